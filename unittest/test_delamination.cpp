// Delaminations along an interface (pyrocrack_delamination.h), without LAMMPS: debonded runs of
// bins, where a crack meets the interface, and which runs count. The compute on relaxed
// lattices: mpi/test_segmentation_patterns.py.
#include "pyrocrack_delamination.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

using namespace pyrocrack::delamination;
using pyrocrack::load::Bins;
using pyrocrack::load::Opening;

namespace {

// an interface of `n` unit bins, two springs per bin, those of bins [a, b] broken
struct Interface {
  std::vector<std::int64_t> intact, broken;
  explicit Interface(int n) : intact(n, 2), broken(n, 0) {}
  Interface &debond(int a, int b)
  {
    for (int k = a; k <= b; ++k) {
      intact[k] = 0;
      broken[k] = 2;
    }
    return *this;
  }
};

Opening crack_at(int bin, int shift = 0)
{
  return Opening{bin, bin, 1.0, bin + 0.5, 0.0, shift};
}

}    // namespace

TEST(Delamination, DebondsAreRunsOfBinsWithNoIntactSpring)
{
  const Bins bins = Bins::over(0.0, 20.0, 1.0, false);
  Interface face(20);
  face.debond(3, 7).debond(12, 12);
  face.broken[15] = 1;    // one of two springs broken: still bonded
  face.intact[9] = 0;     // a bin without springs neither starts nor ends a run
  face.debond(8, 8);
  face.debond(10, 10);
  const auto runs = debonds(face.intact, face.broken, bins);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 3);
  EXPECT_EQ(runs[0].last, 10);
  EXPECT_DOUBLE_EQ(runs[0].length, 8.0);
  EXPECT_EQ(runs[1].first, 12);
  EXPECT_DOUBLE_EQ(runs[1].length, 1.0);
}

TEST(Delamination, APeriodicInterfaceJoinsTheRunThroughItsEnds)
{
  const Bins bins = Bins::over(0.0, 10.0, 1.0, true);
  Interface face(10);
  face.debond(0, 1).debond(8, 9).debond(5, 5);
  const auto runs = debonds(face.intact, face.broken, bins);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 8);
  EXPECT_EQ(runs[0].last, 1);
  EXPECT_DOUBLE_EQ(runs[0].length, 4.0);
  EXPECT_NEAR(distance_to(runs[0], 0.2, bins), 0.3, 1e-12);
  EXPECT_NEAR(distance_to(runs[0], 9.9, bins), 0.4, 1e-12);
  // an open interface does not
  const Bins open = Bins::over(0.0, 10.0, 1.0, false);
  EXPECT_EQ(debonds(face.intact, face.broken, open).size(), 3u);
}

TEST(Delamination, TheFootOfAnInclinedCrackIsWhereItsCutMeetsTheRow)
{
  const Bins bins = Bins::over(0.0, 40.0, 1.0, false);
  // a cut moving 10 bins over rows 0..20: the top row reads 5 bins right, the bottom 5 left
  EXPECT_DOUBLE_EQ(foot(crack_at(20, 10), 20, 0, 20, bins), 25.5);
  EXPECT_DOUBLE_EQ(foot(crack_at(20, 10), 0, 0, 20, bins), 15.5);
  EXPECT_DOUBLE_EQ(foot(crack_at(20), 20, 0, 20, bins), 20.5);
}

TEST(Delamination, OnlyLongDebondsAtACrackFootCount)
{
  const Bins bins = Bins::over(0.0, 60.0, 1.0, false);
  Interface face(60);
  face.debond(20, 27);    // 8 long, starting at the crack of bin 20
  face.debond(40, 49);    // 10 long, no crack near
  face.debond(5, 6);      // a crack's foot of 2 bins
  const auto runs = debonds(face.intact, face.broken, bins);
  const std::vector<Opening> cracks{crack_at(5), crack_at(19)};
  // reach of a one-bin crack: 1.5 bins from its centre to the run's nearest bin centre
  const auto found = delaminations(runs, cracks, 0, 0, 0, 4.0, bins);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first, 20);
  EXPECT_DOUBLE_EQ(total_length(found), 8.0);
  // a crack one bin further away is not beside it
  EXPECT_TRUE(delaminations(runs, {crack_at(18)}, 0, 0, 0, 4.0, bins).empty());
  // without a least length the crack's foot counts too
  EXPECT_EQ(delaminations(runs, cracks, 0, 0, 0, 0.0, bins).size(), 2u);
  // longer than the debond: none
  EXPECT_TRUE(delaminations(runs, cracks, 0, 0, 0, 8.5, bins).empty());
}

TEST(Delamination, AnInclinedCrackIsMetWhereItReachesTheInterface)
{
  const Bins bins = Bins::over(0.0, 60.0, 1.0, false);
  Interface top(60);
  top.debond(33, 40);
  const auto runs = debonds(top.intact, top.broken, bins);
  // mid-height at bin 25, its cut 10 bins across rows 0..20: it meets the top row at 30.5
  const std::vector<Opening> inclined{crack_at(25, 10)};
  EXPECT_EQ(delaminations(runs, inclined, 20, 0, 20, 4.0, bins).size(), 0u);
  top.debond(31, 32);
  EXPECT_EQ(
      delaminations(debonds(top.intact, top.broken, bins), inclined, 20, 0, 20, 4.0, bins).size(),
      1u);
  // the bottom row meets it at 20.5: far from the run
  EXPECT_TRUE(delaminations(runs, inclined, 0, 0, 20, 4.0, bins).empty());
}
