"""Independent reference for compute crack/cluster (docs/compute_crack_cluster.rst).

Whole-lattice, serial and deliberately plain: triangles from Python sets of bond partners, cracks
as connected components (scipy.sparse.csgraph) of the dual graph whose nodes are the broken matrix
springs and whose edges join two of them that are sides of one triangle. Reads LAMMPS data files
and the compute's dump local / dump custom output so that tests compare every output.
"""
import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from pyrocrack.analysis import ply_load
from pyrocrack.analysis.quasistatic import Spring, box_lines
from pyrocrack.io import datafile, dump

# names of the global vector entries, in the order of compute crack/cluster and of compute
# ply/load (thickness and length are in both)
CRACKS = ["nbonds", "nbroken", "fraction", "ncracks", "nopen", "nseg_cluster",
          "seg_density_cluster", "largest", "area", "area0", "area_closed", "area_open",
          "porosity", "porosity_closed", "porosity_open", "spacing_cluster", "thickness",
          "length", "pieces", "segments"]
LOAD = ["load", "nseg_relief", "seg_density_relief", "spacing", "relieved", "delam_top",
        "delam_top_length", "delam_bottom", "delam_bottom_length", "ndelam", "delaminated",
        "stress", "thickness", "length"]
ARRAY = ["x", "load", "carried", "strain", "crack", "incline"]
LOCAL = ["atom1", "atom2", "crack", "segmentation", "open", "area", "xmid", "ymid"]
SIDES = ("top", "bottom", "left", "right")


def read_data(path):
    """Atoms {id: (type, x, y)}, bonds [(type, a, b)] and the x box bounds of a data file (atom
    style bond)."""
    data = datafile.DataFile(path)
    atoms = {int(w[0]): (int(w[2]), float(w[3]), float(w[4])) for _, w in data.section("Atoms")}
    bonds = [(int(w[1]), int(w[2]), int(w[3])) for _, w in data.sections.get("Bonds", [])]
    return atoms, bonds, data.bounds("x")


def read_dump_local(path):
    """Rows of the last snapshot of a dump local of c_ID[*], sorted by their two atom IDs."""
    _, _, data = dump.snapshot_at(path)
    return sorted(data.tolist(), key=lambda r: (r[0], r[1]))


def read_dump_atoms(path):
    """{id: value} from the last snapshot of a dump custom with columns id and one value."""
    _, columns, data = dump.snapshot_at(path)
    if len(columns) != 2 or columns[0] != "id":
        raise ValueError(f"{path}: expected the columns id and one value, not {' '.join(columns)}")
    return {int(atom): float(value) for atom, value in data}


