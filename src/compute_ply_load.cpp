/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the PYROCRACK developers; the model is that of
   F. K. Wittel et al., Comput. Mater. Sci. 28 (2003) 1-15
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PYROCRACK: discrete-element transverse cracking during pyrolysis.
   compute ply/load (docs/compute_ply_load.rst)

   The ply's load and strain profile along x is summed in integers
   (pyrocrack::load::ExactSums) by one all-reduce, so that the segmentation
   count taken from it is the same at any number of ranks. Each rank deposits
   the springs its atoms store; no ghost needs its bonds.
------------------------------------------------------------------------- */

#include "compute_ply_load.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "math_const.h"
#include "memory.h"
#include "update.h"
#include "variable.h"

#include "pyrocrack_bond_styles.h"
#include "pyrocrack_crack_graph.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
namespace crack = pyrocrack::crack;

namespace {

// the largest lattice spacing of the bond style's spring types (0 without such a style)
double largest_spacing(const pyrocrack::SpringLattice *springs, int ntypes)
{
  double spacing = 0.0;
  for (int t = 1; springs && t <= ntypes; ++t)
    if (springs->is_spring(t)) spacing = std::max(spacing, springs->lattice_spacing(t));
  return spacing;
}

// global vector, in the order documented in docs/compute_ply_load.rst
enum {
  V_LOAD,
  V_NSEG,
  V_SEG_DENSITY,
  V_SPACING,
  V_RELIEVED,
  V_DELAM_TOP,
  V_DELAM_TOP_LENGTH,
  V_DELAM_BOTTOM,
  V_DELAM_BOTTOM_LENGTH,
  V_NDELAM,
  V_DELAMINATED,
  V_STRESS,
  V_THICKNESS,
  V_LENGTH,
  NVECTOR
};

// global array: one row per bin of the profile along x
enum { A_X, A_LOAD, A_CARRIED, A_STRAIN, A_CRACK, A_INCLINE, NARRAY_COLS };

// per bin, summed exactly: load carried and undamaged load (over the force scale); per row and
// bin the span strain and free shrinkage of its horizontal springs and how much of the bin they
// cover
enum { P_CARRIED, P_UNDAMAGED, PROFILE_SUMS };
enum { R_STRAIN, R_SHRINKAGE, R_COVERED, ROW_SUMS };
// then per bin the interface springs by the bin of their ply atom: intact and broken, on the top
// and the bottom interface
enum { I_TOP_INTACT, I_TOP_BROKEN, I_BOTTOM_INTACT, I_BOTTOM_BROKEN, INTERFACE_SUMS };
// resolution of the profile sums: 2^-40 of a bond's force scale, of a unit strain
constexpr double PROFILE_QUANTUM = 0x1.0p-40;

// global sums, one MPI_Allreduce: the sides' tallies (ComputePly) first
enum {
  S_SIDES,
  S_IFACE_TOP_BROKEN = S_SIDES + ComputePly::NSIDE_SUMS,
  S_IFACE_BOTTOM_BROKEN,
  NSUMS
};

}    // namespace

/* ---------------------------------------------------------------------- */

