"""pyrocrack snapshot --cracks: crack segments, the kinds of broken springs, strips and step
selection on hand-made dumps, and (with a build) agreement with the flagship deck's thermo."""
import math
import pathlib
import subprocess

import numpy as np
import pytest

from pyrocrack import InputError, cli
from pyrocrack.analysis import curves, snapshots
from pyrocrack.io.lattice import FLAGSHIP
from pyrocrack.plot import snapshot

ROW = math.sqrt(3.0) / 2.0
NX, NY = 8, 4


def render_cracks(atoms, cracks, bonds, step=None, strips=None, profile=None, log=None,
                  types=FLAGSHIP, through=False):
    """What the command does: the files read (analysis.snapshots), the data drawn (plot);
    the step, the counts and the figure."""
    data = snapshots.read_cracks(atoms, cracks, bonds, step, profile, log, types, through)
    counts, figure = snapshot.render_cracks(data, strips)
    return data.step, counts, figure


def render(atom_dump, color="", step=None, log=None, strips=None):
    data = snapshots.read_atoms(atom_dump, color, step, log)
    return data.step, snapshot.render(data, strips)


def scene(nx=NX, ny=NY):
    """Triangular lattice like the deck's (orient x): ply columns 0..nx-1 and rows 0..ny-1,
    beams one row above and below and one column at each end. Returns {(c, r): ID}, positions
    {ID: (x, y)} and bonds [(type, a, b)] (1 between ply atoms, 3 from ply to beam)."""
    ids, xy = {}, {}
    for r in range(-1, ny + 1):
        for c in range(-2, nx + 1):
            x = c + 0.5 * (r % 2)
            if -1.01 <= x <= nx + 0.01:
                ids[(c, r)] = len(ids) + 1
                xy[ids[(c, r)]] = (x, r * ROW)
    ply = {i for (c, r), i in ids.items() if 0 <= c + 0.5 * (r % 2) <= nx - 1 and 0 <= r < ny}
    bonds = []
    for a in xy:
        for b in xy:
            if a < b and (a in ply or b in ply) and math.dist(xy[a], xy[b]) < 1.01:
                bonds.append((1 if a in ply and b in ply else 3, a, b))
    return ids, xy, bonds


def write_dump(path, steps, columns, rows_of_step, kind="ATOMS"):
    text = []
    for step in steps:
        rows = rows_of_step(step)
        text += ["ITEM: TIMESTEP", str(step), f"ITEM: NUMBER OF {kind}", str(len(rows)),
                 "ITEM: BOX BOUNDS ff ff pp", "-2 9", "-1 4", "-0.5 0.5",
                 f"ITEM: {kind} " + " ".join(columns)]
        text += [" ".join(f"{v:g}" for v in row) for row in rows]
    path.write_text("\n".join(text) + "\n")


@pytest.fixture
def dumps(tmp_path):
    """Step 100 has a segmentation crack (every spring cut by x = 2.75, crack 7), one other
    broken spring (crack 99), broken interface springs on the top and bottom rows, one of the
    top-left corner atom to the left beam (a delamination: the corner is in the top row) and
    one at the left end (row 1)."""
    ids, xy, bonds = scene()
    cut = []
    for r in range(NY):
        cut.append((ids[(2, r)], ids[(3, r)]))
        if r + 1 < NY:
            cut.append((ids[(3, r)], ids[(2, r + 1)]) if r % 2 == 0
                       else (ids[(2, r)], ids[(3, r + 1)]))
    single = (ids[(5, 1)], ids[(6, 1)])
    broken_interface = [(ids[(4, NY - 1)], ids[(4, NY)]), (ids[(6, 0)], ids[(6, -1)]),
                        (ids[(0, NY - 1)], ids[(-1, NY - 1)]), (ids[(0, 1)], ids[(-1, 1)])]
    broken = {frozenset(p) for p in cut + [single] + broken_interface}
    assert len(broken) == 2 * NY - 1 + 5 and all(
        any({a, b} == set(p) for _, a, b in bonds) for p in broken)

    def bond_rows(step):
        return [(a, b, t + (step == 100 and frozenset((a, b)) in broken)) for t, a, b in bonds]

    def crack_rows(step):
        if step != 100:
            return []
        return ([(min(p), max(p), 7, 1, 1, 0, 0, 0) for p in cut]
                + [(min(single), max(single), 99, 0, 0, 0, 0, 0)])

    paths = {name: tmp_path / f"dump.{name}" for name in ("atoms", "cracks", "bonds")}
    write_dump(paths["atoms"], (0, 100), ["id", "type", "x", "y", "crack"],
               lambda step: [(i, 1, x, y, 0) for i, (x, y) in xy.items()])
    write_dump(paths["cracks"], (0, 100), ["atom1", "atom2", "crack", "segmentation", "open",
                                           "area", "xmid", "ymid"], crack_rows, "ENTRIES")
    write_dump(paths["bonds"], (0, 100), ["batom1", "batom2", "btype"], bond_rows, "ENTRIES")
    return paths, len(cut)


