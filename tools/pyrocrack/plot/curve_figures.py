"""The figure of ensembles' curves (pyrocrack.analysis.curves averages them): one panel per
quantity, the mean as a line, its standard error as a band; axis labels of the deck's thermo
columns. matplotlib's Figure without pyplot: no backend is chosen here."""
import numpy as np

from .. import InputError
from ..analysis.curves import temperature_scale

# axis labels of the thermo columns of examples/pyrolysis/in.pyrolysis (the paper's symbols)
LABELS = {
    "Step": "timestep",
    "eps": r"matrix strain $\varepsilon^m$ (dimensionless)",
    "eps/eps_c": r"$\varepsilon^m/\varepsilon_c$ (dimensionless)",
    "broken": r"broken matrix springs $N_{broken}$ (count)",
    # the paper writes N_cracks / N_bonds for the fraction of the matrix springs broken
    "broken/bonds": r"broken / all matrix springs $N_{broken}/N_{bonds}$",
    "cracks": "cracks (count)",
    "Nseg": r"segmentation cracks $N_{seg}$ (count)",
    "Nseg_t/l": r"$N_{seg}\,t/l$ (dimensionless)",
    "spacing": "segmentation crack spacing / $t$ (dimensionless)",
    "porosity": "total porosity (area fraction)",
    "closed": "closed porosity (area fraction)",
    "open": "open porosity (area fraction)",
    "load": r"ply's load / undamaged ply's $N/N_0$ (dimensionless)",
    "matrix_broken": "broken matrix springs (count)",
    "delam_top": "broken interface springs, top (count)",
    "delam_bottom": "broken interface springs, bottom (count)",
    "PotEng": "potential energy (LJ units)",
}

DEFAULT_TITLE = r"ensemble mean (line) $\pm$ standard error over the seeds (band)"


def axis_label(column):
    return LABELS.get(column, column)


def add_temperature_axis(axes, eps, temperature):
    """A secondary top axis of temperature over a strain axis (the table must cover it)."""
    from matplotlib.ticker import MaxNLocator

    low, high = axes.get_xlim()
    if low < eps[0] or high > eps[-1]:
        raise InputError(f"the temperature table covers eps {eps[0]:g} to {eps[-1]:g}, "
                         f"the curves {low:g} to {high:g}")
    scale = temperature_scale(eps, temperature)
    top = axes.secondary_xaxis("top", functions=scale)
    # few ticks, so that labels do not crowd where the temperature rises fast in the strain,
    # and only inside the table (interpolation clamps outside values onto its ends)
    t_low, t_high = sorted(scale[0](np.array([low, high])))
    top.set_xticks([t for t in MaxNLocator(nbins=5).tick_values(t_low, t_high)
                    if t_low <= t <= t_high])
    top.set_xlabel("temperature (K)")
    return top


def panel_grid(count):
    """(rows, columns) of the panels of `count` quantities: one row up to 3, 2 x 2 for 4, then
    rows of 3."""
    columns = count if count <= 3 else 2 if count == 4 else 3
    return -(-count // columns), columns


BAND_TEXT = r"line: mean over the seeds; band: mean $\pm$ its standard error"


def plot_ensembles(ensembles, x, ys, temperature=None, title=DEFAULT_TITLE):
    """A Figure of one panel per y (in a grid: 2 x 2 for four), each with its own y label: each
    ensemble's mean as a line, its standard error as a band; below the panels one legend
    naming the ensembles (line and band) and saying what line and band are; the title wrapped
    to the figure's width. temperature: (eps, T) of read_temperature, drawn as a top axis (x
    must be eps). A plotting function: matplotlib's Figure without pyplot, so no backend is
    chosen here."""
    import textwrap

    from matplotlib.figure import Figure
    from matplotlib.legend_handler import HandlerTuple
    from matplotlib.patches import Patch
    from matplotlib.ticker import MaxNLocator

    rows, columns = panel_grid(len(ys))
    width = max(6.4, 4.8 * columns)
    lines = []
    for paragraph in (title or "").split("\n"):
        lines += textwrap.wrap(paragraph, width=int(11 * width), break_on_hyphens=False) or [""]
    title_height = 0.22 * len(lines) + 0.15 if title else 0.0
    legend_height = 0.25 * (-(-len(ensembles) // 2) + 1) + 0.2
    height = 3.6 * rows + title_height + legend_height
    figure = Figure(figsize=(width, height))
    panels = figure.subplots(rows, columns, squeeze=False).ravel()
    for axes in panels[len(ys):]:
        axes.remove()
    handles = []
    for y, axes in zip(ys, panels):
        for ensemble in ensembles:
            mean, error = ensemble.mean[y], ensemble.error[y]
            line, = axes.plot(ensemble.x, mean, label=ensemble.legend())
            axes.fill_between(ensemble.x, mean - error, mean + error,
                              color=line.get_color(), alpha=0.25, linewidth=0)
            if axes is panels[0]:
                handles.append((Patch(color=line.get_color(), alpha=0.25, linewidth=0), line))
        partial = [e for e in ensembles if e.partly_defined(y)]
        if partial:
            # where some samples leave y undefined, the mean is over the others: say how many
            counts = axes.twinx()
            for ensemble in partial:
                counts.step(ensemble.x, ensemble.defined[y], where="mid", color="0.5",
                            linewidth=0.8, linestyle=":")
            counts.set_ylabel("samples defining it (dotted)", color="0.4")
            counts.yaxis.set_major_locator(MaxNLocator(integer=True))
            counts.set_ylim(0, 1.05 * max(e.samples for e in ensembles))
        # no margin on x: a temperature axis must not reach beyond the data
        axes.set_xlim(min(e.x[0] for e in ensembles), max(e.x[-1] for e in ensembles))
        axes.set_xlabel(axis_label(x))
        axes.set_ylabel(axis_label(y))
        axes.grid(alpha=0.3)
        if temperature is not None:
            add_temperature_axis(axes, *temperature)
    figure.legend(handles=handles, labels=[e.legend() for e in ensembles], loc="lower center",
                  ncol=min(2, len(ensembles)), frameon=False, bbox_to_anchor=(0.5, 0.0),
                  title=BAND_TEXT, title_fontsize=9, handler_map={tuple: HandlerTuple(ndivide=1)})
    if title:
        figure.suptitle("\n".join(lines), y=1 - 0.08 / height, va="top")
    # tight_layout keeps the panels below the suptitle itself
    figure.tight_layout(rect=(0, legend_height / height, 1, 1))
    return figure