ComputePlyLoad::ComputePlyLoad(LAMMPS *lmp, int narg, char **arg) :
    ComputePly(lmp, narg, arg), bin_wanted(0.0), bins_unknown(false), incline(MY_PI / 3.0),
    delamination_length(0.5), stretch_var(-1), row_count(1), analysed_step(-1),
    profile_rows(nullptr)
{
  const auto fraction = [this](int &iarg, int narg, char **arg) {
    const double value = fraction_of(iarg, narg, arg);
    (strcmp(arg[iarg], "relaxed") == 0     ? relief.relaxed
         : strcmp(arg[iarg], "share") == 0 ? relief.share
                                           : relief.cut) = value;
    iarg += 2;
  };
  keywords.push_back({"bin", [this](int &iarg, int narg, char **arg) {
                        parse_bin(iarg, narg, arg);
                      }});
  keywords.push_back({"relaxed", fraction});
  keywords.push_back({"share", fraction});
  keywords.push_back({"cut", fraction});
  keywords.push_back({"through", [this](int &iarg, int narg, char **arg) {
                        relief.through =
                            utils::logical(FLERR, value_of(iarg, narg, arg), false, this->lmp) == 1;
                        iarg += 2;
                      }});
  keywords.push_back({"incline", [this](int &iarg, int narg, char **arg) {
                        parse_incline(iarg, narg, arg);
                      }});
  keywords.push_back({"delamination", [this](int &iarg, int narg, char **arg) {
                        parse_delamination(iarg, narg, arg);
                      }});
  keywords.push_back({"stretch", [this](int &iarg, int narg, char **arg) {
                        parse_stretch(iarg, narg, arg);
                      }});
  parse_keywords(narg, arg);

  vector_flag = 1;
  size_vector = NVECTOR;
  extvector = 0;
  memory->create(vector, NVECTOR, "ply/load:vector");
  std::fill(vector, vector + NVECTOR, 0.0);

  // the profile's bins are fixed here: fix ave/time sizes its output when it is defined
  choose_bins();
  array_flag = 1;
  size_array_rows = bins.count;
  size_array_cols = NARRAY_COLS;
  extarray = 0;
  memory->create(profile_rows, bins.count, NARRAY_COLS, "ply/load:profile_rows");
  for (int b = 0; b < bins.count; ++b) {
    std::fill(profile_rows[b], profile_rows[b] + NARRAY_COLS, 0.0);
    profile_rows[b][A_X] = bins.centre(b);
  }
}

ComputePlyLoad::~ComputePlyLoad()
{
  memory->destroy(vector);
  memory->destroy(profile_rows);
}

void ComputePlyLoad::parse_bin(int &iarg, int narg, char **arg)
{
  bin_wanted = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (bin_wanted <= 0.0) error->all(FLERR, iarg + 1, "Compute ply/load: bin must be > 0");
  const double box = domain->boxhi[0] - domain->boxlo[0];
  if (bin_wanted > box)
    error->all(FLERR, iarg + 1,
               "Compute ply/load: bin {} is wider than the box along x ({}): the profile needs "
               "two bins or more",
               bin_wanted, box);
  iarg += 2;
}

void ComputePlyLoad::parse_incline(int &iarg, int narg, char **arg)
{
  const double degrees = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (degrees < 0.0 || degrees > 60.0)
    error->all(FLERR, iarg + 1,
               "Compute ply/load: incline must be in [0, 60] degrees from the vertical, not {}",
               degrees);
  incline = degrees * MY_PI / 180.0;
  iarg += 2;
}

void ComputePlyLoad::parse_delamination(int &iarg, int narg, char **arg)
{
  delamination_length = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (delamination_length < 0.0)
    error->all(FLERR, iarg + 1,
               "Compute ply/load: delamination (a length in ply thicknesses) must be >= 0, not {}",
               delamination_length);
  iarg += 2;
}

void ComputePlyLoad::parse_stretch(int &iarg, int narg, char **arg)
{
  const char *name = value_of(iarg, narg, arg);
  if (strncmp(name, "v_", 2) != 0 || name[2] == '\0')
    error->all(FLERR, iarg + 1,
               "Compute ply/load: stretch needs an equal-style variable (v_name), not {}", name);
  stretch_name = name + 2;
  iarg += 2;
}

/* ----------------------------------------------------------------------
   bins of about the wanted width (default: the lattice spacing of the bond style, the
   resolution of the lattice) over the box along x: the same bins for a compute defined on the
   undamaged scene and for one defined after read_restart of a damaged one
------------------------------------------------------------------------- */