def analyse(atoms, bonds, *, ply, sides, matrix, interface, broken_of, rest_length,
            outside=None, periodic=None, thickness=None, length=None, join="triangle",
            span="inside", laws=None, eps=0.0, bin=None, relaxed=0.5,
            share=0.5, cut=0.5, box=None, incline=60.0, delamination=0.5, stretch=0.0,
            through=True):
    """All outputs of compute crack/cluster and compute ply/load for one configuration.

    atoms {id: (type, x, y)}; bonds [(type, a, b)]; ply: the compute group's atom IDs; sides
    {side: set of IDs} for top, bottom (and left, right unless periodic); matrix, interface: spring
    types; broken_of {spring type: broken type}; rest_length {spring type: l0}; outside: sides whose
    cracks are open (default every side given); periodic: (xlo, xhi) of the box if x is periodic.
    join, span: the compute's keywords (rhombus: two crack tips one intact spring apart are one
    crack; reach: springs with an atom in the top or bottom row are left out, reaching them spans).
    laws {type: quasistatic.Spring or Contact} and the matrix strain eps give the profile along
    x (tools/pyrocrack/analysis/ply_load.py) with bins about `bin` wide (default the largest r0 of the
    spring types) over the box's x bounds `box` (xlo, xhi; `periodic` when x is periodic), and
    from it the segmentation by relief (relaxed, share, cut, through; inclined cuts up to
    `incline` degrees from the vertical) and the delaminations beside its cracks (at least `delamination`
    ply thicknesses long); `stretch` is the bars' x-strain (the compute's keyword). Without laws
    the profile's outputs are NaN.
    Returns {"vector": {name: value} (the names of CRACKS and LOAD), "local": rows sorted by atom
    IDs, "peratom": {id: crack}, "array": rows of the profile, as ARRAY}.
    """
    outside = set(sides) if outside is None else set(outside)
    xlo, periodic_length = (periodic[0], periodic[1] - periodic[0]) if periodic else (0.0, None)
    maxtag = max(atoms)
    spring_of = {b: s for s, b in broken_of.items()}
    matrix_broken = {broken_of[s] for s in matrix}
    interface_broken = {broken_of[s] for s in interface}

    def key(a, b):
        a, b = min(a, b), max(a, b)
        return (a - 1) * maxtag + b

    def delta(a, b):
        """Separation from the smaller ID to the larger one, minimum image in x."""
        a, b = min(a, b), max(a, b)
        dx = atoms[b][1] - atoms[a][1]
        if periodic_length:
            dx -= periodic_length * round(dx / periodic_length)
        return dx, atoms[b][2] - atoms[a][2]

    partners = {a: set() for a in atoms}
    for _, a, b in bonds:
        partners[a].add(b)
        partners[b].add(a)

    boundary = sides["top"] | sides["bottom"] if span == "reach" else set()
    cracks = [(a, b, t) for t, a, b in bonds
              if t in matrix_broken and a in ply and b in ply
              and a not in boundary and b not in boundary]
    index = {key(a, b): n for n, (a, b, _) in enumerate(cracks)}
    rows, cols = [], []
    for n, (a, b, _) in enumerate(cracks):
        for k in partners[a] & partners[b]:
            for other in (key(a, k), key(b, k)):
                if other in index:
                    rows.append(n)
                    cols.append(index[other])
            if join == "rhombus" and key(a, k) not in index and key(b, k) not in index:
                # a crack tip: look across each intact side for the tip of another crack
                for p, q, apex in ((a, k, b), (b, k, a)):
                    for far in partners[p] & partners[q] - {apex}:
                        broken = [e for e in (key(p, far), key(q, far)) if e in index]
                        if len(broken) == 1:
                            rows.append(n)
                            cols.append(index[broken[0]])
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(cracks), len(cracks)))
    ncomp, label = connected_components(graph, directed=False)

    comp_key = [min(key(a, b) for (a, b, _), lab in zip(cracks, label) if lab == c)
                for c in range(ncomp)]
    comp_size = np.bincount(label, minlength=ncomp) if len(cracks) else np.zeros(0)
    comp_sides = [set() for _ in range(ncomp)]
    comp_area = np.zeros(ncomp)
    comp_x = np.zeros(ncomp)
    spring_values = []
    for (a, b, t), lab in zip(cracks, label):
        a, b = min(a, b), max(a, b)
        dx, dy = delta(a, b)
        l0 = rest_length[spring_of[t]]
        area = (dx * dx + dy * dy - l0 * l0) / (2.0 * math.sqrt(3.0))
        xmid, ymid = atoms[a][1] + 0.5 * dx, atoms[a][2] + 0.5 * dy
        if periodic_length:
            xmid = xlo + (xmid - xlo) % periodic_length
        comp_area[lab] += area
        comp_x[lab] += xmid
        comp_sides[lab] |= {s for s, members in sides.items() if a in members and b in members}
        if span == "reach":
            comp_sides[lab] |= {s for s in ("top", "bottom")
                                for k in partners[a] & partners[b] if k in sides[s]}
        spring_values.append((area, xmid, ymid))

    def is_seg(c):
        return "top" in comp_sides[c] and "bottom" in comp_sides[c]

    def is_open(c):
        return bool(comp_sides[c] & outside)

    seg = [c for c in range(ncomp) if is_seg(c)]
    closed = [c for c in range(ncomp) if not is_open(c)]
    mean = {s: np.mean([atoms[i][2 if s in ("top", "bottom") else 1] for i in m])
            for s, m in sides.items()}
    measured_t = mean["top"] - mean["bottom"]
    width = periodic_length if periodic_length else mean["right"] - mean["left"]
    t = thickness or measured_t
    l = length or width
    per_row = 0.5 * (len(sides["top"]) + len(sides["bottom"]))
    if periodic_length:
        nrows, spacings = len(ply) / per_row, per_row
    else:
        nrows, spacings = 0.5 * (len(sides["left"]) + len(sides["right"])), per_row - 1
    matrix_springs = [(t_, a, b) for t_, a, b in bonds
                      if (t_ in matrix or t_ in matrix_broken) and a in ply and b in ply]
    mean_l0sq = np.mean([rest_length[spring_of.get(t_, t_)] ** 2 for t_, _, _ in matrix_springs])
    area = measured_t * width
    area0 = spacings * (nrows - 1) * math.sqrt(3.0) / 2.0 * mean_l0sq
    area_closed = float(sum(comp_area[c] for c in closed))
    area_open = area - area0 - area_closed

    def interface_broken_count(side):
        return sum(1 for t_, a, b in bonds
                   if t_ in interface_broken and (a in sides[side] or b in sides[side]))

    seg_x = sorted(comp_x[c] / comp_size[c] for c in seg)
    if laws is None:
        array, relief_x, relieved, delaminated = [], [], math.nan, {"top": [], "bottom": []}
    else:
        array, relief_x, relieved, geometry = ply_profile(
            atoms, bonds, ply, matrix, matrix_broken, laws, eps, bin, relaxed, share, cut,
            periodic, box, incline, sides, stretch, through)
        delaminated = {side: interface_delaminations(atoms, bonds, sides, side, interface,
                                                     interface_broken, geometry, delamination * t)
                       for side in ("top", "bottom")}
    delam_length = {side: sum(d[2] for d in runs) for side, runs in delaminated.items()}

    def spacing(xs):
        """Undefined (NaN) without two cracks (one if periodic), as the computes have it."""
        if periodic_length:
            return l / len(xs) if xs else math.nan
        return (xs[-1] - xs[0]) / (len(xs) - 1) if len(xs) > 1 else math.nan

    vector = {
        "nbonds": len(matrix_springs), "nbroken": len(cracks),
        "fraction": len(cracks) / len(matrix_springs) if matrix_springs else 0.0,
        "ncracks": ncomp, "nopen": ncomp - len(closed), "nseg_cluster": len(seg),
        "seg_density_cluster": len(seg) * t / l,
        "largest": int(comp_size.max()) if ncomp else 0,
        "area": area, "area0": area0, "area_closed": area_closed, "area_open": area_open,
        "porosity": (area - area0) / area, "porosity_closed": area_closed / area,
        "porosity_open": area_open / area, "spacing_cluster": spacing(seg_x) / t,
        "delam_top": interface_broken_count("top"), "delam_top_length": delam_length["top"],
        "delam_bottom": interface_broken_count("bottom"),
        "delam_bottom_length": delam_length["bottom"],
        "spacing": spacing(relief_x) / t if array else math.nan,
        "thickness": t, "length": l,
    }
    vector["pieces"], vector["segments"] = network_pieces(ply, bonds, matrix, sides)
    carried = sum(row[2] for row in array)
    undamaged = sum(row[6] for row in array)
    in_ply = [row for row in array if not math.isnan(row[3])]
    vector["load"] = carried / undamaged if undamaged > 0 else (1.0 if array else math.nan)
    vector["nseg_relief"] = len(relief_x) if array else math.nan
    vector["seg_density_relief"] = vector["nseg_relief"] * t / l
    vector["relieved"] = relieved / len(in_ply) if in_ply else math.nan
    vector["ndelam"] = len(delaminated["top"]) + len(delaminated["bottom"])
    vector["delaminated"] = (delam_length["top"] + delam_length["bottom"]) / (2.0 * l)
    # the load's integral over the ply (bins of equal width) over its length and the height
    # its rows take (rows times their mean spacing)
    row_height = measured_t / (nrows - 1) if nrows > 1 else 0.0
    bin_width = array[1][0] - array[0][0] if len(array) > 1 else 0.0
    height = width * nrows * row_height
    vector["stress"] = carried * bin_width / height if height > 0 else 0.0
    array = [row[:6] for row in array]
    local = []
    peratom = {i: 0 for i in atoms}
    for (a, b, _), lab, (area_ij, xmid, ymid) in zip(cracks, label, spring_values):
        cid = comp_key[lab]
        local.append([min(a, b), max(a, b), cid, float(is_seg(lab)), float(is_open(lab)),
                      area_ij, xmid, ymid])
        for i in (a, b):
            peratom[i] = cid if peratom[i] == 0 else min(peratom[i], cid)
    local.sort(key=lambda r: (r[0], r[1]))
    return {"vector": vector, "local": local, "peratom": peratom, "array": array}


