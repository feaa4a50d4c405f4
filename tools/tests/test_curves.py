"""pyrocrack curves: ensemble means and errors on hand-made logs, the figure, the errors, and
(with a build) the flagship deck's own logs."""
import csv
import pathlib

import numpy as np
import pytest

from pyrocrack import InputError, cli
from pyrocrack.analysis import curves
from pyrocrack.plot import curve_figures
from pyrocrack.runs import ensemble

COLUMNS = ["Step", "eps", "eps/eps_c", "broken/bonds", "Nseg_t/l"]


def write_log(path, rows, columns=COLUMNS, ended=True):
    """A log of thermo rows; ended: LAMMPS's last line, as in the log of a run that ended."""
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = ["LAMMPS (4 Jul 2026)", "   " + "   ".join(columns)]
    lines += ["  ".join(f"{v:g}" for v in row) for row in rows]
    lines += ["Loop time of 0.1 on 1 procs for 10 steps"] + (["Total wall time: 0:00:01"]
                                                             if ended else [])
    path.write_text("\n".join(lines + [""]))


def sample(folder, seed, x, y, name="log.lammps"):
    """A sample whose eps/eps_c is x and broken/bonds is y (eps = x / 10, Nseg_t/l = 2 y)."""
    rows = [(10 * i, xv / 10, xv, yv, 2 * yv) for i, (xv, yv) in enumerate(zip(x, y))]
    write_log(folder / f"seed-{seed}" / name, rows)


@pytest.fixture
def two_ensembles(tmp_path):
    """m2: seeds 1, 2 and 10 (seed 2 on other x values, shorter); m4: one sample run in two
    parts (a log and its resumed log, which repeats step 20; the resume's own name)."""
    m2 = tmp_path / "m2"
    sample(m2, 1, [0, 1, 2, 3], [0, 2, 4, 6])
    sample(m2, 2, [0, 0.5, 1.5, 2.5], [0, 2, 6, 10])      # y = 4 x: 0, 4, 8 at x = 0, 1, 2
    sample(m2, 10, [0, 1, 2, 3, 4], [0, 3, 3, 3, 3])
    m4 = tmp_path / "m4"
    write_log(m4 / "seed-1" / "log.lammps", [(0, 0, 0, 0, 0), (10, 0.1, 1, 1, 0),
                                             (20, 0.2, 2, 9, 0)])
    write_log(m4 / "seed-1" / "log.resumed.20.lammps", [(20, 0.2, 2, 2, 0), (30, 0.3, 3, 3, 0.5)])
    return m2, m4


def read_csv(path):
    with open(path) as handle:
        return list(csv.DictReader(handle))


def test_csv_has_means_and_errors_on_the_common_range(two_ensembles, tmp_path, capsys):
    m2, m4 = two_ensembles
    out = tmp_path / "out.csv"
    assert cli.main(["curves", str(m2), str(m4), "--label", "m=2", "--label", "m=4",
                     "--y", "broken/bonds", "--y", "Nseg_t/l", "--csv", str(out)]) == 0
    rows = read_csv(out)
    m2_rows = [r for r in rows if r["ensemble"] == "m=2"]
    # the grid of seed 1 where every sample has data (seed 2 ends at 2.5)
    assert [float(r["eps/eps_c"]) for r in m2_rows] == [0, 1, 2]
    assert {r["samples"] for r in m2_rows} == {"3"}
    samples = np.array([[0, 2, 4], [0, 4, 8], [0, 3, 3]])
    mean = samples.mean(axis=0)
    error = samples.std(axis=0, ddof=1) / np.sqrt(3)
    np.testing.assert_allclose([float(r["broken/bonds"]) for r in m2_rows], mean)
    np.testing.assert_allclose([float(r["broken/bonds_stderr"]) for r in m2_rows], error)
    np.testing.assert_allclose([float(r["Nseg_t/l"]) for r in m2_rows], 2 * mean)
    # the resumed log's rows follow the first log's, whose row of the repeated step stays; one
    # sample has no error
    m4_rows = [r for r in rows if r["ensemble"] == "m=4"]
    assert [float(r["broken/bonds"]) for r in m4_rows] == [0, 1, 9, 3]
    assert [float(r["broken/bonds_stderr"]) for r in m4_rows] == [0, 0, 0, 0]


