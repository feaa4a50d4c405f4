"""The figures of `pyrocrack mmd` (pyrocrack.theory.mmd computes the curves): crack density and
delamination against strain or temperature, saturation and onsets against the ply thickness.
matplotlib's Figure without pyplot: no backend is chosen here."""
import numpy as np


def x_values(curve, x, eps_c):
    return curve.temperature if x == "temperature" else curve.misfit / eps_c


X_LABELS = {"strain": r"misfit strain $\varepsilon/\varepsilon_c$ (dimensionless)",
            "temperature": "temperature $T$ (K)"}


def plot_crack_density(curves, x, eps_c, title):
    """A Figure, per outer-ply choice (a row): (a) N_seg t/l, a dot where delamination starts,
    and (b) the delaminated fraction (d1 + d2)/(2a) of the interface, against strain or
    temperature, one colour per 90° ply thickness. (matplotlib's Figure without pyplot: no
    backend is chosen here.)"""
    from matplotlib import colormaps
    from matplotlib.figure import Figure

    families = list(dict.fromkeys(c.outer for c in curves))
    figure = Figure(figsize=(11.0, 0.6 + 3.9 * len(families)))
    panels = figure.subplots(len(families), 2, squeeze=False)
    thicknesses = sorted({c.t_mm for c in curves})
    colour_of = dict(zip(thicknesses,
                         colormaps["viridis"](np.linspace(0.0, 0.85, len(thicknesses)))))
    letters = iter("abcdefghijklmnopqrstuvwxyz")
    for outer, (left, right) in zip(families, panels):
        for c in (c for c in curves if c.outer == outer):
            xs = x_values(c, x, eps_c)
            colour = colour_of[c.t_mm]
            left.plot(xs, c.nseg_t_over_l, color=colour, label=f"t = {c.t_mm:g} mm")
            right.plot(xs, c.delaminated, color=colour, label=f"t = {c.t_mm:g} mm")
            if c.first_delamination is not None:
                d = c.first_delamination
                left.plot(xs[d], c.nseg_t_over_l[d], "o", color=colour, markersize=4)
        left.set_ylabel(r"segmentation crack density $N_{seg}\,t/l = t/(2a)$ (dimensionless)",
                        fontsize=9)
        right.set_ylabel(r"delaminated fraction $(d_1 + d_2)/(2a)$ (dimensionless)", fontsize=9)
        left.set_title(f"({next(letters)}) crack density, {outer.label}; dot: delamination "
                       "starts", fontsize=10)
        right.set_title(f"({next(letters)}) delamination, {outer.label}", fontsize=10)
        for axes, corner in ((left, "lower right"), (right, "upper left")):
            axes.set_xlabel(X_LABELS[x])
            axes.grid(alpha=0.3)
            axes.set_ylim(bottom=0.0, top=1.12 * max(axes.get_ylim()[1], 1e-3))
            axes.legend(fontsize=8, title="90° ply thickness", title_fontsize=8, loc=corner)
    figure.suptitle(title, fontsize=9)
    figure.tight_layout()
    return figure


def plot_saturation(curves, x, eps_c, title):
    """A Figure of (a) the segment ratio at saturation against the 90° ply thickness, (b) the
    onsets of segmentation and delamination: the paper's Fig. 3dplot."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(10.5, 4.2))
    left, right = figure.subplots(1, 2)
    for outer in dict.fromkeys(c.outer for c in curves):
        mine = sorted((c for c in curves if c.outer == outer), key=lambda c: c.t_mm)
        t = [c.t_mm for c in mine]
        sat = [np.nan if c.saturation is None else c.saturation for c in mine]
        line, = left.plot(t, sat, "o-", label=outer.label)

        def onset(c, step):
            return np.nan if step is None else x_values(c, x, eps_c)[step]

        right.plot(t, [onset(c, c.first_crack) for c in mine], "o-", color=line.get_color(),
                   label=f"segmentation, {outer.label}")
        right.plot(t, [onset(c, c.first_delamination) for c in mine], "s--",
                   color=line.get_color(), label=f"delamination, {outer.label}")
    left.set_xlabel("90° ply thickness $t = 2t_1$ (mm)")
    left.set_ylabel(r"saturation $N_{seg}\,t/l = t/(2a)$ (dimensionless)")
    left.set_title("(a) segment thickness/width ratio at saturation", fontsize=10)
    right.set_xlabel("90° ply thickness $t = 2t_1$ (mm)")
    right.set_ylabel("initiation " + X_LABELS[x])
    right.set_title("(b) initiation of segmentation and delamination", fontsize=10)
    for axes in (left, right):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=7)
    left.set_ylim(bottom=0.0, top=1.15 * np.nanmax([c.saturation or 0.0 for c in curves] + [0.1]))
    figure.suptitle(title, fontsize=9)
    figure.tight_layout()
    return figure
