// The ply's load and strain profile and the segmentation count by relief (pyrocrack_ply_load.h),
// without LAMMPS: bins and their overlaps, order-free exact sums, and the relief rule on
// profiles whose count is plain. The compute on relaxed lattices:
// mpi/test_segmentation_patterns.py.
#include "pyrocrack_ply_load.h"
#include "pyrocrack_weibull.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace pyrocrack::load;

TEST(PlyLoadLaws, AxialForceUndamagedTensionAndStrains)
{
  // a spring at 60 degrees passes half its tension along x
  EXPECT_DOUBLE_EQ(axial_force(2.0, 0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(axial_force(2.0, -0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(axial_force(2.0, 0.5, 0.0), 0.0);
  // the undamaged ply's horizontal spring: stretched from l0 to r0
  EXPECT_DOUBLE_EQ(undamaged_tension(100.0, 1.0, 0.99), 100.0 * (1.0 - 0.99));
  EXPECT_TRUE(is_horizontal(1.0, 0.1));
  EXPECT_FALSE(is_horizontal(0.5, 0.866));
  // held at the lattice length: no strain; shrunk to l0: minus the free shrinkage
  const double r0 = 1.0, l0 = pyrocrack::rest_length(1.0, 0.8, 0.05);
  EXPECT_DOUBLE_EQ(span_strain(r0, r0), 0.0);
  EXPECT_NEAR(span_strain(l0, r0) / free_shrinkage(r0, l0), -1.0 / l0, 1e-12);
  EXPECT_NEAR(free_shrinkage(r0, l0), (1.0 - 0.8) * 0.05, 1e-15);
  // the law the bond style computes with
  EXPECT_DOUBLE_EQ(pyrocrack::spring_tension(100.0, 1.1, 1.0), 100.0 * (1.1 - 1.0));
  EXPECT_DOUBLE_EQ(pyrocrack::contact_tension(100.0, 0.7, 0.8), -100.0 * (0.8 - 0.7));
  EXPECT_DOUBLE_EQ(pyrocrack::contact_tension(100.0, 0.9, 0.8), 0.0);
}

TEST(PlyLoadBins, CountWidthAndOverlaps)
{
  const Bins bins = Bins::over(0.0, 10.0, 1.3, false);
  EXPECT_EQ(bins.count, 8);    // 10 / 1.3 = 7.7
  EXPECT_DOUBLE_EQ(bins.width, 10.0 / 8);
  EXPECT_DOUBLE_EQ(bins.centre(0), 0.625);
  // the fractions of the bins an interval covers add up to its length over the width
  std::vector<double> covered(bins.count, 0.0);
  bins.for_each_overlap(0.3, 4.1, [&](int b, double f) {
    covered[b] += f;
  });
  EXPECT_NEAR(std::accumulate(covered.begin(), covered.end(), 0.0) * bins.width, 3.8, 1e-12);
  EXPECT_NEAR(covered[0], (1.25 - 0.3) / 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(covered[4], 0.0);
  // outside the line: nothing; a point: nothing
  int calls = 0;
  bins.for_each_overlap(-3.0, -1.0, [&](int, double) {
    ++calls;
  });
  bins.for_each_overlap(2.0, 2.0, [&](int, double) {
    ++calls;
  });
  EXPECT_EQ(calls, 0);
}

TEST(PlyLoadBins, PeriodicIntervalsWrapAround)
{
  const Bins bins = Bins::over(-0.5, 9.5, 1.0, true);    // bin 9 is [8.5, 9.5)
  std::vector<double> covered(bins.count, 0.0);
  bins.for_each_overlap(8.5, 9.5, [&](int b, double f) {
    covered[b] += f;
  });
  EXPECT_DOUBLE_EQ(covered[9], 1.0);
  EXPECT_DOUBLE_EQ(covered[0], 0.0);
  std::fill(covered.begin(), covered.end(), 0.0);
  bins.for_each_overlap(9.2, 10.2, [&](int b, double f) {
    covered[b] += f;
  });    // past the end
  EXPECT_NEAR(covered[9], 0.3, 1e-12);
  EXPECT_NEAR(covered[0], 0.7, 1e-12);
  std::fill(covered.begin(), covered.end(), 0.0);
  bins.for_each_overlap(-10.8, -9.8, [&](int b, double f) {
    covered[b] += f;
  });    // an image
  EXPECT_NEAR(covered[9] + covered[0], 1.0, 1e-12);
  EXPECT_NEAR(covered[9], 0.3, 1e-12);
}

// the same terms in any order give the same bits (what makes the count rank-independent),
// where plain double sums in another order differ
TEST(PlyLoadExactSums, OrderDoesNotChangeTheBits)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> terms(10000);
  for (auto &t : terms) t = value(rng) * std::pow(10.0, (int) (value(rng) * 6));
  std::vector<double> plain;
  std::vector<std::int64_t> exact;
  for (int trial = 0; trial < 4; ++trial) {
    std::shuffle(terms.begin(), terms.end(), rng);
    ExactSums sums;
    sums.reset(1, 0x1.0p-40 * 1e6);
    double sum = 0.0;
    for (double t : terms) {
      ASSERT_TRUE(sums.add(0, t));
      sum += t;
    }
    plain.push_back(sum);
    exact.push_back(sums.raw()[0]);
    EXPECT_NEAR(sums.value(0), sum, 1e-9 * 1e6);
  }
  EXPECT_TRUE(std::all_of(exact.begin(), exact.end(), [&](std::int64_t e) {
    return e == exact[0];
  }));
  EXPECT_FALSE(std::all_of(plain.begin(), plain.end(), [&](double p) {
    return p == plain[0];
  }));
  ExactSums tiny;
  tiny.reset(1, 1e-30);
  EXPECT_FALSE(tiny.add(0, 1.0));    // beyond the integers: refused, not wrapped
}

// each term rounded to the quantum's multiples as value / quantum rounds it, with a power of two
// (the compute's 2^-40, taken by a multiplication) and with any other quantum
TEST(PlyLoadExactSums, EachTermRoundsAsItsQuotient)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  for (const double quantum : {0x1.0p-40, 0x1.0p-3, 0x1.0p-40 * 1e6, 0.1}) {
    for (int trial = 0; trial < 2000; ++trial) {
      const double term = value(rng) * std::pow(10.0, (int) (value(rng) * 6));
      ExactSums sums;
      sums.reset(1, quantum);
      ASSERT_TRUE(sums.add(0, term));
      ASSERT_EQ(sums.raw()[0], (std::int64_t) std::nearbyint(term / quantum))
          << "term " << term << ", quantum " << quantum;
    }
  }
}

namespace {

// a profile of `segments` relaxed (e = -1) stretches of `length` bins between openings that take
// up their shrinkage (e = length - 1 ... over one bin), held ends of `end` bins
std::vector<double> segmented(int segments, int length, int end)
{
  std::vector<double> e(end, 0.0);
  for (int s = 0; s < segments; ++s) {
    if (s > 0) e.push_back((double) length);
    e.insert(e.end(), length, -1.0);
  }
  e.insert(e.end(), end, 0.0);
  return e;
}

std::vector<Opening> count(const std::vector<double> &e, const std::vector<double> &n,
                           bool periodic = false)
{
  return relief_cracks(e, n, Bins::over(0.0, (double) e.size(), 1.0, periodic), Relief());
}

std::vector<double> flat(std::size_t size, double load)
{
  return std::vector<double>(size, load);
}

}    // namespace

TEST(PlyLoadRelief, OpeningsBetweenRelaxedStretchesCount)
{
  const auto e = segmented(4, 10, 5);
  const auto cracks = count(e, flat(e.size(), 0.0));
  ASSERT_EQ(cracks.size(), 3u);
  EXPECT_DOUBLE_EQ(cracks[0].x, 15.5);    // the opening's bin centre
  EXPECT_DOUBLE_EQ(cracks[0].opening, 10.0);
  EXPECT_EQ(cracks[1].first, 26);
}

TEST(PlyLoadRelief, HeldPlyWithOpeningsDoesNotCount)
{
  // a ply held everywhere (e = 0) with small openings: nothing relaxed, the load is not cut
  std::vector<double> e(40, 0.0), n(40, 1.0);
  e[10] = e[25] = 0.3;
  n[10] = n[25] = 0.9;
  EXPECT_TRUE(count(e, n).empty());
  // relaxed on one side only (a crack at the end of a relieved stretch next to a held one)
  std::vector<double> half = segmented(1, 10, 0);
  half.push_back(10.0);
  half.insert(half.end(), 10, -0.2);
  EXPECT_TRUE(count(half, flat(half.size(), 0.9)).empty());
}

TEST(PlyLoadRelief, SmallOpeningInsideARelievedSegmentIsNotItsCrack)
{
  auto e = segmented(3, 20, 2);
  e[2 + 20 + 1 + 10] = 0.5;    // in the middle segment: opens half a bin's shrinkage
  const auto cracks = count(e, flat(e.size(), 0.0));
  EXPECT_EQ(cracks.size(), 2u);
  for (const auto &c : cracks) EXPECT_GT(c.opening, 5.0);
}

TEST(PlyLoadRelief, AnOpeningAtAnEndIsTheEndComingLoose)
{
  auto e = segmented(2, 10, 0);
  e.insert(e.begin(), 5.0);    // the first bin open: the end's interface, not a crack
  e.push_back(5.0);
  const auto cracks = count(e, flat(e.size(), 0.0));
  ASSERT_EQ(cracks.size(), 1u);
  EXPECT_EQ(cracks[0].first, 11);
}

TEST(PlyLoadRelief, ACrackThatCutsTheLoadOfALoadedPlyCounts)
{
  // the ply beside the crack still carries 70-100 % of its load (its bridges hold it), the
  // crack lets 30 % through: relieving by cutting; at 60 % through it lets more than half pass
  std::vector<double> e(41, -0.3), n(41, 0.0);
  for (int b = 0; b < 41; ++b) n[b] = 1.0 - 0.3 * std::exp(-std::abs(b - 20) / 5.0);
  e[20] = 6.0;
  n[20] = 0.3;
  EXPECT_EQ(count(e, n).size(), 1u);
  n[20] = 0.6;
  EXPECT_TRUE(count(e, n).empty());
  // flanks in compression (contacts push, the load is gone): nothing left to cut
  for (auto &v : n) v = -0.01;
  n[20] = -0.05;
  EXPECT_TRUE(count(e, n).empty());
}

TEST(PlyLoadRelief, PeriodicLineCountsTheCrackAcrossItsEnds)
{
  // relaxed everywhere but one opening split over the last and the first bin
  std::vector<double> e(30, -1.0);
  e[0] = 14.0;
  e[29] = 14.0;
  e[15] = 1.0;    // a small opening halfway: less than its share
  const auto cracks = count(e, flat(e.size(), 0.0), true);
  ASSERT_EQ(cracks.size(), 1u);
  EXPECT_EQ(cracks[0].first, 29);
  EXPECT_EQ(cracks[0].last, 0);
  EXPECT_NEAR(cracks[0].x, 0.0, 1e-12);    // between the centres 29.5 and 30.5 = 0.5, wrapped
  // open everywhere: no ply between openings, no crack
  EXPECT_TRUE(count(flat(10, 1.0), flat(10, 0.0), true).empty());
}

TEST(PlyLoadRelief, ThresholdsMoveTheCountWhereTheyShould)
{
  // stretches relaxed to 40 %: not relieved at relaxed = 1/2, relieved at 0.3
  std::vector<double> e = segmented(3, 10, 3);
  for (auto &v : e)
    if (v == -1.0) v = -0.4;
  for (auto &v : e)
    if (v == 10.0) v = 4.0;
  const Bins bins = Bins::over(0.0, (double) e.size(), 1.0, false);
  EXPECT_TRUE(relief_cracks(e, flat(e.size(), 0.4), bins, Relief{0.5, 0.5, 0.5}).empty());
  EXPECT_EQ(relief_cracks(e, flat(e.size(), 0.4), bins, Relief{0.3, 0.5, 0.5}).size(), 2u);
  // the share: each opening takes up exactly its due (4 = half of 4 + half of 4)
  EXPECT_EQ(relief_cracks(e, flat(e.size(), 0.4), bins, Relief{0.3, 1.0, 0.5}).size(), 2u);
}

// the inclined cuts: rows read whole bins aside, rounded half up, from -shift/2 to +shift/2
TEST(PlyLoadInclined, RowShiftsAndTheLargestShift)
{
  EXPECT_EQ(row_shift(8, 0, 0, 8), -4);
  EXPECT_EQ(row_shift(8, 4, 0, 8), 0);
  EXPECT_EQ(row_shift(8, 8, 0, 8), 4);
  EXPECT_EQ(row_shift(1, 8, 0, 8), 1);    // 0.5 rounds up
  EXPECT_EQ(row_shift(1, 0, 0, 8), 0);    // -0.5 rounds up
  EXPECT_EQ(row_shift(5, 3, 3, 3), 0);    // one row: no inclination
  // 60 degrees over 8 rows of height sqrt(3)/2 with bins of 1: tan 60 * 6.93 = 12
  EXPECT_EQ(max_shift(M_PI / 3.0, 0, 8, 0.5 * std::sqrt(3.0), 1.0), 12);
  EXPECT_EQ(max_shift(0.0, 0, 8, 0.5 * std::sqrt(3.0), 1.0), 0);
}

namespace {
// rows 0..8 of 30 bins, relaxed (e = -1) but for a crack opening `open` in row j at bin
// 11 + j: a crack across the ply at 8 bins over its height, at bin 15 at mid-height
struct DiagonalCrack {
  static constexpr int rows = 9, nbins = 30;
  std::vector<double> strain, shrinkage;
  explicit DiagonalCrack(double open) : strain(rows * nbins, -1.0), shrinkage(rows * nbins, 1.0)
  {
    for (int j = 0; j < rows; ++j) strain[j * nbins + 11 + j] = open;
  }
};
}    // namespace

TEST(PlyLoadInclined, CutStrainFollowsTheCut)
{
  const DiagonalCrack crack(7.5);
  const auto vertical = cut_strain(crack.strain, crack.shrinkage, 30, 0, 8, 0, false);
  EXPECT_DOUBLE_EQ(vertical[15], (7.5 - 8.0) / 9.0);    // one row open, eight relaxed
  const auto along = cut_strain(crack.strain, crack.shrinkage, 30, 0, 8, 8, false);
  EXPECT_DOUBLE_EQ(along[15], 7.5);
  EXPECT_DOUBLE_EQ(along[14], -1.0);
  // near the ends of a non-periodic ply a cut has fewer rows; a periodic one wraps
  EXPECT_DOUBLE_EQ(along[0], -1.0);
  const auto wrapped = cut_strain(crack.strain, crack.shrinkage, 30, 0, 8, 8, true);
  EXPECT_DOUBLE_EQ(wrapped[15], 7.5);
  EXPECT_DOUBLE_EQ(wrapped[1], -1.0);
}

TEST(PlyLoadInclined, ACrackTheVerticalCutsMissIsCountedAlongItsCut)
{
  // its opening (7.5 free-shrinkage lengths) takes up more than its share (1/2 of half the
  // neighbours' 29); along vertical cuts the relaxed rows outweigh it
  const DiagonalCrack crack(7.5);
  const Bins bins = Bins::over(0.0, 30.0, 1.0, false);
  const std::vector<double> n(30, 0.0);
  EXPECT_TRUE(
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 0, Relief()).empty());
  const auto cracks =
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 12, Relief());
  // counted once, along the least inclined cut that sees it (the families are taken by growing
  // inclination): near its own 8 bins over the height, at bin 15 at mid-height
  ASSERT_EQ(cracks.size(), 1u);
  EXPECT_GE(cracks[0].shift, 6);
  EXPECT_LE(cracks[0].shift, 8);
  EXPECT_NEAR(cracks[0].x, 15.5, 1.0);
}

TEST(PlyLoadInclined, ACrackSeenAlongSeveralCutsIsOneCrack)
{
  // wider open, the vertical cuts see it too (over the 9 bins it crosses): counted as they see
  // it, the inclined families' sharper views of it are the same crack
  const DiagonalCrack crack(20.0);
  const Bins bins = Bins::over(0.0, 30.0, 1.0, false);
  const std::vector<double> n(30, 0.0);
  const auto cracks =
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 12, Relief());
  ASSERT_EQ(cracks.size(), 1u);
  EXPECT_EQ(cracks[0].shift, 0);
  EXPECT_EQ(cracks[0].first, 11);
  EXPECT_EQ(cracks[0].last, 19);
  // same_crack: cuts that come within one bin plus half their widths in some row
  Opening a{15, 15, 0.0, 15.5, 0.0, 8}, b{15, 15, 0.0, 15.5, 0.0, -8};    // an X: they cross
  EXPECT_TRUE(same_crack(a, b, bins, 0, 8));
  Opening c{25, 25, 0.0, 25.5, 0.0, 0};    // 10 bins aside, never nearer than 6
  EXPECT_FALSE(same_crack(a, c, bins, 0, 8));
}

