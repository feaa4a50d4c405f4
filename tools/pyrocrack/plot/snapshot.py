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
    "delamination": ("tab:green", "interfaces: {springs} broken interface spring{s}"),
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
# the through-bands of the bond topology alone (analysis.through_bands), the count's cross-check:
# the colour of their ▲ under the ply, and PATH that of their least-holding paths, drawn over the
# cracks (a path runs along its crack's segments: drawn thin, black and under them, it was lost)
THROUGH = ("black", "through-bands of the bond topology (least-holding paths, rule-free): "
           "{bands}")
PATH = "magenta"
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


# the strips' width and the margins left and right of them, in inches: the figure's width
AXES_WIDTH, MARGINS = 11.0, (0.8, 0.3)
FIGURE_WIDTH = MARGINS[0] + AXES_WIDTH + MARGINS[1]


BAR_HEIGHT = 0.12    # the colour bar of a column of fractional values, in inches


def head_height(key_height, bar=False):
    """The inches above the strips: the title, the key of key_height inches and (bar) a
    colour bar with its ticks and label under the key."""
    return KEY_TOP + key_height + (0.25 + BAR_HEIGHT + 0.5 if bar else 0.15)


def strip_figure(xlo, xhi, ylo, yhi, count, head):
    """A Figure of `count` stacked strips of the range [xlo, xhi] x [ylo, yhi], each an axes of
    the data's aspect ratio exactly, 11 inches wide, with `head` inches above them for the title
    and the key. Returns the figure, the strips' axes, points per length unit and the figure's
    height in inches."""
    from matplotlib.figure import Figure

    strip_width = (xhi - xlo) / count
    left, axes_width, right = MARGINS[0], AXES_WIDTH, MARGINS[1]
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


# the key: its font, and where it is (inches from the figure's top to its top)
KEY = {"loc": "upper center", "fontsize": 9, "frameon": False}
KEY_TOP = 0.45


def key_layout(handles, width, most=3):
    """The columns of the key of `handles` and its height in inches: the most columns, up to
    `most`, in which it fits a figure `width` inches wide with 0.1 inch to spare at each side
    (the key of --profile --through in three columns was wider than the figure, clipped at
    both sides), measured on a scratch figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if not handles:
        return 1, 0.0
    scratch = Figure(figsize=(width, 4.0))
    renderer = FigureCanvasAgg(scratch).get_renderer()
    ncol = min(most, len(handles))
    while True:
        legend = scratch.legend(handles=handles, ncol=ncol, **KEY)
        box = legend.get_window_extent(renderer)
        legend.remove()
        if box.width / scratch.dpi <= width - 0.2 or ncol == 1:
            return ncol, box.height / scratch.dpi
        ncol -= 1


def head_texts(figure, height, title, handles, ncol=3):
    """The title and the key (a legend of `handles` in `ncol` columns) above the strips."""
    figure.suptitle(title, y=1 - 0.15 / height)
    if handles:
        figure.legend(handles=handles, ncol=ncol, bbox_to_anchor=(0.5, 1 - KEY_TOP / height),
                      **KEY)


def type_name(atom_type, types=FLAGSHIP_ATOMS):
    """The flagship deck's name of an atom type (the ply, or which bar), with its number."""
    names = {types.ply: "ply (fibres)", types.bottom: "bottom bar", types.top: "top bar",
             types.left: "left bar", types.right: "right bar"}
    name = names.get(int(atom_type)) if float(atom_type).is_integer() else None
    return f"atom type {atom_type:g}" + (f", {name}" if name else "")


# Roberts' R3 sequence (the golden ratio's step in three dimensions: g is the real root of
# g^4 = g + 1) through hue, saturation and brightness: the k-th colour of
# k * (1/g, 1/g^2, 1/g^3) mod 1, so that colours of consecutive k lie far apart and many stay
# distinct (200 at least 0.07 apart in RGB; tab20 repeated its colours past 20)
R3 = 1.22074408460575947536
SATURATION, BRIGHTNESS = (0.55, 1.0), (0.5, 0.95)


def id_colours(count):
    """`count` RGB colours, one for each of `count` whole-number IDs in increasing order: the
    R3 sequence's points in hue, saturation (0.55 to 1: never the grey of 0) and brightness
    (0.5 to 0.95), starting from its middle. Shape (count, 3)."""
    from matplotlib.colors import hsv_to_rgb

    k = np.arange(count)[:, None]
    step = np.array([1.0 / R3, 1.0 / R3 ** 2, 1.0 / R3 ** 3])
    h, s, v = np.mod(0.5 + k * step, 1.0).T
    return hsv_to_rgb(np.column_stack([h, SATURATION[0] + np.ptp(SATURATION) * s,
                                       BRIGHTNESS[0] + np.ptp(BRIGHTNESS) * v]))


