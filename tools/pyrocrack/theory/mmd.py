"""`pyrocrack mmd`: the micro-mechanics-of-damage (MMD) analysis the paper compares with (section
"Analytical model"): Hashin's stress analysis of the cracked [0/90]s with elastic outer plies and
Nairn's energy release rates (tools/pyrocrack/theory/nairn.py) drive the segmentation crack density and
the delaminations of the 90° ply under its misfit (thermal) strain, with the paper's laminate data
(tools/pyrocrack/data/pyrolysis_laminate.json). docs/mmd.md. The figures:
pyrocrack.plot.mmd_figures; the command's options: pyrocrack.cli."""
import csv
import dataclasses
import importlib.resources
import json
import math
import pathlib
import sys

import numpy as np
from scipy.optimize import brentq

from .. import InputError
from ..io.text import read_pairs, read_text
from . import nairn

PARAMETER_FILE = "pyrolysis_laminate.json"
PROPERTY_NAMES = ("E_xUD", "E_zUD", "nu_xzUD", "G_yzUD", "G_xzUD", "nu_yzUD")
UNIT_FACTORS = {"GPa": 1.0e9, "1": 1.0}
MM = 1.0e-3
DEFAULT_THICKNESSES_MM = (0.1, 0.2, 0.3, 0.4, 0.5)
DEFAULT_TEMPERATURE_K = 773.0     # where the paper's misfit changes sign (section "constcomp")
LARGEST_PLAUSIBLE_STRAIN = 0.2    # a misfit beyond this is a table in percent, not elastic
# load steps of a history: the default resolves the curves; each step takes about 0.1 ms a
# laminate, so the most, 100000, takes about a minute for the paper's five thicknesses
# (--steps 10000000 ran for hours)
DEFAULT_STEPS, MIN_STEPS, MAX_STEPS = 2000, 10, 100000

# The bonded half length L = (a - d) / t1 of the cells runs down this grid as cracks and
# delaminations grow (one grid step 2.3e-4 of L); its first point stands for "no crack yet".
GRID = np.geomspace(1.0e4, 1.0e-3, 70001)
FIRST_CHUNK, LARGEST_CHUNK = 32, 8192   # grid points evaluated at once: most loads move a few


def default_parameter_path():
    return importlib.resources.files("pyrocrack") / "data" / PARAMETER_FILE


def load_parameters(path=None):
    """The laminate data (the shipped file of the paper's values unless a path is given)."""
    source = default_parameter_path() if path is None else pathlib.Path(path)
    try:
        params = json.loads(read_text(source))
    except FileNotFoundError:
        raise InputError(f"{source}: no such parameter file") from None
    except json.JSONDecodeError as error:
        raise InputError(f"{source}: not JSON ({error})") from None
    if not isinstance(params, dict) or not isinstance(params.get("properties", {}), dict):
        raise InputError(f"{source}: not a parameter file (a JSON object with \"properties\", "
                         "as pyrocrack/data/pyrolysis_laminate.json)")
    missing = [n for n in PROPERTY_NAMES if n not in params.get("properties", {})]
    missing += [k for k in ("G_mc_J_per_m2", "eps_c", "temperature_laws_valid_above_K")
                if k not in params]
    if missing:
        raise InputError(f"{source}: missing {', '.join(missing)}")
    return params


def property_value(name, entry, T):
    """A property at temperature T (K) in SI units, from its law in the parameter file."""
    if not isinstance(entry, dict):
        raise InputError(f"property {name}: not an object with a law ({entry!r})")
    law = entry.get("law")
    try:
        if law == "linear":
            value = float(entry["a"]) * T + float(entry["b"])
        elif law == "reciprocal":
            value = float(entry["a"]) / T + float(entry["b"])
        elif law == "constant":
            value = float(entry["value"])
        else:
            raise InputError(f"property {name}: unknown law {law!r} (linear, reciprocal, "
                             "constant)")
    except KeyError as missing:
        raise InputError(f"property {name}: its {law} law lacks {missing}") from None
    except (TypeError, ValueError):
        raise InputError(f"property {name}: its {law} law's values are not numbers") from None
    unit = entry.get("unit", "1")
    if unit not in UNIT_FACTORS:
        raise InputError(f"property {name}: unknown unit {unit!r} (GPa or 1)")
    return value * UNIT_FACTORS[unit]


