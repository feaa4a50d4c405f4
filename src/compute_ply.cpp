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

#include "compute_ply.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"

#include "pyrocrack_bond_styles.h"
#include "pyrocrack_crack_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
namespace crack = pyrocrack::crack;

namespace {
const char *const SIDE_NAME[ComputePly::NSIDES] = {"top", "bottom", "left", "right"};
}    // namespace

const char *ComputePly::side_name(int side)
{
  return SIDE_NAME[side];
}

int ComputePly::side_index(const char *word)
{
  for (int s = 0; s < NSIDES; ++s)
    if (strcmp(word, SIDE_NAME[s]) == 0) return s;
  return -1;
}

/* ---------------------------------------------------------------------- */

ComputePly::ComputePly(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bond_style(nullptr), springs(nullptr), side_bit{}, thickness_user(0.0),
    length_user(0.0), periodic_x(false)
{
  if (atom->avec->bonds_allow == 0)
    error->all(FLERR, "Compute {}: requires an atom style with bonds", style);
  const int ntypes = atom->nbondtypes;
  matrix_listed.assign(ntypes + 1, 0);
  interface_listed.assign(ntypes + 1, 0);

  const auto side = [this](int &iarg, int narg, char **arg) {
    const char *name = value_of(iarg, narg, arg);
    if (group->find(name) < 0)
      error->all(FLERR, iarg + 1, "Compute {}: group {} for side {} does not exist", style, name,
                 arg[iarg]);
    side_group[side_index(arg[iarg])] = name;
    iarg += 2;
  };
  const auto extent = [this](int &iarg, int narg, char **arg) {
    const double value = utils::numeric(FLERR, value_of(iarg, narg, arg), false, this->lmp);
    if (value <= 0.0) error->all(FLERR, iarg + 1, "Compute {}: {} must be > 0", style, arg[iarg]);
    (strcmp(arg[iarg], "thickness") == 0 ? thickness_user : length_user) = value;
    iarg += 2;
  };
  keywords = {
      {"matrix",
       [this](int &iarg, int narg, char **arg) {
         parse_types(++iarg, narg, arg, matrix_listed, "matrix");
       }},
      {"interface",
       [this](int &iarg, int narg, char **arg) {
         parse_types(++iarg, narg, arg, interface_listed, "interface");
       }},
      {"top", side},
      {"bottom", side},
      {"left", side},
      {"right", side},
      {"thickness", extent},
      {"length", extent},
  };
}

/* ----------------------------------------------------------------------
   the keywords: one table drives the parser, the test for where a list of values ends, and the
   refusal of a keyword given twice
------------------------------------------------------------------------- */

bool ComputePly::is_keyword(const char *word) const
{
  for (const Keyword &k : keywords)
    if (strcmp(word, k.name) == 0) return true;
  return false;
}

void ComputePly::parse_keywords(int narg, char **arg)
{
  std::vector<std::string> given;
  int iarg = 3;
  while (iarg < narg) {
    const Keyword *found = nullptr;
    for (const Keyword &k : keywords)
      if (strcmp(arg[iarg], k.name) == 0) found = &k;
    if (!found) error->all(FLERR, iarg, "Compute {}: unknown keyword {}", style, arg[iarg]);
    if (std::find(given.begin(), given.end(), found->name) != given.end())
      error->all(FLERR, iarg, "Compute {}: keyword {} is given twice", style, found->name);
    given.emplace_back(found->name);
    found->parse(iarg, narg, arg);
  }
  check_sides_given();
}

// the one value after keyword arg[iarg]
const char *ComputePly::value_of(int iarg, int narg, char **arg) const
{
  if (iarg + 2 > narg)
    utils::missing_cmd_args(FLERR, fmt::format("compute {} {}", style, arg[iarg]), error);
  return arg[iarg + 1];
}

// which of `choices` the value after keyword arg[iarg] is
int ComputePly::choice_of(int iarg, int narg, char **arg,
                          const std::vector<const char *> &choices) const
{
  const char *value = value_of(iarg, narg, arg);
  for (std::size_t c = 0; c < choices.size(); ++c)
    if (strcmp(value, choices[c]) == 0) return (int) c;
  std::string allowed = choices[0];
  for (std::size_t c = 1; c < choices.size(); ++c)
    allowed += (c + 1 == choices.size() ? " or " : ", ") + std::string(choices[c]);
  error->all(FLERR, iarg + 1, "Compute {}: {} must be {}, not {}", style, arg[iarg], allowed,
             value);
  return -1;
}

double ComputePly::fraction_of(int iarg, int narg, char **arg) const
{
  const double value = utils::numeric(FLERR, value_of(iarg, narg, arg), false, lmp);
  if (value <= 0.0 || value > 1.0)
    error->all(FLERR, iarg + 1, "Compute {}: {} must be in (0, 1], not {}", style, arg[iarg],
               value);
  return value;
}

void ComputePly::parse_types(int &iarg, int narg, char **arg, std::vector<char> &listed,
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
    error->all(FLERR, first - 1, "Compute {}: {} needs one or more bond types", style, what);
}

void ComputePly::check_sides_given()
{
  if (side_group[TOP].empty() || side_group[BOTTOM].empty())
    error->all(FLERR, "Compute {}: needs the top and bottom groups (keywords top, bottom)", style);
  if (side_group[LEFT].empty() != side_group[RIGHT].empty())
    error->all(FLERR, "Compute {}: needs both the left and the right group, or neither", style);
  for (int s = 0; s < NSIDES; ++s)
    for (int other = s + 1; other < NSIDES; ++other)
      if (!side_group[s].empty() && side_group[s] == side_group[other])
        error->all(FLERR, "Compute {}: sides {} and {} name the same group {}", style, SIDE_NAME[s],
                   SIDE_NAME[other], side_group[s]);
  for (int t = 1; t <= atom->nbondtypes; ++t)
    if (matrix_listed[t] && interface_listed[t])
      error->all(FLERR, "Compute {}: bond type {} is listed as matrix and as interface", style, t);
}

/* ---------------------------------------------------------------------- */

void ComputePly::init()
{
  springs = pyrocrack::spring_lattice_of(force, &bond_style);
  if (!springs)
    error->all(FLERR,
               "Compute {}: requires a bond style that offers its springs (bond_style "
               "spring/weibull, alone or in hybrid), not {}",
               style, force->bond_style ? force->bond_style : "none");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "Compute {}: does not support molecule templates", style);
  if (domain->dimension != 2)
    error->all(FLERR, "Compute {}: requires a 2d simulation (dimension 2)", style);
  if (domain->yperiodic)
    error->all(FLERR, "Compute {}: needs a non-periodic y boundary (the ply thickness)", style);
  periodic_x = domain->xperiodic;
  if (side_group[LEFT].empty() && !periodic_x)
    error->all(FLERR, "Compute {}: needs the left and right groups unless x is periodic", style);
  if (!side_group[LEFT].empty() && periodic_x)
    error->all(FLERR, "Compute {}: left and right groups need a non-periodic x boundary", style);
  for (int s = 0; s < NSIDES; ++s) {
    if (side_group[s].empty()) continue;
    const int igroup_side = group->find(side_group[s]);
    if (igroup_side < 0)
      error->all(FLERR, "Compute {}: group {} for side {} does not exist", style, side_group[s],
                 SIDE_NAME[s]);
    side_bit[s] = group->bitmask[igroup_side];
  }
  check_side_groups();
  classify_bond_types();
}

