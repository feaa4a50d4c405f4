"""Curves from thermo output: one column against another, averaged over an ensemble (the
figures: pyrocrack.plot.curve_figures)."""
import csv
import dataclasses
import json
import pathlib
import re

import numpy as np

from .. import InputError
from ..io import logfile
from ..io.text import read_pairs
from ..runs import sample


def thermo_table(paths):
    """The continuous thermo record of one sample's logs (a run and its resumes) as arrays."""
    return {c: np.asarray(v) for c, v in logfile.read_record(paths).items()}


class Samples(list):
    """The thermo tables of the samples an ensemble's average takes (a list, in seed order), and
    what it says about them: names (their folders' names), left_out [(name, why)] (failed or
    unfinished samples not averaged), unfinished [(name, why)] (averaged though not finished:
    load_ensemble's unfinished=True) and unchecked (names of samples without a record, whose
    settings could not be compared)."""

    def __init__(self, folder):
        super().__init__()
        self.folder = folder
        self.names, self.left_out, self.unfinished, self.unchecked = [], [], [], []

    def note(self):
        """One line naming the samples left out, the unfinished ones averaged and the
        unchecked ones, or "" when every sample is finished and recorded."""
        parts = []
        if self.left_out:
            parts.append("left out " + ", ".join(f"{n} ({why})" for n, why in self.left_out)
                         + " (--unfinished averages the unfinished and failed ones too)")
        if self.unfinished:
            parts.append(f"averaged {len(self.unfinished)} unfinished sample"
                         f"{'s' if len(self.unfinished) > 1 else ''} too: "
                         + ", ".join(f"{n} ({why})" for n, why in self.unfinished)
                         + "; the curves end where the shortest sample ends")
        if self.unchecked:
            parts.append(f"{', '.join(self.unchecked)}: no {sample.RECORD}, settings "
                         "compared as far as the logs say")
        return f"{self.folder}: " + "; ".join(parts) if parts else ""


def sample_folders(folder):
    """The sample folders folder/seed-N (with a log or a record), in seed order."""
    return sorted((p for p in folder.glob("seed-*")
                   if p.is_dir() and (sample.logs(p) or (p / sample.RECORD).exists())),
                  key=lambda p: [int(n) for n in re.findall(r"\d+", p.name)])


def read_sample_record(path):
    try:
        return json.loads((path / sample.RECORD).read_text())
    except ValueError:
        raise InputError(f"{path / sample.RECORD}: garbled") from None


def check_settings(folder, names, records):
    """InputError naming the samples whose records differ from the first one's (other than in
    the seed): an average of m = 2 among m = 4 samples is no ensemble mean."""
    from ..runs.ensemble import differences

    def without_seed(record):
        return dict(record, variables={k: v for k, v in record.get("variables", {}).items()
                                       if k != "seed"})
    recorded = [(n, without_seed(r)) for n, r in zip(names, records) if r is not None]
    if not recorded:
        return
    first, reference = recorded[0]
    other = [(n, differences(reference, r)) for n, r in recorded[1:]]
    other = [(n, found) for n, found in other if found]
    if other:
        raise InputError(f"{folder}: samples made with other settings than {first}: "
                         + "; ".join(f"{n} ({', '.join(found)})" for n, found in other)
                         + ": an ensemble's samples differ only in the seed")


