// Crack clusters on the dual lattice and the porosity balance, without LAMMPS.
#include "crack_graph_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>

using namespace pyrocrack::crack;

namespace {

// Triangular lattice of nx atoms per row and ny rows, odd rows shifted by half a spacing;
// vertex of (column, row) is row * nx + column.
struct Lattice {
  int nx, ny;
  std::vector<Edge> edges;
  std::map<std::pair<int, int>, int> id;    // (smaller vertex, larger vertex) -> edge

  Lattice(int nx_, int ny_) : nx(nx_), ny(ny_)
  {
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c) {
        if (c + 1 < nx) add(vertex(c, r), vertex(c + 1, r));
        if (r + 1 == ny) continue;
        // the row above reaches this atom from columns c and c-1 (even row) or c and c+1 (odd)
        const int shift = (r % 2 == 0) ? -1 : 1;
        add(vertex(c, r), vertex(c, r + 1));
        if (c + shift >= 0 && c + shift < nx) add(vertex(c, r), vertex(c + shift, r + 1));
      }
  }
  int vertex(int c, int r) const { return r * nx + c; }
  void add(int a, int b)
  {
    id[{std::min(a, b), std::max(a, b)}] = (int) edges.size();
    edges.push_back({a, b});
  }
  int edge(int a, int b) const { return id.at({std::min(a, b), std::max(a, b)}); }
  double x(int v) const { return (v % nx) + 0.5 * ((v / nx) % 2); }
  double y(int v) const { return (v / nx) * std::sqrt(3.0) / 2.0; }
  int nvertex() const { return nx * ny; }
};

// The springs cut by the line x = x0 + slope * y: a straight crack, or a zig-zag one on the
// lattice when the line is slanted.
std::vector<int> line_crack(const Lattice &lat, double x0, double slope = 0.0)
{
  std::vector<int> broken;
  for (int e = 0; e < (int) lat.edges.size(); ++e) {
    const int a = lat.edges[e][0], b = lat.edges[e][1];
    const double side_a = lat.x(a) - x0 - slope * lat.y(a),
                 side_b = lat.x(b) - x0 - slope * lat.y(b);
    if (side_a * side_b < 0.0) broken.push_back(e);
  }
  return broken;
}

std::vector<char> mask(const Lattice &lat, const std::vector<int> &broken)
{
  std::vector<char> crack(lat.edges.size(), 0);
  for (int e : broken) crack[e] = 1;
  return crack;
}

int count_cracks(const std::vector<int> &label)
{
  std::set<int> roots;
  for (int l : label)
    if (l >= 0) roots.insert(l);
  return (int) roots.size();
}

// PieceFinder::crack_pieces on one rank that owns the whole lattice: the rules as the compute
// runs them.
// span_reach: springs with an atom in the bottom or top row are left out, reaching them spans.
struct Found {
  int cracks = 0, segmentation = 0;
};

Found whole_lattice_pieces(const Lattice &lat, const std::vector<int> &broken, bool join_rhombus,
                           bool span_reach)
{
  const auto crack = mask(lat, broken);
  LocalLattice whole;
  whole.vertex_owned.assign(lat.nvertex(), 1);
  whole.join_rhombus = join_rhombus;
  const auto row_sides = [&](int v) {
    const int row = v / lat.nx;
    return (row == lat.ny - 1 ? TOP : 0u) | (row == 0 ? BOTTOM : 0u);
  };
  for (int e = 0; e < (int) lat.edges.size(); ++e) {
    const int a = lat.edges[e][0], b = lat.edges[e][1];
    const unsigned rows = row_sides(a) | row_sides(b);
    whole.edges.push_back(lat.edges[e]);
    whole.keys.push_back(edge_key(a + 1, b + 1, lat.nvertex()));
    whole.owned.push_back(1);
    whole.area.push_back(0.0);
    whole.xmid.push_back(0.0);
    if (span_reach) {
      whole.crack.push_back(crack[e] && !rows);
      whole.reaches.push_back(rows);
      whole.sides.push_back(0u);
    } else {
      whole.crack.push_back(crack[e]);
      whole.sides.push_back(row_sides(a) & row_sides(b));
    }
  }
  Found found;
  PieceFinder finder;
  for (const auto &piece : finder.crack_pieces(whole).pieces) {
    ++found.cracks;
    if (is_segmentation(piece.sides)) ++found.segmentation;
  }
  return found;
}

