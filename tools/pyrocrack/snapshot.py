"""Snapshots of a lattice: fibres coloured by a per-atom column (e.g. the crack they border), or
every broken spring drawn as a crack segment (from the deck's dumps of cracks and bonds)."""
import math

import numpy as np

from . import InputError, dump

# bond types of examples/pyrolysis/in.pyrolysis
MATRIX, MATRIX_BROKEN, INTERFACE, INTERFACE_BROKEN = 1, 2, 3, 4

# kinds of broken springs, in drawing order (the last on top): colour, legend text
KINDS = {
    "ends": ("0.55", "ply ends: {springs} broken interface spring{s}"),
    "delamination": ("tab:green", "delaminations: {springs} broken interface spring{s}"),
    "other": ("navy", "other cracks: {springs} spring{s} in {cracks} crack{c}"),
    "segmentation": ("darkorange", "spanning clusters (the paper's rule): {springs} spring{s} in "
                     "{cracks} crack{c}"),
}


def legend_text(text, springs, cracks):
    return text.format(springs=springs, cracks=cracks, s="" if springs == 1 else "s",
                       c="" if cracks == 1 else "s")


def render(atom_dump, png, color="", step=None, size=1.0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    snapshot = dump.snapshot_at(atom_dump, step)
    timestep = snapshot[0]
    atom = columns(atom_dump, snapshot, ["x", "y"] + ([color] if color else []))
    x, y = atom["x"], atom["y"]
    width = max(np.ptp(x), 1.0)
    height = max(np.ptp(y), 1.0)
    figure, axes = plt.subplots(figsize=(min(40, max(6, width / height * 3)), 3.5))
    if color:
        value = atom[color]
        background = value == 0
        axes.scatter(x[background], y[background], s=size, c="0.8", linewidths=0)
        ids = np.unique(value[~background])
        # neighbouring cracks get distant colours
        shuffled = np.random.default_rng(1).permutation(len(ids)) if len(ids) else ids
        index = {v: shuffled[i] for i, v in enumerate(ids)}
        colours = [index[v] for v in value[~background]]
        axes.scatter(x[~background], y[~background], s=4 * size, c=colours, cmap="tab20",
                     linewidths=0)
    else:
        axes.scatter(x, y, s=size, c="0.3", linewidths=0)
    axes.set_aspect("equal")
    axes.set_title(f"step {timestep}")
    axes.set_xlabel("x")
    axes.set_ylabel("y")
    figure.tight_layout()
    figure.savefig(png, dpi=150)
    plt.close(figure)
    return timestep


def columns(path, snapshot, names):
    """{name: column} of a snapshot; InputError naming the dump if one is missing."""
    _, have, data = snapshot
    missing = [n for n in names if n not in have]
    if missing:
        # a dump local in place of the atom dump is the likely mistake: say what is needed
        atoms = " (an atom dump: dump custom ... id x y)" if "x" in missing else ""
        raise InputError(f"{path}: no column {', '.join(missing)}{atoms} (have: "
                         f"{' '.join(have) or 'none'})")
    return {n: data[:, have.index(n)] for n in names}


def crack_segments(positions, pairs, length):
    """Segments of `length` through each spring's midpoint, perpendicular to it: with length
    s/sqrt(3) they join the centres of the two triangles sharing the spring, so the segments of
    a crack join into a line of the dual honeycomb lattice. Shape (springs, 2 ends, xy)."""
    start, end = positions[pairs[:, 0]], positions[pairs[:, 1]]
    middle = 0.5 * (start + end)
    along = (end - start) / np.linalg.norm(end - start, axis=1)[:, None]
    half = 0.5 * length * np.column_stack([-along[:, 1], along[:, 0]])
    return np.stack([middle - half, middle + half], axis=1)


def boundary_rows(positions, pairs, kind, ply, spacing):
    """Which atoms are the ply's top and bottom rows, and the interface springs (ply atom first)
    with their mask among all springs."""
    # the beams keep their x, so the beam atoms over the ply's x range are those of the top and
    # bottom beams, and the ply atoms bonded to them are the top and bottom rows, corners
    # included (compute crack/cluster's top and bottom)
    interface_kind = np.isin(kind, (INTERFACE, INTERFACE_BROKEN))
    interface = pairs[interface_kind]
    interface = np.where(ply[interface[:, :1]], interface, interface[:, ::-1])
    ply_x = positions[ply, 0]
    beam_x = positions[interface[:, 1], 0]
    over_ply = (beam_x > ply_x.min() - 0.25 * spacing) & (beam_x < ply_x.max() + 0.25 * spacing)
    top_or_bottom = np.zeros(len(positions), dtype=bool)
    top_or_bottom[interface[over_ply, 0]] = True
    return top_or_bottom, interface, interface_kind


def broken_springs(positions, cracks, bonds):
    """Atom-ID pairs of the broken springs of each kind with their crack counts, the mean intact
    matrix spring length s, and which atoms are the ply's (by atom ID).
    cracks, bonds: columns of the crack and bond dumps."""
    pairs = np.column_stack([bonds["batom1"], bonds["batom2"]]).astype(int)
    kind = bonds["btype"]
    if pairs.size and (pairs.max() >= len(positions) or np.isnan(positions[pairs]).any()):
        raise InputError("the bond dump has atoms that the atom dump lacks (another run?)")
    ply = np.zeros(len(positions), dtype=bool)
    ply[pairs[np.isin(kind, (MATRIX, MATRIX_BROKEN))].ravel()] = True
    intact = pairs[kind == MATRIX]
    if not len(intact):
        raise InputError(f"the bond dump has no intact matrix springs (btype {MATRIX})")
    spacing = np.linalg.norm(positions[intact[:, 1]] - positions[intact[:, 0]], axis=1).mean()

    top_or_bottom, interface, interface_kind = boundary_rows(positions, pairs, kind, ply, spacing)
    broken_interface = interface[kind[interface_kind] == INTERFACE_BROKEN]
    delaminated = top_or_bottom[broken_interface[:, 0]]

    crack_pairs = np.column_stack([cracks["atom1"], cracks["atom2"]]).astype(int)
    spanning = cracks["segmentation"] == 1
    found = {
        "ends": (broken_interface[~delaminated], 0),
        "delamination": (broken_interface[delaminated], 0),
        "other": (crack_pairs[~spanning], len(np.unique(cracks["crack"][~spanning]))),
        "segmentation": (crack_pairs[spanning], len(np.unique(cracks["crack"][spanning]))),
    }
    return found, spacing, ply


def strip_count(width, height):
    """Plies longer than 25 thicknesses are cut into stacked strips about 8 thicknesses long,
    so that one broken spring stays visible (3 strips at aspect 26, 5 at 800 x 20 whether or
    not the ply has shrunk)."""
    aspect = width / height
    return 1 if aspect <= 25 else round(aspect / 8)


# the segmentation cracks by relief (compute crack/cluster's count), from the profile file
RELIEF = ("red", "segmentation cracks by relief (the count): {cracks}")


def relief_bands(profile_path, step):
    """(x from, x to, x per unit height, crack number) of each run of bins of one segmentation
    crack by relief at `step` in the deck's profile file (column 5: its number, or a flag in a
    file of 5 columns; column 6: the incline of the cut it was counted along), widened to whole
    bins; x from and to are at the ply's mid-height. A crack across the ends of a periodic ply
    is two runs of one number."""
    from . import ply_load
    profiles = ply_load.read_profile(profile_path)
    if step not in profiles:
        raise InputError(f"{profile_path}: no profile at step {step} (has "
                         f"{', '.join(map(str, list(profiles)[:12]))})")
    rows = profiles[step]
    width = rows[1, 0] - rows[0, 0] if len(rows) > 1 else 1.0
    number = rows[:, 4]
    if rows.shape[1] == 5:    # flags: each run is a crack
        number = np.cumsum(np.diff(np.concatenate([[0.0], number > 0]).astype(int)) == 1) * (
            number > 0)
    slope = rows[:, 5] if rows.shape[1] > 5 else np.zeros(len(rows))
    bands, start = [], None
    for b in range(len(rows) + 1):
        here = number[b] if b < len(rows) else 0.0
        if start is not None and here != number[start]:
            bands.append((rows[start, 0] - 0.5 * width, rows[b - 1, 0] + 0.5 * width,
                          float(slope[start]), int(number[start])))
            start = None
        if start is None and here > 0:
            start = b
    return bands


def strain_at(log, step):
    """eps/eps_c at `step` from a deck's log (between two thermo rows, in proportion: the deck
    loads linearly), None if its thermo has no eps/eps_c around that step."""
    from . import logfile
    for run in logfile.read_thermo(log):
        steps = run["Step"]
        if "eps/eps_c" in run and steps[0] <= step <= steps[-1]:
            return float(np.interp(step, steps, run["eps/eps_c"]))
    return None


def render_cracks(atom_dump, crack_dump, bond_dump, png, step=None, strips=None, profile=None,
                  log=None):
    """Draw the broken springs of one timestep as crack segments over faint fibres, and with the
    deck's profile file the segmentation cracks by relief as red bands across the ply; with its
    log the title gives eps/eps_c. Returns the timestep and {kind: (springs, cracks)} (and
    "relief": (0, cracks) with a profile)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    atoms = dump.snapshot_at(atom_dump, step)
    timestep = atoms[0]
    crack_snapshot = dump.snapshot_at(crack_dump, timestep)
    bond_snapshot = dump.snapshot_at(bond_dump, timestep)
    atom = columns(atom_dump, atoms, ["id", "x", "y"])
    ids = atom["id"].astype(int)
    positions = np.full((ids.max() + 1, 2), np.nan)
    positions[ids] = np.column_stack([atom["x"], atom["y"]])
    found, spacing, ply = broken_springs(
        positions,
        columns(crack_dump, crack_snapshot, ["atom1", "atom2", "crack", "segmentation"]),
        columns(bond_dump, bond_snapshot, ["batom1", "batom2", "btype"]))
    segments = {k: crack_segments(positions, pairs, spacing / math.sqrt(3.0))
                for k, (pairs, _) in found.items()}
    bands = relief_bands(profile, timestep) if profile else []
    fibre, beam = ply[ids], ~ply[ids]

    xlo, xhi = atom["x"].min() - spacing, atom["x"].max() + spacing
    ylo, yhi = atom["y"].min() - spacing, atom["y"].max() + spacing
    count = strips or strip_count(xhi - xlo, yhi - ylo)
    strip_width = (xhi - xlo) / count
    # the layout in inches, so that each strip's axes has the data's aspect ratio exactly
    left, axes_width, right = 0.8, 11.0, 0.3
    head, above, below, foot = 1.1, 0.3 if count > 1 else 0.1, 0.35, 0.35
    strip_height = axes_width * (yhi - ylo) / strip_width
    width = left + axes_width + right
    height = head + count * (above + strip_height + below) + foot
    figure = plt.figure(figsize=(width, height))
    scale = axes_width * 72.0 / strip_width    # points per length unit
    dot_size = (0.35 * spacing * scale) ** 2
    line_width = min(max(0.15 * scale, 1.0), 2.5)
    for k in range(count):
        bottom = height - head - (k + 1) * (above + strip_height + below) + below
        axes = figure.add_axes([left / width, bottom / height, axes_width / width,
                                strip_height / height])
        low = xlo + k * strip_width
        ply_y = atom["y"][fibre]
        middle = 0.5 * (ply_y.min() + ply_y.max())
        for a, b, slope, _ in bands:
            # the band along the cut the crack was counted on, from interface to interface
            ys = np.array([ylo, ylo, yhi, yhi])
            xs = np.array([a, b, b, a]) + slope * (ys - middle)
            axes.fill(xs, ys, color=RELIEF[0], alpha=0.18, lw=0)
            axes.plot([0.5 * (a + b) + slope * (ply_y.max() - middle)],
                      [ply_y.max() + 0.6 * spacing], marker="v", color=RELIEF[0], ms=5)
        axes.scatter(atom["x"][fibre], atom["y"][fibre], s=dot_size, c="0.82", linewidths=0)
        axes.scatter(atom["x"][beam], atom["y"][beam], s=dot_size, c="0.45", linewidths=0)
        for kind, (colour, _) in KINDS.items():
            axes.add_collection(LineCollection(segments[kind], colors=colour,
                                               linewidths=line_width))
        axes.set_xlim(low, low + strip_width)
        axes.set_ylim(ylo, yhi)
        axes.set_aspect("equal")
        axes.set_ylabel("y")
        if count > 1:
            axes.set_title(f"x = {low:.0f} to {low + strip_width:.0f}", loc="left", fontsize=9,
                           pad=3)
    axes.set_xlabel("x (length units of the deck)")
    counts = {k: (len(pairs), cracks) for k, (pairs, cracks) in found.items()}
    handles = [Line2D([], [], color=colour, linewidth=2.5, label=legend_text(text, *counts[k]))
               for k, (colour, text) in reversed(KINDS.items())]
    if profile:
        cracks = len({n for *_, n in bands})
        counts["relief"] = (0, cracks)
        handles.insert(0, Line2D([], [], color=RELIEF[0], marker="v", linewidth=6, alpha=0.4,
                                 label=RELIEF[1].format(cracks=cracks)))
    handles += [Line2D([], [], color=c, marker="o", linestyle="", label=text)
                for c, text in (("0.82", "fibres of the ply"), ("0.45", "rigid beams"))]
    strain = strain_at(log, timestep) if log else None
    when = f"ε^m/ε_c = {strain:.2f} (step {timestep})" if strain is not None else f"step {timestep}"
    figure.suptitle(f"Broken springs at {when} (mean intact spring length "
                    f"s = {spacing:.3g}; crack segments of length s/$\\sqrt{{3}}$)",
                    y=1 - 0.15 / height)
    figure.legend(handles=handles, loc="upper center", ncol=3, fontsize=9, frameon=False,
                  bbox_to_anchor=(0.5, 1 - 0.45 / height))
    figure.savefig(png, dpi=200)
    plt.close(figure)
    return timestep, counts