def plies_at(params, T):
    """The plies of the [0/90]s at temperature T (K)."""
    floor = params["temperature_laws_valid_above_K"]
    if not T > floor:
        raise InputError(f"T = {T:g} K: the laminate's laws hold for T > {floor:g} K only")
    p = {n: property_value(n, params["properties"][n], T) for n in PROPERTY_NAMES}
    return nairn.unidirectional_plies(E_A=p["E_xUD"], E_T=p["E_zUD"], nu_A=p["nu_xzUD"],
                                      nu_T=p["nu_yzUD"], G_A=p["G_xzUD"], G_T=p["G_yzUD"])


def critical_strain(params, percent=None):
    """eps_c as a fraction: the file's value read in its declared unit (percent for the paper's
    1.0176, printed without a unit), or `percent` if given."""
    if percent is not None:
        if not percent > 0:
            raise InputError(f"--eps-c must be positive, not {percent}")
        return percent / 100.0
    entry = params["eps_c"]
    read_as = entry.get("read_as", "fraction")
    if read_as not in ("percent", "fraction"):
        raise InputError(f"eps_c: read_as must be percent or fraction, not {read_as!r}")
    return entry["value"] / 100.0 if read_as == "percent" else entry["value"]


@dataclasses.dataclass(frozen=True)
class OuterPlies:
    """The 0° plies' thickness t2: a fixed ratio lam = t2/t1, or a fixed t2 (mm) whatever the 90°
    ply's thickness t = 2 t1."""
    lam: float = None
    t2_mm: float = None

    def ratio(self, t_mm):
        return self.lam if self.lam is not None else self.t2_mm / (0.5 * t_mm)

    @property
    def label(self):
        if self.lam is not None:
            return rf"$\lambda = t_2/t_1$ = {self.lam:g}"
        return rf"0° plies $t_2$ = {self.t2_mm:g} mm"

    @property
    def name(self):
        return f"lambda={self.lam:g}" if self.lam is not None else f"t2={self.t2_mm:g}mm"


def read_strain_curve(path, percent=False):
    """The user's thermal strain table: temperature (K) and misfit strain (the 90° ply's free
    shrinkage along x relative to the 0° plies; positive puts the 90° ply in tension), two
    columns, comma or blank separated, an optional header; rows in order of heating."""
    try:
        rows = read_pairs(path, "T in K, strain")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    if len(rows) < 2:
        raise InputError(f"{path}: needs at least 2 rows of T and strain, found {len(rows)}")
    temperature, strain = np.array(rows).T
    if np.any(np.diff(temperature) <= 0):
        raise InputError(f"{path}: the temperature must rise from row to row (a heating)")
    if percent:
        strain = strain / 100.0
    elif np.abs(strain).max() > LARGEST_PLAUSIBLE_STRAIN:
        raise InputError(f"{path}: strains up to {np.abs(strain).max():g}: a table in percent? "
                         "(give --strain-percent)")
    if strain.max() <= 0:
        raise InputError(f"{path}: no positive misfit: the strain column is the 90° ply's "
                         "shrinkage relative to the 0° plies (negate a dilatometer shrinkage)")
    return temperature, strain


def strain_history(eps_c, eps_max, steps, temperature):
    """A load history at constant temperature: misfit from 0 to eps_max eps_c."""
    misfit = np.linspace(0.0, eps_max * eps_c, steps + 1)
    return np.full_like(misfit, temperature), misfit


def curve_history(temperature, strain, steps):
    """The table resampled on `steps` equal temperature intervals (linear between its rows)."""
    fine = np.linspace(temperature[0], temperature[-1], steps + 1)
    return fine, np.interp(fine, temperature, strain)


@dataclasses.dataclass
class Damage:
    """The cells' state as steps down GRID: `index` steps of the bonded half length L, of which
    `delaminating` were delaminations (which leave the crack spacing alone). The crack half
    spacing rho took the other steps, so rho = GRID[index - delaminating], exactly."""
    index: int = 0
    delaminating: int = 0
    cracked: bool = False

    @property
    def bonded(self):
        return float(GRID[self.index])

    @property
    def rho(self):
        return float(GRID[self.index - self.delaminating])