def test_segments_cross_the_spring_and_meet_at_triangle_centres():
    positions = np.array([[np.nan, np.nan], [0.0, 0.0], [1.0, 0.0], [0.5, ROW]])
    segments = snapshot.crack_segments(positions, np.array([[1, 2], [2, 3], [3, 1]]),
                                       1 / math.sqrt(3))
    half = 1 / (2 * math.sqrt(3))
    np.testing.assert_allclose(segments[0], [[0.5, -half], [0.5, half]], atol=1e-12)
    centre = [0.5, ROW / 3]
    for segment in segments:
        assert min(math.dist(end, centre) for end in segment) == pytest.approx(0, abs=1e-12)


def drawn_segments(figure):
    """{kind: segments} of the crack segments drawn in the strips of a crack snapshot."""
    from matplotlib.collections import LineCollection
    found = {}
    for axes in figure.axes:
        for collection in axes.collections:
            if isinstance(collection, LineCollection):
                found.setdefault(collection.get_label(), []).extend(collection.get_segments())
    return found


def test_kinds_of_broken_springs_and_their_counts(dumps, tmp_path):
    paths, seg_springs = dumps
    step, counts, figure = render_cracks(paths["atoms"], paths["cracks"], paths["bonds"])
    assert step == 100
    assert counts == {"segmentation": (seg_springs, 1), "other": (1, 1),
                      "delamination": (3, 0), "ends": (1, 0)}
    # what the figure shows: each broken spring a segment of its kind's colour, and the key
    segments = drawn_segments(figure)
    assert {k: len(v) for k, v in segments.items()} == {k: n for k, (n, _) in counts.items()}
    for kind, (colour, text) in snapshot.KINDS.items():
        assert snapshot.legend_text(text, *counts[kind]) in [
            t.get_text() for t in figure.legends[0].get_texts()]
    # the segmentation crack's segments cross the cut at x = 2.75
    middles = np.array([np.mean(s, axis=0) for s in segments["segmentation"]])
    assert np.all(np.abs(middles[:, 0] - 2.75) < 0.3)
    # at step 0 nothing is broken
    _, counts, figure = render_cracks(paths["atoms"], paths["cracks"], paths["bonds"], 0)
    assert set(counts.values()) == {(0, 0)}
    assert not any(drawn_segments(figure).values())


def test_crack_snapshot_title_gives_the_strain(dumps, tmp_path, capsys):
    """issue 20, item 17: the title gave the step, not eps/eps_c, unless --log was given; now
    the logs in the dump's folder (a sample folder, a run by hand) give it by default."""
    paths, _ = dumps
    command = [paths["atoms"], paths["cracks"], paths["bonds"]]
    assert render_cracks(*command)[2]._suptitle.get_text().startswith(
        "Broken springs at step 100 ")
    (tmp_path / "log.lammps").write_text("LAMMPS (4 Jul 2026)\nStep eps/eps_c\n0 0\n50 1.5\n"
                                         "150 2.5\nLoop time of 1\n")
    title = r"$\varepsilon^m/\varepsilon_c$ = 2.00 (step 100)"
    assert title in render_cracks(*command)[2]._suptitle.get_text()
    other = tmp_path / "other.log"
    other.write_text("Step eps/eps_c\n0 0\n100 3\n")
    figure = render_cracks(*command, log=other)[2]
    assert "= 3.00 (step 100)" in figure._suptitle.get_text()
    _, figure = render(paths["atoms"])
    assert title in figure._suptitle.get_text()


