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
   and the boundary-crossing pieces of all ranks.
------------------------------------------------------------------------- */

#include "compute_crack_cluster.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include "pyrocrack_crack_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
namespace crack = pyrocrack::crack;

namespace {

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
  V_SPACING,
  V_THICKNESS,
  V_LENGTH,
  V_PIECES,
  V_SEGMENTS,
  NVECTOR
};

// local array columns
enum { L_ATOM1, L_ATOM2, L_CRACK, L_SEGMENTATION, L_OPEN, L_AREA, L_XMID, L_YMID, NLOCAL_COLS };

// global sums, one MPI_Allreduce: the sides' tallies (ComputePly) first
enum {
  S_SIDES,
  S_NBONDS = S_SIDES + ComputePly::NSIDE_SUMS,
  S_NBROKEN,
  S_L0SQ,
  S_NCRACKS,
  S_NOPEN,
  S_NSEG,
  S_AREA_CLOSED,
  NSUMS
};

// global maxima, one MPI_Allreduce: the smallest position enters negated
enum { M_LARGEST, M_SEG_XMAX, M_SEG_MINUS_XMIN, NMAXES };

constexpr double NO_CRACK = std::numeric_limits<double>::max();
constexpr unsigned SIDE_FLAG[ComputePly::NSIDES] = {crack::TOP, crack::BOTTOM, crack::LEFT,
                                                    crack::RIGHT};

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeCrackCluster::ComputeCrackCluster(LAMMPS *lmp, int narg, char **arg) :
    ComputePly(lmp, narg, arg), outside(0u), outside_given(false), span_rule(SPAN_INSIDE),
    join_rhombus(false), analysed_step(-1), nmax(0), maxbond(0), nstored(nullptr),
    stored_partner(nullptr), stored_type(nullptr), crack_of_atom(nullptr), maxlocal(0),
    local_rows(nullptr), nlocal_rows(0), local_rows_current(false)
{
  keywords.push_back({"outside", [this](int &iarg, int narg, char **arg) {
                        parse_outside(iarg, narg, arg);
                      }});
  keywords.push_back({"join", [this](int &iarg, int narg, char **arg) {
                        join_rhombus = choice_of(iarg, narg, arg, {"triangle", "rhombus"}) == 1;
                        iarg += 2;
                      }});
  keywords.push_back({"span", [this](int &iarg, int narg, char **arg) {
                        span_rule = choice_of(iarg, narg, arg, {"inside", "reach"}) == 0
                            ? SPAN_INSIDE
                            : SPAN_REACH;
                        iarg += 2;
                      }});
  parse_keywords(narg, arg);

  for (int s = 0; s < NSIDES; ++s)
    if ((outside & SIDE_FLAG[s]) && side_group[s].empty())
      error->all(FLERR, "Compute crack/cluster: outside side {} has no group (keyword {})",
                 side_name(s), side_name(s));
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
}