def ply_profile(atoms, bonds, ply, matrix, matrix_broken, laws, eps, width, relaxed, share, cut,
                periodic, box, incline=60.0, sides=None, stretch=0.0, through=True):
    """Rows (x, load fraction, load, strain over free shrinkage, crack number, incline, undamaged
    load) of the compute's bins, the positions of the cracks by relief, how many bins are
    relieved, and the geometry of the bins, rows and cracks (for the delaminations)."""
    ids = sorted(atoms)
    positions = np.full((max(ids) + 1, 2), np.nan)
    for i in ids:
        positions[i] = atoms[i][1:]
    springs = [(t, a, b) for t, a, b in bonds
               if (t in matrix or t in matrix_broken) and a in ply and b in ply]
    pairs = np.array([(a, b) for _, a, b in springs], dtype=int).reshape(-1, 2)
    types = np.array([t for t, _, _ in springs], dtype=int)
    spacing = max(law.r0 for law in laws.values() if hasattr(law, "rcore"))
    width = width or spacing
    lo, hi = periodic or box
    period = (lo, hi - lo) if periodic else None
    count = max(1, math.floor((hi - lo) / width + 0.5))
    edges = lo + (hi - lo) / count * np.arange(count + 1)
    width = edges[1] - edges[0]
    carried, undamaged = ply_load.profile(positions, pairs, types, laws, eps, matrix,
                                          matrix_broken, edges, period, stretch)
    rows = (0.0, 1.0, 1)
    if incline > 0:
        # the compute's rows: one atom per row in the left column (or the ply's atoms over a
        # boundary row's if periodic), from the bottom row's mean height to the top row's
        if "left" in sides:
            nrows = len(sides["left"])
        else:
            nrows = round(len(ply) / (0.5 * (len(sides["top"]) + len(sides["bottom"]))))
        mean = {s: np.mean([atoms[i][2] for i in sides[s]]) for s in ("top", "bottom")}
        if nrows > 1:
            rows = ply_load.rows_between(mean["bottom"], mean["top"], nrows)
    row_strain, row_shrinkage, row_cover = ply_load.row_sums(
        positions, pairs, types, laws, eps, matrix, matrix_broken, lo, width, count, rows, period,
        stretch)
    covered = row_cover.sum(axis=0)
    shrinkage = row_shrinkage.sum(axis=0)
    strain = np.divide(row_strain.sum(axis=0), shrinkage, out=np.zeros(count),
                       where=shrinkage > 0)
    strain = np.where(covered > 0, strain, np.nan)
    load = np.where(np.isnan(strain), np.nan,
                    np.divide(carried, undamaged, out=np.ones_like(carried), where=undamaged > 0))
    in_rows = np.flatnonzero(row_cover.sum(axis=1) > 0)
    flag, slope, crack_x = np.zeros(count), np.zeros(count), []
    geometry = {"cracks": [], "first": 0, "last": -1, "lo": lo, "width": width, "count": count,
                "periodic": bool(periodic)}
    if len(in_rows):
        first, last = int(in_rows[0]), int(in_rows[-1])
        shifts = ply_load.max_shift(math.radians(incline), first, last, rows[1], width)
        cracks = ply_load.inclined_relief_cracks(row_strain, row_shrinkage, np.nan_to_num(load),
                                                 lo, width, first, last, shifts, relaxed, share,
                                                 cut, periodic=bool(periodic),
                                                 through=through)
        geometry.update(cracks=cracks, first=first, last=last)
        height = (last - first) * rows[1]
        for number, (a, b, x, shift) in enumerate(cracks, start=1):
            bins = np.arange(a, b + 1) if a <= b else np.r_[a:count, 0:b + 1]
            flag[bins] = number
            slope[bins] = shift * width / height if height > 0 else 0.0
            crack_x.append(x)
    centres = 0.5 * (edges[1:] + edges[:-1])
    relieved = int(np.sum(strain[~np.isnan(strain)] <= -relaxed))
    rows = [list(row) for row in zip(centres, load, carried, strain, flag, slope, undamaged)]
    return rows, crack_x, relieved, geometry


