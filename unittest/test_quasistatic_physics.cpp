// LAMMPS-free tests of the quasi-static solver (src/pyrocrack_quasistatic.h) and its CHOLMOD
// factorisation (src/pyrocrack_cholmod.h): the rank-one downdate against a fresh factorisation,
// and scenes whose answers are derived by hand (a chain between side bars, a fibre bundle with
// equal load sharing, a bundle pressed onto a contact), as tools/tests/test_quasistatic.py
// checks the Python solver.
#include "pyrocrack_cholmod.h"
#include "pyrocrack_quasistatic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace pyrocrack;
using namespace pyrocrack::quasistatic;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// a dense symmetric positive definite matrix as the upper triangle of a full pattern
struct Dense {
  int n;
  std::vector<double> a;    // n x n
  std::vector<int> colptr, rowind;
  std::vector<double> upper() const
  {
    std::vector<double> v;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i <= j; ++i) v.push_back(a[i * n + j]);
    return v;
  }
  explicit Dense(int n_) : n(n_), a(n_ * n_, 0.0)
  {
    colptr.push_back(0);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) rowind.push_back(i);
      colptr.push_back((int) rowind.size());
    }
  }
};

std::vector<double> multiply(const Dense &m, const std::vector<double> &x)
{
  std::vector<double> y(m.n, 0.0);
  for (int i = 0; i < m.n; ++i)
    for (int j = 0; j < m.n; ++j) y[i] += m.a[i * m.n + j] * x[j];
  return y;
}

TEST(Cholmod, DowndateAndUpdateEqualAFreshFactorisation)
{
  const int n = 12;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Dense m(n);
  for (int k = 0; k < 3 * n; ++k) {    // a sum of rank-one terms plus the diagonal
    std::vector<double> v(n);
    for (double &x : v) x = uniform(random);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m.a[i * n + j] += v[i] * v[j];
  }
  for (int i = 0; i < n; ++i) m.a[i * n + i] += 1.0;
  CholmodFactorisation factor;
  factor.analyse(n, m.colptr, m.rowind);
  ASSERT_TRUE(factor.factorise(m.upper()));
  // take out c c^T with c on rows 2, 5 and 9, then put back d d^T on rows 0 and 11
  const int rows[3] = {9, 2, 5};
  const double c[3] = {0.8, -0.3, 0.5};
  ASSERT_TRUE(factor.modify(false, 3, rows, c));
  for (int u = 0; u < 3; ++u)
    for (int v = 0; v < 3; ++v) m.a[rows[u] * n + rows[v]] -= c[u] * c[v];
  const int rows_d[2] = {11, 0};
  const double d[2] = {0.7, 0.4};
  ASSERT_TRUE(factor.modify(true, 2, rows_d, d));
  for (int u = 0; u < 2; ++u)
    for (int v = 0; v < 2; ++v) m.a[rows_d[u] * n + rows_d[v]] += d[u] * d[v];
  std::vector<double> b(n), x;
  for (double &value : b) value = uniform(random);
  factor.solve(b, x);
  const std::vector<double> back = multiply(m, x);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(back[i], b[i], 1e-12);
}

TEST(Cholmod, ADowndateThatLeavesNoPositivePivotFails)
{
  Dense m(2);
  m.a = {2.0, 0.0, 0.0, 1.0};
  CholmodFactorisation factor;
  factor.analyse(2, m.colptr, m.rowind);
  ASSERT_TRUE(factor.factorise(m.upper()));
  const int rows[1] = {1};
  const double c[1] = {1.0};    // leaves diag(2, 0)
  EXPECT_FALSE(factor.modify(false, 1, rows, c));
}

// --- scenes --------------------------------------------------------------------------------

const double K = 100.0;

BondLaw spring(double k, double rcore, int broken)
{
  BondLaw law;
  law.spring = true;
  law.k = k;
  law.r0 = 1.0;
  law.rcore = rcore;
  law.f0 = 1.0;
  law.m = 4.0;
  law.broken = broken;
  return law;
}

BondLaw contact(double kc, double d)
{
  BondLaw law;
  law.kc = kc;
  law.d = d;
  return law;
}

struct SceneBuilder {
  Scene s;
  int atom(double x, double y, int xdof, int ydof)
  {
    s.x.push_back(x);
    s.x.push_back(y);
    s.dof.push_back(xdof);
    s.dof.push_back(ydof);
    s.stretched.push_back(0);
    s.xref.push_back(x);
    s.ndof = std::max({s.ndof, xdof + 1, ydof + 1});
    return (int) s.stretched.size() - 1;
  }
  void bond(int a, int b, int type, double threshold, bool intact = true)
  {
    s.a.push_back(a);
    s.b.push_back(b);
    s.spring_type.push_back(type);
    s.threshold.push_back(threshold);
    s.intact.push_back(intact);
  }
};