void ComputePlyLoad::choose_bins()
{
  double wanted = bin_wanted;
  if (wanted == 0.0) {
    wanted = largest_spacing(pyrocrack::spring_lattice_of(force), atom->nbondtypes);
    // without it init() stops: with the bond style's message, or this one
    bins_unknown = wanted <= 0.0;
    if (bins_unknown) wanted = 1.0;
  }
  bins = pyrocrack::load::Bins::over(domain->boxlo[0], domain->boxhi[0], wanted,
                                     domain->xperiodic != 0);
}

/* ----------------------------------------------------------------------
   how many rows the ply has, for the inclined cuts: one atom per row in the left group (the
   lattice of the porosity's A0), or the group's atoms over those of a boundary row if x is
   periodic; one band when incline is 0 (the vertical cuts alone)
------------------------------------------------------------------------- */

void ComputePlyLoad::count_rows()
{
  row_count = 1;
  if (incline == 0.0) return;
  if (!side_group[LEFT].empty()) {
    row_count = (int) group->count(group->find(side_group[LEFT]));
  } else {
    const double per_row = 0.5 *
        (group->count(group->find(side_group[TOP])) +
         group->count(group->find(side_group[BOTTOM])));
    row_count = per_row > 0.0 ? (int) std::lround(group->count(igroup) / per_row) : 1;
  }
  row_count = std::max(1, row_count);
}

/* ----------------------------------------------------------------------
   the rows as the ply is now, from the mean heights of its bottom and top rows
------------------------------------------------------------------------- */

void ComputePlyLoad::place_rows()
{
  rows = pyrocrack::load::Rows();
  if (row_count <= 1) return;
  double sums[4] = {0.0, 0.0, 0.0, 0.0}, total[4];
  for (int i = 0; i < atom->nlocal; ++i) {
    if (atom->mask[i] & side_bit[BOTTOM]) {
      sums[0] += atom->x[i][1];
      sums[1] += 1.0;
    }
    if (atom->mask[i] & side_bit[TOP]) {
      sums[2] += atom->x[i][1];
      sums[3] += 1.0;
    }
  }
  MPI_Allreduce(sums, total, 4, MPI_DOUBLE, MPI_SUM, world);
  if (total[1] > 0.0 && total[3] > 0.0)
    rows = pyrocrack::load::Rows::between(total[0] / total[1], total[2] / total[3], row_count);
}

int ComputePlyLoad::profile_index(int row, int bin, int what) const
{
  return PROFILE_SUMS * bins.count + ROW_SUMS * (row * bins.count + bin) + what;
}

int ComputePlyLoad::interface_index(int bin, int what) const
{
  return (PROFILE_SUMS + ROW_SUMS * rows.count) * bins.count + INTERFACE_SUMS * bin + what;
}

/* ---------------------------------------------------------------------- */

void ComputePlyLoad::init()
{
  ComputePly::init();
  if (bins_unknown)
    error->all(FLERR,
               "Compute ply/load: the lattice spacing was not known when the compute was defined "
               "(bond_style spring/weibull and its bond_coeff come first), so give the profile's "
               "bin width (keyword bin)");
  if (!stretch_name.empty()) {
    stretch_var = input->variable->find(stretch_name.c_str());
    if (stretch_var < 0)
      error->all(FLERR, "Compute ply/load: variable {} for stretch does not exist", stretch_name);
    if (!input->variable->equalstyle(stretch_var))
      error->all(FLERR, "Compute ply/load: variable {} for stretch is not equal-style",
                 stretch_name);
  }
  count_rows();
  analysed_step = -1;
}

void ComputePlyLoad::setup()
{
  // a new run may follow displace_atoms or set at the same timestep
  analysed_step = -1;
}

void ComputePlyLoad::compute_vector()
{
  invoked_vector = update->ntimestep;
  analyse();
}

void ComputePlyLoad::compute_array()
{
  invoked_array = update->ntimestep;
  analyse();
  fill_profile_rows();
  array = profile_rows;
}

