// LAMMPS-free tests of the threshold hash, the Weibull law and the rest-length law.
#include "pyrocrack_weibull.h"
#include "weibull_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace pyrocrack;
using pyrocrack_test::weibull_cdf;

namespace {

// Kolmogorov-Smirnov distance between a sample and the Weibull(F0, m) law.
double ks_distance(std::vector<double> sample, double f0, double m)
{
  std::sort(sample.begin(), sample.end());
  const double n = (double) sample.size();
  double d = 0.0;
  for (size_t i = 0; i < sample.size(); i++) {
    const double cdf = weibull_cdf(sample[i], f0, m);
    d = std::max({d, cdf - i / n, (i + 1) / n - cdf});
  }
  return d;
}

// the bonds of a 100 x 100 triangular lattice, numbered row by row
std::vector<std::pair<long, long>> lattice_bonds()
{
  const long nx = 100, ny = 100;
  std::vector<std::pair<long, long>> bonds;
  auto id = [&](long i, long j) {
    return 1 + ((j + ny) % ny) * nx + (i + nx) % nx;
  };
  for (long j = 0; j < ny; j++)
    for (long i = 0; i < nx; i++) {
      bonds.emplace_back(id(i, j), id(i + 1, j));
      const long shift = j % 2;    // odd rows are shifted right by half a spacing
      bonds.emplace_back(id(i, j), id(i + shift, j + 1));
      bonds.emplace_back(id(i, j), id(i + shift - 1, j + 1));
    }
  return bonds;
}

}    // namespace

TEST(WeibullHash, UniformIsInOpenIntervalAndSymmetricInTags)
{
  for (long a = 1; a < 2000; a++) {
    const double u = spring_uniform(7, 1, a, a + 13);
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_EQ(u, spring_uniform(7, 1, a + 13, a));
  }
}

TEST(WeibullHash, DependsOnSeedTypeAndBothTags)
{
  const double base = spring_uniform(11, 1, 5, 6);
  EXPECT_NE(base, spring_uniform(12, 1, 5, 6));
  EXPECT_NE(base, spring_uniform(11, 2, 5, 6));
  EXPECT_NE(base, spring_uniform(11, 1, 4, 6));
  EXPECT_NE(base, spring_uniform(11, 1, 5, 7));
  std::set<double> distinct;
  for (const auto &[a, b] : lattice_bonds()) distinct.insert(spring_uniform(11, 1, a, b));
  EXPECT_EQ(distinct.size(), lattice_bonds().size());
}

TEST(WeibullLaw, QuantileInvertsCdf)
{
  for (double m : {1.0, 2.0, 4.0, 10.0})
    for (double u : {1e-12, 0.01, 0.3, 0.5, 0.9, 1.0 - 1e-12})
      EXPECT_NEAR(weibull_cdf(weibull_quantile(u, 2.5, m), 2.5, m), u, 1e-12);
}

// the package's quantile at points where the law's value is known by hand: P(F0) = 1 - 1/e for
// every modulus (the characteristic strength), P(5 F0 / 4) = 1 - exp(-(5/4)^m) and
// P(F0 / 2) = 1 - exp(-2^-m) (points where u is not so close to 1 that its rounding dominates)
TEST(WeibullLaw, QuantileAtKnownPoints)
{
  for (double m : {1.0, 2.0, 4.0, 10.0}) {
    EXPECT_NEAR(weibull_quantile(1.0 - std::exp(-1.0), 3.0, m), 3.0, 1e-14) << "m = " << m;
    EXPECT_NEAR(weibull_quantile(-std::expm1(-std::pow(1.25, m)), 3.0, m), 3.75, 1e-12)
        << "m = " << m;
    EXPECT_NEAR(weibull_quantile(-std::expm1(-std::pow(2.0, -m)), 3.0, m), 1.5, 1e-13)
        << "m = " << m;
  }
}

// Kolmogorov-Smirnov at the 1% level on the 3e4 bonds of a lattice, for several moduli.
TEST(WeibullLaw, LatticeThresholdsFollowTheLaw)
{
  const auto bonds = lattice_bonds();
  ASSERT_GE(bonds.size(), 10000u);
  const double critical = 1.628 / std::sqrt((double) bonds.size());
  for (double m : {2.0, 4.0, 10.0})
    for (std::uint64_t seed : {1ULL, 987654321ULL}) {
      std::vector<double> f;
      for (const auto &[a, b] : bonds) f.push_back(spring_threshold(seed, 1, a, b, 1.5, m));
      EXPECT_LT(ks_distance(f, 1.5, m), critical) << "m = " << m << " seed = " << seed;
      // the same sample is far from a law with another modulus: the test can tell them apart
      EXPECT_GT(ks_distance(f, 1.5, m * 1.2), critical) << "m = " << m;
    }
}

// the paper's Eq. Kantenlange2 by what it says, not by its formula: the fibre core 2 r_f does not
// shrink, the matrix between the fibres' surfaces shrinks by the strain, linearly
TEST(RestLength, CoreKeepsMatrixShrinks)
{
  const double s = 1.0, rf = 0.4067;    // the flagship's fibre radius (v_f = 0.6)
  const double core = 2 * rf, gap = s - core;
  EXPECT_DOUBLE_EQ(rest_length(s, core, 0.0), s);       // unstrained: the lattice spacing
  EXPECT_DOUBLE_EQ(rest_length(s, core, 1.0), core);    // the whole matrix gone: fibres touch
  for (double eps : {-0.1, 0.02, 0.06, 0.5}) {
    // the matrix strain is the relative shrinkage of the gap between the fibre surfaces
    const double matrix = rest_length(s, core, eps) - core;
    EXPECT_NEAR((gap - matrix) / gap, eps, 1e-15) << "eps = " << eps;
    // linear: the midpoint's rest length is the mean of its neighbours'
    EXPECT_NEAR(rest_length(s, core, eps),
                0.5 * (rest_length(s, core, eps - 0.01) + rest_length(s, core, eps + 0.01)), 1e-15);
  }
  EXPECT_GT(rest_length(s, core, -0.1), s);    // negative strain expands
}