def test_figure_has_a_panel_per_quantity_with_labels_and_legend(two_ensembles):
    tables = [curves.load_ensemble(folder, ["eps/eps_c", "broken/bonds", "Nseg_t/l"])
              for folder in two_ensembles]
    ensembles = [curves.average_ensemble(t, label, "eps/eps_c", ["broken/bonds", "Nseg_t/l"])
                 for t, label in zip(tables, ["m=2", "m=4"])]
    figure = curve_figures.plot_ensembles(ensembles, "eps/eps_c", ["broken/bonds", "Nseg_t/l"])
    left, right = figure.axes
    assert left.get_ylabel() == "broken / all matrix springs $N_{broken}/N_{bonds}$"
    assert right.get_ylabel() == r"$N_{seg}\,t/l$ (dimensionless)"
    assert left.get_xlabel() == r"$\varepsilon^m/\varepsilon_c$ (dimensionless)"
    # one legend below the panels, hiding no band, saying what line and band are
    legend, = figure.legends
    assert [t.get_text() for t in legend.get_texts()] == ["m=2 (n = 3)", "m=4 (n = 1)"]
    assert legend.get_title().get_text() == curve_figures.BAND_TEXT
    assert left.get_legend() is None
    assert left.get_xlim() == (0, 3)
    band = left.collections[0].get_paths()[0].vertices    # m=2: mean +- error at x = 0, 1, 2
    at_two = np.array([4, 8, 3])
    assert band[:, 1].max() == pytest.approx(at_two.mean() + at_two.std(ddof=1) / np.sqrt(3))
    assert band[:, 1].min() == 0


@pytest.fixture
def saved(monkeypatch):
    """The Figures the commands save, in order (the PNG files are written too)."""
    from matplotlib.figure import Figure
    figures, save = [], Figure.savefig

    def savefig(figure, *args, **kwargs):
        figures.append(figure)
        return save(figure, *args, **kwargs)
    monkeypatch.setattr(Figure, "savefig", savefig)
    return figures


def test_average_png_has_a_labelled_panel_per_quantity(two_ensembles, tmp_path, capsys, saved):
    """issue 20, item 17: average --png had no y label, drew porosity (about 0.015) on the axis
    of Nseg_t/l, and its legend hid the band without saying what it is."""
    png = tmp_path / "a.png"
    assert cli.main(["average", str(two_ensembles[0]), "--x", "eps/eps_c", "--y", "broken/bonds",
                     "Nseg_t/l", "--png", str(png)]) == 0
    printed = capsys.readouterr()
    table = np.loadtxt(printed.out.splitlines()[1:])
    assert printed.err.strip() == f"wrote {png}"    # on stderr: stdout is the table
    figure, = saved
    panels = [a for a in figure.axes if a.get_ylabel()]
    assert [a.get_ylabel() for a in panels] == [curve_figures.axis_label("broken/bonds"),
                                                curve_figures.axis_label("Nseg_t/l")]
    for axes, column in zip(panels, (1, 3)):
        line, = axes.get_lines()    # one quantity per axes
        np.testing.assert_allclose(line.get_xdata(), table[:, 0])
        np.testing.assert_allclose(line.get_ydata(), table[:, column])
        assert axes.get_xlabel() == curve_figures.axis_label("eps/eps_c")
        assert len(axes.collections) == 1 and axes.get_legend() is None    # the band, unhidden
    assert figure.legends[0].get_title().get_text() == curve_figures.BAND_TEXT
    assert [t.get_text() for t in figure.legends[0].get_texts()] == ["m2 (n = 3)"]