def load_ensemble(folder, columns=(), unfinished=False):
    """The thermo tables of the finished samples `folder`/seed-N, in seed order (Samples);
    checks `columns`, and that the samples were made by the same settings (their sample.json).
    Failed and unfinished samples are left out and named, or with unfinished=True averaged too
    (those with thermo rows)."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: no such folder")
    samples = sample_folders(folder)
    if not samples:
        if sample.logs(folder):
            raise InputError(f"{folder}: one sample, not an ensemble of samples (seed-*/log.lammps)"
                             f": give the folder that holds it, {folder.parent}")
        raise InputError(f"{folder}: no sample logs (seed-*/log.lammps)")
    tables, records = Samples(folder), []
    for path in samples:
        state, why = sample.status(path)
        if state != "finished" and not unfinished:
            tables.left_out.append((path.name, f"{state}: {why}"))
            continue
        table = thermo_table([log for _, log in sample.logs(path)])
        if state != "finished" and not len(table.get("Step", ())):
            tables.left_out.append((path.name, f"{state}: {why}"))
            continue
        missing = [c for c in columns if c not in table]
        if missing:
            raise InputError(f"{path}: no thermo column {', '.join(missing)} "
                             f"(have: {' '.join(table) or 'no thermo output'})")
        if state != "finished":
            tables.unfinished.append((path.name, f"{state}: {why}"))
        tables.append(table)
        tables.names.append(path.name)
        records.append(read_sample_record(path) if (path / sample.RECORD).exists() else None)
    if not tables:
        raise InputError(f"{folder}: no finished sample: "
                         + ", ".join(f"{n} ({why})" for n, why in tables.left_out)
                         + " (--unfinished averages the unfinished and failed ones too)")
    check_settings(folder, tables.names, records)
    if any(r is None for r in records):
        check_logged_settings(folder, tables.names)
    if any(r is not None for r in records):
        tables.unchecked = [n for n, r in zip(tables.names, records) if r is None]
    return tables


def check_logged_settings(folder, names):
    """For samples without a record (in.partition, runs by hand): InputError naming those whose
    first log says other settings than the first sample's (the variables LAMMPS substituted,
    the box, the atom count; the seed and resume aside): m = 2 samples among m = 4 ones were
    averaged in without a word (issue 28)."""
    settings = [(n, sample.run_settings(folder / n)) for n in names]
    settings = [(n, s) for n, s in settings if s is not None]
    if not settings:
        return
    first, reference = settings[0]
    other = [(n, sample.setting_differences(reference, s, ignore=("seed",)))
             for n, s in settings[1:]]
    other = [(n, found) for n, found in other if found]
    if other:
        raise InputError(f"{folder}: samples made with other settings than {first} (from their "
                         "logs): " + "; ".join(f"{n} ({', '.join(found)})" for n, found in other)
                         + ": an ensemble's samples differ only in the seed")


def ensemble_average(tables, x, y):
    """Mean and standard error of y over samples, interpolated onto the x values of the first
    sample in the range of x that every sample covers (x must not decrease in any sample).
    Where y is undefined in a sample (NaN: the compute's spacing before two cracks) the mean
    and error are over the samples that define it, NaN where none does (samples_defining says
    how many)."""
    grid, values = interpolated(tables, x, y)
    count = np.isfinite(values).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(count > 0, np.nansum(values, axis=0) / np.maximum(count, 1), np.nan)
        spread = np.sqrt(np.nansum((values - mean) ** 2, axis=0) / np.maximum(count - 1, 1))
    error = np.where(count > 1, spread / np.sqrt(np.maximum(count, 1)),
                     np.where(count == 1, 0.0, np.nan))
    return grid, mean, error


def samples_defining(tables, x, y):
    """How many samples define y at each point of ensemble_average's grid."""
    return np.isfinite(interpolated(tables, x, y)[1]).sum(axis=0)


def interpolated(tables, x, y):
    """The common x grid of ensemble_average and every sample's y on it (NaN where a sample's
    y is undefined next to the grid point)."""
    if any(np.any(np.diff(t[x]) < 0) for t in tables):
        raise InputError(f"{x} decreases in a sample: it cannot be the abscissa")
    low = max(t[x][0] for t in tables)
    high = min(t[x][-1] for t in tables)
    grid = tables[0][x][(tables[0][x] >= low) & (tables[0][x] <= high)]
    if len(grid) == 0:
        raise InputError(f"the samples share no range of {x}")
    return grid, np.array([np.interp(grid, t[x], np.asarray(t[y], dtype=float))
                           for t in tables])


def read_temperature(path):
    """Matrix strain and temperature (K) of a two-column table (comma or blank separated, an
    optional header line), sorted by strain; both must be strictly monotonic so that the
    temperature axis has one strain for each temperature."""
    rows = read_pairs(path, "eps, T in K")
    if len(rows) < 2:
        raise InputError(f"{path}: needs at least 2 rows of eps and T, found {len(rows)}")
    eps, temperature = np.array(sorted(rows)).T
    if np.any(np.diff(eps) <= 0):
        raise InputError(f"{path}: the strain column repeats a value")
    if not (np.all(np.diff(temperature) > 0) or np.all(np.diff(temperature) < 0)):
        raise InputError(f"{path}: the temperature is not strictly monotonic in the strain")
    return eps, temperature


def temperature_scale(eps, temperature):
    """Strain -> temperature and temperature -> strain by linear interpolation of the table."""
    by_temperature = np.argsort(temperature)
    return (lambda e: np.interp(e, eps, temperature),
            lambda t: np.interp(t, temperature[by_temperature], eps[by_temperature]))


@dataclasses.dataclass
class EnsembleCurves:
    """The curves of one ensemble: mean and standard error of each y on a common x grid."""
    label: str
    samples: int
    x: np.ndarray
    mean: dict
    error: dict
    unfinished: int = 0    # of the samples, how many were not finished (load_ensemble's option)
    defined: dict = dataclasses.field(default_factory=dict)    # y -> samples defining it per x

    def partly_defined(self, y):
        """Whether some samples leave y undefined somewhere (the mean is over fewer there)."""
        return y in self.defined and bool(np.any(self.defined[y] < self.samples))

    def legend(self):
        extra = f", {self.unfinished} unfinished" if self.unfinished else ""
        return f"{self.label} (n = {self.samples}{extra})"


def average_ensemble(tables, label, x, ys):
    results = {y: ensemble_average(tables, x, y) for y in ys}
    grid = results[ys[0]][0]
    return EnsembleCurves(label, len(tables), grid, {y: r[1] for y, r in results.items()},
                          {y: r[2] for y, r in results.items()},
                          len(getattr(tables, "unfinished", ())),
                          {y: samples_defining(tables, x, y) for y in ys})


def write_csv(path, ensembles, x, ys):
    """Long format: one row per ensemble and grid point, the mean and error of every y."""
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle)
        counted = [y for y in ys if any(e.partly_defined(y) for e in ensembles)]
        out.writerow(["ensemble", "samples", "unfinished", x]
                     + [f"{y}{part}" for y in ys for part in ("", "_stderr")]
                     + [f"{y}_samples" for y in counted])
        for ensemble in ensembles:
            for i, xv in enumerate(ensemble.x):
                row = [ensemble.label, ensemble.samples, ensemble.unfinished, f"{xv:.10g}"]
                for y in ys:
                    row += [f"{ensemble.mean[y][i]:.10g}", f"{ensemble.error[y][i]:.10g}"]
                row += [str(int(ensemble.defined[y][i])) for y in counted]
                out.writerow(row)
