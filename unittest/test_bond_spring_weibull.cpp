// bond_style spring/weibull through the LAMMPS C++ API: forces and energies against the
// formulas and fix numdiff, the Weibull law on a lattice, breaking at the threshold, fix adapt,
// newton_bond, restart and data round trips, and the error messages.
#include "lammps_test.h"
#include "weibull_law.h"

#include "atom.h"
#include "bond.h"
#include "compute.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pyrocrack_weibull.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

using namespace LAMMPS_NS;

namespace {

constexpr double K = 50.0, F0 = 2.0, M = 4.0, R0 = 1.0, RCORE = 0.4, KC = 80.0, D = 0.4;

using BondKey = std::pair<tagint, tagint>;

class BondSpringWeibullTest : public LammpsTest {
 protected:
  // the plugin's classes are not linked into the test: ask through LAMMPS's interfaces
  double rest_length(int type) { return lmp->force->bond->equilibrium_distance(type); }
  double broken_springs() { return evaluate("c_count[2]"); }

  // compute bond/local b1 (threshold) of every bond, keyed by (smaller, larger) atom ID
  std::map<BondKey, double> thresholds()
  {
    command("compute thresholds all bond/local b1");
    command("compute thresholds_atoms all property/local batom1 batom2");
    Compute *b1 = lmp->modify->get_compute_by_id("thresholds");
    Compute *atoms = lmp->modify->get_compute_by_id("thresholds_atoms");
    b1->compute_local();
    atoms->compute_local();
    std::map<BondKey, double> result;
    for (int n = 0; n < b1->size_local_rows; n++) {
      const auto a = (tagint) atoms->array_local[n][0], c = (tagint) atoms->array_local[n][1];
      result[{std::min(a, c), std::max(a, c)}] = b1->vector_local[n];
    }
    command("uncompute thresholds");
    command("uncompute thresholds_atoms");
    return result;
  }

  // two atoms a distance r apart along (1, 2, 2)/3, bonded by one bond of the given type
  void two_atoms(double r, int btype, double eps = 0.0, double f0 = F0)
  {
    reopen();
    commands(R"(
      units lj
      atom_style bond
      boundary f f f
      region box block -5 5 -5 5 -5 5
      create_box 1 box bond/types 2 extra/bond/per/atom 1
      mass 1 1.0
      pair_style none
      comm_modify cutoff 4.0
      create_atoms 1 single 0 0 0
      bond_style spring/weibull seed 42
      bond_coeff 2 contact 80 0.4
    )");
    command(fmt::format("create_atoms 1 single {} {} {}", r / 3, 2 * r / 3, 2 * r / 3));
    command(fmt::format("bond_coeff 1 spring {} {} {} {} {} broken 2 eps {}", K, f0, M, R0, RCORE,
                        eps));
    command(fmt::format("create_bonds single/bond {} 1 2", btype));
    command("thermo_style custom step pe ebond press");
    command("thermo_modify norm no");
  }

  // force on an atom, by ID
  std::array<double, 3> force_on(tagint id)
  {
    const int i = lmp->atom->map(id);
    return {lmp->atom->f[i][0], lmp->atom->f[i][1], lmp->atom->f[i][2]};
  }

  // bond types of all bonds, keyed by (smaller, larger) atom ID
  std::map<BondKey, int> bond_types()
  {
    std::map<BondKey, int> types;
    Atom *atom = lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      for (int b = 0; b < atom->num_bond[i]; b++) {
        const tagint a = atom->tag[i], c = atom->bond_atom[i][b];
        types[{std::min(a, c), std::max(a, c)}] = atom->bond_type[i][b];
      }
    return types;
  }

  // 2D periodic triangular lattice (spacing 1) of nx x 2 ny atoms with springs of type 1
  void lattice(int nx, int ny, const std::string &spring_coeff, const std::string &extra = "")
  {
    triangular_lattice("p p p", fmt::format("0 {} 0 {} -0.5 0.5", nx, ny), 3, 2026,
                       "bond_coeff 1 " + spring_coeff +
                           "\nbond_coeff 2 contact 80 0.4\nbond_coeff 3 contact 60 2.0",
                       extra);
    commands(R"(
      reset_atoms id sort yes
      thermo_style custom step pe ebond press
      thermo_modify norm no
    )");
  }
};

}    // namespace

