"""Options that take several values take them both ways, `--opt A B` and `--opt A --opt B`
(argparse extend), in every command (issue 20, item 11: `mmd --lambda 1 --lambda 2` kept only
2, `curves --y A B` was rejected)."""
import pytest

from pyrocrack import cli


@pytest.mark.parametrize("grouped, repeated, dest, want", [
    (["mmd", "--lambda", "1", "2"], ["mmd", "--lambda", "1", "--lambda", "2"], "lam", [1.0, 2.0]),
    (["mmd", "--thickness", "0.1", "0.3"], ["mmd", "--thickness", "0.1", "--thickness", "0.3"],
     "thickness", [0.1, 0.3]),
    (["mmd", "--outer-thickness", "0.2", "0.4"],
     ["mmd", "--outer-thickness", "0.2", "--outer-thickness", "0.4"], "outer_thickness",
     [0.2, 0.4]),
    (["curves", "e", "--y", "A", "B"], ["curves", "e", "--y", "A", "--y", "B"], "y", ["A", "B"]),
    (["curves", "e", "f", "--y", "A", "--label", "a", "b"],
     ["curves", "e", "f", "--y", "A", "--label", "a", "--label", "b"], "label", ["a", "b"]),
    (["average", "e", "--x", "eps", "--y", "A", "B"],
     ["average", "e", "--x", "eps", "--y", "A", "--y", "B"], "y", ["A", "B"]),
    (["ensemble", "deck", "--var", "nx=200", "ny=10"],
     ["ensemble", "deck", "--var", "nx=200", "--var", "ny=10"], "var", ["nx=200", "ny=10"]),
])
def test_several_values_both_ways(grouped, repeated, dest, want):
    parser = cli.build_parser()
    for argv in (grouped, repeated):
        assert getattr(parser.parse_args(argv), dest) == want, argv


def test_mmd_thickness_default_is_not_extended():
    """a default list would be extended by the user's values: the default is filled in later"""
    args = cli.build_parser().parse_args(["mmd", "--thickness", "0.2"])
    assert args.thickness == [0.2]
    assert cli.build_parser().parse_args(["mmd"]).thickness is None


def test_only_the_command_line_chooses_the_backend(tmp_path, monkeypatch):
    """issue 20, item 18: the plotting functions called matplotlib.use("Agg"), switching the
    backend of whoever imports them (a notebook's). Only cli.main chooses it now."""
    import matplotlib
    import numpy as np

    from pyrocrack.analysis import curves, snapshots
    from pyrocrack.plot import curve_figures, mmd_figures, snapshot
    from pyrocrack.theory import mmd
    chosen = []
    monkeypatch.setattr(matplotlib, "use", lambda *args, **kwargs: chosen.append(args))
    ensemble = curves.EnsembleCurves("m", 2, np.arange(3.0), {"y": np.arange(3.0)},
                                     {"y": np.zeros(3)})
    curve_figures.plot_ensembles([ensemble], "x", ["y"])
    eps_c = mmd.critical_strain(mmd.load_parameters(), None)
    temperature, misfit = mmd.strain_history(eps_c, 3.0, 20, mmd.DEFAULT_TEMPERATURE_K)
    curve = mmd.damage_curve(mmd.load_parameters(), 0.2, mmd.OuterPlies(lam=1.0), temperature,
                             misfit, None)
    mmd_figures.plot_crack_density([curve], "strain", eps_c, "t")
    mmd_figures.plot_saturation([curve], "strain", eps_c, "t")
    atoms = tmp_path / "dump.atoms"
    atoms.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp\n"
                     "0 1\n0 1\n-0.5 0.5\nITEM: ATOMS id x y\n1 0 0\n2 1 0\n")
    snapshot.render(snapshots.read_atoms(atoms))
    assert chosen == []
    assert cli.main(["snapshot", str(atoms), str(tmp_path / "a.png")]) == 0
    assert chosen == [("Agg",)]


def test_thermo_takes_columns_on_both_sides_of_its_options():
    """issue 28, item 3: main() re-parsed argparse's leftovers for `thermo LOG A --run 0 B`;
    the parser takes them itself now (an intermixed sub-parser)."""
    args = cli.build_parser().parse_args(["thermo", "log", "A", "--run", "0", "B"])
    assert (args.log, args.columns, args.run) == ("log", ["A", "B"], 0)
    with pytest.raises(SystemExit):
        cli.build_parser().parse_args(["thermo", "log", "A", "--bogus"])


def test_one_small_function_per_command():
    """issue 28, item 3: build_parser was 203 lines; each command's options are a function."""
    import inspect
    commands = cli.build_parser()._subparsers._group_actions[0].choices
    for name in commands:
        add = getattr(cli, f"add_{name}")
        assert len(inspect.getsource(add).splitlines()) <= 60, name
    assert len(inspect.getsource(cli.build_parser).splitlines()) <= 10
    assert "parse_known_args" not in inspect.getsource(cli.main)
