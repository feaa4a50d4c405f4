"""Snapshots of a lattice: fibres coloured by a per-atom column (e.g. the crack they border), or
every broken spring drawn as a crack segment. A plotting module: it takes the data
(pyrocrack.analysis.snapshots reads it from the deck's dumps, profile and log) and returns
matplotlib Figures (no pyplot, no backend chosen here: the command line chooses it) for the
caller to save or inspect."""
import math

import numpy as np

from .. import InputError
from ..io.lattice import FLAGSHIP_ATOMS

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


def crack_segments(positions, pairs, length):
    """Segments of `length` through each spring's midpoint, perpendicular to it: with length
    s/sqrt(3) they join the centres of the two triangles sharing the spring, so the segments of
    a crack join into a line of the dual honeycomb lattice. Shape (springs, 2 ends, xy)."""
    start, end = positions[pairs[:, 0]], positions[pairs[:, 1]]
    middle = 0.5 * (start + end)
    along = (end - start) / np.linalg.norm(end - start, axis=1)[:, None]
    half = 0.5 * length * np.column_stack([-along[:, 1], along[:, 0]])
    return np.stack([middle - half, middle + half], axis=1)


def strip_count(width, height):
    """Plies longer than 25 thicknesses are cut into stacked strips about 8 thicknesses long,
    so that one broken spring stays visible (3 strips at aspect 26, 5 at 800 x 20 whether or
    not the ply has shrunk)."""
    aspect = width / height
    return 1 if aspect <= 25 else round(aspect / 8)


# the segmentation cracks by relief (compute crack/cluster's count), from the profile file
RELIEF = ("red", "segmentation cracks by relief (the count): {cracks}")
# the through-bands of the bond topology alone (analysis.through_bands), the count's cross-check
THROUGH = ("black", "through-bands of the bond topology (least-holding paths, rule-free): "
           "{bands}")
BRANCH = "their branches (paths that meet a band's): {branches}"


# the command's resolution, and the largest image Agg draws (pixels each way)
DPI = 200
MAX_PIXELS = 2 ** 16 - 1


def figure_height(xlo, xhi, ylo, yhi, count, head):
    """The height in inches of strip_figure's figure."""
    strip_height = 11.0 * (yhi - ylo) * count / (xhi - xlo)
    return head + count * ((0.3 if count > 1 else 0.1) + strip_height + 0.35) + 0.35


def strips_for(strips, xlo, xhi, ylo, yhi, head):
    """The strip count: `strips`, or strip_count's. InputError for more strips than make a
    figure at most MAX_PIXELS high at DPI (--strips 500 of a small ply was a traceback about
    a 2420 x 131527811 pixel image)."""
    if strips is None:
        return strip_count(xhi - xlo, yhi - ylo)
    if strips < 1:
        raise InputError(f"--strips must be 1 or more, not {strips}")
    if figure_height(xlo, xhi, ylo, yhi, strips, head) * DPI > MAX_PIXELS:
        most = 1
        while figure_height(xlo, xhi, ylo, yhi, most + 1, head) * DPI <= MAX_PIXELS:
            most += 1
        raise InputError(f"--strips {strips}: this ply ({xhi - xlo:.4g} x {yhi - ylo:.4g}) takes "
                         f"at most {most} (more make the figure over {MAX_PIXELS} pixels high)")
    return strips


def strip_figure(xlo, xhi, ylo, yhi, count, head):
    """A Figure of `count` stacked strips of the range [xlo, xhi] x [ylo, yhi], each an axes of
    the data's aspect ratio exactly, 11 inches wide, with `head` inches above them for the title
    and the key. Returns the figure, the strips' axes, points per length unit and the figure's
    height in inches."""
    from matplotlib.figure import Figure

    strip_width = (xhi - xlo) / count
    left, axes_width, right = 0.8, 11.0, 0.3
    above, below, foot = 0.3 if count > 1 else 0.1, 0.35, 0.35
    strip_height = axes_width * (yhi - ylo) / strip_width
    width = left + axes_width + right
    height = head + count * (above + strip_height + below) + foot
    figure = Figure(figsize=(width, height))
    strips = []
    for k in range(count):
        bottom = height - head - (k + 1) * (above + strip_height + below) + below
        axes = figure.add_axes([left / width, bottom / height, axes_width / width,
                                strip_height / height])
        low = xlo + k * strip_width
        axes.set_xlim(low, low + strip_width)
        axes.set_ylim(ylo, yhi)
        axes.set_aspect("equal")
        axes.set_ylabel("y (length units)")
        if count > 1:
            axes.set_title(f"x = {low:.0f} to {low + strip_width:.0f}", loc="left", fontsize=9,
                           pad=3)
        strips.append(axes)
    strips[-1].set_xlabel("x (length units of the deck)")
    return figure, strips, axes_width * 72.0 / strip_width, height