/* ----------------------------------------------------------------------
   one analysis per timestep, whichever of the global outputs asks first
------------------------------------------------------------------------- */

void ComputePlyLoad::analyse()
{
  if (analysed_step == update->ntimestep) return;
  analysed_step = update->ntimestep;

  double sums[NSUMS] = {0.0};
  place_rows();
  work.profile.reset((PROFILE_SUMS + ROW_SUMS * rows.count + INTERFACE_SUMS) * bins.count,
                     PROFILE_QUANTUM);
  work.force_scale = springs->force_scale();
  work.stretch = held_stretch();
  deposit_owned_springs(sums);
  reduce_profile();
  tally_side_atoms(sums + S_SIDES);
  double total[NSUMS];
  MPI_Allreduce(sums, total, NSUMS, MPI_DOUBLE, MPI_SUM, world);
  fill_global_vector(total);
}

/* ----------------------------------------------------------------------
   the springs this rank's atoms store, each once (newton off stores a bond with both atoms:
   the one with the smaller ID deposits it): matrix springs of the ply into the profile,
   interface springs into the bins of their ply atoms and the broken ones into sums
------------------------------------------------------------------------- */

void ComputePlyLoad::deposit_owned_springs(double *sums)
{
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const bool newton_bond = force->newton_bond;
  for (int i = 0; i < atom->nlocal; ++i) {
    for (int m = 0; m < atom->num_bond[i]; ++m) {
      const tagint partner = atom->bond_atom[i][m];
      if (!newton_bond && partner < tag[i]) continue;
      const int j = local_index(partner);
      if (j < 0)
        error->one(FLERR, "Compute ply/load: bond atom {} of atom {} is missing", partner, tag[i]);
      const int type = atom->bond_type[i][m];
      const int cls = class_of(type);
      if (cls == INTERFACE || cls == INTERFACE_BROKEN) {
        const bool broken = cls == INTERFACE_BROKEN;
        if ((mask[i] | mask[j]) & side_bit[TOP]) {
          if (broken) sums[S_IFACE_TOP_BROKEN] += 1.0;
          deposit_interface(mask[i] & side_bit[TOP] ? i : j, broken ? I_TOP_BROKEN : I_TOP_INTACT);
        }
        if ((mask[i] | mask[j]) & side_bit[BOTTOM]) {
          if (broken) sums[S_IFACE_BOTTOM_BROKEN] += 1.0;
          deposit_interface(mask[i] & side_bit[BOTTOM] ? i : j,
                            broken ? I_BOTTOM_BROKEN : I_BOTTOM_INTACT);
        }
        continue;
      }
      if ((cls == MATRIX || cls == MATRIX_BROKEN) && (mask[i] & groupbit) && (mask[j] & groupbit))
        deposit_profile(i, j, type);
    }
  }
}

/* ----------------------------------------------------------------------
   the x-strain the outer plies hold the ply at now: the stretch variable's value, 0 without one
------------------------------------------------------------------------- */

double ComputePlyLoad::held_stretch()
{
  if (stretch_var < 0) return 0.0;
  const double value = input->variable->compute_equal(stretch_var);
  if (!std::isfinite(value) || value <= -1.0)
    error->all(FLERR,
               "Compute ply/load: stretch variable {} is {}: it must be a finite "
               "strain > -1",
               stretch_name, value);
  return value;
}

/* ----------------------------------------------------------------------
   one matrix spring (intact or broken) of the ply into the profile: the x-force it carries
   across the lines it spans; a horizontal one also what it would carry in the undamaged ply
   (over its lattice length about its middle), its span strain and the free shrinkage
------------------------------------------------------------------------- */