ComputeCrackCluster::~ComputeCrackCluster()
{
  memory->destroy(vector);
  memory->destroy(nstored);
  memory->destroy(stored_partner);
  memory->destroy(stored_type);
  memory->destroy(crack_of_atom);
  memory->destroy(local_rows);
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

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::init()
{
  ComputePly::init();
  if (join_rhombus) require_rhombus_ghosts();
  // per ghost: the count, then (partner, type) of every stored bond
  comm_forward = 1 + 2 * atom->bond_per_atom;
  analysed_step = -1;
}

// join rhombus looks one triangle beyond a spring: the far corner of that rhombus lies sqrt(3)
// spring lengths from the spring's atoms, and a rank must see it as a ghost
void ComputeCrackCluster::require_rhombus_ghosts()
{
  double longest = 0.0;
  for (int t = 1; t <= atom->nbondtypes; ++t)
    if (edge_class[t] == MATRIX) longest = std::max(longest, bond_style->equilibrium_distance(t));
  const double needed = 1.1 * std::sqrt(3.0) * longest;
  if (comm->get_comm_cutoff() < needed)
    error->all(FLERR,
               "Compute crack/cluster: join rhombus needs a ghost cutoff of at least {:.4g} "
               "(comm_modify cutoff), not {:.4g}",
               needed, comm->get_comm_cutoff());
}

void ComputeCrackCluster::setup()
{
  // a new run may follow displace_atoms or set at the same timestep, or group and create_bonds
  analysed_step = -1;
  work.lattice.topology = 0;
}

/* ---------------------------------------------------------------------- */

void ComputeCrackCluster::compute_vector()
{
  invoked_vector = update->ntimestep;
  analyse();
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
    intact[e] = class_of(edge_type[e]) == MATRIX;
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
  measure_owned_springs(lattice, work.edge_type, work.ymid, sums);

  const auto &local = work.cracks.crack_pieces(lattice);
  work.pieces = &local;
  work.merged = merge_across_ranks(local);
  const auto &merged = work.merged;
  // a piece that does not cross to another rank is a whole crack
  for (std::size_t p = 0; p < local.pieces.size(); ++p)
    if (!local.crosses[p]) tally_crack(local.pieces[p], sums, maxes);
  tally_side_atoms(sums + S_SIDES);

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
                                        std::vector<int> &edge_type)
{
  const Workspace::Key key = lattice_key(maxtag);
  if (lattice.topology != 0 && key == work.built_from) {
    refresh_edge_types(lattice, edge_type);
    return;
  }
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  lattice.clear();
  edge_type.clear();
  work.edge_slot.clear();
  work.may_crack.clear();
  lattice.join_rhombus = join_rhombus;
  lattice.vertex_owned.resize(nall);
  for (int i = 0; i < nall; ++i) lattice.vertex_owned[i] = i < nlocal;
  const bool newton_bond = force->newton_bond;
  for (int i = 0; i < nall; ++i) {
    if (local_index(tag[i]) != i) continue;
    for (int m = 0; m < nstored[i]; ++m) {
      const tagint partner = stored_partner[i][m];
      if (!newton_bond && partner < tag[i]) continue;
      const int j = local_index(partner);
      if (j < 0) {
        if (i < nlocal)
          error->one(FLERR, "Compute crack/cluster: bond atom {} of atom {} is missing", partner,
                     tag[i]);
        continue;
      }
      const unsigned reached = boundary_rows_of(mask[i] | mask[j]);
      if (span_rule == SPAN_REACH) lattice.reaches.push_back(reached);
      lattice.edges.push_back({i, j});
      lattice.keys.push_back(crack::edge_key(tag[i], partner, maxtag));
      lattice.owned.push_back(i < nlocal);
      work.edge_slot.push_back({i, m});
      work.may_crack.push_back((mask[i] & groupbit) && (mask[j] & groupbit) &&
                               !(span_rule == SPAN_REACH && reached));
    }
  }
  lattice.crack.resize(lattice.edges.size());
  edge_type.resize(lattice.edges.size());
  refresh_edge_types(lattice, edge_type);
  lattice.rebuilt();
  work.built_from = key;
}

/* ----------------------------------------------------------------------
   what the lattice is built from: the atoms this rank sees as LAMMPS last indexed them (a
   neighbour list build is where atoms move between ranks, are sorted and ghosts are made) and
   their stored bonds (count and partners: fixes that make or delete bonds)
------------------------------------------------------------------------- */

ComputeCrackCluster::Workspace::Key ComputeCrackCluster::lattice_key(bigint maxtag) const
{
  Workspace::Key key{neighbor->ncalls, maxtag, 0, 0, atom->nlocal, atom->nghost};
  for (int i = 0; i < atom->nlocal + atom->nghost; ++i) {
    key.stored_bonds += nstored[i];
    for (int m = 0; m < nstored[i]; ++m) key.partner_sum += stored_partner[i][m];
  }
  return key;
}

/* ----------------------------------------------------------------------
   each edge's bond type and crack flag from its stored bond now (springs break into other types)
------------------------------------------------------------------------- */

void ComputeCrackCluster::refresh_edge_types(crack::LocalLattice &lattice,
                                             std::vector<int> &edge_type) const
{
  for (std::size_t e = 0; e < lattice.edges.size(); ++e) {
    const auto &slot = work.edge_slot[e];
    const int type = stored_type[slot[0]][slot[1]];
    edge_type[e] = type;
    lattice.crack[e] = work.may_crack[e] && class_of(type) == MATRIX_BROKEN;
  }
}

/* ----------------------------------------------------------------------
   the springs this rank reports: matrix counts into sums, and area, midpoint and sides of each
   broken matrix spring into the lattice (y of the midpoint into ymid)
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
    const int cls = class_of(type);
    if ((cls != MATRIX && cls != MATRIX_BROKEN) || !(mask[i] & groupbit) || !(mask[j] & groupbit))
      continue;
    const double l0 = springs->rest_length(spring_of[type]);
    sums[S_NBONDS] += 1.0;
    sums[S_L0SQ] += l0 * l0;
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
   the global vector from the reduced sums and maxima and the intact-network count
------------------------------------------------------------------------- */

void ComputeCrackCluster::fill_global_vector(const double *total, const double *maxima,
                                             const std::array<double, 2> &network_pieces)
{
  const Extent extent = extent_of(total + S_SIDES);
  const double t = extent.t, l = extent.l;
  const double mean_l0sq = total[S_NBONDS] > 0.0 ? total[S_L0SQ] / total[S_NBONDS] : 0.0;

  const double area = extent.thickness_measured * extent.width;
  const double area0 =
      crack::stress_free_area(extent.atoms_per_row, extent.rows, mean_l0sq, periodic_x);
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
  vector[V_NSEG] = total[S_NSEG];
  vector[V_SEG_DENSITY] = ratio(total[S_NSEG] * t, l);
  vector[V_LARGEST] = maxima[M_LARGEST];
  vector[V_AREA] = area;
  vector[V_AREA0] = area0;
  vector[V_AREA_CLOSED] = area_closed;
  vector[V_AREA_OPEN] = area_open;
  vector[V_POROSITY] = per_area(area - area0);
  vector[V_POROSITY_CLOSED] = per_area(area_closed);
  vector[V_POROSITY_OPEN] = per_area(area_open);
  const double spacing = crack::mean_spacing(-maxima[M_SEG_MINUS_XMIN], maxima[M_SEG_XMAX],
                                             total[S_NSEG], periodic_x ? l : 0.0);
  vector[V_SPACING] = t > 0.0 ? spacing / t : spacing;
  vector[V_THICKNESS] = t;
  vector[V_LENGTH] = l;
  vector[V_PIECES] = network_pieces[0];
  vector[V_SEGMENTS] = network_pieces[1];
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
  return (double) nmax * (sizeof(double) + sizeof(int) + maxbond * (sizeof(tagint) + sizeof(int))) +
      (double) maxlocal * NLOCAL_COLS * sizeof(double) +
      (double) crack_atoms.capacity() * sizeof(int) + work.memory_usage();
}

double ComputeCrackCluster::Workspace::memory_usage() const
{
  using crack::bytes_of;
  return lattice.memory_usage() + bytes_of(edge_type) + bytes_of(ymid) + bytes_of(edge_slot) +
      bytes_of(may_crack) + cracks.memory_usage() + network.memory_usage() + bytes_of(member) +
      bytes_of(intact) + bytes_of(tag) + bytes_of(vertex_sides) + bytes_of(merged.cracks);
}