def rendered_inside(figure, artist):
    """Whether a text's drawn extent lies inside the figure's canvas."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    renderer = FigureCanvasAgg(figure).get_renderer()
    box = artist.get_window_extent(renderer)
    return box.x0 >= 0 and box.y0 >= 0 and box.x1 <= figure.bbox.width and \
        box.y1 <= figure.bbox.height


def test_four_panels_make_a_grid_and_one_keeps_its_title(two_ensembles):
    """issue 20, item 17: four --y made one 4000 x 840 row; one --y clipped the title."""
    tables = curves.load_ensemble(two_ensembles[0])
    ys = ["eps", "broken/bonds", "Nseg_t/l", "Step"]
    figure = curve_figures.plot_ensembles([curves.average_ensemble(tables, "m2", "eps/eps_c", ys)],
                                          "eps/eps_c", ys)
    corners = {(round(a.get_position().x0, 3), round(a.get_position().y0, 3))
               for a in figure.axes}
    assert len({x for x, _ in corners}) == 2 and len({y for _, y in corners}) == 2    # 2 x 2
    width, height = figure.get_size_inches()
    assert width / height < 1.5
    assert curve_figures.panel_grid(3) == (1, 3) and curve_figures.panel_grid(5) == (2, 3)
    for title in (curve_figures.DEFAULT_TITLE, "a long title " * 12):
        mean = curves.average_ensemble(tables, "m2", "eps/eps_c", ["eps"])
        one = curve_figures.plot_ensembles([mean], "eps/eps_c", ["eps"], title=title)
        assert rendered_inside(one, one._suptitle), title
        assert not any(rendered_inside(one, a.yaxis.label) is False for a in one.axes)


def test_unknown_labels_fall_back_to_the_column_name():
    assert curve_figures.axis_label("c_foo[3]") == "c_foo[3]"
    assert curve_figures.axis_label("closed") == "closed porosity (area fraction)"


def test_temperature_table_and_axis(two_ensembles, tmp_path):
    table = tmp_path / "t.csv"
    table.write_text("eps,T (K)\n0.2,600\n0.0,300\n\n0.4,700\n")      # header, unsorted
    eps, temperature = curves.read_temperature(table)
    np.testing.assert_array_equal(eps, [0.0, 0.2, 0.4])
    to_temperature, to_eps = curves.temperature_scale(eps, temperature)
    assert to_temperature(0.1) == pytest.approx(450.0)
    assert to_eps(650.0) == pytest.approx(0.3)
    png = tmp_path / "t.png"
    assert cli.main(["curves", str(two_ensembles[0]), "--x", "eps", "--y", "broken/bonds",
                     "--temperature", str(table), "--png", str(png)]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"
    tables = curves.load_ensemble(two_ensembles[0], ["eps", "broken/bonds"])
    mean = curves.average_ensemble(tables, "m", "eps", ["broken/bonds"])
    figure = curve_figures.plot_ensembles([mean], "eps", ["broken/bonds"], (eps, temperature))
    top = [a for a in figure.axes[0].child_axes if a.get_xlabel() == "temperature (K)"]
    assert len(top) == 1
    ticks = top[0].get_xticks()
    assert len(ticks) and ticks.min() >= 300 and ticks.max() <= 600    # eps 0 to 0.2 shown


@pytest.mark.parametrize("text, message", [
    ("eps,T\n0.1,300\n", "at least 2 rows"),
    ("0,300\n0.1,500\n0.2,400\n", "not strictly monotonic"),
    ("0,300\n0,500\n", "repeats"),
    ("0,300\n0.1 500 7\n", "expected 2 columns"),
    ("eps,T\n0,300\nsome,words\n", "not two numbers"),
])
def test_bad_temperature_tables(tmp_path, text, message):
    table = tmp_path / "t.csv"
    table.write_text(text)
    with pytest.raises(InputError, match=message):
        curves.read_temperature(table)


def test_temperature_table_must_cover_the_curves(two_ensembles, tmp_path):
    table = tmp_path / "t.csv"
    table.write_text("0,300\n0.1,500\n")
    with pytest.raises(InputError, match="covers eps 0 to 0.1"):
        tables = curves.load_ensemble(two_ensembles[0], ["eps", "broken/bonds"])
        mean = curves.average_ensemble(tables, "m", "eps", ["broken/bonds"])
        curve_figures.plot_ensembles([mean], "eps", ["broken/bonds"],
                                     curves.read_temperature(table))


def test_decreasing_abscissa_is_refused(tmp_path):
    sample(tmp_path / "e", 1, [0, 2, 1], [0, 1, 2])
    with pytest.raises(InputError, match="decreases"):
        curves.ensemble_average(curves.load_ensemble(tmp_path / "e"), "eps/eps_c", "broken/bonds")


@pytest.mark.parametrize("arguments, message", [
    (["{tmp}/missing", "--y", "broken/bonds", "--png", "{tmp}/a.png"], "missing: no such folder"),
    (["{tmp}", "--y", "broken/bonds", "--png", "{tmp}/a.png"], "no sample logs"),
    # issue 20, item 15: a sample's folder given for its ensemble's
    (["{m2}/seed-1", "--y", "broken/bonds", "--png", "{tmp}/a.png"],
     "seed-1: one sample, not an ensemble of samples (seed-*/log.lammps): give the folder that "
     "holds it"),
    (["{m2}", "--y", "porosity", "--png", "{tmp}/a.png"],
     "no thermo column porosity (have: Step eps eps/eps_c broken/bonds Nseg_t/l)"),
    (["{m2}", "--y", "broken/bonds", "--png", "{tmp}/a.png", "--temperature", "{tmp}/none"],
     "needs --x eps"),
    (["{m2}", "--x", "eps", "--y", "broken/bonds", "--png", "{tmp}/a.png",
      "--temperature", "{tmp}/none.csv"], "No such file"),
    (["{m2}", "{m2}", "--label", "a", "--y", "broken/bonds", "--csv", "{tmp}/a.csv"],
     "1 --label for 2 ensemble folders"),
    (["{m2}", "--y", "broken/bonds"], "nothing to write"),
    # issue 28, item 12: the same folder twice drew two identical entries
    (["{m2}", "{m2}", "--label", "a", "--label", "b", "--y", "broken/bonds", "--csv",
      "{tmp}/a.csv"], "ensemble folder given twice"),
    (["{m2}", "{m4}", "--label", "a", "--label", "a", "--y", "broken/bonds", "--csv",
      "{tmp}/a.csv"], "two ensembles with the label a: give --label for each"),
    # issue 20, item 13: a binary table ended in a UnicodeDecodeError traceback
    (["{m2}", "--x", "eps", "--y", "broken/bonds", "--png", "{tmp}/a.png",
      "--temperature", "{m2}/seed-1/log.lammps.bin"], "log.lammps.bin: not a text file"),
])
def test_errors_are_one_line(two_ensembles, tmp_path, capsys, arguments, message):
    empty = tmp_path / "empty"
    empty.mkdir()
    (two_ensembles[0] / "seed-1" / "log.lammps.bin").write_bytes(bytes(range(128, 256)))
    names = {"tmp": empty, "m2": two_ensembles[0], "m4": two_ensembles[1]}
    assert cli.main(["curves"] + [a.format(**names) for a in arguments]) == 1
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1 and error.startswith("pyrocrack curves:")


def test_average_command_still_prints_the_table(two_ensembles, capsys):
    assert cli.main(["average", str(two_ensembles[0]), "--x", "eps/eps_c", "--y",
                     "broken/bonds"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "eps/eps_c broken/bonds broken/bonds_stderr"
    assert [float(v) for v in lines[2].split()[:2]] == [1, 3]


def test_flagship_deck_ensemble(lmp, tmp_path):
    deck = pathlib.Path(__file__).resolve().parents[2] / "examples" / "pyrolysis" / "in.pyrolysis"
    small = {"nx": 30, "ny": 6, "steps": 1000, "out": 100}
    ensemble.run_ensemble(lmp, deck, [1, 2], tmp_path / "runs", small)
    out = tmp_path / "runs.csv"
    png = tmp_path / "runs.png"
    assert cli.main(["curves", str(tmp_path / "runs"), "--y", "broken/bonds", "--y", "porosity",
                     "--csv", str(out), "--png", str(png)]) == 0
    last = [curves.thermo_table([tmp_path / "runs" / f"seed-{s}" / "log.lammps"])
            for s in (1, 2)]
    rows = read_csv(out)
    assert len(rows) == len(last[0]["Step"])    # the seeds share the strain grid
    final = [t["broken/bonds"][-1] for t in last]
    assert final[0] > 0
    assert float(rows[-1]["broken/bonds"]) == pytest.approx(np.mean(final))
    assert float(rows[-1]["broken/bonds_stderr"]) == pytest.approx(abs(final[0] - final[1]) / 2)
    assert png.stat().st_size > 10000


def test_a_reader_that_stops_early_loses_nothing(tmp_path):
    """issue 20, item 13: `average --png a.png | head` left no PNG and `thermo LOG | head`
    printed "[Errno 32] Broken pipe"; both now end quietly with their files written. The
    output is larger than a pipe holds, so that head closes it while the command writes."""
    import subprocess
    import sys
    tools = pathlib.Path(__file__).resolve().parents[1]
    x = np.linspace(0.0, 6.0, 30000)
    for seed in (1, 2):
        sample(tmp_path / "big", seed, x, x * seed)
    png = tmp_path / "a.png"
    # the command imports the checkout's tools: it must leave no __pycache__ there (issue 28,
    # item 3: this test wrote one, its environment lacking PYTHONDONTWRITEBYTECODE)
    caches = {p: p.stat().st_mtime_ns for p in tools.rglob("*.pyc")}
    for arguments in (["average", str(tmp_path / "big"), "--x", "eps/eps_c", "--y",
                       "broken/bonds", "--png", str(png)],
                      ["thermo", str(tmp_path / "big" / "seed-1" / "log.lammps")]):
        pipeline = subprocess.run(
            f"{sys.executable} -m pyrocrack {' '.join(arguments)} | head -1", shell=True,
            cwd=tmp_path, capture_output=True, text=True,
            env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(tools),
                 "PYTHONDONTWRITEBYTECODE": "1"})
        # quiet but for the figure's "wrote" (on stderr, stdout being the table)
        assert pipeline.returncode == 0 and pipeline.stderr in ("", f"wrote {png}\n"), \
            pipeline.stderr
        assert len(pipeline.stdout.splitlines()) == 1
    assert png.stat().st_size > 0
    assert {p: p.stat().st_mtime_ns for p in tools.rglob("*.pyc")} == caches


def test_failed_and_unfinished_samples_are_named_and_left_out(tmp_path, capsys):
    """issue 20, item 5: a crashed sample collapsed the mean, an interrupted one cut every curve
    off at its last strain, both without a word and with exit code 0."""
    ensemble_folder = tmp_path / "e"
    sample(ensemble_folder, 1, [0, 1, 2, 3], [0, 1, 2, 3])
    sample(ensemble_folder, 2, [0, 1, 2, 3], [0, 3, 6, 9])
    crashed = ensemble_folder / "seed-3" / "log.lammps"
    crashed.parent.mkdir()
    crashed.write_text("LAMMPS (4 Jul 2026)\nERROR: Lost atoms: original 10 current 9\n")
    write_log(ensemble_folder / "seed-4" / "log.lammps",
              [(0, 0, 0, 0, 0), (10, 0.1, 1, 5, 10)], ended=False)    # killed at step 10
    command = ["average", str(ensemble_folder), "--x", "eps/eps_c", "--y", "broken/bonds"]
    assert cli.main(command) == 0
    out, err = capsys.readouterr()
    assert [line.split()[:2] for line in out.splitlines()[1:]] == [
        ["0", "0"], ["1", "2"], ["2", "4"], ["3", "6"]]    # seeds 1 and 2 alone
    assert err == (f"pyrocrack average: {ensemble_folder}: left out seed-3 (failed: ERROR: Lost "
                   "atoms: original 10 current 9), seed-4 (unfinished: stopped at step 10) "
                   "(--unfinished averages the unfinished and failed ones too)\n")
    # asked for, the unfinished one is averaged in and the output says so; the crashed one has
    # no rows to average
    assert cli.main(command + ["--unfinished"]) == 0
    out, err = capsys.readouterr()
    lines = out.splitlines()
    assert lines[0] == "# with unfinished samples: seed-4 (unfinished: stopped at step 10)"
    assert [line.split()[:2] for line in lines[2:]] == [["0", "0"], ["1", "3"]]
    assert "left out seed-3 (failed: ERROR: Lost atoms" in err
    assert "averaged 1 unfinished sample too: seed-4" in err
    csv_path = tmp_path / "e.csv"
    assert cli.main(["curves", str(ensemble_folder), "--y", "broken/bonds", "--csv",
                     str(csv_path), "--unfinished"]) == 0
    assert {(r["samples"], r["unfinished"]) for r in read_csv(csv_path)} == {("3", "1")}
    tables = curves.load_ensemble(ensemble_folder, unfinished=True)
    figure = curve_figures.plot_ensembles([curves.average_ensemble(tables, "e", "eps/eps_c",
                                                                   ["broken/bonds"])],
                                          "eps/eps_c", ["broken/bonds"])
    assert [t.get_text() for t in figure.legends[0].get_texts()] == ["e (n = 3, 1 unfinished)"]
    # nothing finished: an error naming them
    for seed in (1, 2):
        write_log(ensemble_folder / f"seed-{seed}" / "log.lammps", [(0, 0, 0, 0, 0)], ended=False)
    capsys.readouterr()
    assert cli.main(command) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"pyrocrack average: {ensemble_folder}: no finished sample: seed-1 "
                          "(unfinished: stopped at step 0), seed-2") and err.count("\n") == 1


def test_samples_made_with_other_settings_are_refused(tmp_path, capsys):
    """issue 20, item 5: samples of m = 2 among m = 4, or of another dt, were averaged in
    although sample.json records their settings."""
    import json
    deck = tmp_path / "in.deck"
    deck.write_text("variable m index 4\nvariable dt index 0.035\nrun 1000 upto\n")
    version = {"lammps": "LAMMPS (4 Jul 2026)", "plugins": {"pyrocrackplugin.so": "ab"}}
    folder = tmp_path / "e"
    settings = {1: {}, 2: {"m": "4.0"}, 3: {"m": "2"}, 4: {"dt": "0.02"}}
    for seed, variables in settings.items():
        sample(folder, seed, [0, 1, 2], [0, seed, 2 * seed])
        (folder / f"seed-{seed}" / "finished").write_text("")
        (folder / f"seed-{seed}" / "sample.json").write_text(json.dumps(
            ensemble.record_of(deck, seed, variables, version)))
    command = ["average", str(folder), "--x", "eps/eps_c", "--y", "broken/bonds"]
    assert cli.main(command) == 1
    assert capsys.readouterr().err == (
        f"pyrocrack average: {folder}: samples made with other settings than seed-1: seed-3 "
        "(-var m 4 (the deck's) -> 2); seed-4 (-var dt 0.035 (the deck's) -> 0.02): an "
        "ensemble's samples differ only in the seed\n")
    assert cli.main(["curves", str(folder), "--y", "broken/bonds", "--csv",
                     str(tmp_path / "a.csv")]) == 1
    assert "seed-3 (-var m 4 (the deck's) -> 2)" in capsys.readouterr().err
    # m = 4.0 given is the deck's m = 4; a sample without a record is named, compared as far
    # as its log says (these logs say nothing: tools/tests/test_bad_inputs.py has logs that do)
    for seed in (3, 4):
        (folder / f"seed-{seed}" / "sample.json").unlink()
    assert cli.main(command) == 0
    assert capsys.readouterr().err == (f"pyrocrack average: {folder}: seed-3, seed-4: no "
                                       "sample.json, settings compared as far as the logs say\n")


def test_an_undefined_quantity_is_averaged_where_samples_define_it(tmp_path):
    """issue 20, item 6: the spacing is undefined (NaN) before two cracks; it was 0 there and the
    zeros were averaged in. The mean is over the samples that define it, which the CSV and the
    figure count."""
    folder = tmp_path / "spacing"
    nan = float("nan")
    for seed, values in ((1, [nan, 2.0, 1.0, 1.0]), (2, [nan, nan, 3.0, 1.4]),
                         (3, [nan, nan, nan, 1.2])):
        write_log(folder / f"seed-{seed}" / "log.lammps",
                  [(10 * i, i, v, 0) for i, v in enumerate(values)],
                  ["Step", "eps/eps_c", "spacing", "broken/bonds"])
    out = tmp_path / "spacing.csv"
    assert cli.main(["curves", str(folder), "--y", "spacing", "--y", "broken/bonds",
                     "--csv", str(out)]) == 0
    rows = read_csv(out)
    assert [r["spacing_samples"] for r in rows] == ["0", "1", "2", "3"]
    assert "broken/bonds_samples" not in rows[0]    # defined everywhere: no count column
    assert np.isnan(float(rows[0]["spacing"]))
    assert float(rows[1]["spacing"]) == 2.0 and float(rows[1]["spacing_stderr"]) == 0.0
    assert float(rows[2]["spacing"]) == 2.0
    assert float(rows[2]["spacing_stderr"]) == pytest.approx(1.0)    # std [1, 3] / sqrt 2
    assert float(rows[3]["spacing"]) == pytest.approx(1.2)
    result = curves.average_ensemble(curves.load_ensemble(folder), "spacing", "eps/eps_c",
                                     ["spacing", "broken/bonds"])
    figure = curve_figures.plot_ensembles([result], "eps/eps_c", ["spacing", "broken/bonds"])
    twins = [a for a in figure.axes if a.get_ylabel().startswith("samples defining it")]
    assert len(twins) == 1
    assert list(twins[0].lines[0].get_ydata()) == [0, 1, 2, 3]
    # a count of samples has whole ticks only (issue 28, item 12: they were fractional)
    ticks = [t for t in twins[0].get_yticks() if 0 <= t <= 3]
    assert ticks and all(float(t).is_integer() for t in ticks), ticks