def head_texts(figure, height, title, handles, ncol=3):
    """The title and the key (a legend of `handles`) above the strips."""
    figure.suptitle(title, y=1 - 0.15 / height)
    if handles:
        figure.legend(handles=handles, loc="upper center", ncol=ncol, fontsize=9,
                      frameon=False, bbox_to_anchor=(0.5, 1 - 0.45 / height))


def type_name(atom_type, types=FLAGSHIP_ATOMS):
    """The flagship deck's name of an atom type (the ply, or which bar), with its number."""
    names = {types.ply: "ply (fibres)", types.bottom: "bottom bar", types.top: "top bar",
             types.left: "left bar", types.right: "right bar"}
    name = names.get(int(atom_type)) if float(atom_type).is_integer() else None
    return f"atom type {atom_type:g}" + (f", {name}" if name else "")


def colour_groups(value, name):
    """How render colours a per-atom column: [(mask, colours, key text)] and, for a column of
    fractional values, (low, high) for a colour bar (else None). 0 is grey; a column of
    whole numbers (crack IDs) gets one colour of tab20 per value, neighbouring IDs far apart."""
    from matplotlib import colormaps

    zero = value == 0
    groups = [(zero, "0.8", f"{name} = 0: {zero.sum()} atoms")] if zero.any() else []
    ids = np.unique(value[~zero])
    if not len(ids):
        return groups, None
    if np.all(ids == np.round(ids)):
        shuffled = np.random.default_rng(1).permutation(len(ids))
        palette = colormaps["tab20"]
        index = dict(zip(ids, shuffled))
        if len(ids) <= 6:
            groups += [(value == v, [palette(index[v] % 20)], f"{name} = {v:g}: "
                        f"{(value == v).sum()} atoms") for v in ids]
        else:
            colours = [palette(index[v] % 20) for v in value[~zero]]
            groups.append((~zero, colours, f"{name} ≠ 0: {(~zero).sum()} atoms, one colour per "
                           f"value ({len(ids)} values)"))
        return groups, None
    groups.append((~zero, value[~zero], f"{name} ≠ 0 (colour bar)"))
    return groups, (float(ids.min()), float(ids.max()))


def render(atoms, strips=None):
    """Figure of one snapshot of an atom dump (analysis.snapshots.Atoms) in stacked strips as
    render_cracks draws them: each atom a dot of 0.6 lattice spacings, coloured by its
    colouring column (0 grey; e.g. the flagship's crack ID) or else by atom type, with a key;
    the title gives the snapshot's time (eps/eps_c where the log has it)."""
    from matplotlib.lines import Line2D

    x, y, color = atoms.x, atoms.y, atoms.color
    area = max(np.ptp(x), 1.0) * max(np.ptp(y), 1.0)
    # the spacing of a triangular lattice of as many sites in the box the atoms fill
    spacing = math.sqrt(2.0 * area / (math.sqrt(3.0) * len(x)))
    xlo, xhi, ylo, yhi = x.min() - spacing, x.max() + spacing, y.min() - spacing, y.max() + spacing
    if color:
        groups, bar = colour_groups(atoms.values, color)
    elif atoms.types is not None:
        from matplotlib import colormaps
        kinds = np.unique(atoms.types)
        groups = [(atoms.types == t, [colormaps["tab10"](i % 10)],
                   f"{type_name(t)}: {(atoms.types == t).sum()} atoms")
                  for i, t in enumerate(kinds)]
        bar = None
    else:
        groups, bar = [(np.ones(len(x), dtype=bool), "0.3", f"atoms: {len(x)}")], None
    head = 1.6 if bar else 1.1
    count = strips_for(strips, xlo, xhi, ylo, yhi, head)
    figure, strips, scale, height = strip_figure(xlo, xhi, ylo, yhi, count, head)
    dot = (0.6 * spacing * scale) ** 2
    mappable = None
    for axes in strips:
        for mask, colours, _ in groups:
            if bar is not None and not isinstance(colours, (str, list)):
                mappable = axes.scatter(x[mask], y[mask], s=dot, c=colours, cmap="viridis",
                                        vmin=bar[0], vmax=bar[1], linewidths=0)
            else:
                axes.scatter(x[mask], y[mask], s=dot, c=colours, linewidths=0)
    handles = [Line2D([], [], color=c if isinstance(c, str) else c[0], marker="o",
                      linestyle="", label=text)
               for _, c, text in groups if isinstance(c, (str, list))]
    title = f"{atoms.name} at {atoms.time}"
    head_texts(figure, height, title + (f", coloured by {color}" if color else ""), handles)
    if mappable is not None:
        bar_axes = figure.add_axes([0.3, 1 - 1.05 / height, 0.4, 0.12 / height])
        figure.colorbar(mappable, cax=bar_axes, orientation="horizontal", label=color)
    return figure