void ComputePlyLoad::deposit_profile(int i, int j, int type)
{
  namespace load = pyrocrack::load;
  int from;
  double delta[3];
  const double r = spring_delta(i, j, delta, from);
  const int spring = spring_of[type];
  // the undamaged ply is held at the lattice spacing stretched with the outer plies
  const double r0 = springs->lattice_spacing(spring) * (1.0 + work.stretch);
  const double l0 = springs->rest_length(spring);
  const double xa = atom->x[from][0] + std::min(0.0, delta[0]);
  const double xb = atom->x[from][0] + std::max(0.0, delta[0]);
  const double scale = work.force_scale;
  auto &sums = work.profile;
  bool fits = true;
  const auto add = [&](int index, double value) {
    fits &= sums.add(index, value);
  };

  const double carried = load::axial_force(springs->tension(type, r), delta[0], r) / scale;
  if (!load::is_horizontal(delta[0], delta[1])) {
    bins.for_each_overlap(xa, xb, [&](int b, double f) {
      add(PROFILE_SUMS * b + P_CARRIED, carried * f);
    });
  } else {
    const double undamaged =
        load::undamaged_tension(springs->spring_stiffness(spring), r0, l0) / scale;
    const double middle = 0.5 * (xa + xb);
    bins.for_each_overlap(middle - 0.5 * r0, middle + 0.5 * r0, [&](int b, double f) {
      add(PROFILE_SUMS * b + P_UNDAMAGED, undamaged * f);
    });
    const double strain = load::span_strain(xb - xa, r0);
    const double shrinkage = load::free_shrinkage(r0, l0);
    const int row = rows.of(atom->x[from][1] + 0.5 * delta[1]);
    // the carried force and the row's sums over the same span: one pass over its bins (the sums
    // are integers: their order does not change them)
    bins.for_each_overlap(xa, xb, [&](int b, double f) {
      add(PROFILE_SUMS * b + P_CARRIED, carried * f);
      add(profile_index(row, b, R_STRAIN), strain * f);
      add(profile_index(row, b, R_SHRINKAGE), shrinkage * f);
      add(profile_index(row, b, R_COVERED), f);
    });
  }
  if (!fits)
    error->one(FLERR,
               "Compute ply/load: the spring between atoms {} and {} is too long or "
               "too loaded for the profile (length {})",
               atom->tag[i], atom->tag[j], r);
}

/* ----------------------------------------------------------------------
   one interface spring into the bin of its ply atom (what: I_TOP_INTACT, ...)
------------------------------------------------------------------------- */

void ComputePlyLoad::deposit_interface(int ply_atom, int what)
{
  double x[3] = {atom->x[ply_atom][0], atom->x[ply_atom][1], atom->x[ply_atom][2]};
  domain->remap(x);
  work.profile.add(interface_index(bins.of(x[0]), what), 1.0);
}

/* ----------------------------------------------------------------------
   the debonds beside a segmentation crack by relief, per interface, at least
   delamination_length ply thicknesses t long
------------------------------------------------------------------------- */

void ComputePlyLoad::find_delaminations(double t)
{
  namespace delam = pyrocrack::delamination;
  const auto &raw = work.profile.raw();
  const int nbins = bins.count;
  std::vector<std::int64_t> intact(nbins), broken(nbins);
  for (int side = 0; side < 2; ++side) {
    work.delaminations[side].clear();
    if (work.last_row < work.first_row) continue;    // no ply
    const int first = side == 0 ? I_TOP_INTACT : I_BOTTOM_INTACT;
    for (int b = 0; b < nbins; ++b) {
      intact[b] = raw[interface_index(b, first)];
      broken[b] = raw[interface_index(b, first + 1)];
    }
    const int row = side == 0 ? work.last_row : work.first_row;
    work.delaminations[side] =
        delam::delaminations(delam::debonds(intact, broken, bins), work.relief, row, work.first_row,
                             work.last_row, delamination_length * t, bins);
  }
}

/* ----------------------------------------------------------------------
   the profile summed over the ranks (exactly, in integers), the load and strain per bin, and
   the segmentation cracks by relief; the same on every rank
------------------------------------------------------------------------- */