TEST(PlyLoadInclined, AnInclinedCutThatLeavesThePlyReadsItsEnd)
{
  // the same crack against the ply's left end: in row 0 it opens at bin 0, nothing beside it
  DiagonalCrack crack(7.5);
  std::fill(crack.strain.begin(), crack.strain.end(), -1.0);
  for (int j = 0; j < DiagonalCrack::rows; ++j) crack.strain[j * DiagonalCrack::nbins + j] = 7.5;
  const Bins bins = Bins::over(0.0, 30.0, 1.0, false);
  const std::vector<double> n(30, 0.0);
  EXPECT_TRUE(
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 12, Relief()).empty());
  // one bin further in, ply lies beside it in every row: a crack
  std::fill(crack.strain.begin(), crack.strain.end(), -1.0);
  for (int j = 0; j < DiagonalCrack::rows; ++j)
    crack.strain[j * DiagonalCrack::nbins + 1 + j] = 7.5;
  EXPECT_EQ(
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 12, Relief()).size(),
      1u);
}

TEST(PlyLoadInclined, AnOpeningInOneHalfOfTheRowsIsNotCounted)
{
  // a crack leaning through the lower half (rows 0-4, bins 11-15) and on vertically through the
  // upper half (rows 5-8, bin 15): along the vertical cut at bin 15 it is open in both halves;
  // along the cut that follows its lower half (shift 8) the upper half reads bins 16-19, relaxed
  DiagonalCrack crack(20.0);
  for (int j = 5; j < DiagonalCrack::rows; ++j) {
    crack.strain[j * DiagonalCrack::nbins + 11 + j] = -1.0;
    crack.strain[j * DiagonalCrack::nbins + 15] = 20.0;
  }
  const Bins bins = Bins::over(0.0, 30.0, 1.0, false);
  const Opening vertical{15, 15, 0.0, 15.5, 0.0, 0}, along{15, 15, 0.0, 15.5, 0.0, 8};
  EXPECT_TRUE(opens_through(vertical, crack.strain, bins, 0, 8));
  EXPECT_FALSE(opens_through(along, crack.strain, bins, 0, 8));
  EXPECT_TRUE(opens_through(along, crack.strain, bins, 0, 0));    // one row: no halves
  const DiagonalCrack diagonal(7.5);    // open in both halves along its own cut only
  EXPECT_TRUE(opens_through(along, diagonal.strain, bins, 0, 8));
  EXPECT_FALSE(opens_through(vertical, diagonal.strain, bins, 0, 8));

  // a wide-open crack through the lower half only, in a relaxed ply: its opening along the
  // vertical cut takes up its share (10.7 against 7.25) and the ply beside it is relaxed, so only
  // the check keeps it out
  std::vector<double> half(DiagonalCrack::rows * DiagonalCrack::nbins, -1.0);
  for (int j = 0; j <= 4; ++j) half[j * DiagonalCrack::nbins + 15] = 20.0;
  const std::vector<double> shrinkage(half.size(), 1.0), n(30, 0.0);
  Relief loose;
  loose.through = false;
  EXPECT_EQ(inclined_relief_cracks(half, shrinkage, n, bins, 0, 8, 0, loose).size(), 1u);
  EXPECT_TRUE(inclined_relief_cracks(half, shrinkage, n, bins, 0, 8, 0, Relief()).empty());
  EXPECT_TRUE(inclined_relief_cracks(half, shrinkage, n, bins, 0, 8, 12, Relief()).empty());
  EXPECT_EQ(
      inclined_relief_cracks(crack.strain, crack.shrinkage, n, bins, 0, 8, 12, Relief()).size(),
      1u);
}