def render_cracks(data, strips=None):
    """Figure of the broken springs of one timestep (analysis.snapshots.Cracks) drawn as crack
    segments over faint fibres; with the profile's relief bands the segmentation cracks by
    relief as red bands across the ply; with the through-bands of the bond topology their
    least-holding paths, marked under the ply; the title gives the time (eps/eps_c where the
    log has it). Returns {kind: (springs, cracks)} (and "relief": (0, cracks) with a profile,
    "through": (minima, bands) with through-bands) and the Figure."""
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    positions, spacing, found, ids = data.positions, data.spacing, data.found, data.ids
    atom = {"x": data.x, "y": data.y}
    segments = {k: crack_segments(positions, pairs, spacing / math.sqrt(3.0))
                for k, (pairs, _) in found.items()}
    profile, bands = data.bands is not None, data.bands or []
    found_bands = data.through
    through = found_bands is not None
    if through:
        # each band's least-holding minimum filled, its branches hollow
        heads = {min(g, key=lambda k: found_bands.holding[found_bands.bins[k]])
                 for g in found_bands.groups}
    fibre, beam = data.ply[ids], ~data.ply[ids]

    xlo, xhi = atom["x"].min() - spacing, atom["x"].max() + spacing
    ylo, yhi = atom["y"].min() - spacing, atom["y"].max() + spacing
    count = strips_for(strips, xlo, xhi, ylo, yhi, 1.1)
    figure, panels, scale, height = strip_figure(xlo, xhi, ylo, yhi, count, 1.1)
    dot_size = (0.35 * spacing * scale) ** 2
    line_width = min(max(0.15 * scale, 1.0), 2.5)
    ply_y = atom["y"][fibre]
    middle = 0.5 * (ply_y.min() + ply_y.max())
    for axes in panels:
        for a, b, slope, _ in bands:
            # the band along the cut the crack was counted on, from interface to interface
            ys = np.array([ylo, ylo, yhi, yhi])
            xs = np.array([a, b, b, a]) + slope * (ys - middle)
            axes.fill(xs, ys, color=RELIEF[0], alpha=0.18, lw=0)
            axes.plot([0.5 * (a + b) + slope * (ply_y.max() - middle)],
                      [ply_y.max() + 0.6 * spacing], marker="v", color=RELIEF[0], ms=5)
        if through:
            for path in found_bands.paths:
                axes.plot(path[:, 0], path[:, 1], color=THROUGH[0], lw=0.6 * line_width,
                          alpha=0.6)
            for k, x in enumerate(found_bands.x):
                axes.plot([x], [ply_y.min() - 0.6 * spacing], marker="^", color=THROUGH[0],
                          ms=4, mfc=THROUGH[0] if k in heads else "white")
        axes.scatter(atom["x"][fibre], atom["y"][fibre], s=dot_size, c="0.82", linewidths=0)
        axes.scatter(atom["x"][beam], atom["y"][beam], s=dot_size, c="0.45", linewidths=0)
        for kind, (colour, _) in KINDS.items():
            axes.add_collection(LineCollection(segments[kind], colors=colour,
                                               linewidths=line_width, label=kind))
    counts = {k: (len(pairs), cracks) for k, (pairs, cracks) in found.items()}
    handles = [Line2D([], [], color=colour, linewidth=2.5, label=legend_text(text, *counts[k]))
               for k, (colour, text) in reversed(KINDS.items())]
    if profile:
        cracks = len({n for *_, n in bands})
        counts["relief"] = (0, cracks)
        handles.insert(0, Line2D([], [], color=RELIEF[0], marker="v", linewidth=6, alpha=0.4,
                                 label=RELIEF[1].format(cracks=cracks)))
    if through:
        minima, groups = len(found_bands.x), len(found_bands.groups)
        counts["through"] = (minima, groups)
        handles[:0] = [Line2D([], [], color=THROUGH[0], marker="^", linewidth=0.8,
                              label=THROUGH[1].format(bands=groups)),
                       Line2D([], [], color=THROUGH[0], marker="^", mfc="white", linestyle="",
                              label=BRANCH.format(branches=minima - groups))]
    handles += [Line2D([], [], color=c, marker="o", linestyle="", label=text)
                for c, text in (("0.82", "fibres of the ply"), ("0.45", "rigid beams"))]
    head_texts(figure, height, f"Broken springs at {data.time} (mean intact "
               f"spring length s = {spacing:.3g}; crack segments of length s/$\\sqrt{{3}}$)",
               handles)
    return counts, figure
