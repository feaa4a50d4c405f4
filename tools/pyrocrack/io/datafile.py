"""LAMMPS data files (write_data): the header and the sections, read once for every tool that
needs them (crack_reference's atoms and bonds, quasistatic's bond coefficients)."""
import pathlib

from .. import InputError
from .text import read_lines

# the section keywords of LAMMPS's data file format (read_data doc page) that write_data writes
SECTIONS = ("Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies",
            "Bonds", "Angles", "Dihedrals", "Impropers", "Pair Coeffs", "PairIJ Coeffs",
            "Bond Coeffs", "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs",
            "BondBond Coeffs", "BondAngle Coeffs", "MiddleBondTorsion Coeffs",
            "EndBondTorsion Coeffs", "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs",
            "BondBond13 Coeffs", "AngleAngle Coeffs", "Atom Type Labels", "Bond Type Labels",
            "Angle Type Labels", "Dihedral Type Labels", "Improper Type Labels")


class DataFile:
    """header: the words of each header line (the first line, a title, left out); sections:
    {keyword: [(line number, words), ...]}; comments (after #) are dropped."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        lines = read_lines(self.path)
        self.header, self.sections = [], {}
        current = None
        for number, raw in enumerate(lines[1:], start=2):
            text = raw.split("#")[0].strip()
            if not text:
                continue
            if text in SECTIONS:
                current = self.sections.setdefault(text, [])
                continue
            if current is None:
                self.header.append(text.split())
            else:
                current.append((number, text.split()))

    def section(self, name):
        """The rows of a section; InputError naming the file when it has none."""
        if name not in self.sections:
            raise InputError(f"{self.path}: no {name} section (a data file of write_data?)")
        return self.sections[name]

    def bounds(self, axis="x"):
        """(lo, hi) of the box along axis, from the header's 'lo hi xlo xhi' line."""
        for words in self.header:
            if words[2:4] == [f"{axis}lo", f"{axis}hi"]:
                return float(words[0]), float(words[1])
        raise InputError(f"{self.path}: no {axis}lo {axis}hi line in the header")
