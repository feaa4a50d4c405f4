"""Command line of the PYROCRACK tools: `pyrocrack <command> ...` (see --help)."""
import argparse
import json
import os
import pathlib
import sys

import numpy as np

from . import InputError
from .analysis import bursts, curves, cuts, quasistatic, snapshots
from .io import breaks, lattice, logfile
from .plot import burst_figures, curve_figures, files, mmd_figures, residual_figures, snapshot
from .runs import ensemble, residual, sample
from .theory import mmd


def figure_file(path, option):
    """A figure file the command will write: checked before the work (plot.files)."""
    if path:
        files.check_image(path, option)


def cmd_thermo(args):
    if pathlib.Path(args.log).is_dir():
        if args.run is not None:
            raise InputError("--run picks a run of one log, not of a sample folder")
        table = sample.read_record(args.log)
    else:
        runs = logfile.read_thermo(args.log)
        if args.run is not None and not -len(runs) <= args.run < len(runs):
            raise InputError(f"{args.log}: no run {args.run}: it has {len(runs)} (--run counts "
                             "from 0; -1 is the last)")
        table = runs[-1 if args.run is None else args.run] if runs else {}
    if not table:
        raise InputError(f"{args.log}: no thermo output found")
    columns = args.columns or list(table)
    missing = [c for c in columns if c not in table]
    if missing:
        raise InputError(f"{args.log}: no column {', '.join(missing)} (have: {' '.join(table)})")
    print(" ".join(columns))
    for row in zip(*(table[c] for c in columns)):
        print(" ".join(f"{v:.10g}" for v in row))
    return 0


def cmd_ensemble(args):
    variables = ensemble.parse_variables(args.var)
    sweep = ensemble.parse_sweep(args.sweep) if args.sweep else None
    outcome = ensemble.run_ensemble(args.lmp, args.deck, ensemble.parse_seeds(args.seeds),
                                    args.out, variables, args.np, adopt=args.adopt,
                                    retry=args.retry, jobs=args.jobs, sweep=sweep)
    counts = {k: list(outcome.values()).count(k)
              for k in ("ran", "resumed", "skipped", "refused", "failed")}
    print(", ".join(f"{n} {k}" for k, n in counts.items() if n))
    return 1 if counts["refused"] or counts["failed"] else 0


def load(folder, args):
    """An ensemble's samples for average and curves; the line of what was left out or taken
    though unfinished goes to stderr."""
    tables = curves.load_ensemble(folder, [args.x] + args.y, args.unfinished)
    if tables.note():
        print(f"pyrocrack {args.command}: {tables.note()}", file=sys.stderr)
    return tables


def cmd_average(args):
    figure_file(args.png, "--png")
    tables = load(args.out, args)
    name = pathlib.Path(args.out).resolve().name
    result = curves.average_ensemble(tables, name, args.x, args.y)
    if args.png:    # first: a reader of the table that stops early (| head) must not lose it
        figure = curve_figures.plot_ensembles([result], args.x, args.y)
        figure.savefig(args.png, dpi=150)
        print(f"wrote {args.png}", file=sys.stderr)    # stdout is the table
    if tables.unfinished:    # the table itself says so: its first line
        print("# with unfinished samples: " + ", ".join(f"{n} ({why})"
                                                       for n, why in tables.unfinished))
    # a quantity that some samples leave undefined somewhere gets the count of those defining it
    counted = [y for y in args.y if result.partly_defined(y)]
    print(" ".join([args.x] + [f"{y} {y}_stderr" for y in args.y]
                   + [f"{y}_samples" for y in counted]))
    for i, xv in enumerate(result.x):
        print(" ".join([f"{xv:.8g}"] + [f"{result.mean[y][i]:.8g} {result.error[y][i]:.8g}"
                                        for y in args.y]
                       + [str(int(result.defined[y][i])) for y in counted]))
    return 0