void ComputePlyLoad::reduce_profile()
{
  auto &raw = work.profile.raw();
  work.profile_total.resize(raw.size());
  MPI_Allreduce(raw.data(), work.profile_total.data(), (int) raw.size(), MPI_INT64_T, MPI_SUM,
                world);
  raw.swap(work.profile_total);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto &sums = work.profile;
  const int nbins = bins.count;
  auto &row_strain = work.row_strain, &row_shrinkage = work.row_shrinkage;
  row_strain.assign((std::size_t) rows.count * nbins, 0.0);
  row_shrinkage.assign((std::size_t) rows.count * nbins, 0.0);
  std::vector<std::int64_t> strain_sum(nbins, 0), shrinkage_sum(nbins, 0), covered(nbins, 0);
  work.first_row = rows.count;
  work.last_row = -1;
  for (int row = 0; row < rows.count; ++row)
    for (int b = 0; b < nbins; ++b) {
      const std::int64_t cover = raw[profile_index(row, b, R_COVERED)];
      if (cover > 0) {
        work.first_row = std::min(work.first_row, row);
        work.last_row = std::max(work.last_row, row);
      }
      covered[b] += cover;
      strain_sum[b] += raw[profile_index(row, b, R_STRAIN)];
      shrinkage_sum[b] += raw[profile_index(row, b, R_SHRINKAGE)];
      row_strain[(std::size_t) row * nbins + b] = sums.value(profile_index(row, b, R_STRAIN));
      row_shrinkage[(std::size_t) row * nbins + b] = sums.value(profile_index(row, b, R_SHRINKAGE));
    }
  work.load.assign(nbins, nan);
  work.strain.assign(nbins, nan);
  // bins without ply (a periodic box wider than the ply) count as held and unloaded
  std::vector<double> load(nbins, 0.0);
  for (int b = 0; b < nbins; ++b) {
    if (covered[b] <= 0) continue;    // no ply here
    const double undamaged = sums.value(PROFILE_SUMS * b + P_UNDAMAGED);
    // at zero strain the ply is undamaged and held, the limits of both ratios
    work.load[b] = undamaged > 0.0 ? sums.value(PROFILE_SUMS * b + P_CARRIED) / undamaged : 1.0;
    work.strain[b] = shrinkage_sum[b] > 0 ? (double) strain_sum[b] / (double) shrinkage_sum[b]
                                          : 0.0;
    load[b] = work.load[b];
  }
  if (work.last_row < work.first_row) {
    work.relief.clear();    // no ply
    return;
  }
  const int shifts =
      pyrocrack::load::max_shift(incline, work.first_row, work.last_row, rows.height, bins.width);
  work.relief = pyrocrack::load::inclined_relief_cracks(
      row_strain, row_shrinkage, load, bins, work.first_row, work.last_row, shifts, relief);
}

/* ----------------------------------------------------------------------
   the global vector from the reduced profile and sums
------------------------------------------------------------------------- */