def long_ply(path, nx=200, ny=5):
    """An atom dump of a triangular ply nx x ny (aspect about 50) with a bar row above and
    below (types 1 ply, 2 bottom, 3 top) and a crack column of two cracks."""
    rows = []
    for r in range(-1, ny + 1):
        for c in range(nx):
            kind = 2 if r < 0 else 3 if r == ny else 1
            crack = 7 if kind == 1 and 50 <= c < 53 else 9 if kind == 1 and 120 <= c < 122 else 0
            rows.append((len(rows) + 1, kind, c + 0.5 * (r % 2), r * ROW, crack))
    write_dump(path, (0,), ["id", "type", "x", "y", "crack"], lambda step: rows)
    return len(rows)


def test_plain_snapshot_is_readable_and_has_a_colour_key(tmp_path):
    """issue 20, item 17: the plain snapshot was a 5010 x 525 canvas of tiny dots without a
    colour key. Now strips as the crack snapshot, dots of 0.6 spacings, a key."""
    count = long_ply(tmp_path / "dump.atoms")
    step, figure = render(tmp_path / "dump.atoms")
    strips = figure.axes
    assert len(strips) == snapshot.strip_count(201, 7 * ROW) > 1
    assert figure.get_figwidth() * 200 < 2500    # pixels at the command's dpi
    for axes in strips:    # each strip in the data's aspect, every atom drawn
        assert axes.get_aspect() == 1.0
        assert sum(len(c.get_offsets()) for c in axes.collections) == count
    # dots about 0.6 lattice spacings across: size in points^2 against points per length unit
    axes = strips[0]
    points_per_unit = axes.get_position().width * figure.get_figwidth() * 72 / np.diff(
        axes.get_xlim())[0]
    diameter = np.sqrt(axes.collections[0].get_sizes()[0]) / points_per_unit
    assert 0.4 < diameter < 0.8
    key = [t.get_text() for t in figure.legends[0].get_texts()]
    # the flagship's names of its types, and the axes' units (issue 28, item 12)
    assert key == [f"atom type 1, ply (fibres): {5 * 200} atoms",
                   "atom type 2, bottom bar: 200 atoms", "atom type 3, top bar: 200 atoms"]
    assert all(a.get_ylabel() == "y (length units)" for a in strips)
    _, figure = render(tmp_path / "dump.atoms", color="crack")
    key = [t.get_text() for t in figure.legends[0].get_texts()]
    assert key == [f"crack = 0: {count - 5 * 5} atoms", "crack = 7: 15 atoms",
                   "crack = 9: 10 atoms"]
    assert figure._suptitle.get_text() == "dump.atoms at step 0, coloured by crack"


def test_legend_text():
    text = snapshot.KINDS["segmentation"][1]
    assert snapshot.legend_text(text, 1, 1) == ("spanning clusters (the paper's rule): 1 spring "
                                                "in 1 crack")
    assert snapshot.legend_text(text, 22, 3) == ("spanning clusters (the paper's rule): 22 "
                                                 "springs in 3 cracks")


def test_long_plies_are_cut_into_strips():
    assert snapshot.strip_count(62, 9.5) == 1           # 60 x 10
    assert snapshot.strip_count(25, 1) == 1
    assert snapshot.strip_count(26, 1) == 3
    assert snapshot.strip_count(802, 20.2) == snapshot.strip_count(802, 19.0) == 5    # 800 x 20


def test_cli_strips_and_step_missing_from_one_dump(dumps, tmp_path, capsys):
    paths, _ = dumps
    png = tmp_path / "s.png"
    command = ["snapshot", str(paths["atoms"]), str(png), "--cracks", str(paths["cracks"]),
               "--bonds", str(paths["bonds"])]
    assert cli.main(command + ["--strips", "3"]) == 0
    assert "(step 100)" in capsys.readouterr().out
    write_dump(paths["cracks"], (0,), ["atom1", "atom2", "crack", "segmentation"], lambda s: [],
               "ENTRIES")
    assert cli.main(command) == 1
    error = capsys.readouterr().err
    # the steps the dump has are named, so that the user can pick one
    assert error == (f"pyrocrack snapshot: {paths['cracks']}: no snapshot at step 100 "
                     "(it has 1: 0)\n")
    assert cli.main(command[:-2]) == 1
    assert "--cracks needs --bonds" in capsys.readouterr().err