def cmd_curves(args):
    if not (args.png or args.csv):
        raise InputError("nothing to write: give --png and/or --csv")
    figure_file(args.png, "--png")
    labels = args.label or [pathlib.Path(f).name for f in args.ensembles]
    if len(labels) != len(args.ensembles):
        raise InputError(f"{len(labels)} --label for {len(args.ensembles)} ensemble folders")
    folders = [pathlib.Path(f).resolve() for f in args.ensembles]
    twice = sorted({str(f) for f in args.ensembles if folders.count(pathlib.Path(f).resolve()) > 1})
    if twice:    # two identical curves under identical legend entries
        raise InputError(f"ensemble folder given twice: {', '.join(twice)}")
    if len(set(labels)) < len(labels):
        same = sorted({label for label in labels if labels.count(label) > 1})
        raise InputError(f"two ensembles with the label {', '.join(same)}: give --label for each")
    temperature = None
    if args.temperature:
        if args.x != "eps":
            raise InputError(f"--temperature needs --x eps (the matrix strain), not {args.x}")
        temperature = curves.read_temperature(args.temperature)
    ensembles = [curves.average_ensemble(load(folder, args), label, args.x, args.y)
                 for folder, label in zip(args.ensembles, labels)]
    if args.csv:
        curves.write_csv(args.csv, ensembles, args.x, args.y)
        print(f"wrote {args.csv}")
    if args.png:
        figure = curve_figures.plot_ensembles(ensembles, args.x, args.y, temperature, args.title)
        figure.savefig(args.png, dpi=200)
        print(f"wrote {args.png}")
    return 0


def cmd_snapshot(args):
    figure_file(args.png, "the PNG")
    if args.strips is not None and args.strips < 1:
        raise InputError(f"--strips must be 1 or more, not {args.strips}")
    if args.cracks:
        if not args.bonds:
            raise InputError("--cracks needs --bonds (the dump of every bond with its type)")
        if args.color:
            raise InputError("--color colours fibres; it does not go with --cracks")
        data = snapshots.read_cracks(args.dump, args.cracks, args.bonds, args.step, args.profile,
                                     args.log, lattice.bond_types(args.matrix, args.interface),
                                     args.through)
        _, figure = snapshot.render_cracks(data, args.strips)
    else:
        if args.bonds or args.profile or args.matrix or args.interface or args.through:
            raise InputError("--bonds, --profile, --through, --matrix and --interface go with "
                             "--cracks")
        data = snapshots.read_atoms(args.dump, args.color, args.step, args.log)
        figure = snapshot.render(data, args.strips)
    figure.savefig(args.png, dpi=snapshot.DPI)
    print(f"wrote {args.png} (step {data.step})")
    return 0


def cmd_cuts(args):
    if not 0.0 < args.fraction < 1.0:
        raise InputError(f"--fraction must be between 0 and 1, not {args.fraction}")
    step, xs, profile, thickness, length = cuts.analyse(
        args.dump, args.bonds, args.step, args.half_width, args.pitch,
        lattice.bond_types(args.matrix, args.interface))
    bands = cuts.crack_bands(xs, profile, args.fraction)
    print(f"step {step}: {len(bands)} crack bands where at most {args.fraction:g} of the springs "
          f"hold (ply thickness t = {thickness:.4g}, length l = {length:.4g}, "
          f"N t/l = {len(bands) * thickness / length:.4g})")
    if bands:
        print("band_start band_end")
    for start, end in bands:
        print(f"{start:.6g} {end:.6g}")
    if args.csv:
        # comma-separated with a header line, as curves --csv
        np.savetxt(args.csv, np.column_stack([xs, profile]), header="x,holding_fraction",
                   comments="", fmt="%.8g", delimiter=",")
    return 0


def cmd_quasistatic(args):
    if args.rows is not None and args.rows < 1:
        raise InputError(f"--rows must be 1 or more, not {args.rows}")
    if args.steps is not None and args.steps < 1:
        raise InputError(f"--steps must be 1 or more, not {args.steps}")
    if args.eps_max is not None and not args.eps_max > 0:
        raise InputError(f"--eps-max must be above 0, not {args.eps_max:g}")
    quasistatic.run_command(args.folder, args.out, args.atoms, args.springs, args.bonds, args.data,
                            args.log, args.eps_max, args.steps, args.rows, args.dumps,
                            atom_types=lattice.atom_types(args.atom_types),
                            bond_types=lattice.bond_types(args.matrix, args.interface))
    return 0