TEST(PlyLoadRows, RowsFollowTheHeightOfAShrunkPly)
{
  // 20 rows of a ply whose height has shrunk by 3 % (eps^m = 0.16): each lattice row keeps its
  // own band; bands of the undeformed row height from the lowest row put two rows into one
  const int count = 20;
  const double h = 0.5 * std::sqrt(3.0), shrunk = 0.97, y0 = 0.25;
  const Rows rows = Rows::between(y0, y0 + (count - 1) * h * shrunk, count);
  Rows undeformed;
  undeformed.y0 = y0;
  undeformed.height = h;
  undeformed.count = count;
  std::vector<int> seen(count, 0), seen_undeformed(count, 0);
  for (int j = 0; j < count; ++j) {
    const double y = y0 + j * h * shrunk;
    EXPECT_EQ(rows.of(y), j);
    ++seen_undeformed[undeformed.of(y)];
  }
  EXPECT_TRUE(std::any_of(seen_undeformed.begin(), seen_undeformed.end(), [](int n) {
    return n > 1;
  }));
  // a ply of one row, or none: one band
  EXPECT_EQ(Rows::between(1.0, 1.0, 1).count, 1);
  EXPECT_EQ(Rows::between(1.0, 1.0, 1).of(5.0), 0);
}

TEST(PlyLoadBins, TheBinOfAPoint)
{
  const Bins open = Bins::over(0.0, 10.0, 1.0, false), ring = Bins::over(0.0, 10.0, 1.0, true);
  EXPECT_EQ(open.of(3.5), 3);
  EXPECT_EQ(open.of(-0.5), 0);    // beyond the ends: the end bins
  EXPECT_EQ(open.of(10.5), 9);
  EXPECT_EQ(ring.of(-0.5), 9);    // wrapped
  EXPECT_EQ(ring.of(10.5), 0);
}