def test_missing_column_is_named(dumps, tmp_path):
    paths, _ = dumps
    write_dump(paths["bonds"], (0, 100), ["batom1", "batom2"], lambda s: [], "ENTRIES")
    with pytest.raises(InputError, match="no column btype"):
        render_cracks(paths["atoms"], paths["cracks"], paths["bonds"])


def test_coloured_fibres_stay_the_default(dumps, tmp_path, capsys):
    paths, _ = dumps
    png = tmp_path / "colour.png"
    assert cli.main(["snapshot", str(paths["atoms"]), str(png), "--color", "crack"]) == 0
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_flagship_deck_counts_agree_with_its_thermo(lmp, tmp_path):
    deck = pathlib.Path(__file__).resolve().parents[2] / "examples" / "pyrolysis" / "in.pyrolysis"
    subprocess.run([lmp, "-in", str(deck), "-var", "nx", "40", "-var", "ny", "8", "-var",
                    "steps", "2000", "-var", "out", "200", "-var", "m", "10", "-log",
                    "log.lammps", "-screen", "none"], cwd=tmp_path, check=True)
    step, counts, figure = render_cracks(tmp_path / "dump.pyrolysis.atoms",
                                                  tmp_path / "dump.pyrolysis.cracks",
                                                  tmp_path / "dump.pyrolysis.bonds",
                                                  profile=tmp_path / "profile.pyrolysis",
                                                  log=tmp_path / "log.lammps")
    thermo = curves.thermo_table([tmp_path / "log.lammps"])
    at = list(thermo["Step"]).index(step)
    assert counts["relief"][1] == thermo["Nseg"][at]    # the bands marked are the count
    _, through, figure = render_cracks(tmp_path / "dump.pyrolysis.atoms",
                                                tmp_path / "dump.pyrolysis.cracks",
                                                tmp_path / "dump.pyrolysis.bonds", step=step,
                                                through=True)
    minima, bands = through["through"]
    assert 0 < bands <= minima    # the m = 10 ply cracks through
    key = [t.get_text() for t in figure.legends[0].get_texts()]
    assert snapshot.THROUGH[1].format(bands=bands) in key
    assert snapshot.BRANCH.format(branches=minima - bands) in key
    assert counts["segmentation"][1] == thermo["Nseg_rule"][at]
    assert counts["segmentation"][1] + counts["other"][1] == thermo["cracks"][at]
    assert counts["segmentation"][0] + counts["other"][0] == thermo["broken"][at] > 0
    # the top and bottom rows found from the beams are compute crack/cluster's groups
    delaminated = thermo["delam_top"][at] + thermo["delam_bottom"][at]
    assert counts["delamination"][0] == delaminated > 0


def test_crack_snapshot_of_other_bond_types(dumps, tmp_path, capsys):
    """issue 20, item 16: the flagship's bond types 1-4 were hard-coded; --matrix and
    --interface give another deck's (here 5-8), as compute crack/cluster's keywords do."""
    paths, seg_springs = dumps
    from pyrocrack.io.lattice import bond_types
    _, want, _ = render_cracks(paths["atoms"], paths["cracks"], paths["bonds"])
    text = paths["bonds"].read_text().split("ITEM: ENTRIES batom1 batom2 btype\n")
    renumbered = [text[0]] + ["\n".join(" ".join(line.split()[:2] + [str(int(line.split()[2]) + 4)])
                                        if len(line.split()) == 3 else line
                                        for line in part.split("\n")) for part in text[1:]]
    other = tmp_path / "dump.other"
    other.write_text("ITEM: ENTRIES batom1 batom2 btype\n".join(renumbered))
    _, got, _ = render_cracks(paths["atoms"], paths["cracks"], other,
                                       types=bond_types(["5:6"], ["7:8"]))
    assert got == want and want["segmentation"] == (seg_springs, 1)
    command = ["snapshot", str(paths["atoms"]), str(tmp_path / "o.png"), "--cracks",
               str(paths["cracks"]), "--bonds", str(other)]
    assert cli.main(command) == 1
    assert "no intact matrix springs (btype 1; other types: --matrix)" in capsys.readouterr().err
    assert cli.main(command + ["--matrix", "5:6", "--interface", "7:8"]) == 0
    assert cli.main(["snapshot", str(paths["atoms"]), str(tmp_path / "o.png"), "--matrix",
                     "5:6"]) == 1
    assert "go with --cracks" in capsys.readouterr().err