def interface_delaminations(atoms, bonds, sides, side, interface, interface_broken, geometry,
                            min_length):
    """The delaminations (first bin, last bin, length) of the top or bottom interface: its
    springs binned by the x of their ply atom, the debonded runs beside a crack by relief."""
    g = geometry
    if g["last"] < g["first"]:
        return []
    intact, broken = np.zeros(g["count"], dtype=int), np.zeros(g["count"], dtype=int)
    for t, a, b in bonds:
        if t not in interface and t not in interface_broken:
            continue
        atom = a if a in sides[side] else b if b in sides[side] else None
        if atom is None:
            continue
        k = math.floor((atoms[atom][1] - g["lo"]) / g["width"])
        k = k % g["count"] if g["periodic"] else min(g["count"] - 1, max(0, k))
        (broken if t in interface_broken else intact)[k] += 1
    runs = ply_load.debonds(intact, broken, g["width"], g["periodic"])
    row = g["last"] if side == "top" else g["first"]
    return ply_load.delaminations(runs, g["cracks"], row, g["first"], g["last"], min_length,
                                  g["lo"], g["width"], g["count"], g["periodic"])


def network_pieces(ply, bonds, matrix, sides):
    """Pieces of the intact matrix network of the ply's fibres, and how many of them hold fibres
    of both the top and the bottom row."""
    fibres = sorted(ply)
    index = {a: n for n, a in enumerate(fibres)}
    rows, cols = [], []
    for t, a, b in bonds:
        if t in matrix and a in index and b in index:
            rows.append(index[a])
            cols.append(index[b])
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(fibres), len(fibres)))
    npieces, label = connected_components(graph, directed=False)
    top = {label[index[a]] for a in sides["top"] if a in index}
    bottom = {label[index[a]] for a in sides["bottom"] if a in index}
    return npieces, len(top & bottom)