def cmd_residual(args):
    residual.check_options(args.np, args.k, args.probe, args.ftol, args.maxiter)
    figure_file(args.png, "--png")
    deck = residual.check_deck(args.deck or residual.DECK)
    folder, restarts = residual.find_restarts(args.inputs)
    run = residual.read_run(folder, args.log, args.k)
    chosen = residual.select(restarts, run, args.steps, args.strains)
    # the temperature table before the work: a mistake in it should not wait for the probes
    temperature = curves.read_temperature(args.temperature) if args.temperature else None
    out = pathlib.Path(args.out) if args.out else folder / "residual"
    print(f"{len(chosen)} restart files of {folder}, k = {run.k:g} (from {run.k_from}); "
          f"a work folder each in {out}")
    from tqdm import tqdm
    rows, failed = [], 0
    # a bar over the probes on a terminal, with the running one's stage; a pipe or a log gets
    # the lines below alone
    with tqdm(total=len(chosen), desc="residual", unit="probe", leave=False, disable=None,
              file=sys.stderr, dynamic_ncols=True) as bar:
        for step, restart in chosen:
            variables = residual.deck_variables(run, step, args.probe, args.ftol, args.maxiter)
            bar.set_postfix_str(f"step {step}")
            try:
                found = residual.probe(
                    args.lmp, deck, step, restart, out / f"step-{step}", variables, args.np,
                    args.rerun, lambda text: bar.set_postfix_str(f"step {step}: {text}"))
            except residual.ProbeError as error:
                bar.write(f"pyrocrack residual: {error}", file=sys.stderr)
                failed += 1
                bar.update()
                continue
            for warning in found.warnings:
                bar.write(f"pyrocrack residual: step {step}: {warning}", file=sys.stderr)
            took = f" in {found.seconds:.1f} s" if found.outcome == "ran" else ""
            bar.write(f"step {step}: {found.outcome}{took} ({found.log})", file=sys.stdout)
            sys.stdout.flush()
            rows.append(residual.row(found, run))
            bar.update()
    if rows:
        table = pathlib.Path(args.csv) if args.csv else out / "residual.csv"
        residual.write_csv(table, rows)
        for line in residual.format_table(rows):
            print(line)
        print(f"wrote {table}")
        if args.png:
            figure = residual_figures.plot_residual(rows, temperature, args.title)
            figure.savefig(args.png, dpi=150)
            print(f"wrote {args.png}")
    if failed:
        print(f"pyrocrack residual: {failed} of {len(chosen)} restart files failed",
              file=sys.stderr)
    return 1 if failed else 0


def cmd_mmd(args):
    figure_file(args.png, "--png")
    figure_file(args.saturation_png, "--saturation-png")
    if not mmd.MIN_STEPS <= args.steps <= mmd.MAX_STEPS:
        raise InputError(f"--steps must be {mmd.MIN_STEPS} to {mmd.MAX_STEPS}, not {args.steps} "
                         f"(the default {mmd.DEFAULT_STEPS} resolves the curves; each step "
                         "takes about 0.1 ms a laminate)")
    params = mmd.load_parameters(args.params)
    eps_c = mmd.critical_strain(params, args.eps_c)
    if args.g_mc is not None and not args.g_mc > 0:
        raise InputError(f"--g-mc must be positive, not {args.g_mc}")
    x = args.x or ("temperature" if args.curve else "strain")
    if x == "temperature" and not args.curve:
        raise InputError("temperatures need --curve CSV (T in K, misfit strain): the paper shows "
                         "its thermal strain only as a figure, so the table is yours to give")
    if args.curve:
        temperature, misfit = mmd.curve_history(
            *mmd.read_strain_curve(args.curve, args.strain_percent), args.steps)
        where = f"along {pathlib.Path(args.curve).name}"
    else:
        if not args.eps_max > 0:
            raise InputError(f"--eps-max must be positive, not {args.eps_max}")
        temperature, misfit = mmd.strain_history(eps_c, args.eps_max, args.steps,
                                                 args.temperature)
        mmd.plies_at(params, args.temperature)      # the temperature's check, before the work
        where = f"properties at T = {args.temperature:g} K"
    laminates = mmd.damage_curves(params, [(t, outer) for outer in mmd.outer_choices(
        args.lam, args.outer_thickness) for t in args.thickness or mmd.DEFAULT_THICKNESSES_MM],
        temperature, misfit, args.g_mc)
    title = (f"MMD analysis (Hashin's stresses, Nairn's energy release rates), {where}\n"
             rf"$G_{{mc}} = G_{{dc}}$ = {args.g_mc or params['G_mc_J_per_m2']:g} J/m², "
             rf"$\varepsilon_c$ = {100 * eps_c:g} % (the paper's 1.0176 read as percent)")
    for line in mmd.summary_lines(laminates, eps_c, with_temperature=bool(args.curve)):
        print(line)
    if args.csv:
        mmd.write_csv(args.csv, laminates, eps_c)
        print(f"wrote {args.csv}")
    if args.png:
        mmd_figures.plot_crack_density(laminates, x, eps_c, title).savefig(args.png, dpi=150)
        print(f"wrote {args.png}")
    if args.saturation_png:
        mmd_figures.plot_saturation(laminates, x, eps_c, title).savefig(args.saturation_png,
                                                                        dpi=150)
        print(f"wrote {args.saturation_png}")
    return 0