def grow(damage, sigma1, t1, coeffs, g_mc, g_dc):
    """Let cracks and delaminations grow at this load while either energy release rate reaches
    its toughness, one grid step of the bonded length at a time, the larger G/G_c acting: a new
    crack midway halves rho and the bonded length alike, a delamination shortens only the bonded
    length. Returns the numbers of cracking and delaminating steps."""
    cracking_steps = delaminating_steps = 0
    size = FIRST_CHUNK
    while damage.index < len(GRID) - 1:
        chunk = GRID[damage.index:min(damage.index + size, len(GRID) - 1)]
        size = min(2 * size, LARGEST_CHUNK)
        gm = nairn.microcrack_err(sigma1, t1, coeffs, chunk) / g_mc
        gd = nairn.delamination_err(sigma1, t1, coeffs, chunk) / g_dc
        if not damage.cracked:
            gd[0] = 0.0           # no crack tip to delaminate from yet
        active = np.maximum(gm, gd) >= 1.0
        steps = len(chunk) if active.all() else int(np.argmin(active))
        cracking = int(np.count_nonzero(gm[:steps] >= gd[:steps]))
        damage.index += steps
        damage.delaminating += steps - cracking
        damage.cracked = damage.cracked or steps > 0
        cracking_steps += cracking
        delaminating_steps += steps - cracking
        if steps < len(chunk):
            break
    return cracking_steps, delaminating_steps


@dataclasses.dataclass
class Curve:
    """One laminate's damage along a load history (arrays, one entry per load step), and its
    onsets (None where they did not happen)."""
    t_mm: float
    outer: OuterPlies
    temperature: np.ndarray
    misfit: np.ndarray
    nseg_t_over_l: np.ndarray        # t / (2a) = N_seg t / l
    segment_ratio: np.ndarray        # t / (2a - d1 - d2), the paper's analytic segment ratio
    delaminated: np.ndarray          # (d1 + d2) / (2a)
    gm: np.ndarray                   # G_m / G_mc in the state reached
    gd: np.ndarray                   # G_d / G_dc in the state reached
    first_crack: int = None          # load step index
    first_delamination: int = None

    @property
    def saturation(self):
        """N_seg t/l when delamination starts (None if it does not in this history)."""
        if self.first_delamination is None:
            return None
        return float(self.nseg_t_over_l[self.first_delamination])


def damage_curve(params, t_mm, outer, temperature, misfit, g_mc=None, g_dc=None,
                 progress=None):
    """Run the MMD analysis of the laminate of 90° ply thickness t_mm along the load history;
    progress(1), if given, after each load step."""
    if not t_mm > 0:
        raise InputError(f"ply thickness must be positive, not {t_mm} mm")
    g_mc = params["G_mc_J_per_m2"] if g_mc is None else g_mc
    g_dc = g_mc if g_dc is None else g_dc
    t1 = 0.5 * t_mm * MM
    lam = outer.ratio(t_mm)
    damage = Damage()
    columns = {k: [] for k in ("nseg", "segment", "delaminated", "gm", "gd")}
    first_crack = first_delamination = None
    for step, (T, eps) in enumerate(zip(temperature, misfit)):
        plies = plies_at(params, T)
        coeffs = nairn.coefficients(plies, lam)
        sigma1, _ = nairn.uncracked_stresses(plies, lam, eps)
        cracking, delaminating = grow(damage, sigma1, t1, coeffs, g_mc, g_dc)
        if cracking and first_crack is None:
            first_crack = step
        if delaminating and first_delamination is None:
            first_delamination = step
        L = damage.bonded
        columns["nseg"].append(1.0 / damage.rho if damage.cracked else 0.0)
        columns["segment"].append(1.0 / L if damage.cracked else 0.0)
        columns["delaminated"].append(1.0 - L / damage.rho)
        columns["gm"].append(float(nairn.microcrack_err(sigma1, t1, coeffs, L)) / g_mc)
        columns["gd"].append(float(nairn.delamination_err(sigma1, t1, coeffs, L)) / g_dc
                             if damage.cracked else 0.0)
        if progress is not None:
            progress(1)
    arrays = {k: np.array(v) for k, v in columns.items()}
    return Curve(t_mm, outer, np.asarray(temperature), np.asarray(misfit), arrays["nseg"],
                 arrays["segment"], arrays["delaminated"], arrays["gm"], arrays["gd"],
                 first_crack, first_delamination)


def damage_curves(params, laminates, temperature, misfit, g_mc=None, progress_file=None):
    """damage_curve of each (t_mm, OuterPlies) of `laminates` along one load history, with a
    progress bar over all their load steps (the longest, 100000 steps for the paper's five
    thicknesses, takes about a minute) on progress_file (default stderr) when that is a
    terminal."""
    from tqdm import tqdm

    curves = []
    with tqdm(total=len(laminates) * len(misfit), desc="mmd", unit="step", leave=False,
              disable=None, file=progress_file or sys.stderr, dynamic_ncols=True) as bar:
        for t_mm, outer in laminates:
            bar.set_postfix_str(f"t = {t_mm:g} mm, {outer.name}")
            curves.append(damage_curve(params, t_mm, outer, temperature, misfit, g_mc,
                                       progress=bar.update))
    return curves