def sides_of(lattice):
    """The ply's boundary rows and columns as the deck's groups: the ply fibres an interface
    spring joins to the top, bottom, left or right bar."""
    scene = lattice.scene
    sides = {name: set() for name in ("top", "bottom", "left", "right")}
    kinds = scene.atom_types
    bar_side = {kinds.top: "top", kinds.bottom: "bottom", kinds.left: "left",
                kinds.right: "right"}
    for a, b in scene.pairs:
        for fibre, other in ((a, b), (b, a)):
            if scene.kinds[fibre] == kinds.ply and scene.kinds[other] in bar_side:
                sides[bar_side[scene.kinds[other]]].add(int(scene.ids[fibre]))
    return sides


def analyse_state(solver, span="reach", join="rhombus"):
    """analyse() of a quasi-static solver's state (pyrocrack.analysis.quasistatic.QuasiStatic) with the deck's compute cracks (span reach
    join rhombus by default): {"vector": ..., "peratom": ...}."""
    lattice = solver.lattice
    scene = lattice.scene
    xy = lattice.positions(solver.q)
    atoms = {int(i): (int(t), float(x), float(y))
             for i, t, (x, y) in zip(scene.ids, scene.kinds, xy)}
    types = lattice.bond_types(solver.intact)
    bonds = [(int(t), int(scene.ids[a]), int(scene.ids[b]))
             for t, (a, b) in zip(types, scene.pairs)]
    ply = {int(i) for i, t in zip(scene.ids, scene.kinds) if t == scene.atom_types.ply}
    springs = scene.bond_types
    rest = {t: law.rest_length(solver.eps) for t, law in scene.laws.items()
            if isinstance(law, Spring)}
    box = [float(v) for v in box_lines(scene)[1].split()[:2]]
    return analyse(atoms, bonds, ply=ply, sides=sides_of(lattice),
                   matrix=set(springs.matrix_intact),
                   interface=set(springs.interface_intact),
                   broken_of=dict(springs.matrix + springs.interface),
                   rest_length=rest, join=join, span=span, laws=scene.laws,
                   eps=solver.eps, box=box)