def cmd_bursts(args):
    figure_file(args.png, "--png")
    bursts.check_options(args.window, args.min_tail, args.smin, args.bootstrap, args.radius)
    steps = bursts.parse_range(args.steps, "--steps")
    eps = bursts.parse_range(args.eps, "--eps")
    paths = bursts.record_files(args.runs)
    bursts.check_window(bursts.record_kinds(paths), args.window, args.radius)
    records = [breaks.read_record(path) for path in paths]
    from tqdm import tqdm
    # a bar over the resamples on a terminal; a pipe or a log gets none
    with tqdm(total=args.bootstrap, desc="bootstrap", unit="resample", leave=False,
              disable=None if args.bootstrap else True, file=sys.stderr) as bar:
        stats = bursts.statistics(records, args.window, steps, eps, args.min_tail, args.smin,
                                  args.bootstrap, args.seed, bar.update, args.radius)
    # stdout is the JSON with --json: what was written goes to stderr then
    said = sys.stderr if args.json else sys.stdout
    if args.csv:
        bursts.write_csv(args.csv, stats)
        print(f"wrote {args.csv}", file=said)
    if args.png:
        burst_figures.plot_bursts(stats).savefig(args.png, dpi=150)
        print(f"wrote {args.png}", file=said)
    if args.json:
        print(json.dumps(stats.as_json(), indent=1))
    else:
        for line in stats.summary_lines():
            print(line)
    return 0


class Parser(argparse.ArgumentParser):
    """Option mistakes too are one line and exit code 1, like the tools' other errors. An
    intermixed parser takes its positionals between its options (`thermo LOG A --run 1 B`:
    argparse alone fills a positional of nargs="*" once, before the first option)."""

    def __init__(self, *args, intermixed=False, **kwargs):
        super().__init__(*args, **kwargs)
        self.intermixed, self._intermixing = intermixed, False

    def parse_known_args(self, args=None, namespace=None):
        # the sub-command's parser is called through this method; argparse's intermixed parse
        # calls it again, for its two passes
        if self.intermixed and not self._intermixing:
            self._intermixing = True
            try:
                return self.parse_known_intermixed_args(args, namespace)
            finally:
                self._intermixing = False
        return super().parse_known_args(args, namespace)

    def error(self, message):
        self.exit(1, f"{self.prog}: {message} (see {self.prog} --help)\n")


def add_type_options(parser, prefix=""):
    """--matrix and --interface: the deck's spring types, as compute crack/cluster's keywords."""
    parser.add_argument("--matrix", action="extend", nargs="+", metavar="TYPE:BROKEN",
                        help=f"{prefix}bond types of the matrix springs, each with the type it "
                        "breaks into (default the flagship deck's 1:2)")
    parser.add_argument("--interface", action="extend", nargs="+", metavar="TYPE:BROKEN",
                        help=f"{prefix}bond types of the interface springs, each with the type "
                        "it breaks into (default the flagship deck's 3:4)")


# the commands that draw figures; the command line is the one place that picks matplotlib's
# backend (a library function must not switch a notebook's)
FIGURES = {"average", "curves", "snapshot", "mmd", "residual", "bursts"}

UNFINISHED = ("average the unfinished and failed samples too, up to the shortest one's end "
              "(default: only finished ones; the others are named on stderr)")


def add_thermo(sub):
    """pyrocrack thermo LOG [COLUMN ...] [--run N], columns and options in any order."""
    thermo = sub.add_parser("thermo", intermixed=True, help="print the thermo table of a LAMMPS "
                            "log, or the whole record of a sample folder (its logs joined)")
    thermo.add_argument("log", help="LAMMPS log file, or a sample folder of `ensemble`")
    thermo.add_argument("--run", type=int, default=None, help="which run of the log, from 0 "
                        "(default: the last, -1)")
    thermo.add_argument("columns", nargs="*", help="columns to print (default: all)")
    thermo.set_defaults(func=cmd_thermo)