// the loading eps = eps_max t over t in [0, 1] for every bond type
Segment loading(int ntypes, double eps0, double eps1, double t0 = 0.0, double t1 = 1.0)
{
  Segment g;
  g.t0 = t0;
  g.t1 = t1;
  g.eps0.assign(ntypes + 1, eps0);
  g.eps1.assign(ntypes + 1, eps1);
  return g;
}

TEST(QuasiStatic, ChainBetweenSideBarsCarriesKTimesTheShrinkage)
{
  // a chain of springs between two held atoms, started crooked: pulled straight and level, every
  // spring at k (r0 - rcore) eps (its length stays r0)
  const int n = 5;
  const double rcore = 0.8, eps = 0.04;
  SceneBuilder b;
  b.atom(0.0, 0.0, -1, -1);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> wiggle(-0.05, 0.05);
  for (int i = 1; i <= n; ++i) b.atom(i, wiggle(random), 2 * (i - 1), 2 * (i - 1) + 1);
  b.atom(n + 1.0, 0.0, -1, -1);
  for (int i = 0; i <= n; ++i) b.bond(i, i + 1, 1, inf);
  b.s.laws = {BondLaw(), spring(K, rcore, 2), contact(K, rcore)};
  // the bond vectors of the crooked start are the reference: the rest length is r0 = 1
  CholmodFactorisation factor;
  Solver solver(b.s, factor);
  solver.begin(loading(2, 0.0, 0.0));
  solver.advance(loading(2, 0.0, eps));
  EXPECT_LE(solver.residual_norm(), solver.force_tolerance());
  for (std::size_t k = 0; k <= n; ++k)
    EXPECT_NEAR(solver.bond_tension((int) k), K * (1.0 - rcore) * eps, 1e-11);
  for (int i = 1; i <= n; ++i) {
    EXPECT_NEAR(solver.position(2 * i), (double) i, 1e-10);
    EXPECT_NEAR(solver.position(2 * i + 1), 0.0, 1e-10);
  }
}

// N springs between the fixed bottom bar and the top bar (one y unknown), which a stiff spring
// KL holds to a fixed atom above. With n intact and delta = (r0 - rcore) eps, the top bar's
// balance n k (w + delta) = KL (delta - w) gives each spring T_n = 2 k KL delta / (KL + n k):
// the weakest intact breaks first, and the next at once while T_(n-1) exceeds its threshold
TEST(QuasiStatic, BundleBreaksInTheOrderAndAtTheStrainsOfEqualLoadSharing)
{
  const std::vector<double> thresholds = {1.3, 0.5, 2.0, 0.56, 1.32, 0.52};
  const int n = (int) thresholds.size();
  const double kl = 300.0, rcore = 0.5, eps_max = 0.05;
  SceneBuilder b;
  for (int i = 0; i < n; ++i) b.atom(i, 0.0, -1, -1);
  for (int i = 0; i < n; ++i) b.atom(i, 1.0, -1, 0);
  const int anchor = b.atom(0.0, 2.0, -1, -1);
  for (int i = 0; i < n; ++i) b.bond(i, n + i, 1, thresholds[i]);
  b.bond(n, anchor, 3, inf);
  b.s.laws = {BondLaw(), spring(K, rcore, 2), contact(K, rcore), spring(kl, rcore, 4),
              contact(kl, rcore)};
  CholmodFactorisation factor;
  Solver solver(b.s, factor);
  solver.begin(loading(4, 0.0, 0.0));
  solver.advance(loading(4, 0.0, eps_max));

  std::vector<double> sorted = thresholds;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> order, avalanche;
  std::vector<double> strain;
  double eps = 0.0;
  int count = 0;
  for (int j = 0; j < n; ++j) {
    const double needed = sorted[j] * (kl + (n - j) * K) / (2 * K * kl) / (1.0 - rcore);
    if (needed > eps) {
      eps = needed;
      ++count;
    }
    order.push_back(
        (int) (std::find(thresholds.begin(), thresholds.end(), sorted[j]) - thresholds.begin()));
    strain.push_back(eps);
    avalanche.push_back(count);
  }
  const auto &breaks = solver.breaks();
  ASSERT_EQ(breaks.size(), (std::size_t) n);
  for (int j = 0; j < n; ++j) {
    EXPECT_EQ(breaks[j].bond, order[j]) << "break " << j;
    EXPECT_NEAR(breaks[j].eps, strain[j], 1e-8 * strain[j]) << "break " << j;
    EXPECT_EQ(breaks[j].avalanche, avalanche[j]) << "break " << j;
  }
  EXPECT_EQ(avalanche, (std::vector<int>{1, 1, 1, 2, 2, 3}));
  // the avalanche's first break is at its threshold, the others above
  EXPECT_NEAR(breaks[0].load, 1.0, 1e-8);
  EXPECT_GT(breaks[1].load, 1.0 + 1e-3);
}

