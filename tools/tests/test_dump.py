import numpy as np
import pytest

from pyrocrack import InputError, cli
from pyrocrack.io import dump

ATOMS = """ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS ff ff pp
0 1
0 1
-0.5 0.5
ITEM: ATOMS id type x y
1 1 0.0 0.5
2 1 1.0 0.5
ITEM: TIMESTEP
100
ITEM: NUMBER OF ENTRIES
0
ITEM: BOX BOUNDS ff ff pp
0 1
0 1
-0.5 0.5
ITEM: ENTRIES c_a[1] c_a[2]
"""


def test_reads_atom_and_empty_local_snapshots(tmp_path):
    path = tmp_path / "dump.txt"
    path.write_text(ATOMS)
    snapshots = list(dump.read_dump(path))
    assert [s[0] for s in snapshots] == [0, 100]
    step, columns, data = snapshots[0]
    assert columns == ["id", "type", "x", "y"]
    np.testing.assert_array_equal(data[:, 2], [0.0, 1.0])
    step, columns, data = dump.snapshot_at(path)
    assert step == 100 and columns == ["c_a[1]", "c_a[2]"] and data.shape == (0, 2)


def test_units_and_time_items_and_labels(tmp_path):
    path = tmp_path / "dump.txt"
    # dump_modify units yes writes UNITS once, time yes TIME before each TIMESTEP;
    # dump_modify label BONDS names the entries of a dump local
    path.write_text("ITEM: UNITS\nlj\n" + ATOMS.replace("ITEM: TIMESTEP\n", "ITEM: TIME\n0.5\n"
                                                       "ITEM: TIMESTEP\n").replace("ENTRIES", "BONDS"))
    assert [(s, c) for s, c, _ in dump.read_dump(path)] == [
        (0, ["id", "type", "x", "y"]), (100, ["c_a[1]", "c_a[2]"])]


@pytest.mark.parametrize("text, arguments, message", [
    (None, [], "No such file or directory"),
    ("", [], "no snapshot"),
    (ATOMS[:ATOMS.index("2 1 1.0")], [], "ends inside the snapshot that starts at line 1 "
                                         "(truncated: a killed run?)"),
    (ATOMS.replace("NUMBER OF ATOMS\n2", "NUMBER OF ATOMS\ntwo"), [], ":4: garbled dump"),
    (ATOMS.replace("1.0 0.5", "1.0"), ["--step", "0"],
     "the snapshot of step 0 has rows that are not 4 numbers"),
    (b"\x89PNG\r\n\x1a\n\x00\x00", [], "not a text file"),
    ("LAMMPS (4 Jul 2026)\n", [], ":1: not a LAMMPS text dump (expected ITEM: TIMESTEP"),
    (ATOMS, [], "no column x, y (an atom dump: dump custom ... id x y) (have: c_a[1] c_a[2])"),
    (ATOMS, ["--step", "0", "--color", "crack"], "no column crack (have: id type x y)"),
])
def test_snapshot_mistakes_are_one_line(tmp_path, capsys, text, arguments, message):
    path = tmp_path / "dump.txt"
    if isinstance(text, bytes):
        path.write_bytes(text)
    elif text is not None:
        path.write_text(text)
    assert cli.main(["snapshot", str(path), str(tmp_path / "s.png")] + arguments) == 1
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1 and error.startswith("pyrocrack snapshot: ")


def test_lattices_read_each_dump_once_for_every_step(tmp_path, monkeypatch):
    """issue 30, item 4: dump.Lattices gives lattice_at at any step, with each dump split once,
    and numpy's parser reads the numbers to the bits float() reads."""
    atoms, bonds = tmp_path / "atoms", tmp_path / "bonds"
    rng = np.random.default_rng(2)
    xy = {step: rng.normal(size=(3, 2)) * 10.0 ** rng.integers(-8, 8, (3, 2)) for step in (0, 5)}
    box = "ITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n-0.5 0.5\n"
    atoms.write_text("".join(
        f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n3\n{box}ITEM: ATOMS id x y\n" +
        "".join(f"{i + 1} {x!r} {y!r}\n" for i, (x, y) in enumerate(xy[step])) for step in xy))
    bonds.write_text("".join(
        f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ENTRIES\n{1 + step // 5}\n{box}"
        "ITEM: ENTRIES batom1 batom2 btype\n1 2 1\n" + ("2 3 2\n" if step else "")
        for step in xy))
    want = {step: dump.lattice_at(atoms, bonds, step) for step in (0, 5, None)}
    splits, split = [], dump.split
    monkeypatch.setattr(dump, "split", lambda path: splits.append(path) or split(path))
    lattices = dump.Lattices(atoms, bonds)
    for step, (timestep, positions, pairs, kinds) in want.items():
        got = lattices.at(step)
        assert got[0] == timestep and got[1].tobytes() == positions.tobytes()
        assert got[2].tolist() == pairs.tolist() and got[3].tolist() == kinds.tolist()
    assert splits == [atoms, bonds]
    assert want[5][1][1:].tolist() == xy[5].tolist()    # repr's digits read back to the bit
    with pytest.raises(InputError, match="no snapshot at step 3"):
        lattices.at(3)