def add_ensemble(sub):
    """The options of pyrocrack ensemble."""
    runs = sub.add_parser("ensemble", help="run a deck for many seeds; skips finished samples, "
                          "resumes interrupted ones, refuses those made by other settings")
    runs.add_argument("deck", help="LAMMPS input deck (what it must do: docs/tools.md)")
    runs.add_argument("--seeds", default="1-9", help="e.g. 1-9 or 1,5,8 (default 1-9)")
    runs.add_argument("--out", default="runs", help="folder of the samples (default runs)")
    runs.add_argument("--var", action="extend", nargs="+", default=[], metavar="NAME=VALUE",
                      help="deck variables (--var a=1 b=2, or repeated)")
    runs.add_argument("--sweep", metavar="NAME=VALUE,...", help="one ensemble per value of a "
                      "deck variable, each in OUT/NAMEvalue (--sweep m=2,4,10: runs/m2, ...), or "
                      "in OUT with {NAME} replaced by the value (--out runs/m{m}-ny20)")
    runs.add_argument("--np", type=int, default=1, help="MPI ranks per sample (default 1; "
                      "more run under mpirun)")
    runs.add_argument("--jobs", type=int, default=1, help="samples run at a time (default 1); "
                      "with --sweep they are drawn from all its ensembles")
    runs.add_argument("--lmp", default=os.environ.get("PYROCRACK_LMP", "lmp"),
                      help="the LAMMPS program (default: $PYROCRACK_LMP, else lmp)")
    runs.add_argument("--adopt", action="store_true", help="take sample folders without a "
                      "record (from in.partition or an older pyrocrack) as made by these "
                      "settings")
    runs.add_argument("--retry", action="store_true", help="start a failed sample made by "
                      "other settings afresh with these (else it is refused; its last log is "
                      "kept as log.failed.lammps)")
    runs.set_defaults(func=cmd_ensemble)


def add_average(sub):
    """The options of pyrocrack average."""
    average = sub.add_parser("average", help="average thermo curves over the samples of an "
                             "ensemble (mean and standard error)")
    average.add_argument("out", help="the ensemble folder")
    average.add_argument("--x", required=True, help="thermo column of the abscissa")
    average.add_argument("--y", required=True, action="extend", nargs="+",
                         help="column(s) to average (--y A B, or repeated)")
    average.add_argument("--png", help="also plot into this PNG file")
    average.add_argument("--unfinished", action="store_true", help=UNFINISHED)
    average.set_defaults(func=cmd_average)


def add_snapshot(sub):
    """The options of pyrocrack snapshot."""
    snap = sub.add_parser("snapshot", help="draw a snapshot of an atom dump into a PNG file")
    snap.add_argument("dump")
    snap.add_argument("png")
    snap.add_argument("--color", default="", help="per-atom column that colours the fibres "
                      "(0 = grey), e.g. the crack ID from compute crack/cluster")
    snap.add_argument("--step", type=int, default=None, help="timestep (default: the last "
                      "of the atom dump; every dump must have it)")
    snap.add_argument("--cracks", help="dump local of the broken matrix springs (atom1 atom2 "
                      "crack segmentation ...): draw every broken spring as a crack segment")
    snap.add_argument("--bonds", help="dump local of every bond (batom1 batom2 btype), with "
                      "--cracks: intact spring length, delaminations")
    snap.add_argument("--strips", type=int, default=None, help="draw the ply in this many "
                      "stacked strips (default: more than one for long plies)")
    snap.add_argument("--profile", help="with --cracks: the deck's profile file "
                      "(profile.pyrolysis): mark the segmentation cracks by relief")
    snap.add_argument("--through", action="store_true", help="with --cracks: draw the "
                      "through-bands of the bond topology (the least number of intact springs "
                      "a path across the ply crosses: a rule-free cross-check of the count)")
    snap.add_argument("--log", help="the deck's log or a sample folder, for eps/eps_c in the "
                      "title (default: the logs in the atom dump's folder)")
    add_type_options(snap, "with --cracks: ")
    snap.set_defaults(func=cmd_snapshot)