def wide_dumps(folder, nx=40, ny=12, cut=20.25):
    """Dumps (atoms, cracks, bonds) of a nx x ny scene whose matrix springs crossing x = cut are
    broken at step 100 (crack 7, spanning: a through-band), and its profile file (bins of one
    spacing over the ply, crack 1 counted in the bin of the cut at step 100)."""
    _, xy, bonds = scene(nx, ny)
    broken = {(a, b) for t, a, b in bonds
              if t == 1 and (xy[a][0] - cut) * (xy[b][0] - cut) < 0}
    paths = {name: folder / f"dump.{name}" for name in ("atoms", "cracks", "bonds")}
    write_dump(paths["atoms"], (0, 100), ["id", "type", "x", "y", "crack"],
               lambda step: [(i, 1, x, y, 0) for i, (x, y) in xy.items()])
    write_dump(paths["cracks"], (0, 100), ["atom1", "atom2", "crack", "segmentation", "open",
                                           "area", "xmid", "ymid"],
               lambda step: [(a, b, 7, 1, 1, 0, 0, 0) for a, b in sorted(broken)]
               if step == 100 else [], "ENTRIES")
    write_dump(paths["bonds"], (0, 100), ["batom1", "batom2", "btype"],
               lambda step: [(a, b, t + (step == 100 and (a, b) in broken))
                             for t, a, b in bonds], "ENTRIES")
    lines = ["# Time-averaged data for fix profile", "# TimeStep Number-of-rows"]
    for step in (0, 100):
        lines.append(f"{step} {nx}")
        lines += [f"{b + 1} {b} 1 0 0 {1 if step == 100 and b == round(cut) else 0} 0"
                  for b in range(nx)]
    paths["profile"] = folder / "profile.pyrolysis"
    paths["profile"].write_text("\n".join(lines) + "\n")
    return paths