void ComputePlyLoad::fill_global_vector(const double *total)
{
  const Extent extent = extent_of(total + S_SIDES);
  const double t = extent.t, l = extent.l;
  auto ratio = [](double a, double b) {
    return b > 0.0 ? a / b : 0.0;
  };
  const double nrelief = (double) work.relief.size();
  vector[V_NSEG] = nrelief;
  vector[V_SEG_DENSITY] = ratio(nrelief * t, l);
  const double spacing = work.relief.empty()
      ? crack::mean_spacing(0.0, 0.0, 0.0, periodic_x ? l : 0.0)
      : crack::mean_spacing(work.relief.front().x, work.relief.back().x, nrelief,
                            periodic_x ? l : 0.0);
  vector[V_SPACING] = t > 0.0 ? spacing / t : spacing;
  find_delaminations(t);
  const double top_length = pyrocrack::delamination::total_length(work.delaminations[0]);
  const double bottom_length = pyrocrack::delamination::total_length(work.delaminations[1]);
  vector[V_DELAM_TOP] = total[S_IFACE_TOP_BROKEN];
  vector[V_DELAM_TOP_LENGTH] = top_length;
  vector[V_DELAM_BOTTOM] = total[S_IFACE_BOTTOM_BROKEN];
  vector[V_DELAM_BOTTOM_LENGTH] = bottom_length;
  vector[V_NDELAM] = (double) (work.delaminations[0].size() + work.delaminations[1].size());
  vector[V_DELAMINATED] = ratio(top_length + bottom_length, 2.0 * l);
  vector[V_THICKNESS] = t;
  vector[V_LENGTH] = l;

  double carried = 0.0, undamaged = 0.0, ply_bins = 0.0, relieved_bins = 0.0;
  for (int b = 0; b < bins.count; ++b) {
    carried += work.profile.value(PROFILE_SUMS * b + P_CARRIED);
    undamaged += work.profile.value(PROFILE_SUMS * b + P_UNDAMAGED);
    if (std::isnan(work.strain[b])) continue;
    ply_bins += 1.0;
    if (work.strain[b] <= -relief.relaxed) relieved_bins += 1.0;
  }
  vector[V_LOAD] = undamaged > 0.0 ? carried / undamaged : 1.0;
  vector[V_RELIEVED] = ratio(relieved_bins, ply_bins);
  // the integral of the x-force its matrix springs carry over the ply's length (the bins hold
  // its means: the end bins, partly empty, count by what they hold), over that length and the
  // height its rows take (rows times their mean spacing: the area per fibre is then that of
  // the lattice, and the undamaged ply gives E times its strain)
  const double rows_in_ply = extent.rows;
  const double row_height = rows_in_ply > 1.0 ? extent.thickness_measured / (rows_in_ply - 1.0)
                                              : 0.0;
  vector[V_STRESS] =
      ratio(carried * bins.width * work.force_scale, extent.width * rows_in_ply * row_height);
}

/* ----------------------------------------------------------------------
   the global array: per bin its centre, the load fraction, the load, the strain over the free
   shrinkage, in the bins of a counted crack by relief its number (1, 2, ... along x) and the
   x per unit height of the cut it was found on (0: vertical), elsewhere 0
------------------------------------------------------------------------- */

void ComputePlyLoad::fill_profile_rows()
{
  const double scale = work.force_scale;
  for (int b = 0; b < bins.count; ++b) {
    double *row = profile_rows[b];
    row[A_X] = bins.centre(b);
    row[A_LOAD] = work.load[b];
    row[A_CARRIED] = work.profile.value(PROFILE_SUMS * b + P_CARRIED) * scale;
    row[A_STRAIN] = work.strain[b];
    row[A_CRACK] = 0.0;
    row[A_INCLINE] = 0.0;
  }
  // the cut's x per unit height: shift bins over the ply's rows
  const double ply_height = (work.last_row - work.first_row) * rows.height;
  double number = 0.0;
  for (const auto &crack : work.relief) {
    number += 1.0;
    const double slope = ply_height > 0.0 ? crack.shift * bins.width / ply_height : 0.0;
    for (int b = crack.first;; b = (b + 1) % bins.count) {
      profile_rows[b][A_CRACK] = number;
      profile_rows[b][A_INCLINE] = slope;
      if (b == crack.last) break;
    }
  }
}

/* ---------------------------------------------------------------------- */

double ComputePlyLoad::memory_usage()
{
  return (double) bins.count * NARRAY_COLS * sizeof(double) + work.memory_usage();
}

double ComputePlyLoad::Workspace::memory_usage() const
{
  using crack::bytes_of;
  return (double) profile.size() * sizeof(std::int64_t) + bytes_of(profile_total) + bytes_of(load) +
      bytes_of(strain) + bytes_of(row_strain) + bytes_of(row_shrinkage) + bytes_of(relief);
}