std::vector<int> without(std::vector<int> broken, int spring)
{
  broken.erase(std::find(broken.begin(), broken.end(), spring));
  return broken;
}

void expect_same_pieces(const std::vector<Piece> &got, const std::vector<Piece> &expected)
{
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t p = 0; p < got.size(); ++p) {
    EXPECT_EQ(got[p].id, expected[p].id) << "piece " << p;
    EXPECT_EQ(got[p].size, expected[p].size) << "piece " << p;
    EXPECT_EQ(got[p].area, expected[p].area) << "piece " << p;
    EXPECT_EQ(got[p].sides, expected[p].sides) << "piece " << p;
    EXPECT_EQ(got[p].xsum, expected[p].xsum) << "piece " << p;
  }
}

void expect_same_links(const std::vector<Link> &got, const std::vector<Link> &expected)
{
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t l = 0; l < got.size(); ++l) {
    EXPECT_EQ(got[l].edge, expected[l].edge) << "link " << l;
    EXPECT_EQ(got[l].piece, expected[l].piece) << "link " << l;
  }
}

}    // namespace

TEST(CrackGraph, EdgeKeyIsSymmetricAndOrdered)
{
  EXPECT_EQ(edge_key(3, 7, 100), edge_key(7, 3, 100));
  EXPECT_EQ(edge_key(1, 2, 100), 2);
  EXPECT_LT(edge_key(3, 99, 100), edge_key(4, 5, 100));
  EXPECT_LT(edge_key(4, 5, 100), edge_key(4, 6, 100));
  EXPECT_TRUE(keys_exact_in_double(94906265));
  EXPECT_FALSE(keys_exact_in_double(94906266));
}

TEST(CrackGraph, CrackAreaIsTheSpringShareOfTheLatticeArea)
{
  EXPECT_DOUBLE_EQ(crack_area(1.0, 1.0), 0.0);
  EXPECT_LT(crack_area(0.81, 1.0), 0.0);
  // an equilateral lattice of spacing r holds sqrt(3)/2 r^2 per node and three springs per node
  const double r = 1.3;
  EXPECT_NEAR(3.0 * crack_area(r * r, 0.0), std::sqrt(3.0) / 2.0 * r * r, 1e-12);
  EXPECT_NEAR(crack_area(4.0, 1.0), 3.0 / (2.0 * std::sqrt(3.0)), 1e-12);
}