def add_cuts(sub):
    """The options of pyrocrack cuts."""
    cut = sub.add_parser("cuts", help="how many intact springs hold the ply together across "
                         "each position: crack bands without a crack rule")
    cut.add_argument("dump", help="atom dump (id x y)")
    cut.add_argument("bonds", help="dump local of every bond: batom1 batom2 btype")
    cut.add_argument("--step", type=int, default=None, help="timestep (default: the last)")
    cut.add_argument("--fraction", type=float, default=0.25,
                     help="a crack band holds at most this fraction of the springs the "
                     "undamaged lattice holds there (default 0.25)")
    cut.add_argument("--half-width", type=float, default=None,
                     help="half width of the band a cut may wander in (default 0.35 t)")
    cut.add_argument("--pitch", type=float, default=None, help="step of the positions, at least "
                     "0.05 spring lengths (default 1)")
    cut.add_argument("--csv", help="also write the profile: x and the holding fraction")
    add_type_options(cut)
    cut.set_defaults(func=cmd_cuts)


def add_quasistatic(sub):
    """The options of pyrocrack quasistatic."""
    static = sub.add_parser("quasistatic", help="the quasi-static limit of a run of "
                            "examples/pyrolysis/in.pyrolysis: equilibrium at every strain, springs "
                            "broken one at a time (docs/quasistatic.md)")
    static.add_argument("folder", help="where the deck ran (its step-0 dumps, data file, log)")
    static.add_argument("--out", help="folder of the outputs (default: the run's folder)")
    static.add_argument("--atoms", help=f"atom dump (default FOLDER/{quasistatic.ATOM_DUMP})")
    static.add_argument("--springs", help=f"dump of every bond's threshold at step 0 (default "
                        f"FOLDER/{quasistatic.SPRING_DUMP})")
    static.add_argument("--bonds", help=f"the run's bond dump, to compare with and for the steps "
                        f"of --dumps (default FOLDER/{quasistatic.BOND_DUMP})")
    static.add_argument("--data", help=f"data file with the Bond Coeffs (default "
                        f"FOLDER/{quasistatic.DATA_FILE})")
    static.add_argument("--log", help="the run's log, or a sample folder (default FOLDER's "
                        "log.lammps): the loading and the table's steps")
    static.add_argument("--eps-max", type=float, help="matrix strain at the run's end "
                        "(default: from the log's eps column)")
    static.add_argument("--steps", type=int, help="steps of the run (default: the log's run "
                        "command)")
    static.add_argument("--rows", type=int, help="table rows at this many + 1 even steps "
                        "(default: the log's thermo steps)")
    static.add_argument("--dumps", action="store_true", help="also write the deck's atom and "
                        "bond dumps of the quasi-static states at the run's bond dump steps")
    static.add_argument("--atom-types", nargs=5, metavar=("PLY", "BOTTOM", "TOP", "LEFT", "RIGHT"),
                        help="atom types of the ply and of the fixed bottom and the moving top, "
                        "left and right bars (default the flagship deck's 1 2 3 4 5)")
    add_type_options(static)
    static.set_defaults(func=cmd_quasistatic)


def add_curves(sub):
    """The options of pyrocrack curves."""
    plot = sub.add_parser("curves", help="figure of thermo curves of several ensembles: mean "
                          "and standard error over the seeds, one panel per quantity")
    plot.add_argument("ensembles", nargs="+", help="ensemble folders (seed-*/log.lammps)")
    plot.add_argument("--label", action="extend", nargs="+", help="legend label of each "
                      "ensemble, in order (default: the folder names; --label a b, or repeated)")
    plot.add_argument("--x", default="eps/eps_c", help="thermo column of the abscissa "
                      "(default eps/eps_c)")
    plot.add_argument("--y", required=True, action="extend", nargs="+", help="column of a "
                      "panel each (--y A B, or repeated)")
    plot.add_argument("--png", help="write the figure to this PNG file")
    plot.add_argument("--unfinished", action="store_true", help=UNFINISHED)
    plot.add_argument("--csv", help="write the means and standard errors to this CSV file")
    plot.add_argument("--temperature", help="CSV of matrix strain eps and temperature in K: a "
                      "top axis of temperature (needs --x eps)")
    plot.add_argument("--title", default=curve_figures.DEFAULT_TITLE, help="figure title ('' for "
                      "none; default: what line and band are)")
    plot.set_defaults(func=cmd_curves)


