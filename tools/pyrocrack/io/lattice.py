"""What the tools read from a deck's dumps about its lattice: which bond types are matrix and
interface springs (and the types they break into), which atom types are the ply and the bars,
as the commands' options give them. The ply's atoms and rows from these types:
pyrocrack.analysis.ply; a dump's columns: pyrocrack.io.dump.columns.

The defaults are the types of examples/pyrolysis/in.pyrolysis; other decks give theirs with the
commands' --matrix and --interface options (as compute crack/cluster's matrix and interface
keywords) and quasistatic's --atom-types.
"""
import dataclasses

import numpy as np

from .. import InputError

# bond types of examples/pyrolysis/in.pyrolysis
MATRIX, MATRIX_BROKEN, INTERFACE, INTERFACE_BROKEN = 1, 2, 3, 4
# its atom types: the ply's fibres, the fixed bottom bar and the moving top, left and right bars
PLY, BOTTOM_BAR, TOP_BAR, LEFT_BAR, RIGHT_BAR = 1, 2, 3, 4, 5


@dataclasses.dataclass(frozen=True)
class BondTypes:
    """The matrix and interface spring types of a deck, each {intact type: broken type}."""
    matrix: tuple = ((MATRIX, MATRIX_BROKEN),)
    interface: tuple = ((INTERFACE, INTERFACE_BROKEN),)

    @property
    def matrix_intact(self):
        return tuple(t for t, _ in self.matrix)

    @property
    def matrix_broken(self):
        return tuple(b for _, b in self.matrix)

    @property
    def matrix_all(self):
        return self.matrix_intact + self.matrix_broken

    @property
    def interface_intact(self):
        return tuple(t for t, _ in self.interface)

    @property
    def interface_broken(self):
        return tuple(b for _, b in self.interface)

    @property
    def interface_all(self):
        return self.interface_intact + self.interface_broken

    def intact_of(self, kind):
        """The bond types with every broken matrix spring made intact again."""
        undamaged = np.array(kind, copy=True)
        for intact, broken in self.matrix:
            undamaged[np.asarray(kind) == broken] = intact
        return undamaged

    def describe(self):
        def pairs(p):
            return " ".join(f"{t}:{b}" for t, b in p)
        return f"--matrix {pairs(self.matrix)} --interface {pairs(self.interface)}"


FLAGSHIP = BondTypes()


@dataclasses.dataclass(frozen=True)
class AtomTypes:
    """The atom types of a deck's scene: the ply's fibres, the fixed bottom bar and the top,
    left and right bars that move (quasistatic's --atom-types)."""
    ply: int = PLY
    bottom: int = BOTTOM_BAR
    top: int = TOP_BAR
    left: int = LEFT_BAR
    right: int = RIGHT_BAR

    @property
    def moving(self):
        return (self.top, self.left, self.right)

    @property
    def all(self):
        return (self.ply, self.bottom) + self.moving

    def describe(self):
        return (f"{self.ply} ply, {self.bottom} bottom, {self.top} top, {self.left} left, "
                f"{self.right} right bar")


FLAGSHIP_ATOMS = AtomTypes()


def atom_types(values=None):
    """The AtomTypes of --atom-types PLY BOTTOM TOP LEFT RIGHT (None: the flagship's)."""
    if not values:
        return FLAGSHIP_ATOMS
    try:
        numbers = [int(v) for v in values]
    except ValueError:
        numbers = []
    if len(numbers) != 5 or len(set(numbers)) != 5 or min(numbers) < 1:
        raise InputError("--atom-types takes five different atom types from 1 up: PLY BOTTOM TOP "
                         f"LEFT RIGHT (the flagship's 1 2 3 4 5), not {' '.join(map(str, values))}")
    return AtomTypes(*numbers)


def parse_pairs(values, option):
    """TYPE:BROKEN words of an option (e.g. --matrix 1:2) -> ((1, 2), ...)."""
    found = []
    for value in values:
        intact, colon, broken = str(value).partition(":")
        try:
            pair = (int(intact), int(broken))
        except ValueError:
            raise InputError(f"{option} takes TYPE:BROKEN_TYPE pairs of bond types, e.g. 1:2, "
                             f"not {value}") from None
        if not colon or min(pair) < 1 or pair[0] == pair[1]:
            raise InputError(f"{option} takes TYPE:BROKEN_TYPE pairs of two bond types from 1 "
                             f"up, e.g. 1:2, not {value}")
        found.append(pair)
    return tuple(found)


def bond_types(matrix=None, interface=None):
    """The BondTypes of the --matrix and --interface options (None: the flagship's)."""
    types = BondTypes(parse_pairs(matrix, "--matrix") if matrix else FLAGSHIP.matrix,
                      parse_pairs(interface, "--interface") if interface else FLAGSHIP.interface)
    every = types.matrix_all + types.interface_all
    twice = sorted({t for t in every if every.count(t) > 1})
    if twice:
        raise InputError(f"bond type {twice[0]} is given twice in {types.describe()}")
    return types