def drawn(figure):
    """The figure drawn by Agg at the command's resolution, as savefig draws it: its renderer."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    canvas = FigureCanvasAgg(figure)
    figure.set_dpi(snapshot.DPI)
    canvas.draw()
    return canvas.get_renderer()


def test_the_key_fits_the_figure_with_profile_and_through(tmp_path):
    """issue 28, item 12: with --profile --through the key, in three columns, was wider than the
    figure and clipped at both sides. Now it takes as many columns as fit, and the room above
    the strips its rows need: the key lies inside the saved figure, under the title and above
    the first strip."""
    import dataclasses
    paths = wide_dumps(tmp_path)
    data = snapshots.read_cracks(paths["atoms"], paths["cracks"], paths["bonds"],
                                 profile=paths["profile"], through=True)
    # the key's numbers as long as those of an 800 x 20 ply of m = 10 at its end (the broken
    # springs of the cut repeated)
    cut = data.found["segmentation"][0]
    found = {kind: (cut[np.arange(springs) % len(cut)], cracks) for kind, (springs, cracks) in
             {"ends": (34, 0), "delamination": (1029, 0), "other": (2168, 398),
              "segmentation": (1481, 36)}.items()}
    counts, figure = snapshot.render_cracks(dataclasses.replace(data, found=found))
    assert counts["relief"] == (0, 1) and counts["through"] == (1, 1)
    figure.savefig(tmp_path / "key.png", dpi=snapshot.DPI)
    renderer = drawn(figure)
    page = figure.bbox
    key = figure.legends[0].get_window_extent(renderer)
    assert len(figure.legends[0].get_texts()) == 9
    assert page.x0 <= key.x0 and key.x1 <= page.x1 and page.y0 <= key.y0 and key.y1 <= page.y1
    title = figure._suptitle.get_window_extent(renderer)
    assert page.x0 <= title.x0 and title.x1 <= page.x1 and title.y0 >= key.y1
    top_strip = figure.axes[0].get_tightbbox(renderer)
    assert key.y0 >= top_strip.y1
    # the plain figure's key too, which is shorter: it keeps three columns
    _, _, plain = render_cracks(paths["atoms"], paths["cracks"], paths["bonds"], step=0)
    renderer = drawn(plain)
    key = plain.legends[0].get_window_extent(renderer)
    assert plain.bbox.x0 <= key.x0 and key.x1 <= plain.bbox.x1
    assert len({round(t.get_window_extent(renderer).x0)
                for t in plain.legends[0].get_texts()}) == 3    # columns


def test_least_holding_paths_are_drawn_over_the_cracks(tmp_path):
    """issue 28, item 12: the least-holding paths, thin, black, translucent and along their
    cracks' segments, almost vanished under them. Now they are drawn over every crack
    segment, as wide as those, opaque, in a colour no crack kind has, with a white edge."""
    from matplotlib.collections import LineCollection
    from matplotlib.colors import same_color
    paths = wide_dumps(tmp_path)
    _, counts, figure = render_cracks(paths["atoms"], paths["cracks"], paths["bonds"],
                                      through=True)
    assert counts["through"] == (1, 1)
    for axes in figure.axes:
        cracks = [c for c in axes.collections if isinstance(c, LineCollection)]
        lines = [line for line in axes.lines if len(line.get_xdata()) > 1]    # not the ▲
        assert len(lines) == counts["through"][0] and len(cracks) == len(snapshot.KINDS)
        for line in lines:
            assert line.get_zorder() > max(c.get_zorder() for c in cracks)
            assert line.get_zorder() > max(c.get_zorder() for c in axes.collections)
            assert line.get_linewidth() >= max(c.get_linewidths()[0] for c in cracks)
            assert line.get_alpha() in (None, 1.0)
            assert not any(same_color(line.get_color(), colour)
                           for colour in [c for c, _ in snapshot.KINDS.values()]
                           + [snapshot.RELIEF[0], "0.82", "0.45"])
            assert line.get_path_effects()    # the white edge


def test_many_crack_ids_get_distinct_colours(tmp_path):
    """issue 28, item 12: crack colouring cycled through tab20's 20 colours, so that 200 crack
    IDs shared them ten each. Now each ID in increasing order takes the next point of a
    low-discrepancy sequence (R3) in hue, saturation and brightness: 200 IDs, 200 colours,
    none grey, and neighbouring IDs far apart."""
    from matplotlib.colors import to_rgb
    rows = []
    for c in range(400):    # a ply 400 x 3, crack c // 2 + 1 (IDs spread out) on column c
        for r in range(3):
            rows.append((len(rows) + 1, 1, c + 0.5 * (r % 2), r * ROW, 1000 * (c // 2 + 1)))
    write_dump(tmp_path / "dump.atoms", (0,), ["id", "type", "x", "y", "crack"],
               lambda step: rows)
    _, figure = render(tmp_path / "dump.atoms", color="crack")
    ids = np.array([row[4] for row in rows])
    colours = {}
    for axes in figure.axes:
        for collection in axes.collections:
            offsets, faces = collection.get_offsets(), collection.get_facecolors()
            for (x, y), face in zip(offsets, faces):
                crack = ids[np.argmin(np.hypot(*(np.array([r[2:4] for r in rows]) - (x, y)).T))]
                colours.setdefault(crack, set()).add(tuple(np.round(face[:3] * 255)))
    assert len(colours) == 200 and all(len(c) == 1 for c in colours.values())
    distinct = {next(iter(c)) for c in colours.values()}
    assert len(distinct) == 200
    palette = snapshot.id_colours(200)
    gaps = np.linalg.norm(palette[:, None] - palette[None], axis=2)[np.triu_indices(200, 1)]
    assert gaps.min() > 0.05                                   # tab20 had 0 past 20 IDs
    assert np.linalg.norm(np.diff(palette, axis=0), axis=1).min() > 0.3    # neighbours apart
    assert np.linalg.norm(palette - to_rgb("0.8"), axis=1).min() > 0.15    # none is crack 0's
    key = [t.get_text() for t in figure.legends[0].get_texts()]
    assert key == ["crack ≠ 0: 1200 atoms, one colour per value (200 values)"]


def test_the_plot_module_takes_data():
    """issue 28, item 3: plot/snapshot.py read the dumps and ran the through-band analysis
    inside render_cracks. It draws what analysis.snapshots reads (Atoms, Cracks): it imports
    none of the package's readers or analyses."""
    import ast
    source = (pathlib.Path(snapshot.__file__)).read_text(encoding="utf-8")
    imported = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and node.level:
            imported |= {f"{node.module}.{a.name}" if node.module else a.name
                         for a in node.names}
    assert imported == {"InputError", "io.lattice.FLAGSHIP_ATOMS"}
