/* -*- c++ -*- ----------------------------------------------------------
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
   Crack clusters on the dual (honeycomb) lattice of a triangular spring
   network, and the porosity balance of the paper, free of LAMMPS so that
   they are tested on their own (unittest/test_crack_graph.cpp).
------------------------------------------------------------------------- */

#ifndef PYROCRACK_CRACK_GRAPH_H
#define PYROCRACK_CRACK_GRAPH_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pyrocrack::crack {

using Key = std::int64_t;

// One integer per spring, the same for both atom orders. Keys sort like (smaller ID, larger ID)
// pairs, so "the smallest key of a crack" does not depend on how the atoms are distributed, and
// they stay exact in a double (per-atom and local outputs) while maxtag^2 < 2^53.
inline Key edge_key(std::int64_t a, std::int64_t b, std::int64_t maxtag)
{
  if (a > b) std::swap(a, b);
  return (a - 1) * maxtag + b;
}

inline bool keys_exact_in_double(std::int64_t maxtag)
{
  return maxtag <= 94906265;    // floor(sqrt(2^53))
}

// Area opened by a broken spring of length r whose stress-free length is l0: the change of the
// area r^2/(2 sqrt 3) that one spring of an equilateral lattice carries (two triangles of area
// sqrt(3)/4 r^2 per node, shared by three springs per node).
inline double crack_area(double r2, double l0)
{
  return (r2 - l0 * l0) / (2.0 * std::sqrt(3.0));
}

// Stress-free, undamaged area of the rectangle between the centres of the boundary rows and
// columns of a triangular lattice with horizontal rows: (columns) spacings of l0 wide and
// (rows - 1) row distances of sqrt(3)/2 l0 high. A periodic row closes on itself and so has as
// many spacings as atoms; an open one has one fewer.
inline double stress_free_area(double atoms_per_row, double rows, double l0sq, bool periodic_x)
{
  const double spacings = periodic_x ? atoms_per_row : atoms_per_row - 1.0;
  return spacings * (rows - 1.0) * 0.5 * std::sqrt(3.0) * l0sq;
}

// The paper's balance: what is neither stress-free solid nor closed crack is open crack.
inline double open_area(double area, double stress_free, double closed)
{
  return area - stress_free - closed;
}

// Mean distance of neighbouring segmentation cracks along x: from the outermost two crack
// positions in an open ply; a periodic ply of length l is a ring with l / nseg per crack.
inline double mean_spacing(double xmin, double xmax, double nseg, double periodic_length = 0.0)
{
  // undefined (NaN) without two cracks (one on a periodic line): not 0, which an average
  // over samples would take for a spacing
  constexpr double undefined = std::numeric_limits<double>::quiet_NaN();
  if (periodic_length > 0.0) return nseg > 0.0 ? periodic_length / nseg : undefined;
  return nseg > 1.0 ? (xmax - xmin) / (nseg - 1.0) : undefined;
}

enum Side : unsigned { TOP = 1, BOTTOM = 2, LEFT = 4, RIGHT = 8, ALL_SIDES = 15 };

inline bool is_segmentation(unsigned sides)
{
  return (sides & TOP) && (sides & BOTTOM);
}
inline bool is_open(unsigned sides, unsigned outside)
{
  return (sides & outside) != 0;
}

// bytes a vector holds (its capacity), for memory_usage()
template <class T> double bytes_of(const std::vector<T> &v)
{
  return (double) v.capacity() * sizeof(T);
}

// Union-find whose root is always the smallest index of a set: callers that number their
// elements in key order get the smallest key of a crack as its root without extra bookkeeping.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) { reset(n); }
  // n singletons again, in the storage of the last use
  void reset(std::size_t n)
  {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i)
  {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a < b)
      parent[b] = a;
    else if (b < a)
      parent[a] = b;
  }
  std::size_t size() const { return parent.size(); }
  double memory_usage() const { return bytes_of(parent); }

 private:
  std::vector<int> parent;
};

using Edge = std::array<int, 2>;