TEST_F(BondSpringWeibullTest, SpringForceAndEnergyFollowTheFormula)
{
  for (double r : {0.7, 0.94, 1.3}) {
    for (double eps : {0.0, 0.1, -0.05}) {
      two_atoms(r, 1, eps);
      command("run 0");
      const double l0 = RCORE + (R0 - RCORE) * (1 - eps);
      const double tension = K * (r - l0);
      const auto f2 = force_on(2), f1 = force_on(1);
      const double unit[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
      for (int d = 0; d < 3; d++) {
        EXPECT_NEAR(f2[d], -tension * unit[d], 1e-12) << "r " << r << " eps " << eps;
        EXPECT_NEAR(f1[d], tension * unit[d], 1e-12);
      }
      EXPECT_NEAR(evaluate("ebond"), 0.5 * K * (r - l0) * (r - l0), 1e-12);
      // run 0 never breaks, however far beyond its threshold a spring is
      EXPECT_EQ(bond_types().begin()->second, 1);
    }
  }
}

// virial: P = sum(r_ij . f_ij) / (3 V) at zero temperature; per-atom energy and stress add up
TEST_F(BondSpringWeibullTest, VirialAndPerAtomTallies)
{
  const double r = 1.3, l0 = R0, tension = K * (r - l0);
  two_atoms(r, 1);
  commands(R"(
    compute pe_atom all pe/atom bond
    compute stress_atom all stress/atom NULL bond
    compute pe_sum all reduce sum c_pe_atom
    compute stress_sum all reduce sum c_stress_atom[1] c_stress_atom[2] c_stress_atom[3]
    thermo_style custom step press c_pe_sum c_stress_sum[*]
    run 0
  )");
  const double volume = 10.0 * 10.0 * 10.0;
  EXPECT_NEAR(evaluate("press"), -tension * r / (3.0 * volume), 1e-12);
  EXPECT_NEAR(evaluate("c_pe_sum"), 0.5 * K * (r - l0) * (r - l0), 1e-12);
  const double unit[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  // compute stress/atom sums to -P_dd V (LAMMPS's sign convention)
  for (int d = 0; d < 3; d++)
    EXPECT_NEAR(evaluate(fmt::format("c_stress_sum[{}]", d + 1)), tension * r * unit[d] * unit[d],
                1e-12);
}

TEST_F(BondSpringWeibullTest, ContactRepelsOnlyOnOverlap)
{
  two_atoms(0.3, 2);
  command("run 0");
  const double push = KC * (D - 0.3);
  EXPECT_NEAR(force_on(2)[0], push / 3, 1e-12);
  EXPECT_NEAR(force_on(2)[2], 2 * push / 3, 1e-12);
  EXPECT_NEAR(evaluate("ebond"), 0.5 * KC * (D - 0.3) * (D - 0.3), 1e-12);

  two_atoms(0.45, 2);
  command("run 0");
  EXPECT_EQ(force_on(2)[0], 0.0);
  EXPECT_EQ(evaluate("ebond"), 0.0);
}

TEST_F(BondSpringWeibullTest, SingleAndBondLocalReportThresholdAndRestLength)
{
  two_atoms(1.2, 1, 0.2);
  commands(R"(
    compute bl all bond/local dist engpot force b1 b2
    compute pl all property/local btype
    run 0
  )");
  Compute *bl = lmp->modify->get_compute_by_id("bl");
  bl->compute_local();
  ASSERT_EQ(bl->size_local_rows, 1);
  const double l0 = RCORE + (R0 - RCORE) * 0.8;
  const double expected_fd = pyrocrack::spring_threshold(42, 1, 1, 2, F0, M);
  EXPECT_NEAR(bl->array_local[0][0], 1.2, 1e-12);
  EXPECT_NEAR(bl->array_local[0][1], 0.5 * K * (1.2 - l0) * (1.2 - l0), 1e-12);
  EXPECT_NEAR(bl->array_local[0][2], -K * (1.2 - l0), 1e-12);    // bond/local: negative = tension
  EXPECT_DOUBLE_EQ(bl->array_local[0][3], expected_fd);
  EXPECT_DOUBLE_EQ(bl->array_local[0][4], l0);

  two_atoms(0.3, 2);
  commands("compute bl all bond/local b1 b2\nrun 0");
  bl = lmp->modify->get_compute_by_id("bl");
  bl->compute_local();
  EXPECT_EQ(bl->array_local[0][0], 0.0);
  EXPECT_EQ(bl->array_local[0][1], D);
}

TEST_F(BondSpringWeibullTest, BreaksExactlyWhenTensionCrossesThreshold)
{
  const double l0 = RCORE + (R0 - RCORE);
  const double fd = pyrocrack::spring_threshold(42, 1, 1, 2, F0, M);
  for (double factor : {1.0 - 1e-9, 1.0 + 1e-9}) {
    two_atoms(l0 + fd / K * factor, 1);
    commands("compute count all count/type bond\nrun 1");    // no integrator: atoms stay put
    const bool broken = factor > 1.0;
    EXPECT_EQ(bond_types().begin()->second, broken ? 2 : 1) << "factor " << factor;
    EXPECT_EQ(broken_springs(), broken ? 1 : 0);
    // a broken spring stops acting in the same force evaluation, and its contact is open
    EXPECT_NEAR(force_on(2)[0], broken ? 0.0 : -fd * factor / 3, 1e-9);
    EXPECT_EQ(evaluate("ebond") == 0.0, broken);
  }
  // compression never breaks
  two_atoms(l0 - 10 * fd / K, 1);
  command("run 1");
  EXPECT_EQ(bond_types().begin()->second, 1);
}

// A spring whose tension passed its threshold by more than `overshoot` F0 within one step was
// not resolved in time: the run stops, naming the spring; `overshoot none` or a larger limit
// lets it break. Atom 2 is moved away by fix move at a constant speed from the rest length, so
// that the tension grows by (F_d + excess F0) / 2 per step: the spring breaks at step 2 with
// the given excess. A spring already past its threshold at the setup breaks at step 1 without
// a check, however far past.
TEST_F(BondSpringWeibullTest, OvershootPastTheLimitStopsTheRun)
{
  const double l0 = RCORE + (R0 - RCORE);
  const double fd = pyrocrack::spring_threshold(42, 1, 1, 2, F0, M);
  ASSERT_GT(fd, 0.6 * F0);    // so that excesses up to 0.6 F0 do not break at step 1
  auto pulled = [&](double excess, const std::string &settings) {
    two_atoms(l0, 1);
    if (!settings.empty()) {
      command("bond_style spring/weibull seed 42 " + settings);
      command(fmt::format("bond_coeff 1 spring {} {} {} {} {} broken 2", K, F0, M, R0, RCORE));
      command("bond_coeff 2 contact 80 0.4");
    }
    const double speed = (fd + excess * F0) / 2 / (K * 0.005);
    commands("compute count all count/type bond\ngroup mover id 2\ntimestep 0.005");
    command(fmt::format("fix pull mover move linear {} {} {}", speed / 3, 2 * speed / 3,
                        2 * speed / 3));
    command("run 3");
  };
  pulled(0.45, "");
  EXPECT_EQ(broken_springs(), 1);
  EXPECT_LAMMPS_ERROR(pulled(0.55, ""),
                      "spring 1-2 of type 1 broke at step 2 .* 0.55 F0 above its threshold .*"
                      "overshoot limit 0.5 F0.*omega_max");
  pulled(0.55, "overshoot 0.6");
  EXPECT_EQ(broken_springs(), 1);
  EXPECT_LAMMPS_ERROR(pulled(0.15, "overshoot 0.1"), "overshoot limit 0.1 F0");
  pulled(0.58, "overshoot none");
  EXPECT_EQ(broken_springs(), 1);
  // past its threshold already at the setup: breaks in the first step without a check
  two_atoms(l0 + (fd + 10 * F0) / K, 1);
  commands("compute count all count/type bond\nrun 1");
  EXPECT_EQ(broken_springs(), 1);
}

// omega_max = sqrt(max_i sum_b k_b / m_i): the M-point mode of the triangular lattice,
// sqrt(6 k / m), whatever newton_bond; and velocity Verlet, stable for omega dt < 2, is stable
// just below 2 / omega_max and unstable just above, so the estimate is the lattice's
// highest frequency.
TEST_F(BondSpringWeibullTest, OmegaMaxIsTheLatticesHighestFrequency)
{
  const std::string spring = "spring 100 1e6 4 1 0.4 broken 2";
  for (const char *newton : {"on", "off"}) {
    lattice(6, 3, spring, fmt::format("newton on {}", newton));
    command("mass 1 4.0");
    command("run 0");
    int dim = -1;
    const auto *omega = static_cast<double *>(lmp->force->bond->extract("omega_max", dim));
    ASSERT_NE(omega, nullptr);
    EXPECT_EQ(dim, 0);
    EXPECT_NEAR(*omega, std::sqrt(6 * 100.0 / 4.0), 1e-12) << "newton_bond " << newton;
  }
  // kinetic energy after 2000 steps (or once it grew a millionfold) over the initial one
  auto growth = [&](double dt) {
    lattice(6, 3, spring);
    commands(R"(
      velocity all create 1e-6 4928459 loop geom
      fix nve all nve
      compute kinetic all ke
      thermo_style custom step c_kinetic
    )");
    command(fmt::format("timestep {:.17g}", dt));
    command("run 0");
    const double initial = evaluate("c_kinetic");
    // in chunks: an unstable run stops once it has grown, before atoms fly apart
    double ratio = 1.0;
    for (int chunk = 0; chunk < 400 && ratio < 1e6; chunk++) {
      command("run 5");
      ratio = evaluate("c_kinetic") / initial;
    }
    return ratio;
  };
  const double limit = 2.0 / std::sqrt(6 * 100.0);
  EXPECT_LT(growth(0.98 * limit), 10.0);
  EXPECT_GT(growth(1.02 * limit), 1e6);
}

TEST_F(BondSpringWeibullTest, ForcesMatchNumericalDerivativeOfEnergy)
{
  lattice(6, 4, "spring 30 1e9 4 1.0 0.4 broken 2 eps 0.05");
  commands(R"(
    create_bonds single/bond 3 1 14
    create_bonds single/bond 3 5 20
    displace_atoms all random 0.08 0.08 0.0 8812
    fix num all numdiff 1 1e-6
    run 1
  )");
  Fix *num = lmp->modify->get_fix_by_id("num");
  double max_force = 0.0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    for (int d = 0; d < 2; d++) {
      EXPECT_NEAR(lmp->atom->f[i][d], num->array_atom[i][d], 1e-6);
      max_force = std::max(max_force, std::fabs(lmp->atom->f[i][d]));
    }
  EXPECT_GT(max_force, 1.0);    // the comparison is not between zeros
}

TEST_F(BondSpringWeibullTest, LatticeThresholdsFollowWeibullLaw)
{
  lattice(70, 40, "spring 30 1.5 4 1.0 0.4 broken 2");
  commands("compute bl all bond/local b1\nrun 0");
  Compute *bl = lmp->modify->get_compute_by_id("bl");
  bl->compute_local();
  std::vector<double> fd(bl->vector_local, bl->vector_local + bl->size_local_rows);
  ASSERT_GE(fd.size(), 10000u);
  std::sort(fd.begin(), fd.end());
  double ks = 0.0;
  const double n = (double) fd.size();
  for (size_t i = 0; i < fd.size(); i++) {
    const double cdf = pyrocrack_test::weibull_cdf(fd[i], 1.5, 4.0);
    ks = std::max({ks, cdf - i / n, (i + 1) / n - cdf});
  }
  EXPECT_LT(ks, 1.628 / std::sqrt(n));
}

// Without motion, one step breaks exactly the springs whose threshold is below the tension:
// the broken fraction is the Weibull probability of that tension.
TEST_F(BondSpringWeibullTest, BrokenFractionOfUniformlyStrainedLattice)
{
  const double eps = 0.5, k = 10.0, f0 = 3.0, m = 4.0;
  lattice(20, 12, fmt::format("spring {} {} {} 1.0 0.4 broken 2 eps {}", k, f0, m, eps));
  commands("compute count all count/type bond\nrun 1");
  const double tension = k * 0.6 * eps;
  const double p = pyrocrack_test::weibull_cdf(tension, f0, m);
  const auto types = bond_types();
  double nbroken = 0;
  for (const auto &[key, type] : types) nbroken += (type == 2);
  const double n = (double) types.size();
  EXPECT_NEAR(nbroken / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
  EXPECT_DOUBLE_EQ(broken_springs(), nbroken);
}

TEST_F(BondSpringWeibullTest, FixAdaptMovesTheRestLength)
{
  two_atoms(1.0, 1, 0.0, 1e6);
  commands(R"(
    variable e equal ramp(0.0,0.2)
    fix shrink all adapt 1 bond spring/weibull eps 1 v_e reset no
    run 10
  )");
  const double l0 = RCORE + (R0 - RCORE) * (1 - 0.2);
  EXPECT_DOUBLE_EQ(rest_length(1), l0);
  commands("unfix shrink\nrun 0");
  EXPECT_NEAR(force_on(2)[0], -K * (1.0 - l0) / 3, 1e-12);

  two_atoms(1.0, 1);
  commands(R"(
    variable r equal 1.1
    fix grow all adapt 1 bond spring/weibull r0 1 v_r reset no
    run 1
  )");
  EXPECT_DOUBLE_EQ(rest_length(1), 1.1);

  two_atoms(1.0, 1);
  command("variable e equal 0.1");
  EXPECT_LAMMPS_ERROR(commands("fix bad all adapt 1 bond spring/weibull rcore 1 v_e\nrun 0"),
                      "Fix adapt bond style parameter rcore not supported");

  // adapted values that make no rest length stop the run with the reason
  two_atoms(1.0, 1);
  command("variable r equal 0.3");
  EXPECT_LAMMPS_ERROR(commands("fix small all adapt 1 bond spring/weibull r0 1 v_r\nrun 1"),
                      "type 1 has r0 = 0.3 and rcore = 0.4; need 0 <= rcore < r0");
  two_atoms(1.0, 1);
  command("variable e equal 3.0");
  EXPECT_LAMMPS_ERROR(commands("fix far all adapt 1 bond spring/weibull eps 1 v_e\nrun 1"),
                      "eps = 3 of type 1 gives a non-positive rest length");
}

TEST_F(BondSpringWeibullTest, NewtonBondOnAndOffGiveTheSameForces)
{
  std::map<tagint, std::array<double, 3>> forces[2];
  for (int newton : {0, 1}) {
    lattice(6, 4, "spring 30 1e9 4 1.0 0.4 broken 2 eps 0.05",
            newton ? "newton on on" : "newton off off");
    commands("displace_atoms all random 0.08 0.08 0.0 8812\nrun 0");
    for (tagint id = 1; id <= lmp->atom->natoms; id++) forces[newton][id] = force_on(id);
  }
  for (const auto &[id, f] : forces[0])
    for (int d = 0; d < 3; d++) EXPECT_NEAR(f[d], forces[1][id][d], 1e-13);
}

TEST_F(BondSpringWeibullTest, RestartAndDataFilesKeepBrokenSpringsAndThresholds)
{
  lattice(10, 6, "spring 10 3 4 1.0 0.4 broken 2 eps 0.5");
  commands("compute count all count/type bond\nrun 1");
  const auto before = bond_types();
  const double nbroken = broken_springs();
  ASSERT_GT(nbroken, 20);
  ASSERT_LT(nbroken, before.size() - 20.0);
  // thresholds of the springs still intact (a broken one reports 0)
  auto intact_thresholds = [&]() {
    auto all = thresholds();
    for (auto it = all.begin(); it != all.end();) it = it->second == 0.0 ? all.erase(it) : ++it;
    return all;
  };
  const auto thresholds_before = intact_thresholds();
  ASSERT_EQ(thresholds_before.size(), before.size() - (size_t) nbroken);
  commands("write_restart spring.restart\nwrite_data spring.data");

  reopen();
  commands("read_restart spring.restart\ncompute count all count/type bond\nrun 0");
  EXPECT_EQ(bond_types(), before);
  EXPECT_EQ(broken_springs(), nbroken);
  EXPECT_EQ(intact_thresholds(), thresholds_before);
  EXPECT_EQ(rest_length(1), 0.4 + 0.6 * 0.5);

  reopen();
  commands(R"(
    atom_style bond
    dimension 2
    bond_style spring/weibull seed 2026
    read_data spring.data
    pair_style none
    comm_modify cutoff 2.5
    run 0
  )");
  EXPECT_EQ(bond_types(), before);
  EXPECT_EQ(intact_thresholds(), thresholds_before);
  EXPECT_EQ(rest_length(1), 0.4 + 0.6 * 0.5);
}

TEST_F(BondSpringWeibullTest, BadInputEndsInANamedError)
{
  auto style = [&](const std::string &line) {
    two_atoms(1.0, 1);
    command(line);
  };
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull"), "requires the seed keyword");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed 0"), "seed must be a positive");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed -4"), "seed must be a positive");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed"), "[Ii]llegal|[Mm]issing");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed 3 damp 1"),
                      "Bond style spring/weibull: unknown keyword damp");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed 3 overshoot -1"),
                      "overshoot must be > 0 or none, not -1");
  // 0 would silently mean none
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed 3 overshoot 0"),
                      "overshoot must be > 0 or none, not 0");
  EXPECT_LAMMPS_ERROR(style("bond_style spring/weibull seed 3 overshoot"), "[Ii]llegal|[Mm]issing");

  const std::map<std::string, std::string> bad_coeffs = {
      {"bond_coeff 1 spring 0 2 4 1 0.4 broken 2", "k must be > 0"},
      {"bond_coeff 1 spring 50 -2 4 1 0.4 broken 2", "F0 must be > 0"},
      {"bond_coeff 1 spring 50 2 0 1 0.4 broken 2", "modulus m must be > 0"},
      {"bond_coeff 1 spring 50 2 4 0 0.4 broken 2", "r0 must be > 0"},
      {"bond_coeff 1 spring 50 2 4 1 -0.1 broken 2", "rcore must satisfy"},
      {"bond_coeff 1 spring 50 2 4 1 1.0 broken 2", "rcore must satisfy"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 3", "broken type 3 is out of range"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 0", "broken type 0 is out of range"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 1", "cannot break into itself"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broke 2", "expects keyword 'broken'"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken", "expects: T spring k F0 m r0"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 2 eps", "expects: T spring k F0 m r0"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 2 strain 0.1",
       "unknown bond_coeff spring keyword strain"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 2 eps 3", "non-positive rest length"},
      {"bond_coeff 1 spring 50 2 4 1 0.4 broken 2 eps x", "[Ee]xpected floating point"},
      {"bond_coeff 1 harmonic 50 1", "unknown bond_coeff law .harmonic."},
      {"bond_coeff 2 contact 0 0.4", "contact kc must be > 0"},
      {"bond_coeff 2 contact 80 -1", "contact d must be > 0"},
      {"bond_coeff 2 contact 80", "expects: Tb contact kc d"},
      {"bond_coeff 3 contact 80 1", "[Nn]umeric index 3 is out of bounds"},
  };
  for (const auto &[line, message] : bad_coeffs) EXPECT_LAMMPS_ERROR(style(line), message);

  // the type map is checked once all coefficients are known
  reopen();
  commands(R"(
    units lj
    atom_style bond
    region box block -5 5 -5 5 -5 5
    create_box 1 box bond/types 3 extra/bond/per/atom 1
    mass 1 1.0
    pair_style none
    bond_style spring/weibull seed 42
    bond_coeff 1 spring 50 2 4 1 0.4 broken 3
    bond_coeff 2 spring 50 2 4 1 0.4 broken 3
    bond_coeff 3 contact 80 0.4
  )");
  EXPECT_LAMMPS_ERROR(command("run 0"), "spring types 1 and 2 share the broken type 3");
  commands("bond_coeff 2 spring 50 2 4 1 0.4 broken 1");
  EXPECT_LAMMPS_ERROR(command("run 0"), "broken type 1 of spring type 2 is not a contact type");

  // broken types may be type labels, as bond types elsewhere in LAMMPS
  commands(R"(
    labelmap bond 1 matrix 2 interface 3 cracked
    bond_coeff 1 spring 50 2 4 1 0.4 broken cracked
    bond_coeff 2 spring 50 2 4 1 0.4 broken cracked
  )");
  EXPECT_LAMMPS_ERROR(command("run 0"), "spring types 1 and 2 share the broken type 3");
  EXPECT_LAMMPS_ERROR(command("bond_coeff 1 spring 50 2 4 1 0.4 broken nolabel"),
                      "nolabel|[Ee]xpected integer");
}