def colour_groups(value, name):
    """How render colours a per-atom column: [(mask, colours, key text)] and, for a column of
    fractional values, (low, high) for a colour bar (else None). 0 is grey; a column of
    whole numbers (crack IDs) gets one colour per value (id_colours, the values in increasing
    order: neighbouring IDs far apart)."""
    zero = value == 0
    groups = [(zero, "0.8", f"{name} = 0: {zero.sum()} atoms")] if zero.any() else []
    ids = np.unique(value[~zero])
    if not len(ids):
        return groups, None
    if np.all(ids == np.round(ids)):
        palette = id_colours(len(ids))
        if len(ids) <= 6:
            groups += [(value == v, [tuple(palette[i])], f"{name} = {v:g}: "
                        f"{(value == v).sum()} atoms") for i, v in enumerate(ids)]
        else:
            colours = palette[np.searchsorted(ids, value[~zero])]
            groups.append((~zero, [tuple(c) for c in colours], f"{name} ≠ 0: {(~zero).sum()} "
                           f"atoms, one colour per value ({len(ids)} values)"))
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
    handles = [Line2D([], [], color=c if isinstance(c, str) else c[0], marker="o",
                      linestyle="", label=text)
               for _, c, text in groups if isinstance(c, (str, list))]
    ncol, key_height = key_layout(handles, FIGURE_WIDTH)
    head = head_height(key_height, bar is not None)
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
    title = f"{atoms.name} at {atoms.time}"
    head_texts(figure, height, title + (f", coloured by {color}" if color else ""), handles,
               ncol)
    if mappable is not None:
        top = KEY_TOP + key_height + 0.25 + BAR_HEIGHT
        bar_axes = figure.add_axes([0.3, 1 - top / height, 0.4, BAR_HEIGHT / height])
        figure.colorbar(mappable, cax=bar_axes, orientation="horizontal", label=color)
    return figure


def render_cracks(data, strips=None):
    """Figure of the broken springs of one timestep (analysis.snapshots.Cracks) drawn as crack
    segments over faint fibres; with the profile's relief bands the segmentation cracks by
    relief as red bands across the ply; with the through-bands of the bond topology their
    least-holding paths over the cracks, each marked under the ply; the title gives the time
    (eps/eps_c where the log has it). Returns {kind: (springs, cracks)} (and "relief":
    (0, cracks) with a profile, "through": (minima, bands) with through-bands) and the
    Figure."""
    from matplotlib import patheffects
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    positions, spacing, found, ids = data.positions, data.spacing, data.found, data.ids
    atom = {"x": data.x, "y": data.y}
    segments = {k: crack_segments(positions, pairs, spacing / math.sqrt(3.0))
                for k, (pairs, _) in found.items()}
    bands = data.bands or []
    found_bands = data.through
    fibre, beam = data.ply[ids], ~data.ply[ids]

    # the key first: its size sets the room above the strips
    counts = {k: (len(pairs), cracks) for k, (pairs, cracks) in found.items()}
    handles = [Line2D([], [], color=colour, linewidth=2.5, label=legend_text(text, *counts[k]))
               for k, (colour, text) in reversed(KINDS.items())]
    if data.bands is not None:
        cracks = len({n for *_, n in bands})
        counts["relief"] = (0, cracks)
        handles.insert(0, Line2D([], [], color=RELIEF[0], marker="v", linewidth=6, alpha=0.4,
                                 label=RELIEF[1].format(cracks=cracks)))
    if found_bands is not None:
        minima, groups = len(found_bands.x), len(found_bands.groups)
        counts["through"] = (minima, groups)
        handles[:0] = [Line2D([], [], color=PATH, marker="^", mfc=THROUGH[0], mec=THROUGH[0],
                              linewidth=2.0, label=THROUGH[1].format(bands=groups)),
                       Line2D([], [], color=THROUGH[0], marker="^", mfc="white", linestyle="",
                              label=BRANCH.format(branches=minima - groups))]
    handles += [Line2D([], [], color=c, marker="o", linestyle="", label=text)
                for c, text in (("0.82", "fibres of the ply"), ("0.45", "rigid beams"))]
    ncol, key_height = key_layout(handles, FIGURE_WIDTH)
    head = head_height(key_height)

    xlo, xhi = atom["x"].min() - spacing, atom["x"].max() + spacing
    ylo, yhi = atom["y"].min() - spacing, atom["y"].max() + spacing
    count = strips_for(strips, xlo, xhi, ylo, yhi, head)
    figure, panels, scale, height = strip_figure(xlo, xhi, ylo, yhi, count, head)
    dot_size = (0.35 * spacing * scale) ** 2
    line_width = min(max(0.15 * scale, 1.0), 2.5)
    ply_y = atom["y"][fibre]
    middle = 0.5 * (ply_y.min() + ply_y.max())
    # the least-holding paths over everything else: a contrasting colour with a white edge,
    # as wide as the crack segments (a path runs along its crack's)
    halo = [patheffects.withStroke(linewidth=line_width + 1.5, foreground="white")]
    for axes in panels:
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
                                               linewidths=line_width, label=kind))
        if found_bands is not None:
            for path in found_bands.paths:
                axes.plot(path[:, 0], path[:, 1], color=PATH, lw=line_width, zorder=3,
                          path_effects=halo, label="least-holding path")
            for k, x in enumerate(found_bands.x):
                axes.plot([x], [ply_y.min() - 0.6 * spacing], marker="^", color=THROUGH[0],
                          ms=4, mfc=THROUGH[0] if k in found_bands.lowest else "white",
                          zorder=3)
    head_texts(figure, height, f"Broken springs at {data.time} (mean intact "
               f"spring length s = {spacing:.3g}; crack segments of length s/$\\sqrt{{3}}$)",
               handles, ncol)
    return counts, figure