// Lattice edges (intact and broken springs alike) as sorted neighbour lists, so the triangles on
// an edge come from the topology alone and survive any deformation of the lattice.
class Adjacency {
 public:
  Adjacency() = default;
  Adjacency(int nvertex, const std::vector<Edge> &edges) { rebuild(nvertex, edges); }

  // the lists of another lattice, in the storage of the last one
  void rebuild(int nvertex, const std::vector<Edge> &edges)
  {
    start.assign(nvertex + 1, 0);
    for (const auto &e : edges) {
      ++start[e[0] + 1];
      ++start[e[1] + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    neighbours.resize(start.back());
    fill.assign(start.begin(), start.end() - 1);
    for (int id = 0; id < (int) edges.size(); ++id) {
      neighbours[fill[edges[id][0]]++] = {edges[id][1], id};
      neighbours[fill[edges[id][1]]++] = {edges[id][0], id};
    }
    for (int v = 0; v < nvertex; ++v)
      std::sort(neighbours.begin() + start[v], neighbours.begin() + start[v + 1]);
  }

  double memory_usage() const { return bytes_of(start) + bytes_of(neighbours) + bytes_of(fill); }

  // f(edge id of ik, edge id of jk) for every vertex k bonded to both i and j
  template <class F> void for_each_triangle(int i, int j, F &&f) const
  {
    auto a = neighbours.begin() + start[i], a_end = neighbours.begin() + start[i + 1];
    auto b = neighbours.begin() + start[j], b_end = neighbours.begin() + start[j + 1];
    while (a != a_end && b != b_end) {
      if (a->first < b->first)
        ++a;
      else if (b->first < a->first)
        ++b;
      else {
        f(a->second, b->second);
        ++a;
        ++b;
      }
    }
  }

 private:
  std::vector<int> start;
  std::vector<std::pair<int, int>> neighbours;    // (vertex, edge id), sorted by vertex
  std::vector<int> fill;                          // where the next neighbour of a vertex goes
};

// A crack that ends in a triangle (its only broken side) continues in the triangle across the
// intact side `side` when that one is a crack end too: two crack tips one intact spring apart.
// A triangle with two broken sides is a crack passing by and is not joined, so two parallel
// cracks one spacing apart stay two.
template <class Lattice, class Join>
void join_tip_across(const Adjacency &adjacency, const Lattice &lat, int side, int apex,
                     Join &&join)
{
  const int a = lat.edges[side][0], b = lat.edges[side][1];
  adjacency.for_each_triangle(a, b, [&](int f1, int f2) {
    const int far = lat.edges[f1][0] == a ? lat.edges[f1][1] : lat.edges[f1][0];
    if (far == apex || lat.crack[f1] == lat.crack[f2]) return;
    join(lat.crack[f1] ? f1 : f2);
  });
}

// The part of a crack one rank found (its own springs) and the sums a crack is reported with.
struct Piece {
  Key id;            // smallest key among its springs
  double size;       // broken springs
  double area;       // sum of crack_area()
  unsigned sides;    // Side bits of the springs lying in a boundary row
  double xsum;       // sum of spring midpoints x, for the crack position
};

// A spring key that a piece reached: pieces reaching one spring are one crack.
struct Link {
  Key edge;
  Key piece;
};

struct MergedCracks {
  std::vector<Piece> cracks;                // sums over the pieces of each crack, id smallest
  std::unordered_map<Key, int> crack_of;    // piece id -> index into cracks
};

// Joins the boundary-crossing pieces of all ranks. The input is the same on every rank (one
// all-gather), and so is the result: cracks come out in order of their ids.
inline MergedCracks merge_pieces(std::vector<Piece> pieces, std::vector<Link> links)
{
  std::sort(pieces.begin(), pieces.end(), [](const Piece &a, const Piece &b) {
    return a.id < b.id;
  });
  std::unordered_map<Key, int> index;
  for (int p = 0; p < (int) pieces.size(); ++p) index[pieces[p].id] = p;

  UnionFind sets(pieces.size());
  std::sort(links.begin(), links.end(), [](const Link &a, const Link &b) {
    return a.edge < b.edge || (a.edge == b.edge && a.piece < b.piece);
  });
  for (std::size_t l = 1; l < links.size(); ++l)
    if (links[l].edge == links[l - 1].edge)
      sets.unite(index.at(links[l].piece), index.at(links[l - 1].piece));

  MergedCracks merged;
  std::vector<int> crack_of_root(pieces.size(), -1);
  for (int p = 0; p < (int) pieces.size(); ++p) {
    const int root = sets.find(p);
    if (crack_of_root[root] < 0) {
      crack_of_root[root] = (int) merged.cracks.size();
      merged.cracks.push_back({pieces[root].id, 0.0, 0.0, 0u, 0.0});
    }
    Piece &crack = merged.cracks[crack_of_root[root]];
    crack.size += pieces[p].size;
    crack.area += pieces[p].area;
    crack.sides |= pieces[p].sides;
    crack.xsum += pieces[p].xsum;
    merged.crack_of[pieces[p].id] = crack_of_root[root];
  }
  return merged;
}

// What one rank knows: its own atoms and the ghosts within a bond length, with every spring
// stored on any of them. Per-edge values need only be set for the springs it reports (owned).
struct LocalLattice {
  std::vector<char> vertex_owned;    // per vertex
  std::vector<Edge> edges;           // unique lattice edges (intact and broken)
  std::vector<Key> keys;             // per edge
  std::vector<char> crack;           // per edge: a broken matrix spring of the analysed group
  std::vector<char> owned;           // per edge: reported by this rank (each spring on one rank)
  std::vector<double> area, xmid;    // per owned crack edge
  std::vector<unsigned> sides;       // per owned crack edge
  // per edge (may be empty): sides a crack reaches when one of its springs is a side of a
  // triangle with this edge (span reach: the edges with a fibre of a boundary row)
  std::vector<unsigned> reaches;
  // join rhombus: two crack tips one intact spring apart are one crack (join_tip_across)
  bool join_rhombus = false;
  // which vertices and edges these are: a number new with every lattice (rebuilt()), the same
  // while only the edges' crack flags change (what a break does), 0 when unknown
  std::uint64_t topology = 0;
  void rebuilt()
  {
    static std::uint64_t last = 0;
    topology = ++last;
  }

  double memory_usage() const
  {
    return bytes_of(vertex_owned) + bytes_of(edges) + bytes_of(keys) + bytes_of(crack) +
        bytes_of(owned) + bytes_of(area) + bytes_of(xmid) + bytes_of(sides) + bytes_of(reaches);
  }

  // empty, keeping the storage for the next analysis
  void clear()
  {
    topology = 0;
    vertex_owned.clear();
    edges.clear();
    keys.clear();
    crack.clear();
    owned.clear();
    area.clear();
    xmid.clear();
    sides.clear();
    reaches.clear();
  }
};

struct LocalPieces {
  std::vector<Piece> pieces;
  std::vector<char> crosses;         // per piece: may continue on another rank
  std::vector<int> piece_of_edge;    // per edge: index into pieces, -1 if none
  std::vector<Link> links;           // the springs through which crossing pieces may continue

  double memory_usage() const
  {
    return bytes_of(pieces) + bytes_of(crosses) + bytes_of(piece_of_edge) + bytes_of(links);
  }

  void clear()
  {
    pieces.clear();
    crosses.clear();
    piece_of_edge.clear();
    links.clear();
  }
};

// What one rank contributes to the all-gather before merge_pieces(): only the pieces that may
// continue elsewhere travel, with all links, as doubles so that one MPI_Allgatherv carries them.
// Keys survive the trip while keys_exact_in_double() holds; sizes and side bits always do.
constexpr int PIECE_DOUBLES = 5, LINK_DOUBLES = 2;

inline std::vector<double> pack_crossing_pieces(const LocalPieces &local)
{
  const auto ncrossing = std::count_if(local.crosses.begin(), local.crosses.end(), [](char c) {
    return c != 0;
  });
  std::vector<double> buf;
  buf.reserve(2 + PIECE_DOUBLES * ncrossing + LINK_DOUBLES * local.links.size());
  buf.push_back((double) ncrossing);
  buf.push_back((double) local.links.size());
  for (std::size_t p = 0; p < local.pieces.size(); ++p) {
    if (!local.crosses[p]) continue;
    const Piece &piece = local.pieces[p];
    buf.insert(buf.end(),
               {(double) piece.id, piece.size, piece.area, (double) piece.sides, piece.xsum});
  }
  for (const auto &link : local.links)
    buf.insert(buf.end(), {(double) link.edge, (double) link.piece});
  return buf;
}

// Appends what pack_crossing_pieces() wrote at `buf` and returns where that rank's part ends,
// which is where the next rank's part of an all-gather starts.
inline const double *unpack_crossing_pieces(const double *buf, std::vector<Piece> &pieces,
                                            std::vector<Link> &links)
{
  const int npieces = (int) buf[0], nlinks = (int) buf[1];
  buf += 2;
  for (int p = 0; p < npieces; ++p, buf += PIECE_DOUBLES)
    pieces.push_back({(Key) buf[0], buf[1], buf[2], (unsigned) buf[3], buf[4]});
  for (int l = 0; l < nlinks; ++l, buf += LINK_DOUBLES)
    links.push_back({(Key) buf[0], (Key) buf[1]});
  return buf;
}

// Finds the pieces of a lattice, keeping its working storage (and the result, valid until the
// next call) between calls: an analysis every few steps of a 10^6-atom lattice then reuses its
// memory instead of taking fresh pages from the system each time (2.3x the cost at 10^6 atoms,
// docs/benchmarks.md).
class PieceFinder {
 public:
  const LocalPieces &crack_pieces(const LocalLattice &lat);
  const LocalPieces &network_pieces(const LocalLattice &lat, const std::vector<char> &intact,
                                    const std::vector<char> &member, const std::vector<Key> &tag,
                                    const std::vector<unsigned> &vertex_sides);
  double memory_usage() const;

 private:
  Adjacency adjacency;
  std::uint64_t adjacency_topology = 0;    // the lattice's topology the adjacency lists are of
  UnionFind sets;
  std::vector<char> link;    // per edge (cracks) or per vertex (network): links to other ranks
  std::vector<unsigned> reached;
  std::vector<int> piece_of_root;
  LocalPieces local;
};

// The cracks one rank can close on its own springs, and the links for merge_pieces().
// Only triangles on owned crack springs are visited; those are complete locally because a
// spring is owned where one of its atoms is, and all three atoms of its triangles are bonded to
// that atom. A crack continues on another rank only through a triangle with atoms of both ranks;
// both see it, and one of its springs there has atoms of both ranks or is the other rank's spring
// met as foreign. So linking the owned crack springs with an atom owned elsewhere and the foreign
// crack springs that were joined gives both sides a link on a common spring, and
// merge_pieces() joins them. Links grow with the springs at subdomain boundaries.
inline const LocalPieces &PieceFinder::crack_pieces(const LocalLattice &lat)
{
  const int nedge = (int) lat.edges.size();
  // the lists depend on the edges alone: a lattice whose springs only broke keeps them
  if (lat.topology == 0 || lat.topology != adjacency_topology) {
    adjacency.rebuild((int) lat.vertex_owned.size(), lat.edges);
    adjacency_topology = lat.topology;
  }
  sets.reset(nedge);
  link.assign(nedge, 0);
  reached.assign(nedge, 0u);
  for (int e = 0; e < nedge; ++e) {
    if (!lat.crack[e] || !lat.owned[e]) continue;
    const int i = lat.edges[e][0], j = lat.edges[e][1];
    if (!lat.vertex_owned[i] || !lat.vertex_owned[j]) link[e] = 1;
    const auto join = [&](int other) {
      if (!lat.crack[other]) return;
      sets.unite(e, other);
      // both ranks link both springs: the one each of them owns and the one it met as foreign
      if (!lat.owned[other]) link[other] = link[e] = 1;
    };
    adjacency.for_each_triangle(i, j, [&](int e1, int e2) {
      for (int other : {e1, e2}) {
        if (!lat.reaches.empty()) reached[e] |= lat.reaches[other];
        join(other);
      }
      if (lat.join_rhombus && !lat.crack[e1] && !lat.crack[e2])
        for (int side : {e1, e2}) join_tip_across(adjacency, lat, side, side == e1 ? j : i, join);
    });
  }

  local.clear();
  local.piece_of_edge.assign(nedge, -1);
  piece_of_root.assign(nedge, -1);
  for (int e = 0; e < nedge; ++e) {
    if (!lat.crack[e] || !lat.owned[e]) continue;
    const int root = sets.find(e);
    if (piece_of_root[root] < 0) {
      piece_of_root[root] = (int) local.pieces.size();
      local.pieces.push_back({lat.keys[e], 0.0, 0.0, 0u, 0.0});
      local.crosses.push_back(0);
    }
    Piece &piece = local.pieces[piece_of_root[root]];
    piece.id = std::min(piece.id, lat.keys[e]);
    piece.size += 1.0;
    piece.area += lat.area[e];
    piece.sides |= lat.sides[e] | reached[e];
    piece.xsum += lat.xmid[e];
    local.piece_of_edge[e] = piece_of_root[root];
  }
  for (int e = 0; e < nedge; ++e) {
    if (!link[e]) continue;
    const int p = piece_of_root[sets.find(e)];
    local.crosses[p] = 1;
    local.links.push_back({lat.keys[e], local.pieces[p].id});
  }
  return local;
}

// The strict check of segmentation: the pieces into which the intact matrix springs hold the
// ply's fibres together, a piece per connected set of `member` vertices. A piece's id is the
// smallest ID (`tag`) of its owned fibres, its size their number, its sides the or of their
// `vertex_sides`. A piece may continue on another rank through a ghost fibre or through an owned
// fibre bonded to a ghost; both ranks then link that fibre's ID (every such pair of fibres is
// bonded, so each rank sees the other's fibre as a ghost), and merge_pieces() joins them.
inline const LocalPieces &PieceFinder::network_pieces(const LocalLattice &lat,
                                                      const std::vector<char> &intact,
                                                      const std::vector<char> &member,
                                                      const std::vector<Key> &tag,
                                                      const std::vector<unsigned> &vertex_sides)
{
  const int nvertex = (int) lat.vertex_owned.size();
  sets.reset(nvertex);
  std::vector<char> &boundary = link;    // per vertex here
  boundary.assign(nvertex, 0);
  for (int e = 0; e < (int) lat.edges.size(); ++e) {
    const int i = lat.edges[e][0], j = lat.edges[e][1];
    if (!member[i] || !member[j]) continue;
    if (lat.vertex_owned[i] != lat.vertex_owned[j]) boundary[i] = boundary[j] = 1;
    if (intact[e]) sets.unite(i, j);
  }

  local.clear();
  piece_of_root.assign(nvertex, -1);
  for (int v = 0; v < nvertex; ++v) {
    if (!member[v] || !lat.vertex_owned[v]) continue;
    const int root = sets.find(v);
    if (piece_of_root[root] < 0) {
      piece_of_root[root] = (int) local.pieces.size();
      local.pieces.push_back({tag[v], 0.0, 0.0, 0u, 0.0});
      local.crosses.push_back(0);
    }
    Piece &piece = local.pieces[piece_of_root[root]];
    piece.id = std::min(piece.id, tag[v]);
    piece.size += 1.0;
    piece.sides |= vertex_sides[v];
  }
  for (int v = 0; v < nvertex; ++v) {
    if (!member[v] || !(boundary[v] || !lat.vertex_owned[v])) continue;
    const int p = piece_of_root[sets.find(v)];
    if (p < 0) continue;    // ghosts joined to none of this rank's fibres
    local.crosses[p] = 1;
    local.links.push_back({tag[v], local.pieces[p].id});
  }
  return local;
}

inline double PieceFinder::memory_usage() const
{
  return adjacency.memory_usage() + sets.memory_usage() + bytes_of(link) + bytes_of(reached) +
      bytes_of(piece_of_root) + local.memory_usage();
}

}    // namespace pyrocrack::crack

#endif
