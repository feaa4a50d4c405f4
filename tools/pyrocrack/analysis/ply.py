"""The ply in a deck's bond dump: which atoms are the ply's (by the deck's spring types,
pyrocrack.io.lattice), its intact matrix springs, its top and bottom rows and the interface
springs. Used by cuts, quasistatic and the crack snapshots."""
import numpy as np

from .. import InputError
from ..io.lattice import FLAGSHIP


def ply_atoms(count, pairs, kind, types=FLAGSHIP):
    """Which of `count` atom IDs are the ply's: those of matrix springs, intact or broken."""
    ply = np.zeros(count, dtype=bool)
    ply[pairs[np.isin(kind, types.matrix_all)].ravel()] = True
    return ply


def intact_matrix(pairs, kind, types=FLAGSHIP):
    """The atom pairs of the intact matrix springs; InputError when there are none (another
    deck's types need --matrix)."""
    intact = pairs[np.isin(kind, types.matrix_intact)]
    if not len(intact):
        raise InputError(f"the bond dump has no intact matrix springs (btype "
                         f"{' '.join(map(str, types.matrix_intact))}; other types: --matrix)")
    return intact


def boundary_rows(positions, pairs, kind, ply, spacing, types=FLAGSHIP):
    """Which atoms are the ply's top and bottom rows, and the interface springs (ply atom first)
    with their mask among all springs."""
    # the beams keep their x, so the beam atoms over the ply's x range are those of the top and
    # bottom beams, and the ply atoms bonded to them are the top and bottom rows, corners
    # included (compute crack/cluster's top and bottom)
    interface_kind = np.isin(kind, types.interface_all)
    interface = pairs[interface_kind]
    interface = np.where(ply[interface[:, :1]], interface, interface[:, ::-1])
    ply_x = positions[ply, 0]
    beam_x = positions[interface[:, 1], 0]
    over_ply = (beam_x > ply_x.min() - 0.25 * spacing) & (beam_x < ply_x.max() + 0.25 * spacing)
    top_or_bottom = np.zeros(len(positions), dtype=bool)
    top_or_bottom[interface[over_ply, 0]] = True
    return top_or_bottom, interface, interface_kind