// three bundle springs (thresholds 1.0, 0.5, 0.55) pull the top bar down against a load spring
// (KL = 100); delta = eps / 2. A broken spring between the bars, a contact (kc = 200, d =
// 0.999), starts pushing at eps = 0.004; then T = (400 delta - 0.2) / 6 and the weakest breaks
// at eps = 0.016, not at the 0.02 the contact-free slope predicts; the second at once; with one
// left the bar rises off the contact and it breaks at eps = 0.02
TEST(QuasiStatic, AContactThatClosesChangesTheBreakStrains)
{
  const double rcore = 0.5;
  SceneBuilder b;
  for (int i = 0; i < 4; ++i) b.atom(i, 0.0, -1, -1);
  for (int i = 0; i < 4; ++i) b.atom(i, 1.0, -1, 0);
  const int anchor = b.atom(0.0, 2.0, -1, -1);
  const double thresholds[3] = {1.0, 0.5, 0.55};
  for (int i = 0; i < 3; ++i) b.bond(i, 4 + i, 1, thresholds[i]);
  b.bond(3, 7, 1, inf, false);
  b.bond(4, anchor, 3, inf);
  b.s.laws = {BondLaw(), spring(K, rcore, 2), contact(200.0, 0.999), spring(100.0, rcore, 4),
              contact(100.0, rcore)};
  for (bool stops : {true, false}) {
    CholmodFactorisation factor;
    Solver solver(b.s, factor);
    solver.begin(loading(4, 0.0, 0.0));
    if (stops) {    // stops on either side of the switch: 0.003, 0.005, 0.03
      solver.advance(loading(4, 0.0, 0.003, 0.0, 0.1));
      EXPECT_GT(solver.bond_length(3), 0.999);
      solver.advance(loading(4, 0.003, 0.005, 0.1, 0.2));
      EXPECT_LT(solver.bond_length(3), 0.999);
      solver.advance(loading(4, 0.005, 0.03, 0.2, 1.0));
      EXPECT_GE(solver.bond_length(3), 0.999 - 1e-12);
    } else {
      solver.advance(loading(4, 0.0, 0.03));
    }
    const auto &breaks = solver.breaks();
    ASSERT_EQ(breaks.size(), 3u);
    const int bond[3] = {1, 2, 0};
    const double eps[3] = {0.016, 0.016, 0.02};
    const long avalanche[3] = {1, 1, 2};
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(breaks[j].bond, bond[j]);
      EXPECT_NEAR(breaks[j].eps, eps[j], 1e-8 * eps[j]);
      EXPECT_EQ(breaks[j].avalanche, avalanche[j]);
    }
  }
}

TEST(QuasiStatic, PrescribedXFollowTheStretch)
{
  // one spring between a held atom at x = 0 and a stretched held atom at x = 2, with a free
  // fibre between: both halves carry k (r - l0) with r = (1 + stretch), the fibre in the middle
  SceneBuilder b;
  b.atom(0.0, 0.0, -1, -1);
  const int middle = b.atom(1.0, 0.0, 0, 1);
  const int end = b.atom(2.0, 0.0, -1, -1);
  b.s.stretched[end] = 1;
  b.bond(0, middle, 1, inf);
  b.bond(middle, end, 1, inf);
  b.s.laws = {BondLaw(), spring(K, 0.5, 2), contact(K, 0.5)};
  CholmodFactorisation factor;
  Solver solver(b.s, factor);
  Segment g = loading(2, 0.0, 0.0);
  solver.begin(g);
  g.stretch1 = 0.01;
  solver.advance(g);
  EXPECT_NEAR(solver.position(2 * end), 2.02, 1e-14);
  EXPECT_NEAR(solver.position(2 * middle), 1.01, 1e-10);
  EXPECT_NEAR(solver.bond_tension(0), K * 0.01, 1e-10);
  EXPECT_NEAR(solver.bond_tension(1), K * 0.01, 1e-10);
}

}    // namespace