TEST(CrackGraph, StressFreeAreaIsTheRectangleBetweenBoundaryRows)
{
  const Lattice lat(9, 6);
  const double l0 = 0.8;
  double ytop = 0, ybot = 0, xleft = 0, xright = 0;
  for (int c = 0; c < lat.nx; ++c) {
    ytop += l0 * lat.y(lat.vertex(c, lat.ny - 1)) / lat.nx;
    ybot += l0 * lat.y(lat.vertex(c, 0)) / lat.nx;
  }
  for (int r = 0; r < lat.ny; ++r) {
    xleft += l0 * lat.x(lat.vertex(0, r)) / lat.ny;
    xright += l0 * lat.x(lat.vertex(lat.nx - 1, r)) / lat.ny;
  }
  EXPECT_NEAR(stress_free_area(lat.nx, lat.ny, l0 * l0, false), (ytop - ybot) * (xright - xleft),
              1e-12);
  EXPECT_NEAR(stress_free_area(lat.nx, lat.ny, l0 * l0, true), (ytop - ybot) * lat.nx * l0, 1e-12);
  EXPECT_DOUBLE_EQ(open_area(10.0, 7.0, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(mean_spacing(2.0, 8.0, 4.0), 2.0);
  EXPECT_TRUE(std::isnan(mean_spacing(2.0, 2.0, 1.0)));    // undefined, not 0
  EXPECT_DOUBLE_EQ(mean_spacing(2.0, 8.0, 4.0, 20.0), 5.0);
  EXPECT_TRUE(std::isnan(mean_spacing(0.0, 0.0, 0.0, 20.0)));
}

TEST(CrackGraph, SidesMakeSegmentationAndOpenCracks)
{
  EXPECT_TRUE(is_segmentation(TOP | BOTTOM));
  EXPECT_FALSE(is_segmentation(TOP | LEFT | RIGHT));
  EXPECT_TRUE(is_open(LEFT, ALL_SIDES));
  EXPECT_FALSE(is_open(LEFT, TOP | BOTTOM));
  EXPECT_FALSE(is_open(0u, ALL_SIDES));
}

TEST(CrackGraph, UnionFindRootIsSmallestIndex)
{
  UnionFind sets(7);
  sets.unite(5, 3);
  sets.unite(3, 4);
  sets.unite(4, 2);
  EXPECT_EQ(sets.find(5), 2);
  EXPECT_EQ(sets.find(0), 0);
  sets.unite(6, 5);
  EXPECT_EQ(sets.find(6), 2);
}

TEST(CrackGraph, TrianglesComeFromTopology)
{
  const Lattice lat(5, 4);
  const Adjacency adjacency(lat.nvertex(), lat.edges);
  // an interior horizontal edge has one triangle above and one below, a boundary one only one
  int interior = 0, bottom = 0;
  adjacency.for_each_triangle(lat.vertex(1, 1), lat.vertex(2, 1), [&](int, int) {
    ++interior;
  });
  adjacency.for_each_triangle(lat.vertex(1, 0), lat.vertex(2, 0), [&](int, int) {
    ++bottom;
  });
  EXPECT_EQ(interior, 2);
  EXPECT_EQ(bottom, 1);
}

TEST(CrackGraph, StraightSpanningCrackIsOne)
{
  const Lattice lat(10, 6);
  const auto broken = line_crack(lat, 4.75);
  EXPECT_EQ(broken.size(), 6u + 5u);
  const auto label = cluster_cracks(lat.nvertex(), lat.edges, mask(lat, broken));
  EXPECT_EQ(count_cracks(label), 1);
}

TEST(CrackGraph, ParallelCracksOneSpacingApartStayTwo)
{
  const Lattice lat(10, 6);
  auto broken = line_crack(lat, 3.75);
  const auto second = line_crack(lat, 4.75);
  broken.insert(broken.end(), second.begin(), second.end());
  const auto label = cluster_cracks(lat.nvertex(), lat.edges, mask(lat, broken));
  EXPECT_EQ(count_cracks(label), 2);
}

TEST(CrackGraph, SharingANodeIsNotEnough)
{
  const Lattice lat(6, 5);
  const int centre = lat.vertex(2, 2);
  // two opposite spokes of one node share no triangle
  const std::vector<int> broken = {lat.edge(centre, lat.vertex(1, 2)),
                                   lat.edge(centre, lat.vertex(3, 2))};
  EXPECT_EQ(count_cracks(cluster_cracks(lat.nvertex(), lat.edges, mask(lat, broken))), 2);
  // neighbouring spokes bound one triangle
  const std::vector<int> wedge = {lat.edge(centre, lat.vertex(1, 2)),
                                  lat.edge(centre, lat.vertex(1, 3))};
  EXPECT_EQ(count_cracks(cluster_cracks(lat.nvertex(), lat.edges, mask(lat, wedge))), 1);
}

TEST(CrackGraph, ZigZagCrackFollowsTheDualLattice)
{
  const Lattice lat(12, 8);
  const auto broken = line_crack(lat, 2.3, 0.8);
  EXPECT_GT(broken.size(), 2u * (lat.ny - 1));
  EXPECT_EQ(count_cracks(cluster_cracks(lat.nvertex(), lat.edges, mask(lat, broken))), 1);
  // a crack through the middle of the ply that reaches neither top nor bottom row
  std::vector<int> inner;
  for (int e : broken)
    if (lat.y(lat.edges[e][0]) > 1.0 && lat.y(lat.edges[e][1]) > 1.0 &&
        lat.y(lat.edges[e][0]) < 4.0 && lat.y(lat.edges[e][1]) < 4.0)
      inner.push_back(e);
  EXPECT_EQ(count_cracks(cluster_cracks(lat.nvertex(), lat.edges, mask(lat, inner))), 1);
}

TEST(CrackGraph, MergePiecesJoinsThroughSharedSprings)
{
  const std::vector<Piece> pieces = {{40, 2, 0.5, TOP, 8.0},
                                     {10, 1, 0.25, 0u, 3.0},
                                     {25, 3, 1.0, BOTTOM, 9.0},
                                     {7, 1, 0.1, LEFT, 1.0}};
  // 10 and 40 meet at spring 41, 40 and 25 at spring 26; 7 is alone
  const std::vector<Link> links = {{41, 40}, {26, 25}, {41, 10}, {26, 40}, {8, 7}};
  const auto merged = merge_pieces(pieces, links);
  ASSERT_EQ(merged.cracks.size(), 2u);
  EXPECT_EQ(merged.cracks[0].id, 7);
  EXPECT_EQ(merged.cracks[1].id, 10);
  EXPECT_DOUBLE_EQ(merged.cracks[1].size, 6.0);
  EXPECT_DOUBLE_EQ(merged.cracks[1].area, 1.75);
  EXPECT_EQ(merged.cracks[1].sides, TOP | BOTTOM);
  EXPECT_DOUBLE_EQ(merged.cracks[1].xsum, 20.0);
  EXPECT_EQ(merged.crack_of.at(25), 1);
  EXPECT_EQ(merged.crack_of.at(7), 0);
}

TEST(CrackGraph, PackedPiecesUnpackToTheCrossingOnes)
{
  // the largest key that keys_exact_in_double() still allows, and extreme sums
  const std::int64_t maxtag = 94906265;
  const Key largest = edge_key(maxtag - 1, maxtag, maxtag);
  const double huge = std::numeric_limits<double>::max();
  LocalPieces local;
  local.pieces = {{largest, 9007199254740992.0, -huge, ALL_SIDES, huge},
                  {12, 1.0, 0.25, 0u, 3.5},
                  {3, 4.0, -1e-300, TOP | LEFT, -huge},
                  {edge_key(1, 2, maxtag), 2.0, 1.0 / 3.0, BOTTOM | RIGHT, 0.1}};
  local.crosses = {1, 0, 1, 1};
  local.links = {{largest, largest}, {edge_key(maxtag - 2, maxtag, maxtag), 3}, {2, 2}};
  const std::vector<Piece> crossing = {local.pieces[0], local.pieces[2], local.pieces[3]};

  const auto buf = pack_crossing_pieces(local);
  EXPECT_EQ(buf.size(), 2u + PIECE_DOUBLES * 3u + LINK_DOUBLES * 3u);
  std::vector<Piece> pieces;
  std::vector<Link> links;
  EXPECT_EQ(unpack_crossing_pieces(buf.data(), pieces, links), buf.data() + buf.size());
  expect_same_pieces(pieces, crossing);
  expect_same_links(links, local.links);

  // a rank with nothing to send still sends its two counts
  const auto nothing = pack_crossing_pieces(LocalPieces());
  EXPECT_EQ(nothing, std::vector<double>({0.0, 0.0}));
  pieces.clear();
  links.clear();
  EXPECT_EQ(unpack_crossing_pieces(nothing.data(), pieces, links), nothing.data() + 2);
  EXPECT_TRUE(pieces.empty());
  EXPECT_TRUE(links.empty());

  // pieces that all stay on the rank travel as none, but their links do
  LocalPieces staying = local;
  staying.crosses.assign(staying.pieces.size(), 0);
  const auto links_only = pack_crossing_pieces(staying);
  EXPECT_EQ(unpack_crossing_pieces(links_only.data(), pieces, links),
            links_only.data() + links_only.size());
  EXPECT_TRUE(pieces.empty());
  expect_same_links(links, local.links);

  // the all-gather concatenates the ranks' parts: each unpack starts where the last one ended
  std::vector<double> gathered = buf;
  gathered.insert(gathered.end(), nothing.begin(), nothing.end());
  gathered.insert(gathered.end(), buf.begin(), buf.end());
  pieces.clear();
  links.clear();
  const double *next = gathered.data();
  for (int rank = 0; rank < 3; ++rank) next = unpack_crossing_pieces(next, pieces, links);
  EXPECT_EQ(next, gathered.data() + gathered.size());
  std::vector<Piece> twice = crossing;
  twice.insert(twice.end(), crossing.begin(), crossing.end());
  std::vector<Link> links_twice = local.links;
  links_twice.insert(links_twice.end(), local.links.begin(), local.links.end());
  expect_same_pieces(pieces, twice);
  expect_same_links(links, links_twice);
}

// The distributed algorithm on emulated ranks (a grid of subdomains, a ghost shell, each spring
// stored with one of its atoms) must give the cracks of the serial one for any pattern.
TEST(CrackGraph, PiecesOnSubdomainsMergeToTheSerialCracks)
{
  const Lattice lat(24, 7);
  const int nvertex = lat.nvertex();
  const int maxtag = nvertex;
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 40; ++trial) {
    std::bernoulli_distribution breaks(0.1 + 0.02 * (trial % 15));
    std::vector<char> crack(lat.edges.size());
    std::vector<int> stored_on(lat.edges.size());
    for (std::size_t e = 0; e < lat.edges.size(); ++e) {
      crack[e] = breaks(rng);
      stored_on[e] = lat.edges[e][rng() % 2];
    }
    const auto serial = cluster_cracks(nvertex, lat.edges, crack);
    std::map<int, std::set<Key>> serial_cracks;
    for (std::size_t e = 0; e < lat.edges.size(); ++e)
      if (crack[e])
        serial_cracks[serial[e]].insert(edge_key(lat.edges[e][0] + 1, lat.edges[e][1] + 1, maxtag));

    const int nrank_x = 1 + trial % 5, nrank_y = 1 + (trial / 5) % 2, nrank = nrank_x * nrank_y;
    std::vector<Piece> all_pieces, crossing;
    std::vector<Link> links;
    std::map<Key, Key> piece_of_key;    // spring -> id of the local piece that reported it
    for (int rank = 0; rank < nrank; ++rank) {
      auto owner = [&](int v) {
        return ((v % lat.nx) * nrank_x / lat.nx) * nrank_y + (v / lat.nx) * nrank_y / lat.ny;
      };
      // ghosts one or two bonds deep: a larger ghost shell must not change anything
      std::vector<char> present(nvertex, 0);
      for (int v = 0; v < nvertex; ++v) present[v] = owner(v) == rank;
      for (int depth = 0; depth < 1 + trial % 2; ++depth) {
        const auto shell = present;
        for (const auto &e : lat.edges)
          if (shell[e[0]] || shell[e[1]]) present[e[0]] = present[e[1]] = 1;
      }
      // local numbering in reverse, so that nothing relies on the global order
      std::vector<int> local(nvertex, -1);
      LocalLattice part;
      for (int v = nvertex - 1; v >= 0; --v)
        if (present[v]) {
          local[v] = (int) part.vertex_owned.size();
          part.vertex_owned.push_back(owner(v) == rank);
        }
      for (std::size_t e = 0; e < lat.edges.size(); ++e) {
        const int a = lat.edges[e][0], b = lat.edges[e][1];
        if (!present[a] || !present[b]) continue;
        part.edges.push_back({local[a], local[b]});
        part.keys.push_back(edge_key(a + 1, b + 1, maxtag));
        part.crack.push_back(crack[e]);
        part.owned.push_back(owner(stored_on[e]) == rank);
        part.area.push_back(1.0);
        part.xmid.push_back(0.5 * (lat.x(a) + lat.x(b)));
        part.sides.push_back(0u);
      }
      const auto found = PieceFinder().crack_pieces(part);
      for (std::size_t p = 0; p < found.pieces.size(); ++p) {
        all_pieces.push_back(found.pieces[p]);
        if (found.crosses[p]) crossing.push_back(found.pieces[p]);
      }
      links.insert(links.end(), found.links.begin(), found.links.end());
      for (std::size_t e = 0; e < part.edges.size(); ++e)
        if (found.piece_of_edge[e] >= 0)
          piece_of_key[part.keys[e]] = found.pieces[found.piece_of_edge[e]].id;
    }
    const auto merged = merge_pieces(crossing, links);
    std::map<Key, std::set<Key>> distributed;
    for (const auto &[key, piece] : piece_of_key) {
      const auto it = merged.crack_of.find(piece);
      distributed[it == merged.crack_of.end() ? piece : merged.cracks[it->second].id].insert(key);
    }
    std::set<std::set<Key>> expected, got;
    for (const auto &c : serial_cracks) expected.insert(c.second);
    for (const auto &c : distributed) {
      EXPECT_EQ(c.first, *c.second.begin()) << "crack id is not its smallest key";
      got.insert(c.second);
    }
    EXPECT_EQ(got, expected) << "trial " << trial << " on " << nrank << " ranks";
    EXPECT_LE(crossing.size(), all_pieces.size());
  }
}

TEST(CrackRules, SpanningCrackWithOneIntactBridgeIsOneCrackOnlyWithRhombus)
{
  const Lattice lat(12, 8);
  const auto full = line_crack(lat, 5.75);
  // leave one diagonal of the middle band intact: two crack tips face each other across it
  int bridge = -1;
  for (int e : full)
    if (lat.edges[e][0] / lat.nx == 3 && lat.edges[e][1] / lat.nx == 4) bridge = e;
  ASSERT_GE(bridge, 0);
  const auto bridged = without(full, bridge);
  EXPECT_EQ(whole_lattice_pieces(lat, full, false, false).segmentation, 1);
  const auto strict = whole_lattice_pieces(lat, bridged, false, false);
  EXPECT_EQ(strict.cracks, 2);
  EXPECT_EQ(strict.segmentation, 0);
  const auto rhombus = whole_lattice_pieces(lat, bridged, true, false);
  EXPECT_EQ(rhombus.cracks, 1);
  EXPECT_EQ(rhombus.segmentation, 1);
  // two intact springs in a row are a real gap
  int second = -1;
  for (int e : bridged)
    if (lat.edges[e][0] / lat.nx == 4 && lat.edges[e][1] / lat.nx == 4) second = e;
  ASSERT_GE(second, 0);
  EXPECT_EQ(whole_lattice_pieces(lat, without(bridged, second), true, false).segmentation, 0);
}

TEST(CrackRules, EnEchelonLadderIsOneCrackOnlyWithRhombus)
{
  const Lattice lat(14, 8);
  // one broken horizontal spring per row, shifted by half a spacing per row: a 60 degree line
  std::vector<int> ladder;
  for (int r = 0; r < lat.ny; ++r) {
    const int c = 3 + r / 2;
    ladder.push_back(lat.edge(lat.vertex(c, r), lat.vertex(c + 1, r)));
  }
  EXPECT_EQ(whole_lattice_pieces(lat, ladder, false, false).cracks, lat.ny);
  const auto rhombus = whole_lattice_pieces(lat, ladder, true, false);
  EXPECT_EQ(rhombus.cracks, 1);
  EXPECT_EQ(rhombus.segmentation, 1);
}

TEST(CrackRules, ParallelCracksTwoSpacingsApartStayTwoWithRhombus)
{
  const Lattice lat(14, 8);
  auto both = line_crack(lat, 3.75);
  const auto second = line_crack(lat, 5.75);
  both.insert(both.end(), second.begin(), second.end());
  EXPECT_EQ(whole_lattice_pieces(lat, both, true, false).segmentation, 2);
  EXPECT_EQ(whole_lattice_pieces(lat, both, true, true).segmentation, 2);
  // one spacing apart, the strip between them is a row of triangles with two broken sides each:
  // cracks passing by, not crack tips, so they stay two as well
  auto close = line_crack(lat, 3.75);
  const auto next = line_crack(lat, 4.75);
  close.insert(close.end(), next.begin(), next.end());
  EXPECT_EQ(whole_lattice_pieces(lat, close, true, false).cracks, 2);
}

TEST(CrackRules, InterfaceRowsAreLeftOutWithSpanReach)
{
  const Lattice lat(14, 8);
  // two spanning cracks joined by a crack along the bottom row (a delamination inside the ply)
  auto broken = line_crack(lat, 3.75);
  const auto second = line_crack(lat, 9.75);
  broken.insert(broken.end(), second.begin(), second.end());
  for (int c = 3; c < 10; ++c) {
    const int bond_row = lat.edge(lat.vertex(c, 0), lat.vertex(c + 1, 0));
    if (std::find(broken.begin(), broken.end(), bond_row) == broken.end())
      broken.push_back(bond_row);
    for (int k : {c - 1, c}) {
      const int diagonal = lat.edge(lat.vertex(c, 0), lat.vertex(k, 1));
      if (std::find(broken.begin(), broken.end(), diagonal) == broken.end())
        broken.push_back(diagonal);
    }
  }
  const auto inside = whole_lattice_pieces(lat, broken, false, false);
  EXPECT_EQ(inside.cracks, 1);
  EXPECT_EQ(inside.segmentation, 1);
  const auto reach = whole_lattice_pieces(lat, broken, false, true);
  EXPECT_EQ(reach.segmentation, 2);
  EXPECT_EQ(reach.cracks, 2);
  // a crack that stops one row short of the top row does not span
  std::vector<int> short_crack;
  for (int e : line_crack(lat, 6.75))
    if (lat.edges[e][0] / lat.nx < lat.ny - 2 && lat.edges[e][1] / lat.nx < lat.ny - 2)
      short_crack.push_back(e);
  EXPECT_EQ(whole_lattice_pieces(lat, short_crack, false, true).segmentation, 0);
  EXPECT_EQ(whole_lattice_pieces(lat, short_crack, true, true).segmentation, 0);
}