// The areas count atoms of the side groups as atoms per row and rows (stress_free_area()): a
// group that is empty, lies outside the ply, or is ragged against its opposite side would give
// silent nonsense, so stop and name it. Opposite sides differ by at most one atom (the rows of a
// triangular lattice alternate between n and n - 1 atoms).
void ComputePly::check_side_groups()
{
  for (int s = 0; s < NSIDES; ++s) {
    if (side_group[s].empty()) continue;
    const int igroup_side = group->find(side_group[s]);
    const bigint atoms = group->count(igroup_side);
    if (atoms == 0)
      error->all(FLERR, "Compute {}: group {} for side {} is empty", style, side_group[s],
                 SIDE_NAME[s]);
    bigint mine = 0, outside_ply = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & side_bit[s]) && !(atom->mask[i] & groupbit)) ++mine;
    MPI_Allreduce(&mine, &outside_ply, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (outside_ply > 0)
      error->all(FLERR,
                 "Compute {}: {} atoms of group {} for side {} are not in the compute group {}",
                 style, outside_ply, side_group[s], SIDE_NAME[s], group->names[igroup]);
  }
  for (const auto &pair : {std::array<int, 2>{TOP, BOTTOM}, std::array<int, 2>{LEFT, RIGHT}}) {
    if (side_group[pair[0]].empty()) continue;
    const bigint a = group->count(group->find(side_group[pair[0]]));
    const bigint b = group->count(group->find(side_group[pair[1]]));
    if (std::abs(a - b) > 1)
      error->all(FLERR,
                 "Compute {}: side groups {} ({} atoms) and {} ({} atoms) are not the two ends "
                 "of the same rows: one atom per row in left and right, one row in top and bottom",
                 style, side_group[pair[0]], a, side_group[pair[1]], b);
  }
}

