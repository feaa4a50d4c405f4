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
   compute crack/cluster (docs/compute_crack_cluster.rst)

   Each rank clusters the broken matrix springs it owns on the triangles it can
   see (PieceFinder::crack_pieces); the pieces that may continue on another
   rank are joined by one all-gather of those pieces and of the springs they
   share (merge_pieces). No rank ever holds more than its subdomain, its ghosts
   and the boundary-crossing pieces of all ranks. The ply's load and strain
   profile along x is summed in integers (pyrocrack::load::ExactSums) by one
   all-reduce, so that the segmentation count taken from it is the same at any
   number of ranks.
------------------------------------------------------------------------- */

#include "compute_crack_cluster.h"

#include "atom.h"
#include "atom_vec.h"
#include "bond_spring_weibull.h"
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

#include "pyrocrack_crack_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using MathConst::MY_PI;
namespace crack = pyrocrack::crack;

namespace {

// the largest lattice spacing of the bond style's spring types (0 without the style or springs)
double largest_spacing(const BondSpringWeibull *springs, int ntypes)
{
  double spacing = 0.0;
  for (int t = 1; springs && t <= ntypes; ++t)
    if (springs->is_spring(t)) spacing = std::max(spacing, springs->lattice_spacing(t));
  return spacing;
}

// global vector, in the order documented in docs/compute_crack_cluster.rst
enum {
  V_NBONDS,
  V_NBROKEN,
  V_FRACTION,
  V_NCRACKS,
  V_NOPEN,
  V_NSEG,
  V_SEG_DENSITY,
  V_LARGEST,
  V_AREA,
  V_AREA0,
  V_AREA_CLOSED,
  V_AREA_OPEN,
  V_POROSITY,
  V_POROSITY_CLOSED,
  V_POROSITY_OPEN,
  V_DELAM_TOP,
  V_DELAM_TOP_LENGTH,
  V_DELAM_BOTTOM,
  V_DELAM_BOTTOM_LENGTH,
  V_SPACING,
  V_THICKNESS,
  V_LENGTH,
  V_PIECES,
  V_SEGMENTS,
  V_LOAD,
  V_NSEG_RELIEF,
  V_SEG_DENSITY_RELIEF,
  V_NSEG_CLUSTER,
  V_SEG_DENSITY_CLUSTER,
  V_RELIEVED,
  V_NDELAM,
  V_DELAMINATED,
  V_STRESS,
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

// local array columns
enum { L_ATOM1, L_ATOM2, L_CRACK, L_SEGMENTATION, L_OPEN, L_AREA, L_XMID, L_YMID, NLOCAL_COLS };

// global sums, one MPI_Allreduce
enum {
  S_NBONDS,
  S_NBROKEN,
  S_L0SQ,
  S_NCRACKS,
  S_NOPEN,
  S_NSEG,
  S_AREA_CLOSED,
  S_SIDE_COUNT,    // NSIDES atom counts, then NSIDES coordinate sums
  S_SIDE_SUM = S_SIDE_COUNT + ComputeCrackCluster::NSIDES,
  S_IFACE_TOP_BROKEN = S_SIDE_SUM + ComputeCrackCluster::NSIDES,
  S_IFACE_BOTTOM_BROKEN,
  S_GROUP_ATOMS,
  NSUMS
};

// global maxima, one MPI_Allreduce: the smallest position enters negated
enum { M_LARGEST, M_SEG_XMAX, M_SEG_MINUS_XMIN, NMAXES };

constexpr double NO_CRACK = std::numeric_limits<double>::max();
const char *const SIDE_NAME[ComputeCrackCluster::NSIDES] = {"top", "bottom", "left", "right"};
constexpr unsigned SIDE_FLAG[ComputeCrackCluster::NSIDES] = {crack::TOP, crack::BOTTOM, crack::LEFT,
                                                             crack::RIGHT};

int side_index(const char *word)
{
  for (int s = 0; s < ComputeCrackCluster::NSIDES; ++s)
    if (strcmp(word, SIDE_NAME[s]) == 0) return s;
  return -1;
}

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeCrackCluster::ComputeCrackCluster(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bond(nullptr), side_bit{}, outside(0u), outside_given(false),
    thickness_user(0.0), length_user(0.0), periodic_x(false), span_rule(SPAN_INSIDE),
    join_rhombus(false), segmentation_rule(SEG_RELIEF), bin_wanted(0.0), bins_unknown(false),
    incline(MY_PI / 3.0), delamination_length(0.5), stretch_var(-1), row_count(1),
    analysed_step(-1), nmax(0), maxbond(0), nstored(nullptr), stored_partner(nullptr),
    stored_type(nullptr), crack_of_atom(nullptr), maxlocal(0), local_rows(nullptr), nlocal_rows(0),
    local_rows_current(false), profile_rows(nullptr)
{
  if (atom->avec->bonds_allow == 0)
    error->all(FLERR, "Compute crack/cluster: requires an atom style with bonds");

  const int ntypes = atom->nbondtypes;
  matrix_listed.assign(ntypes + 1, 0);
  interface_listed.assign(ntypes + 1, 0);

  parse_keywords(narg, arg);

  if (side_group[TOP].empty() || side_group[BOTTOM].empty())
    error->all(FLERR,
               "Compute crack/cluster: needs the top and bottom groups (keywords top, bottom)");
  if (side_group[LEFT].empty() != side_group[RIGHT].empty())
    error->all(FLERR, "Compute crack/cluster: needs both the left and the right group, or neither");
  for (int s = 0; s < NSIDES; ++s)
    for (int other = s + 1; other < NSIDES; ++other)
      if (!side_group[s].empty() && side_group[s] == side_group[other])
        error->all(FLERR, "Compute crack/cluster: sides {} and {} name the same group {}",
                   SIDE_NAME[s], SIDE_NAME[other], side_group[s]);
  for (int t = 1; t <= ntypes; ++t)
    if (matrix_listed[t] && interface_listed[t])
      error->all(FLERR, "Compute crack/cluster: bond type {} is listed as matrix and as interface",
                 t);
  for (int s = 0; s < NSIDES; ++s)
    if ((outside & SIDE_FLAG[s]) && side_group[s].empty())
      error->all(FLERR, "Compute crack/cluster: outside side {} has no group (keyword {})",
                 SIDE_NAME[s], SIDE_NAME[s]);
  if (!outside_given)
    for (int s = 0; s < NSIDES; ++s)
      if (!side_group[s].empty()) outside |= SIDE_FLAG[s];

  vector_flag = 1;
  size_vector = NVECTOR;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 0;
  local_flag = 1;
  size_local_cols = NLOCAL_COLS;
  comm_reverse = 1;
  memory->create(vector, NVECTOR, "crack/cluster:vector");
  std::fill(vector, vector + NVECTOR, 0.0);

  // the profile's bins are fixed here: fix ave/time sizes its output when it is defined
  choose_bins();
  array_flag = 1;
  size_array_rows = bins.count;
  size_array_cols = NARRAY_COLS;
  extarray = 0;
  memory->create(profile_rows, bins.count, NARRAY_COLS, "crack/cluster:profile_rows");
  for (int b = 0; b < bins.count; ++b) {
    std::fill(profile_rows[b], profile_rows[b] + NARRAY_COLS, 0.0);
    profile_rows[b][A_X] = bins.centre(b);
  }
}

/* ----------------------------------------------------------------------
   bins of about the wanted width (default: the lattice spacing of the bond style, the
   resolution of the lattice) over the box along x: the same bins for a compute defined on the
   undamaged scene and for one defined after read_restart of a damaged one
------------------------------------------------------------------------- */

void ComputeCrackCluster::choose_bins()
{
  double wanted = bin_wanted;
  if (wanted == 0.0) {
    wanted = largest_spacing(dynamic_cast<BondSpringWeibull *>(force->bond_match("spring/weibull")),
                             atom->nbondtypes);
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

void ComputeCrackCluster::count_rows()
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

void ComputeCrackCluster::place_rows()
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

int ComputeCrackCluster::profile_index(int row, int bin, int what) const
{
  return PROFILE_SUMS * bins.count + ROW_SUMS * (row * bins.count + bin) + what;
}

int ComputeCrackCluster::interface_index(int bin, int what) const
{
  return (PROFILE_SUMS + ROW_SUMS * rows.count) * bins.count + INTERFACE_SUMS * bin + what;
}

/* ---------------------------------------------------------------------- */

ComputeCrackCluster::~ComputeCrackCluster()
{
  memory->destroy(vector);
  memory->destroy(nstored);
  memory->destroy(stored_partner);
  memory->destroy(stored_type);
  memory->destroy(crack_of_atom);
  memory->destroy(local_rows);
  memory->destroy(profile_rows);
}

/* ---------------------------------------------------------------------- */

// the top and bottom sides whose boundary row holds an atom of `mask` (several atoms' masks or-ed)
unsigned ComputeCrackCluster::boundary_rows_of(int mask) const
{
  return ((mask & side_bit[TOP]) ? crack::TOP : 0u) |
      ((mask & side_bit[BOTTOM]) ? crack::BOTTOM : 0u);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the keywords: one table drives the parser, the test for where a list of values ends, and the
   refusal of a keyword given twice
------------------------------------------------------------------------- */

const std::vector<ComputeCrackCluster::Keyword> &ComputeCrackCluster::keywords()
{
  static const std::vector<Keyword> table = {
      {"matrix", &ComputeCrackCluster::parse_matrix},
      {"interface", &ComputeCrackCluster::parse_interface},
      {"top", &ComputeCrackCluster::parse_side},
      {"bottom", &ComputeCrackCluster::parse_side},
      {"left", &ComputeCrackCluster::parse_side},
      {"right", &ComputeCrackCluster::parse_side},
      {"outside", &ComputeCrackCluster::parse_outside},
      {"join", &ComputeCrackCluster::parse_join},
      {"span", &ComputeCrackCluster::parse_span},
      {"segmentation", &ComputeCrackCluster::parse_segmentation},
      {"bin", &ComputeCrackCluster::parse_bin},
      {"relaxed", &ComputeCrackCluster::parse_relief_fraction},
      {"share", &ComputeCrackCluster::parse_relief_fraction},
      {"cut", &ComputeCrackCluster::parse_relief_fraction},
      {"through", &ComputeCrackCluster::parse_through},
      {"incline", &ComputeCrackCluster::parse_incline},
      {"delamination", &ComputeCrackCluster::parse_delamination},
      {"stretch", &ComputeCrackCluster::parse_stretch},
      {"thickness", &ComputeCrackCluster::parse_extent},
      {"length", &ComputeCrackCluster::parse_extent},
  };
  return table;
}

bool ComputeCrackCluster::is_keyword(const char *word) const
{
  for (const Keyword &k : keywords())
    if (strcmp(word, k.name) == 0) return true;
  return false;
}

void ComputeCrackCluster::parse_keywords(int narg, char **arg)
{
  std::vector<std::string> given;
  int iarg = 3;
  while (iarg < narg) {
    const Keyword *found = nullptr;
    for (const Keyword &k : keywords())
      if (strcmp(arg[iarg], k.name) == 0) found = &k;
    if (!found) error->all(FLERR, iarg, "Compute crack/cluster: unknown keyword {}", arg[iarg]);
    if (std::find(given.begin(), given.end(), found->name) != given.end())
      error->all(FLERR, iarg, "Compute crack/cluster: keyword {} is given twice", found->name);
    given.emplace_back(found->name);
    (this->*found->parse)(iarg, narg, arg);
  }
}

// the one value after keyword arg[iarg]
const char *ComputeCrackCluster::value_of(int iarg, int narg, char **arg) const
{
  if (iarg + 2 > narg)
    utils::missing_cmd_args(FLERR, "compute crack/cluster " + std::string(arg[iarg]), error);
  return arg[iarg + 1];
}

// which of `choices` the value after keyword arg[iarg] is
int ComputeCrackCluster::choice_of(int iarg, int narg, char **arg,
                                   const std::vector<const char *> &choices) const
{
  const char *value = value_of(iarg, narg, arg);
  for (std::size_t c = 0; c < choices.size(); ++c)
    if (strcmp(value, choices[c]) == 0) return (int) c;
  std::string allowed = choices[0];
  for (std::size_t c = 1; c < choices.size(); ++c)
    allowed += (c + 1 == choices.size() ? " or " : ", ") + std::string(choices[c]);
  error->all(FLERR, iarg + 1, "Compute crack/cluster: {} must be {}, not {}", arg[iarg], allowed,
             value);
  return -1;
}

void ComputeCrackCluster::parse_matrix(int &iarg, int narg, char **arg)
{
  parse_types(++iarg, narg, arg, matrix_listed, "matrix");
}

void ComputeCrackCluster::parse_interface(int &iarg, int narg, char **arg)
{
  parse_types(++iarg, narg, arg, interface_listed, "interface");
}

void ComputeCrackCluster::parse_side(int &iarg, int narg, char **arg)
{
  const char *name = value_of(iarg, narg, arg);
  if (group->find(name) < 0)
    error->all(FLERR, iarg + 1, "Compute crack/cluster: group {} for side {} does not exist", name,
               arg[iarg]);
  side_group[side_index(arg[iarg])] = name;
  iarg += 2;
}

void ComputeCrackCluster::parse_outside(int &iarg, int narg, char **arg)
{
  outside_given = true;
  ++iarg;
  // a side name followed by a group ID starts that side's keyword instead
  while (iarg < narg && side_index(arg[iarg]) >= 0 &&
         !(iarg + 1 < narg && !is_keyword(arg[iarg + 1]) && group->find(arg[iarg + 1]) >= 0)) {
    outside |= SIDE_FLAG[side_index(arg[iarg])];
    ++iarg;
  }
  if (outside == 0u)
    error->all(FLERR, iarg,
               "Compute crack/cluster: outside needs one or more of top, bottom, left, right");
}

void ComputeCrackCluster::parse_join(int &iarg, int narg, char **arg)
{
  join_rhombus = choice_of(iarg, narg, arg, {"triangle", "rhombus"}) == 1;
  iarg += 2;
}

void ComputeCrackCluster::parse_span(int &iarg, int narg, char **arg)
{
  span_rule = choice_of(iarg, narg, arg, {"inside", "reach"}) == 0 ? SPAN_INSIDE : SPAN_REACH;
  iarg += 2;
}

void ComputeCrackCluster::parse_segmentation(int &iarg, int narg, char **arg)
{
  segmentation_rule = choice_of(iarg, narg, arg, {"relief", "cluster"}) == 0 ? SEG_RELIEF
                                                                             : SEG_CLUSTER;
  iarg += 2;
}

void ComputeCrackCluster::parse_bin(int &iarg, int narg, char **arg)
{
  bin_wanted = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (bin_wanted <= 0.0) error->all(FLERR, iarg + 1, "Compute crack/cluster: bin must be > 0");
  const double box = domain->boxhi[0] - domain->boxlo[0];
  if (bin_wanted > box)
    error->all(FLERR, iarg + 1,
               "Compute crack/cluster: bin {} is wider than the box along x ({}): the profile "
               "needs two bins or more",
               bin_wanted, box);
  iarg += 2;
}

void ComputeCrackCluster::parse_relief_fraction(int &iarg, int narg, char **arg)
{
  const double value = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (value <= 0.0 || value > 1.0)
    error->all(FLERR, iarg + 1, "Compute crack/cluster: {} must be in (0, 1], not {}", arg[iarg],
               value);
  (strcmp(arg[iarg], "relaxed") == 0     ? relief.relaxed
       : strcmp(arg[iarg], "share") == 0 ? relief.share
                                         : relief.cut) = value;
  iarg += 2;
}

void ComputeCrackCluster::parse_through(int &iarg, int narg, char **arg)
{
  relief.through = utils::logical(FLERR, value_of(iarg, narg, arg), false, lmp) == 1;
  iarg += 2;
}

void ComputeCrackCluster::parse_incline(int &iarg, int narg, char **arg)
{
  const double degrees = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (degrees < 0.0 || degrees > 60.0)
    error->all(FLERR, iarg + 1,
               "Compute crack/cluster: incline must be in [0, 60] degrees from the vertical, "
               "not {}",
               degrees);
  incline = degrees * MY_PI / 180.0;
  iarg += 2;
}

void ComputeCrackCluster::parse_delamination(int &iarg, int narg, char **arg)
{
  delamination_length = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (delamination_length < 0.0)
    error->all(FLERR, iarg + 1,
               "Compute crack/cluster: delamination (a length in ply thicknesses) must be >= 0, "
               "not {}",
               delamination_length);
  iarg += 2;
}

void ComputeCrackCluster::parse_stretch(int &iarg, int narg, char **arg)
{
  const char *name = value_of(iarg, narg, arg);
  if (strncmp(name, "v_", 2) != 0 || name[2] == '\0')
    error->all(FLERR, iarg + 1,
               "Compute crack/cluster: stretch needs an equal-style variable (v_name), not {}",
               name);
  stretch_name = name + 2;
  iarg += 2;
}

void ComputeCrackCluster::parse_extent(int &iarg, int narg, char **arg)
{
  const double value = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (value <= 0.0) error->all(FLERR, iarg + 1, "Compute crack/cluster: {} must be > 0", arg[iarg]);
  (strcmp(arg[iarg], "thickness") == 0 ? thickness_user : length_user) = value;
  iarg += 2;
}

void ComputeCrackCluster::parse_types(int &iarg, int narg, char **arg, std::vector<char> &listed,
                                      const char *what)
{
  const int first = iarg;
  while (iarg < narg && !is_keyword(arg[iarg])) {
    int lo, hi;
    utils::bounds_typelabel(FLERR, arg[iarg], 1, atom->nbondtypes, lo, hi, lmp, Atom::BOND);
    for (int t = lo; t <= hi; ++t) listed[t] = 1;
    ++iarg;
  }
  if (iarg == first)
    error->all(FLERR, first - 1, "Compute crack/cluster: {} needs one or more bond types", what);
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::init()
{
  bond = dynamic_cast<BondSpringWeibull *>(force->bond_match("spring/weibull"));
  if (!bond)
    error->all(FLERR,
               "Compute crack/cluster: requires bond_style spring/weibull (alone or in hybrid)");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "Compute crack/cluster: does not support molecule templates");
  if (domain->dimension != 2)
    error->all(FLERR, "Compute crack/cluster: requires a 2d simulation (dimension 2)");
  if (domain->yperiodic)
    error->all(FLERR, "Compute crack/cluster: needs a non-periodic y boundary (the ply thickness)");
  periodic_x = domain->xperiodic;
  if (side_group[LEFT].empty() && !periodic_x)
    error->all(FLERR,
               "Compute crack/cluster: needs the left and right groups unless x is periodic");
  if (!side_group[LEFT].empty() && periodic_x)
    error->all(FLERR,
               "Compute crack/cluster: left and right groups need a non-periodic x boundary");
  for (int s = 0; s < NSIDES; ++s) {
    if (side_group[s].empty()) continue;
    const int igroup_side = group->find(side_group[s]);
    if (igroup_side < 0)
      error->all(FLERR, "Compute crack/cluster: group {} for side {} does not exist", side_group[s],
                 SIDE_NAME[s]);
    side_bit[s] = group->bitmask[igroup_side];
  }
  if (bins_unknown)
    error->all(FLERR,
               "Compute crack/cluster: the lattice spacing was not known when the compute was "
               "defined (bond_style spring/weibull and its bond_coeff come first), so give the "
               "profile's bin width (keyword bin)");
  if (!stretch_name.empty()) {
    stretch_var = input->variable->find(stretch_name.c_str());
    if (stretch_var < 0)
      error->all(FLERR, "Compute crack/cluster: variable {} for stretch does not exist",
                 stretch_name);
    if (!input->variable->equalstyle(stretch_var))
      error->all(FLERR, "Compute crack/cluster: variable {} for stretch is not equal-style",
                 stretch_name);
  }
  check_side_groups();
  classify_bond_types();
  if (join_rhombus) require_rhombus_ghosts();
  count_rows();

  // per ghost: the count, then (partner, type) of every stored bond
  comm_forward = 1 + 2 * atom->bond_per_atom;
  analysed_step = -1;
}

// The areas count atoms of the side groups as atoms per row and rows (stress_free_area()): a
// group that is empty, lies outside the ply, or is ragged against its opposite side would give
// silent nonsense, so stop and name it. Opposite sides differ by at most one atom (the rows of a
// triangular lattice alternate between n and n - 1 atoms).
void ComputeCrackCluster::check_side_groups()
{
  for (int s = 0; s < NSIDES; ++s) {
    if (side_group[s].empty()) continue;
    const int igroup_side = group->find(side_group[s]);
    const bigint atoms = group->count(igroup_side);
    if (atoms == 0)
      error->all(FLERR, "Compute crack/cluster: group {} for side {} is empty", side_group[s],
                 SIDE_NAME[s]);
    bigint mine = 0, outside_ply = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & side_bit[s]) && !(atom->mask[i] & groupbit)) ++mine;
    MPI_Allreduce(&mine, &outside_ply, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (outside_ply > 0)
      error->all(FLERR,
                 "Compute crack/cluster: {} atoms of group {} for side {} are not in the "
                 "compute group {}",
                 outside_ply, side_group[s], SIDE_NAME[s], group->names[igroup]);
  }
  for (const auto &pair : {std::array<int, 2>{TOP, BOTTOM}, std::array<int, 2>{LEFT, RIGHT}}) {
    if (side_group[pair[0]].empty()) continue;
    const bigint a = group->count(group->find(side_group[pair[0]]));
    const bigint b = group->count(group->find(side_group[pair[1]]));
    if (std::abs(a - b) > 1)
      error->all(FLERR,
                 "Compute crack/cluster: side groups {} ({} atoms) and {} ({} atoms) are not the "
                 "two ends of the same rows: one atom per row in left and right, one row in top "
                 "and bottom",
                 side_group[pair[0]], a, side_group[pair[1]], b);
  }
}

// join rhombus looks one triangle beyond a spring: the far corner of that rhombus lies sqrt(3)
// spring lengths from the spring's atoms, and a rank must see it as a ghost
void ComputeCrackCluster::require_rhombus_ghosts()
{
  double longest = 0.0;
  for (int t = 1; t <= atom->nbondtypes; ++t)
    if (edge_class[t] == MATRIX) longest = std::max(longest, bond->equilibrium_distance(t));
  const double needed = 1.1 * std::sqrt(3.0) * longest;
  if (comm->get_comm_cutoff() < needed)
    error->all(FLERR,
               "Compute crack/cluster: join rhombus needs a ghost cutoff of at least {:.4g} "
               "(comm_modify cutoff), not {:.4g}",
               needed, comm->get_comm_cutoff());
}

// Which bond types are matrix or interface springs, intact or broken, and whose rest length a
// broken spring's crack area refers to. Redone at every init(): bond_coeff may change between runs.
void ComputeCrackCluster::classify_bond_types()
{
  const int ntypes = atom->nbondtypes;
  const bool matrix_given =
      std::find(matrix_listed.begin(), matrix_listed.end(), 1) != matrix_listed.end();
  edge_class.assign(ntypes + 1, OTHER);
  spring_of.assign(ntypes + 1, 0);
  for (int t = 1; t <= ntypes; ++t) {
    if ((matrix_listed[t] || interface_listed[t]) && !bond->is_spring(t))
      error->all(FLERR, "Compute crack/cluster: bond type {} is not a spring/weibull spring type",
                 t);
    if (!bond->is_spring(t)) continue;
    if (interface_listed[t])
      edge_class[t] = INTERFACE;
    else if (matrix_listed[t] || !matrix_given)
      edge_class[t] = MATRIX;
    spring_of[t] = t;
  }

  for (int t = 1; t <= ntypes; ++t) {
    if (edge_class[t] != MATRIX && edge_class[t] != INTERFACE) continue;
    const int broken = bond->broken_type_of(t);
    const int want = edge_class[t] == MATRIX ? MATRIX_BROKEN : INTERFACE_BROKEN;
    if (edge_class[broken] != OTHER && edge_class[broken] != want)
      error->all(FLERR,
                 "Compute crack/cluster: broken bond type {} of spring type {} is also a spring "
                 "or the broken type of another class of springs",
                 broken, t);
    edge_class[broken] = want;
    spring_of[broken] = bond->spring_type_of(broken);
  }
  bool any_matrix = false;
  for (int t = 1; t <= ntypes; ++t) any_matrix |= edge_class[t] == MATRIX;
  if (!any_matrix) error->all(FLERR, "Compute crack/cluster: no matrix spring types");
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::setup()
{
  // a new run may follow displace_atoms or set at the same timestep
  analysed_step = -1;
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::compute_vector()
{
  invoked_vector = update->ntimestep;
  analyse();
}

void ComputeCrackCluster::compute_array()
{
  invoked_array = update->ntimestep;
  analyse();
  fill_profile_rows();
  array = profile_rows;
}

void ComputeCrackCluster::compute_local()
{
  invoked_local = update->ntimestep;
  analyse();
  fill_local_rows();
  size_local_rows = nlocal_rows;
  array_local = local_rows;
}

// the smallest ID of the cracks an atom borders: owners and ghost holders of its springs
// contribute, the reverse communication keeps the minimum
void ComputeCrackCluster::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  analyse();
  fill_local_rows();
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  std::fill(crack_of_atom, crack_of_atom + nall, NO_CRACK);
  for (int r = 0; r < nlocal_rows; ++r)
    for (int end = 0; end < 2; ++end) {
      double &mine = crack_of_atom[crack_atoms[2 * r + end]];
      mine = std::min(mine, local_rows[r][L_CRACK]);
    }
  comm->reverse_comm(this);
  for (int i = 0; i < nlocal; ++i)
    if (crack_of_atom[i] == NO_CRACK) crack_of_atom[i] = 0.0;
  vector_atom = crack_of_atom;
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::grow_peratom()
{
  const int bpa = std::max(atom->bond_per_atom, 1);
  if (atom->nmax > nmax || bpa != maxbond) {
    nmax = atom->nmax;
    maxbond = bpa;
    memory->destroy(nstored);
    memory->destroy(stored_partner);
    memory->destroy(stored_type);
    memory->destroy(crack_of_atom);
    memory->create(nstored, nmax, "crack/cluster:nstored");
    memory->create(stored_partner, nmax, bpa, "crack/cluster:stored_partner");
    memory->create(stored_type, nmax, bpa, "crack/cluster:stored_type");
    memory->create(crack_of_atom, nmax, "crack/cluster:crack_of_atom");
  }
}

/* ----------------------------------------------------------------------
   one all-gather of the pieces that may continue elsewhere and of the keys they reach; the
   merged pieces are the same on every rank
------------------------------------------------------------------------- */

crack::MergedCracks ComputeCrackCluster::merge_across_ranks(const crack::LocalPieces &local)
{
  const std::vector<double> send = crack::pack_crossing_pieces(local);
  const int nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  int nsend = (int) send.size();
  MPI_Allgather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < nprocs; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<double> recv(displs[nprocs - 1] + counts[nprocs - 1]);
  MPI_Allgatherv(send.data(), nsend, MPI_DOUBLE, recv.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);

  std::vector<crack::Piece> crossing;
  std::vector<crack::Link> links;
  const double *buf = recv.data();
  for (int r = 0; r < nprocs; ++r) buf = crack::unpack_crossing_pieces(buf, crossing, links);
  return crack::merge_pieces(crossing, links);
}

/* ----------------------------------------------------------------------
   the strict check: pieces of the intact matrix network of the group, and those of them that
   hold fibres of both the top and the bottom row (segments)
------------------------------------------------------------------------- */

std::array<double, 2> ComputeCrackCluster::count_network_pieces(const crack::LocalLattice &lattice,
                                                                const std::vector<int> &edge_type)
{
  const int nvertex = (int) lattice.vertex_owned.size();
  const int *mask = atom->mask;
  auto &member = work.member, &intact = work.intact;
  auto &tag = work.tag;
  auto &sides = work.vertex_sides;
  member.resize(nvertex);
  intact.resize(lattice.edges.size());
  tag.resize(nvertex);
  sides.resize(nvertex);
  for (int v = 0; v < nvertex; ++v) {
    member[v] = (mask[v] & groupbit) != 0;
    tag[v] = atom->tag[v];
    sides[v] = boundary_rows_of(mask[v]);
  }
  for (std::size_t e = 0; e < lattice.edges.size(); ++e)
    intact[e] = edge_type[e] > 0 && edge_class[edge_type[e]] == MATRIX;
  const auto &local = work.network.network_pieces(lattice, intact, member, tag, sides);
  const auto merged = merge_across_ranks(local);

  const auto tally = [](const crack::Piece &piece, double *counts) {
    counts[0] += 1.0;
    if (crack::is_segmentation(piece.sides)) counts[1] += 1.0;
  };
  double counts[2] = {0.0, 0.0};
  for (std::size_t p = 0; p < local.pieces.size(); ++p)
    if (!local.crosses[p]) tally(local.pieces[p], counts);
  double total[2];
  MPI_Allreduce(counts, total, 2, MPI_DOUBLE, MPI_SUM, world);
  for (const auto &piece : merged.cracks) tally(piece, total);
  return {total[0], total[1]};
}

/* ----------------------------------------------------------------------
   one analysis per timestep, whichever of the global, local and per-atom outputs asks first
------------------------------------------------------------------------- */

void ComputeCrackCluster::analyse()
{
  if (analysed_step == update->ntimestep) return;
  analysed_step = update->ntimestep;

  const bigint maxtag = atom->map_tag_max;
  if (!crack::keys_exact_in_double(maxtag))
    error->all(FLERR, "Compute crack/cluster: atom IDs up to {} are too large for exact crack IDs",
               maxtag);

  gather_ghost_bonds();
  crack::LocalLattice &lattice = work.lattice;
  build_lattice(maxtag, lattice, work.edge_type);

  double sums[NSUMS] = {0.0};
  double maxes[NMAXES] = {0.0, -NO_CRACK, -NO_CRACK};
  place_rows();
  work.profile.reset((PROFILE_SUMS + ROW_SUMS * rows.count + INTERFACE_SUMS) * bins.count,
                     PROFILE_QUANTUM);
  work.force_scale = bond->force_scale();
  work.stretch = held_stretch();
  measure_owned_springs(lattice, work.edge_type, work.ymid, sums);
  reduce_profile();

  const auto &local = work.cracks.crack_pieces(lattice);
  work.pieces = &local;
  work.merged = merge_across_ranks(local);
  const auto &merged = work.merged;
  // a piece that does not cross to another rank is a whole crack
  for (std::size_t p = 0; p < local.pieces.size(); ++p)
    if (!local.crosses[p]) tally_crack(local.pieces[p], sums, maxes);
  tally_side_atoms(sums);

  double total[NSUMS], maxima[NMAXES];
  MPI_Allreduce(sums, total, NSUMS, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(maxes, maxima, NMAXES, MPI_DOUBLE, MPI_MAX, world);
  // the crossing cracks are known alike on every rank: add them once, after the reduction
  for (const auto &c : merged.cracks) tally_crack(c, total, maxima);

  fill_global_vector(total, maxima, count_network_pieces(lattice, work.edge_type));
  local_rows_current = false;
}

/* ----------------------------------------------------------------------
   the stored bonds of the ghosts, from their owners (LAMMPS communicates positions, not bonds)
------------------------------------------------------------------------- */

void ComputeCrackCluster::gather_ghost_bonds()
{
  grow_peratom();
  for (int i = 0; i < atom->nlocal; ++i) {
    nstored[i] = atom->num_bond[i];
    for (int m = 0; m < nstored[i]; ++m) {
      stored_partner[i][m] = atom->bond_atom[i][m];
      stored_type[i][m] = atom->bond_type[i][m];
    }
  }
  comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   the lattice this rank sees: each bond once (newton off stores it with both atoms), on the
   atom's canonical local copy (periodic images share one vertex); edge_type gets each edge's
   bond type
------------------------------------------------------------------------- */

void ComputeCrackCluster::build_lattice(bigint maxtag, crack::LocalLattice &lattice,
                                        std::vector<int> &edge_type) const
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  lattice.clear();
  edge_type.clear();
  lattice.join_rhombus = join_rhombus;
  lattice.vertex_owned.resize(nall);
  for (int i = 0; i < nall; ++i) lattice.vertex_owned[i] = i < nlocal;
  const bool newton_bond = force->newton_bond;
  for (int i = 0; i < nall; ++i) {
    if (atom->map(tag[i]) != i) continue;
    for (int m = 0; m < nstored[i]; ++m) {
      const tagint partner = stored_partner[i][m];
      if (!newton_bond && partner < tag[i]) continue;
      const int j = atom->map(partner);
      if (j < 0) {
        if (i < nlocal)
          error->one(FLERR, "Compute crack/cluster: bond atom {} of atom {} is missing", partner,
                     tag[i]);
        continue;
      }
      const int type = stored_type[i][m];
      const int cls = type > 0 ? edge_class[type] : OTHER;
      const unsigned reached = boundary_rows_of(mask[i] | mask[j]);
      if (span_rule == SPAN_REACH) lattice.reaches.push_back(reached);
      lattice.edges.push_back({i, j});
      lattice.keys.push_back(crack::edge_key(tag[i], partner, maxtag));
      lattice.crack.push_back(cls == MATRIX_BROKEN && (mask[i] & groupbit) &&
                              (mask[j] & groupbit) && !(span_rule == SPAN_REACH && reached));
      lattice.owned.push_back(i < nlocal);
      edge_type.push_back(type);
    }
  }
}

/* ----------------------------------------------------------------------
   the springs this rank reports: matrix and interface counts into sums, and area, midpoint and
   sides of each broken matrix spring into the lattice (y of the midpoint into ymid)
------------------------------------------------------------------------- */

void ComputeCrackCluster::measure_owned_springs(crack::LocalLattice &lattice,
                                                const std::vector<int> &edge_type,
                                                std::vector<double> &ymid, double *sums)
{
  const int *mask = atom->mask;
  const int nedge = (int) lattice.edges.size();
  lattice.area.assign(nedge, 0.0);
  lattice.xmid.assign(nedge, 0.0);
  lattice.sides.assign(nedge, 0u);
  ymid.assign(nedge, 0.0);
  for (int e = 0; e < nedge; ++e) {
    if (!lattice.owned[e]) continue;
    const int i = lattice.edges[e][0], j = lattice.edges[e][1];
    const int type = edge_type[e];
    const int cls = type > 0 ? edge_class[type] : OTHER;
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
    if ((cls != MATRIX && cls != MATRIX_BROKEN) || !(mask[i] & groupbit) || !(mask[j] & groupbit))
      continue;
    const double l0 = bond->rest_length(spring_of[type]);
    sums[S_NBONDS] += 1.0;
    sums[S_L0SQ] += l0 * l0;
    deposit_profile(i, j, type);
    if (!lattice.crack[e]) continue;
    sums[S_NBROKEN] += 1.0;
    double mid[3];
    lattice.area[e] = measure_broken_spring(i, j, l0, mid);
    lattice.xmid[e] = mid[0];
    ymid[e] = mid[1];
    for (int s = 0; s < NSIDES; ++s)
      if ((mask[i] & side_bit[s]) && (mask[j] & side_bit[s])) lattice.sides[e] |= SIDE_FLAG[s];
  }
}

/* ----------------------------------------------------------------------
   crack area of a broken spring, and its midpoint: from the atom with the smaller ID and
   wrapped into the box, so that the midpoint does not depend on which atom is a ghost
------------------------------------------------------------------------- */

double ComputeCrackCluster::measure_broken_spring(int i, int j, double l0, double *mid) const
{
  int from;
  double delta[3];
  const double r = spring_delta(i, j, delta, from);
  for (int d = 0; d < 3; ++d) mid[d] = atom->x[from][d] + 0.5 * delta[d];
  domain->remap(mid);
  return crack::crack_area(r * r, l0);
}

/* ----------------------------------------------------------------------
   the spring from the atom with the smaller ID (`from`) to the nearest image of the other, so
   that every rank computes it from the same numbers; returns its length
------------------------------------------------------------------------- */

double ComputeCrackCluster::spring_delta(int i, int j, double *delta, int &from) const
{
  const tagint *tag = atom->tag;
  from = tag[i] < tag[j] ? i : j;
  const int to = from == i ? j : i;
  // closest_image() has the same signature in every supported LAMMPS version
  double image[3];
  double **x = atom->x;
  domain->closest_image(x[from], x[to], image);
  for (int d = 0; d < 3; ++d) delta[d] = image[d] - x[from][d];
  return std::sqrt(delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]);
}

/* ----------------------------------------------------------------------
   the x-strain the outer plies hold the ply at now: the stretch variable's value, 0 without one
------------------------------------------------------------------------- */

double ComputeCrackCluster::held_stretch()
{
  if (stretch_var < 0) return 0.0;
  const double value = input->variable->compute_equal(stretch_var);
  if (!std::isfinite(value) || value <= -1.0)
    error->all(FLERR,
               "Compute crack/cluster: stretch variable {} is {}: it must be a finite "
               "strain > -1",
               stretch_name, value);
  return value;
}

/* ----------------------------------------------------------------------
   one matrix spring (intact or broken) of the ply into the profile: the x-force it carries
   across the lines it spans; a horizontal one also what it would carry in the undamaged ply
   (over its lattice length about its middle), its span strain and the free shrinkage
------------------------------------------------------------------------- */

void ComputeCrackCluster::deposit_profile(int i, int j, int type)
{
  namespace load = pyrocrack::load;
  int from;
  double delta[3];
  const double r = spring_delta(i, j, delta, from);
  const int spring = spring_of[type];
  // the undamaged ply is held at the lattice spacing stretched with the outer plies
  const double r0 = bond->lattice_spacing(spring) * (1.0 + work.stretch);
  const double l0 = bond->rest_length(spring);
  const double xa = atom->x[from][0] + std::min(0.0, delta[0]);
  const double xb = atom->x[from][0] + std::max(0.0, delta[0]);
  const double scale = work.force_scale;
  auto &sums = work.profile;
  bool fits = true;
  const auto add = [&](int index, double value) {
    fits &= sums.add(index, value);
  };

  const double carried = load::axial_force(bond->tension(type, r), delta[0], r) / scale;
  bins.for_each_overlap(xa, xb, [&](int b, double f) {
    add(PROFILE_SUMS * b + P_CARRIED, carried * f);
  });
  if (load::is_horizontal(delta[0], delta[1])) {
    const double undamaged =
        load::undamaged_tension(bond->spring_stiffness(spring), r0, l0) / scale;
    const double middle = 0.5 * (xa + xb);
    bins.for_each_overlap(middle - 0.5 * r0, middle + 0.5 * r0, [&](int b, double f) {
      add(PROFILE_SUMS * b + P_UNDAMAGED, undamaged * f);
    });
    const double strain = load::span_strain(xb - xa, r0);
    const double shrinkage = load::free_shrinkage(r0, l0);
    const int row = rows.of(atom->x[from][1] + 0.5 * delta[1]);
    bins.for_each_overlap(xa, xb, [&](int b, double f) {
      add(profile_index(row, b, R_STRAIN), strain * f);
      add(profile_index(row, b, R_SHRINKAGE), shrinkage * f);
      add(profile_index(row, b, R_COVERED), f);
    });
  }
  if (!fits)
    error->one(FLERR,
               "Compute crack/cluster: the spring between atoms {} and {} is too long or "
               "too loaded for the profile (length {})",
               atom->tag[i], atom->tag[j], r);
}

/* ----------------------------------------------------------------------
   one interface spring into the bin of its ply atom (what: I_TOP_INTACT, ...)
------------------------------------------------------------------------- */

void ComputeCrackCluster::deposit_interface(int ply_atom, int what)
{
  double x[3] = {atom->x[ply_atom][0], atom->x[ply_atom][1], atom->x[ply_atom][2]};
  domain->remap(x);
  work.profile.add(interface_index(bins.of(x[0]), what), 1.0);
}

/* ----------------------------------------------------------------------
   the debonds beside a segmentation crack by relief, per interface, at least
   delamination_length ply thicknesses t long
------------------------------------------------------------------------- */

void ComputeCrackCluster::find_delaminations(double t)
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

void ComputeCrackCluster::reduce_profile()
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
   one whole crack into the counts and the closed area (sums) and into the largest crack and
   the outermost segmentation cracks (maxes)
------------------------------------------------------------------------- */

void ComputeCrackCluster::tally_crack(const crack::Piece &piece, double *sums, double *maxes) const
{
  sums[S_NCRACKS] += 1.0;
  if (crack::is_open(piece.sides, outside))
    sums[S_NOPEN] += 1.0;
  else
    sums[S_AREA_CLOSED] += piece.area;
  maxes[M_LARGEST] = std::max(maxes[M_LARGEST], piece.size);
  if (crack::is_segmentation(piece.sides)) {
    sums[S_NSEG] += 1.0;
    maxes[M_SEG_XMAX] = std::max(maxes[M_SEG_XMAX], piece.xsum / piece.size);
    maxes[M_SEG_MINUS_XMIN] = std::max(maxes[M_SEG_MINUS_XMIN], -piece.xsum / piece.size);
  }
}

/* ----------------------------------------------------------------------
   boundary rows and columns: atom counts and coordinate sums for their mean positions
------------------------------------------------------------------------- */

void ComputeCrackCluster::tally_side_atoms(double *sums) const
{
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (mask[i] & groupbit) sums[S_GROUP_ATOMS] += 1.0;
    for (int s = 0; s < NSIDES; ++s)
      if (mask[i] & side_bit[s]) {
        sums[S_SIDE_COUNT + s] += 1.0;
        sums[S_SIDE_SUM + s] += atom->x[i][s < LEFT ? 1 : 0];
      }
  }
}

/* ----------------------------------------------------------------------
   the global vector from the reduced sums and maxima and the intact-network count
------------------------------------------------------------------------- */

void ComputeCrackCluster::fill_global_vector(const double *total, const double *maxima,
                                             const std::array<double, 2> &network_pieces)
{
  auto mean = [&](int s) {
    return total[S_SIDE_COUNT + s] > 0.0 ? total[S_SIDE_SUM + s] / total[S_SIDE_COUNT + s] : 0.0;
  };
  const double thickness_measured = mean(TOP) - mean(BOTTOM);
  const double width = periodic_x ? domain->xprd : mean(RIGHT) - mean(LEFT);
  const double t = thickness_user > 0.0 ? thickness_user : thickness_measured;
  const double l = length_user > 0.0 ? length_user : width;
  const double atoms_per_row = 0.5 * (total[S_SIDE_COUNT + TOP] + total[S_SIDE_COUNT + BOTTOM]);
  const double rows = periodic_x
      ? (atoms_per_row > 0.0 ? total[S_GROUP_ATOMS] / atoms_per_row : 0.0)
      : 0.5 * (total[S_SIDE_COUNT + LEFT] + total[S_SIDE_COUNT + RIGHT]);
  const double mean_l0sq = total[S_NBONDS] > 0.0 ? total[S_L0SQ] / total[S_NBONDS] : 0.0;

  const double area = thickness_measured * width;
  const double area0 = crack::stress_free_area(atoms_per_row, rows, mean_l0sq, periodic_x);
  const double area_closed = total[S_AREA_CLOSED];
  const double area_open = crack::open_area(area, area0, area_closed);
  auto per_area = [&](double a) {
    return area > 0.0 ? a / area : 0.0;
  };
  auto ratio = [](double a, double b) {
    return b > 0.0 ? a / b : 0.0;
  };

  vector[V_NBONDS] = total[S_NBONDS];
  vector[V_NBROKEN] = total[S_NBROKEN];
  vector[V_FRACTION] = ratio(total[S_NBROKEN], total[S_NBONDS]);
  vector[V_NCRACKS] = total[S_NCRACKS];
  vector[V_NOPEN] = total[S_NOPEN];
  const double nrelief = (double) work.relief.size();
  const bool by_relief = segmentation_rule == SEG_RELIEF;
  vector[V_NSEG] = by_relief ? nrelief : total[S_NSEG];
  vector[V_SEG_DENSITY] = ratio(vector[V_NSEG] * t, l);
  vector[V_LARGEST] = maxima[M_LARGEST];
  vector[V_AREA] = area;
  vector[V_AREA0] = area0;
  vector[V_AREA_CLOSED] = area_closed;
  vector[V_AREA_OPEN] = area_open;
  vector[V_POROSITY] = per_area(area - area0);
  vector[V_POROSITY_CLOSED] = per_area(area_closed);
  vector[V_POROSITY_OPEN] = per_area(area_open);
  find_delaminations(t);
  const double top_length = pyrocrack::delamination::total_length(work.delaminations[0]);
  const double bottom_length = pyrocrack::delamination::total_length(work.delaminations[1]);
  vector[V_DELAM_TOP] = total[S_IFACE_TOP_BROKEN];
  vector[V_DELAM_TOP_LENGTH] = top_length;
  vector[V_DELAM_BOTTOM] = total[S_IFACE_BOTTOM_BROKEN];
  vector[V_DELAM_BOTTOM_LENGTH] = bottom_length;
  const double spacing = by_relief
      ? (work.relief.empty() ? crack::mean_spacing(0.0, 0.0, 0.0, periodic_x ? l : 0.0)
                             : crack::mean_spacing(work.relief.front().x, work.relief.back().x,
                                                   nrelief, periodic_x ? l : 0.0))
      : crack::mean_spacing(-maxima[M_SEG_MINUS_XMIN], maxima[M_SEG_XMAX], total[S_NSEG],
                            periodic_x ? l : 0.0);
  vector[V_SPACING] = t > 0.0 ? spacing / t : spacing;
  vector[V_THICKNESS] = t;
  vector[V_LENGTH] = l;
  vector[V_PIECES] = network_pieces[0];
  vector[V_SEGMENTS] = network_pieces[1];

  double carried = 0.0, undamaged = 0.0, ply_bins = 0.0, relieved_bins = 0.0;
  for (int b = 0; b < bins.count; ++b) {
    carried += work.profile.value(PROFILE_SUMS * b + P_CARRIED);
    undamaged += work.profile.value(PROFILE_SUMS * b + P_UNDAMAGED);
    if (std::isnan(work.strain[b])) continue;
    ply_bins += 1.0;
    if (work.strain[b] <= -relief.relaxed) relieved_bins += 1.0;
  }
  vector[V_LOAD] = undamaged > 0.0 ? carried / undamaged : 1.0;
  vector[V_NSEG_RELIEF] = nrelief;
  vector[V_SEG_DENSITY_RELIEF] = ratio(nrelief * t, l);
  vector[V_NSEG_CLUSTER] = total[S_NSEG];
  vector[V_SEG_DENSITY_CLUSTER] = ratio(total[S_NSEG] * t, l);
  vector[V_RELIEVED] = ratio(relieved_bins, ply_bins);
  vector[V_NDELAM] = (double) (work.delaminations[0].size() + work.delaminations[1].size());
  vector[V_DELAMINATED] = ratio(top_length + bottom_length, 2.0 * l);
  // the integral of the x-force its matrix springs carry over the ply's length (the bins hold
  // its means: the end bins, partly empty, count by what they hold), over that length and the
  // height its rows take (rows times their mean spacing: the area per fibre is then that of
  // the lattice, and the undamaged ply gives E times its strain)
  const double row_height = rows > 1.0 ? thickness_measured / (rows - 1.0) : 0.0;
  vector[V_STRESS] = ratio(carried * bins.width * work.force_scale, width * rows * row_height);
}

/* ----------------------------------------------------------------------
   the global array: per bin its centre, the load fraction, the load, the strain over the free
   shrinkage, in the bins of a counted crack by relief its number (1, 2, ... along x) and the
   x per unit height of the cut it was found on (0: vertical), elsewhere 0
------------------------------------------------------------------------- */

void ComputeCrackCluster::fill_profile_rows()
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

/* ----------------------------------------------------------------------
   the local array: one row per broken matrix spring this rank owns, with the crack it belongs
   to; crack_atoms keeps the row's atoms for the per-atom vector. Made once per analysis, and
   only when the local or the per-atom output asks (thermo needs the global vector alone)
------------------------------------------------------------------------- */

void ComputeCrackCluster::fill_local_rows()
{
  if (local_rows_current) return;
  local_rows_current = true;
  const crack::LocalLattice &lattice = work.lattice;
  const crack::LocalPieces &local = *work.pieces;
  const crack::MergedCracks &merged = work.merged;
  const std::vector<double> &ymid = work.ymid;
  std::vector<const crack::Piece *> crack_of_piece(local.pieces.size());
  for (std::size_t p = 0; p < local.pieces.size(); ++p)
    crack_of_piece[p] = local.crosses[p] ? &merged.cracks[merged.crack_of.at(local.pieces[p].id)]
                                         : &local.pieces[p];

  const int nedge = (int) lattice.edges.size();
  nlocal_rows = 0;
  for (int e = 0; e < nedge; ++e)
    if (local.piece_of_edge[e] >= 0) ++nlocal_rows;
  if (nlocal_rows > maxlocal) {
    // with room to grow: cracks grow by a few springs per analysis, and a fresh allocation of
    // this size costs its pages anew each time
    maxlocal = nlocal_rows + nlocal_rows / 4 + 64;
    memory->destroy(local_rows);
    memory->create(local_rows, maxlocal, NLOCAL_COLS, "crack/cluster:local_rows");
  }
  crack_atoms.resize(2 * nlocal_rows);

  const tagint *tag = atom->tag;
  int row = 0;
  for (int e = 0; e < nedge; ++e) {
    const int p = local.piece_of_edge[e];
    if (p < 0) continue;
    const int i = lattice.edges[e][0], j = lattice.edges[e][1];
    const crack::Piece &c = *crack_of_piece[p];
    double *out = local_rows[row];
    out[L_ATOM1] = std::min(tag[i], tag[j]);
    out[L_ATOM2] = std::max(tag[i], tag[j]);
    out[L_CRACK] = (double) c.id;
    out[L_SEGMENTATION] = crack::is_segmentation(c.sides) ? 1.0 : 0.0;
    out[L_OPEN] = crack::is_open(c.sides, outside) ? 1.0 : 0.0;
    out[L_AREA] = lattice.area[e];
    out[L_XMID] = lattice.xmid[e];
    out[L_YMID] = ymid[e];
    crack_atoms[2 * row] = i;
    crack_atoms[2 * row + 1] = j;
    ++row;
  }
}

/* ---------------------------------------------------------------------- */

int ComputeCrackCluster::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                           int * /*pbc*/)
{
  int m = 0;
  for (int ii = 0; ii < n; ++ii) {
    const int j = list[ii];
    buf[m++] = nstored[j];
    for (int k = 0; k < nstored[j]; ++k) {
      buf[m++] = ubuf(stored_partner[j][k]).d;
      buf[m++] = stored_type[j][k];
    }
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    nstored[i] = (int) buf[m++];
    for (int k = 0; k < nstored[i]; ++k) {
      stored_partner[i][k] = (tagint) ubuf(buf[m++]).i;
      stored_type[i][k] = (int) buf[m++];
    }
  }
}

int ComputeCrackCluster::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; ++i) buf[i] = crack_of_atom[first + i];
  return n;
}

void ComputeCrackCluster::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; ++i) crack_of_atom[list[i]] = std::min(crack_of_atom[list[i]], buf[i]);
}

/* ---------------------------------------------------------------------- */

double ComputeCrackCluster::memory_usage()
{
  return (double) nmax *
      (4.0 * sizeof(double) + sizeof(int) + maxbond * (sizeof(tagint) + sizeof(int))) +
      (double) maxlocal * NLOCAL_COLS * sizeof(double) +
      (double) crack_atoms.capacity() * sizeof(int) +
      (double) bins.count * NARRAY_COLS * sizeof(double) + work.memory_usage();
}

double ComputeCrackCluster::Workspace::memory_usage() const
{
  using crack::bytes_of;
  return lattice.memory_usage() + bytes_of(edge_type) + bytes_of(ymid) + cracks.memory_usage() +
      network.memory_usage() + bytes_of(member) + bytes_of(intact) + bytes_of(tag) +
      bytes_of(vertex_sides) + bytes_of(merged.cracks) +
      (double) profile.size() * sizeof(std::int64_t) + bytes_of(profile_total) + bytes_of(load) +
      bytes_of(strain) + bytes_of(row_strain) + bytes_of(row_shrinkage) + bytes_of(relief);
}