def add_residual(sub):
    """The options of pyrocrack residual."""
    res = sub.add_parser("residual", help="the residual stiffness of a run's damaged ply: each "
                         "restart file settled and probed by examples/residual/in.residual "
                         "(E_x/E0, G/G0; docs/residual.md)")
    res.add_argument("inputs", nargs="+", metavar="RUN_OR_RESTART", help="a run folder of "
                     "examples/pyrolysis/in.pyrolysis (its log.lammps and pyrolysis.<step>."
                     "restart files: a sample folder of `ensemble`, or a run by hand), or "
                     "restart files of one run")
    res.add_argument("--steps", type=int, nargs="+", action="extend", metavar="STEP",
                     help="only the restart files of these steps")
    res.add_argument("--strains", type=float, nargs="+", action="extend", metavar="EPS/EPS_C",
                     help="only the restart file nearest in eps/eps_c to each value")
    res.add_argument("--log", help="the run's log, or a sample folder (default: the run "
                     "folder, or the folder of the restart files)")
    res.add_argument("--out", help="folder of the probes' work folders step-<S> (default "
                     "RUN/residual)")
    res.add_argument("--csv", help="the table (default OUT/residual.csv)")
    res.add_argument("--png", help="figure: E_x/E0, G/G0 and the load against eps/eps_c, "
                     "porosity and crack density below")
    res.add_argument("--temperature", help="CSV of matrix strain eps and temperature in K (as "
                     "curves --temperature): temperature on the figure's x axis")
    res.add_argument("--title", help="the figure's title (default: what it shows)")
    res.add_argument("--probe", type=float, help="the probe strain (default the deck's, -1e-6; "
                     "a negative value in the form --probe=-1e-5)")
    res.add_argument("--ftol", type=float, help="minimize's force tolerance, two-norm "
                     "(default the deck's: 1e-6 k |probe| sqrt(atoms))")
    res.add_argument("--maxiter", type=int, help="minimize's iteration limit (default the "
                     "deck's, 200000)")
    res.add_argument("--k", type=float, help="the matrix springs' stiffness of the run "
                     "(default: the sample's record, else the log, else 100)")
    res.add_argument("--np", type=int, default=1, help="MPI ranks per probe (default 1; more "
                     "run under mpirun)")
    res.add_argument("--lmp", default=os.environ.get("PYROCRACK_LMP", "lmp"),
                     help="the LAMMPS program (default: $PYROCRACK_LMP, else lmp)")
    res.add_argument("--deck", help="the probe deck (default this checkout's "
                     "examples/residual/in.residual)")
    res.add_argument("--rerun", action="store_true", help="run every probe again (default: "
                     "a finished probe of the same restart, deck and settings is reused)")
    res.set_defaults(func=cmd_residual)


def add_mmd(sub):
    """The options of pyrocrack mmd."""
    model = sub.add_parser("mmd", help="the paper's analytic MMD model: segmentation crack "
                           "density and delamination of the 90° ply (Hashin, Nairn) against "
                           "strain or temperature (docs/mmd.md)")
    # several values: --thickness 0.1 0.2, or the option repeated (argparse extend; a default
    # list would be extended too, so the defaults are filled in after parsing)
    model.add_argument("--thickness", type=float, nargs="+", action="extend", metavar="MM",
                       help="90° ply thicknesses t = 2 t1 in mm (default the paper's 0.1 0.2 "
                       "0.3 0.4 0.5)")
    model.add_argument("--lambda", dest="lam", type=float, nargs="+", action="extend",
                       metavar="L", help="outer-ply ratio t2/t1 (0° ply thickness over the 90° "
                       "ply's half thickness), one curve family each (default 1 when no "
                       "--outer-thickness)")
    model.add_argument("--outer-thickness", type=float, nargs="+", action="extend",
                       metavar="MM", help="fixed 0° ply thickness t2 in mm, one curve family "
                       "each")
    model.add_argument("--curve", help="CSV of temperature (K) and misfit strain (the 90° ply's "
                       "shrinkage relative to the 0° plies, a fraction), rows in heating order")
    model.add_argument("--strain-percent", action="store_true",
                       help="the --curve strain column is in percent")
    model.add_argument("--x", choices=("strain", "temperature"), help="abscissa of the figures "
                       "(default temperature with --curve, else strain eps/eps_c)")
    model.add_argument("--temperature", type=float, default=mmd.DEFAULT_TEMPERATURE_K,
                       help="without --curve: temperature (K) of the properties (default 773)")
    model.add_argument("--eps-max", type=float, default=6.2, help="without --curve: largest "
                       "misfit in eps/eps_c (default 6.2, the flagship simulation's range)")
    model.add_argument("--steps", type=int, default=mmd.DEFAULT_STEPS, help=f"load steps, "
                       f"{mmd.MIN_STEPS} to {mmd.MAX_STEPS} (default {mmd.DEFAULT_STEPS})")
    model.add_argument("--params", help="laminate parameter file (default: the paper's, "
                       "pyrocrack/data/pyrolysis_laminate.json)")
    model.add_argument("--eps-c", type=float, help="eps_c in percent (default the file's: "
                       "1.0176, printed without a unit, read as percent)")
    model.add_argument("--g-mc", type=float, help="G_mc = G_dc in J/m^2 (default the file's "
                       "55.7)")
    model.add_argument("--csv", help="write every laminate's curve (long format) to this CSV")
    model.add_argument("--png", help="crack density figure")
    model.add_argument("--saturation-png", help="saturation and onsets against ply thickness")
    model.set_defaults(func=cmd_mmd)