def initiation_misfit(plies, lam, t1, g_mc):
    """The misfit at which the first crack forms (isolated crack: G_m = G_mc), constant
    properties."""
    coeffs = nairn.coefficients(plies, lam)
    sigma1 = math.sqrt(g_mc / (t1 * coeffs.C22 * nairn.chi_isolated(coeffs.p, coeffs.q)))
    return sigma1 * coeffs.C00          # sigma1 = misfit / C00 without an applied load


def saturation_bonded_length(coeffs, g_mc, g_dc):
    """The crack half spacing rho (in t1) at which delamination takes over from cracking:
    G_m / G_mc = G_d / G_dc, i.e. Y(rho) / G_mc = (q - chi'(rho)) / (2 G_dc), independent of
    the load and of t1; infinity if delamination wins at once."""
    p, q = coeffs.p, coeffs.q

    def balance(L):
        return nairn.new_crack_factor(L, p, q) / g_mc - (q - nairn.chi_slope(L, p, q)) / (2 * g_dc)

    values = balance(GRID)
    if values[0] <= 0:
        return math.inf
    below = np.nonzero(values <= 0)[0]
    if len(below) == 0:
        return 0.0
    i = below[0]
    return brentq(balance, GRID[i], GRID[i - 1], xtol=1e-12, rtol=1e-12)


def saturation_misfit(plies, lam, t1, g_mc, g_dc):
    """The misfit at which delamination starts (constant properties): G_m(rho_sat) = G_mc."""
    coeffs = nairn.coefficients(plies, lam)
    rho = saturation_bonded_length(coeffs, g_mc, g_dc)
    if rho == math.inf:
        return initiation_misfit(plies, lam, t1, g_mc)
    sigma1 = math.sqrt(g_mc / (t1 * coeffs.C22 * float(nairn.new_crack_factor(rho, coeffs.p,
                                                                                coeffs.q))))
    return sigma1 * coeffs.C00


def write_csv(path, curves, eps_c):
    """Long format, one row per laminate and load step: what the comparison figure needs."""
    with open(path, "w", newline="") as handle:
        out = csv.writer(handle)
        out.writerow(["outer_plies", "t_mm", "T_K", "misfit", "eps/eps_c", "Nseg_t/l",
                      "segment_ratio", "delaminated", "G_m/G_mc", "G_d/G_dc"])
        for c in curves:
            for i in range(len(c.misfit)):
                out.writerow([c.outer.name, f"{c.t_mm:g}", f"{c.temperature[i]:.6g}",
                              f"{c.misfit[i]:.8g}", f"{c.misfit[i] / eps_c:.8g}",
                              f"{c.nseg_t_over_l[i]:.8g}", f"{c.segment_ratio[i]:.8g}",
                              f"{c.delaminated[i]:.8g}", f"{c.gm[i]:.6g}", f"{c.gd[i]:.6g}"])


def onset_text(curve, step, eps_c, with_temperature):
    if step is None:
        return "-"
    text = f"{curve.misfit[step] / eps_c:.3f}"
    return text + f" ({curve.temperature[step]:.0f} K)" if with_temperature else text


def summary_lines(curves, eps_c, with_temperature):
    head = "eps/eps_c (T)" if with_temperature else "eps/eps_c"
    yield (f"{'outer plies':<16} {'t (mm)':>7}  {'first crack ' + head:>26}  "
           f"{'delamination ' + head:>27}  {'saturation Nseg t/l':>20}  {'at the end':>10}")
    for c in curves:
        sat = "-" if c.saturation is None else f"{c.saturation:.4f}"
        yield (f"{c.outer.name:<16} {c.t_mm:>7g}  "
               f"{onset_text(c, c.first_crack, eps_c, with_temperature):>26}  "
               f"{onset_text(c, c.first_delamination, eps_c, with_temperature):>27}  "
               f"{sat:>20}  {c.nseg_t_over_l[-1]:>10.4f}")


def outer_choices(lambdas, t2s):
    choices = [OuterPlies(lam=v) for v in lambdas or ()] + [OuterPlies(t2_mm=v) for v in t2s or ()]
    for choice in choices:
        value = choice.lam if choice.lam is not None else choice.t2_mm
        if not value > 0:
            raise InputError(f"--lambda and --outer-thickness must be positive, not {value}")
    return choices or [OuterPlies(lam=1.0)]