// Which bond types are matrix or interface springs, intact or broken, and whose rest length a
// broken spring refers to. Redone at every init(): bond_coeff may change between runs.
void ComputePly::classify_bond_types()
{
  const int ntypes = atom->nbondtypes;
  const bool matrix_given =
      std::find(matrix_listed.begin(), matrix_listed.end(), 1) != matrix_listed.end();
  edge_class.assign(ntypes + 1, OTHER);
  spring_of.assign(ntypes + 1, 0);
  for (int t = 1; t <= ntypes; ++t) {
    if ((matrix_listed[t] || interface_listed[t]) && !springs->is_spring(t))
      error->all(FLERR, "Compute {}: bond type {} is not a spring type of bond style {}", style, t,
                 force->bond_style);
    if (!springs->is_spring(t)) continue;
    if (interface_listed[t])
      edge_class[t] = INTERFACE;
    else if (matrix_listed[t] || !matrix_given)
      edge_class[t] = MATRIX;
    spring_of[t] = t;
  }

  for (int t = 1; t <= ntypes; ++t) {
    if (edge_class[t] != MATRIX && edge_class[t] != INTERFACE) continue;
    const int broken = springs->broken_type_of(t);
    const int want = edge_class[t] == MATRIX ? MATRIX_BROKEN : INTERFACE_BROKEN;
    if (edge_class[broken] != OTHER && edge_class[broken] != want)
      error->all(FLERR,
                 "Compute {}: broken bond type {} of spring type {} is also a spring or the "
                 "broken type of another class of springs",
                 style, broken, t);
    edge_class[broken] = want;
    spring_of[broken] = springs->spring_type_of(broken);
  }
  bool any_matrix = false;
  for (int t = 1; t <= ntypes; ++t) any_matrix |= edge_class[t] == MATRIX;
  if (!any_matrix) error->all(FLERR, "Compute {}: no matrix spring types", style);
}

/* ----------------------------------------------------------------------
   boundary rows and columns: atom counts and coordinate sums for their mean positions
------------------------------------------------------------------------- */

void ComputePly::tally_side_atoms(double *sums) const
{
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (mask[i] & groupbit) sums[GROUP_ATOMS] += 1.0;
    for (int s = 0; s < NSIDES; ++s)
      if (mask[i] & side_bit[s]) {
        sums[SIDE_COUNT + s] += 1.0;
        sums[SIDE_SUM + s] += atom->x[i][s < LEFT ? 1 : 0];
      }
  }
}

ComputePly::Extent ComputePly::extent_of(const double *total) const
{
  auto mean = [&](int s) {
    return total[SIDE_COUNT + s] > 0.0 ? total[SIDE_SUM + s] / total[SIDE_COUNT + s] : 0.0;
  };
  Extent e;
  e.thickness_measured = mean(TOP) - mean(BOTTOM);
  e.width = periodic_x ? domain->xprd : mean(RIGHT) - mean(LEFT);
  e.t = thickness_user > 0.0 ? thickness_user : e.thickness_measured;
  e.l = length_user > 0.0 ? length_user : e.width;
  e.atoms_per_row = 0.5 * (total[SIDE_COUNT + TOP] + total[SIDE_COUNT + BOTTOM]);
  e.rows = periodic_x ? (e.atoms_per_row > 0.0 ? total[GROUP_ATOMS] / e.atoms_per_row : 0.0)
                      : 0.5 * (total[SIDE_COUNT + LEFT] + total[SIDE_COUNT + RIGHT]);
  return e;
}

unsigned ComputePly::boundary_rows_of(int mask) const
{
  return ((mask & side_bit[TOP]) ? crack::TOP : 0u) |
      ((mask & side_bit[BOTTOM]) ? crack::BOTTOM : 0u);
}

double ComputePly::spring_delta(int i, int j, double *delta, int &from) const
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