def add_bursts(sub):
    """The options of pyrocrack bursts."""
    burst = sub.add_parser("bursts", help="avalanche statistics of break records: burst size, "
                           "energy, duration, waiting time distributions and power-law exponents "
                           "(the fibre bundle's closed form: docs/bundle.md)")
    burst.add_argument("runs", nargs="+", metavar="RUN", help="a break record (run_style "
                       "quasistatic's breaks.*, or a dump local of fix break/record), a run "
                       "folder holding one, or an ensemble folder of seed-* run folders; "
                       "several RUNs pool their bursts")
    burst.add_argument("--window", type=float, help="the dynamics: a break within this time "
                       "of an earlier one (within --radius of it) joins its burst, in the "
                       f"record's time units (default {bursts.DEFAULT_WINDOW:g})")
    burst.add_argument("--radius", type=float, help="the dynamics: ... and whose mid-point lies "
                       "within this distance of the earlier one's (default "
                       f"{bursts.DEFAULT_RADIUS:g}; the window and radius were chosen against "
                       "the limit's avalanches: docs/results.md, \"Bursts\")")
    burst.add_argument("--steps", metavar="A:B", help="only bursts starting at step A <= s < B "
                       "(either side may be empty)")
    burst.add_argument("--eps", metavar="A:B", help="only bursts whose first break's eps is in "
                       "[A, B) (either side may be empty)")
    burst.add_argument("--min-tail", type=int, default=bursts.DEFAULT_MIN_TAIL, help="a fit "
                       f"needs this many samples above its cutoff (default "
                       f"{bursts.DEFAULT_MIN_TAIL})")
    burst.add_argument("--smin", type=int, help="fix the size fit's lower cutoff (default: "
                       "chosen by the KS distance)")
    burst.add_argument("--bootstrap", type=int, default=0, metavar="N", help="a 95 %% interval "
                       "of each exponent from N resamples of the bursts (default 0: none)")
    burst.add_argument("--seed", type=int, default=1, help="the bootstrap's random seed "
                       "(default 1)")
    burst.add_argument("--png", help="figure of the distributions and fits")
    burst.add_argument("--csv", help="the log-binned densities: quantity, bin_lo, bin_hi, "
                       "centre, count, density")
    burst.add_argument("--json", action="store_true", help="print the results as JSON")
    burst.set_defaults(func=cmd_bursts)


COMMANDS = (add_thermo, add_ensemble, add_average, add_snapshot, add_cuts, add_quasistatic,
            add_curves, add_residual, add_mmd, add_bursts)


def build_parser():
    parser = Parser(prog="pyrocrack", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    for add in COMMANDS:
        add(sub)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        if args.command in FIGURES:
            import matplotlib
            matplotlib.use("Agg")
        return args.func(args)
    except BrokenPipeError:
        # the reader of the output stopped (| head): what it read is what it wanted; stdout to
        # /dev/null so that the interpreter's last flush does not fail again
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except (InputError, OSError) as error:
        print(f"pyrocrack {args.command}: {error}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:    # Ctrl-C: no traceback; an ensemble resumes when rerun
        print(f"pyrocrack {args.command}: interrupted", file=sys.stderr)
        return 130
