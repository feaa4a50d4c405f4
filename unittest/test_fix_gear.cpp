// fix gear through the LAMMPS C++ API: convergence order and stability limit on the (damped)
// harmonic oscillator against the analysis in pyrocrack_gear.h, restart and run continuity,
// atom sorting, timestep changes, reset, per-atom masses, 2d, post_force fixes, the Verlet
// equivalence of order 2, and the error messages.
#include "lammps_test.h"

#include "atom.h"
#include "domain.h"
#include "gear_analysis.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <vector>

using namespace LAMMPS_NS;
namespace gear = pyrocrack::gear;

namespace {

const char *law_name(gear::ForceLaw law)
{
  return law == gear::ForceLaw::velocity ? "velocity" : "position";
}

// exact solution of x'' = -x - 2 zeta x' (zeta < 1) after time t from (x0, v0)
double exact_x(double x0, double v0, double zeta, double t)
{
  const double wd = std::sqrt(1 - zeta * zeta);
  return std::exp(-zeta * t) * (x0 * std::cos(wd * t) + (v0 + zeta * x0) / wd * std::sin(wd * t));
}

class FixGearTest : public LammpsTest {
 protected:
  // One atom of mass 1 in a well of stiffness 1 (omega = 1), damped by fix viscous with
  // gamma = 2 zeta, starting at rest at x = x0. No reneighbouring: unstable runs must reach
  // the fix's own check, not the neighbour code.
  void oscillator(const std::string &gear_args, double zeta, double dt, double x0 = 1.0)
  {
    reopen();
    commands(R"(
      units lj
      atom_style atomic
      atom_modify map array
      boundary f f f
      region box block -1e6 1e6 -1e6 1e6 -1e6 1e6
      create_box 1 box
      create_atoms 1 single 0 0 0
      mass 1 1.0
      neigh_modify every 100000000 delay 0 check no
      fix well all spring/self 1.0
      thermo 0
    )");
    command(fmt::format("set atom 1 x {:.17g}", x0));
    if (zeta > 0) command(fmt::format("fix damp all viscous {:.17g}", 2 * zeta));
    command("fix int all gear " + gear_args);
    command(fmt::format("timestep {:.17g}", dt));
  }
  double x1() { return evaluate("x[1]"); }
  double v1() { return evaluate("vx[1]"); }

  // position error over [4, 8] against the exact solution through the state at t = 4, when
  // the start-up transient of the zeroed higher derivatives has decayed
  double settled_error(int order, gear::ForceLaw law, double zeta, double dt)
  {
    oscillator(fmt::format("order {} c0 {}", order, law_name(law)), zeta, dt);
    const long n = std::lround(4 / dt);
    command(fmt::format("run {}", n));
    const double xs = x1(), vs = v1();
    command(fmt::format("run {}", n));
    return std::fabs(x1() - exact_x(xs, vs, zeta, n * dt));
  }

  // an LJ crystal with thermal motion, optionally damped, all atoms integrated by fix int
  void crystal(const std::string &integrator, bool damped, const std::string &sort = "0 0.0")
  {
    reopen();
    commands(R"(
      units lj
      atom_style atomic
      atom_modify map array
      lattice fcc 0.8442 origin 0.25 0.25 0.25
      region box block 0 4 0 4 0 4
      create_box 1 box
      create_atoms 1 box
      mass 1 1.0
      pair_style lj/cut 2.5
      pair_coeff 1 1 1.0 1.0 2.5
      neigh_modify every 1 delay 0 check no
      velocity all create 0.1 4928459 loop geom
      timestep 0.005
      thermo 0
    )");
    command("atom_modify sort " + sort);
    if (damped) command("fix damp all viscous 0.5");
    command("fix int all " + integrator);
  }

  // what LAMMPS logs while it runs `cmd` (written to `file`, which is removed again)
  std::string logged(const std::string &cmd, const std::string &file)
  {
    command("log " + file);
    command(cmd);
    command("log none");
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(file.c_str());
    return text;
  }

  // positions and velocities ordered by atom ID
  std::vector<double> state()
  {
    std::vector<double> s;
    Atom *atom = lmp->atom;
    for (tagint id = 1; id <= (tagint) atom->natoms; id++) {
      const int i = atom->map(id);
      for (int d = 0; d < 3; d++) s.push_back(atom->x[i][d]);
      for (int d = 0; d < 3; d++) s.push_back(atom->v[i][d]);
    }
    return s;
  }
  static double max_difference(const std::vector<double> &a, const std::vector<double> &b)
  {
    double m = 0.0;
    for (size_t k = 0; k < a.size(); k++) m = std::max(m, std::fabs(a[k] - b[k]));
    return m;
  }
};

}    // namespace

TEST_F(FixGearTest, SyntaxErrors)
{
  oscillator("", 0.0, 0.01);
  EXPECT_LAMMPS_ERROR(command("fix bad all gear order 1"), "Fix gear: order 1 is out of range");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear order 6"), "Fix gear: order 6 is out of range");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear order"), "fix gear order");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear c0 force"), "c0 must be position or velocity");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear reset maybe"), "boolean");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear drag 0.1"), "Fix gear: unknown keyword drag");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear damping -1"),
                      "Fix gear: damping must be >= 0, not -1");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear damping"), "fix gear damping");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear order 4 4"), "Fix gear: unknown keyword 4");
  // the last one used to win in silence
  EXPECT_LAMMPS_ERROR(command("fix bad all gear order 4 order 2"),
                      "Fix gear: keyword order is given twice");
  EXPECT_LAMMPS_ERROR(command("fix bad all gear stability maybe"),
                      "Fix gear: stability must be error or warn, not maybe");
}

TEST_F(FixGearTest, RespaIsRefused)
{
  oscillator("", 0.0, 0.01);
  command("run_style respa 2 2");
  EXPECT_LAMMPS_ERROR(command("run 1"), "Fix gear: run_style respa is not supported");
}

TEST_F(FixGearTest, WarnsForTwoIntegrators)
{
  oscillator("", 0.0, 0.01);
  command("fix twice all nve");
  EXPECT_NE(logged("run 0", "gear_two_integrators.log").find("time integrated more than once"),
            std::string::npos);
}

TEST_F(FixGearTest, NonFiniteStateStopsWithAnError)
{
  const double limit = (double) gear::stability_limit(4, gear::ForceLaw::position, 0.0);
  oscillator("", 0.0, 3 * limit);
  // found within 100 steps of diverging, although the neighbour lists are never rebuilt
  EXPECT_LAMMPS_ERROR(command("run 100000"),
                      "Fix gear int: non-finite position or velocity by step [0-9]?[0-9]?[0-9]; "
                      "the timestep .* is probably beyond the stability limit");
}

// Every order and coefficient set converges with the order derived in pyrocrack_gear.h, with
// and without velocity-dependent forces.
TEST_F(FixGearTest, ConvergenceOrderOnTheOscillator)
{
  for (int order = gear::min_order; order <= gear::max_order; order++)
    for (auto law : {gear::ForceLaw::position, gear::ForceLaw::velocity})
      for (double zeta : {0.0, 0.1}) {
        const double measured = std::log2(settled_error(order, law, zeta, 0.02) /
                                          settled_error(order, law, zeta, 0.01));
        const double tolerance = order == 5 && zeta == 0.0 ? 0.5 : 0.25;
        EXPECT_NEAR(measured, gear::accuracy_order(order), tolerance)
            << "order " << order << " c0 " << law_name(law) << " zeta " << zeta;
      }
}

// Just below the derived limit the motion stays bounded, just above it grows: the run length
// gives the growing mode a factor e^15 at the growth rate derived for 1.03 times the limit.
TEST_F(FixGearTest, StabilityLimitOnTheOscillator)
{
  for (int order = gear::min_order; order <= gear::max_order; order++)
    for (double zeta : {0.0, 0.1, 0.5, 1.0}) {
      // undamped 5- and 6-value schemes grow slowly at any timestep (principal root)
      if (zeta == 0.0 && order == 5) continue;
      const auto law = gear::ForceLaw::position;
      const double limit = (double) gear::stability_limit(order, law, zeta);
      const double growth =
          std::log((double) gear::spectral_radius(order, law, zeta, 1.03 * limit));
      const long steps = std::lround(15.0 / growth);
      for (double factor : {0.97, 1.03}) {
        oscillator(fmt::format("order {}", order), zeta, factor * limit);
        command(fmt::format("run {}", steps));
        const double amplitude = std::hypot(x1(), v1());
        if (factor < 1)
          EXPECT_LT(amplitude, 1.01) << "order " << order << " zeta " << zeta << " " << steps;
        else
          EXPECT_GT(amplitude, 100.0) << "order " << order << " zeta " << zeta << " " << steps;
      }
    }
}

// run 2N = run N + run N = run N + write_restart + read_restart + run N, bitwise on one rank
TEST_F(FixGearTest, RestartAndRunSplitAreBitwiseContinuations)
{
  for (int order = gear::min_order; order <= gear::max_order; order++) {
    const std::string fix = fmt::format("gear order {} c0 velocity", order);
    crystal(fix, true);
    command("run 100");
    const auto whole = state();

    crystal(fix, true);
    command("run 50");
    command("run 50");
    EXPECT_EQ(state(), whole) << "order " << order << ": run 50 + run 50";

    crystal(fix, true);
    command("run 50");
    command("write_restart gear.restart");
    reopen();
    commands(R"(
      read_restart gear.restart
      pair_style lj/cut 2.5
      pair_coeff 1 1 1.0 1.0 2.5
      neigh_modify every 1 delay 0 check no
      timestep 0.005
      thermo 0
      fix damp all viscous 0.5
    )");
    command("fix int all " + fix);
    command("run 50");
    EXPECT_EQ(state(), whole) << "order " << order << ": restart";
  }
  std::remove("gear.restart");
}

// Sorting permutes the per-atom derivatives with the atoms: only the force summation order
// changes, so trajectories agree to rounding; lost derivatives would show at O(1).
TEST_F(FixGearTest, AtomSortingKeepsTheDerivatives)
{
  // hot enough to melt, so that atoms change bins and the sorting permutations are not trivial
  crystal("gear", true, "0 0.0");
  command("velocity all create 3.0 4928459 loop geom");
  command("run 200");
  const auto unsorted = state();
  crystal("gear", true, "7 0.8");
  command("velocity all create 3.0 4928459 loop geom");
  command("run 200");
  EXPECT_LT(max_difference(state(), unsorted), 1e-9);
}

// Keyword damping is fix viscous's drag, applied where a fix viscous defined next would act: the
// same trajectory to the last bit (issue 28: fix gear read fix viscous's gamma through its
// protected member before; now it knows its own)
TEST_F(FixGearTest, DampingIsFixViscousToTheBit)
{
  crystal("gear", true);
  command("run 200");
  const auto viscous = state();
  crystal("gear damping 0.5", false);
  command("run 200");
  EXPECT_EQ(state(), viscous);
  crystal("gear", false);
  command("run 200");
  EXPECT_GT(max_difference(state(), viscous), 1e-3);    // the damping matters
}

// Order 2 with c0 position is velocity Verlet written in scaled variables (see the doc page):
// x + dt v + dt^2/2 a versus x + dt (v + dt/2 a) differ only by rounding.
TEST_F(FixGearTest, OrderTwoIsVelocityVerlet)
{
  crystal("nve", false);
  command("run 200");
  const auto verlet = state();
  crystal("gear order 2", false);
  command("run 200");
  const double difference = max_difference(state(), verlet);
  EXPECT_LT(difference, 1e-11);
  crystal("gear order 3", false);
  command("run 200");
  EXPECT_GT(max_difference(state(), verlet), 1e3 * std::max(difference, 1e-14));
}

// A timestep change rescales the stored derivatives: the error after halving dt stays at the
// level of the scheme, while re-initialising (reset yes) costs the start-up error again.
TEST_F(FixGearTest, TimestepChangeRescalesAndResetRestarts)
{
  auto error_after_halving = [&](const std::string &args) {
    oscillator(args, 0.1, 0.02);
    command("run 200");
    const double xs = x1(), vs = v1();
    command("timestep 0.01");
    command("run 400");
    return std::fabs(x1() - exact_x(xs, vs, 0.1, 4.0));
  };
  const double rescaled = error_after_halving("order 4");
  const double reset = error_after_halving("order 4 reset yes");
  EXPECT_LT(rescaled, 1e-8);
  EXPECT_GT(reset, 100 * rescaled);

  // reset yes is the same as a fresh fix at the start of the run
  oscillator("order 4 reset yes", 0.1, 0.02);
  command("run 100");
  command("run 100");
  const double with_reset = x1();
  oscillator("order 4", 0.1, 0.02);
  command("run 100");
  command("unfix int");
  command("fix int all gear order 4");
  command("run 100");
  EXPECT_EQ(x1(), with_reset);
}

// velocity, set or displace_atoms between runs: the fix notices and starts again from the new
// state, exactly as a fix defined afresh after the change; without a change a run continues
TEST_F(FixGearTest, ChangesBetweenRunsReinitialiseTheDerivatives)
{
  for (const char *change : {"set atom 1 vx 0.3", "displace_atoms all move 0.2 0 0"}) {
    oscillator("order 4", 0.1, 0.02);
    command("run 100");
    command(change);
    command("run 100");
    const double noticed = x1();
    oscillator("order 4", 0.1, 0.02);
    command("run 100");
    command(change);
    command("unfix int");
    command("fix int all gear order 4");
    command("run 100");
    EXPECT_EQ(x1(), noticed) << change;
  }
  oscillator("order 4", 0.1, 0.02);
  command("run 100");
  command("run 100");
  const double continued = x1();
  oscillator("order 4", 0.1, 0.02);
  command("run 200");
  EXPECT_EQ(x1(), continued);
}

// atoms created between runs get derivatives of their own; the others keep theirs (the run
// continues as if nothing had been created: the new atom is far away, bonded to nothing)
TEST_F(FixGearTest, CreatedAtomsAloneAreInitialised)
{
  oscillator("order 4", 0.1, 0.02);
  command("run 200");
  const double continued = x1();
  oscillator("order 4", 0.1, 0.02);
  command("run 100");
  command("create_atoms 1 single 1000 1000 1000");
  const std::string log = logged("run 100", "created.log");
  EXPECT_EQ(x1(), continued);
  EXPECT_EQ(log.find("re-initialised"), std::string::npos) << log;
  // the new atom was integrated from its own force (fix spring/self pulls it towards an anchor
  // near the origin: LAMMPS leaves the anchor of an atom created later uninitialised, so only
  // that it moved far, and stayed finite, is certain)
  const double created = evaluate("x[2]");
  EXPECT_TRUE(std::isfinite(created));
  EXPECT_LT(created, 900.0);
}

// per-atom masses (rmass) and per-type masses give the same arithmetic
TEST_F(FixGearTest, PerAtomMass)
{
  auto run = [&](const std::string &style, const std::string &mass) {
    reopen();
    command("units lj");
    command("atom_style " + style);
    commands(R"(
      atom_modify map array
      boundary f f f
      region box block -10 10 -10 10 -10 10
      create_box 1 box
      create_atoms 1 single 0 0 0
      fix well all spring/self 2.0
      set atom 1 x 1.0 y 0.5
      thermo 0
    )");
    command(mass);
    command("fix int all gear");
    command("run 300");
    return std::array<double, 2>{x1(), evaluate("y[1]")};
  };
  const auto per_type = run("atomic", "mass 1 4.0");
  const auto per_atom = run("sphere", "set atom 1 mass 4.0");
  EXPECT_EQ(per_type, per_atom);
  // omega = sqrt(k / m) = 1/sqrt(2): the motion has that frequency
  EXPECT_NEAR(per_type[0], std::cos(300 * 0.005 / std::sqrt(2.0)), 1e-6);
}

// In 2d only x and y are integrated, with the arithmetic of a 3d run of the same flat
// configuration; a frozen group (fix setforce) does not move at all.
TEST_F(FixGearTest, TwoDimensionsAndPostForceFixes)
{
  auto run = [&]() {
    commands(R"(
      mass 1 1.0
      pair_style lj/cut 2.5
      pair_coeff 1 1 1.0 1.0 2.5
      neigh_modify every 1 delay 0 check no
      group frozen id 1:6
      fix freeze frozen setforce 0.0 0.0 0.0
      thermo 0
    )");
    if (lmp->domain->dimension == 2) command("fix flat all enforce2d");
    command("fix int all gear");
    std::vector<double> before;
    for (tagint id = 1; id <= 6; id++)
      for (int d = 0; d < 3; d++) before.push_back(lmp->atom->x[lmp->atom->map(id)][d]);
    command("run 200");
    std::vector<double> after;
    for (tagint id = 1; id <= 6; id++)
      for (int d = 0; d < 3; d++) after.push_back(lmp->atom->x[lmp->atom->map(id)][d]);
    EXPECT_EQ(before, after) << "frozen atoms moved in " << lmp->domain->dimension << "d";
    return state();
  };
  commands(R"(
    units lj
    dimension 2
    atom_style atomic
    atom_modify map array
    lattice hex 0.9
    region box block 0 6 0 6 -0.5 0.5
    create_box 1 box
    create_atoms 1 box
    mass 1 1.0
    velocity all create 0.2 87287 loop geom
    group frozen id 1:6
    velocity frozen set 0.0 0.0 0.0
    write_data gear2d.data
  )");
  const auto flat = run();
  reopen();
  commands(R"(
    units lj
    atom_style atomic
    atom_modify map array
    boundary p p f
    read_data gear2d.data
  )");
  const auto slab = run();
  std::remove("gear2d.data");
  for (size_t k = 0; k < flat.size(); k += 6) {
    EXPECT_EQ(flat[k + 2], 0.0);
    EXPECT_EQ(flat[k + 5], 0.0);
  }
  EXPECT_EQ(flat, slab);
}

// A spring/weibull lattice tells fix gear its highest frequency, and keyword damping its damping;
// a timestep past u*(N, c0, zeta) / omega_max is an error that names the limit and what to type
// to run anyway, unless `stability warn`. The limit is real: damped as the paper's scene (gamma
// 1, zeta = 1 / (2 omega_max)), the lattice under order 4 is stable just below
// u*(zeta) / omega_max and blows up just above. (Undamped, the order 4 and 5 schemes drift at
// any dt, fast from u ~ 0.9: docs/fix_gear.rst.)
TEST_F(FixGearTest, TimestepPastTheLatticeLimitIsAnError)
{
  auto lattice = [&](const std::string &gear_args, double dt) {
    triangular_lattice("p p p", "0 6 0 3 -0.5 0.5", 2, 2026,
                       "bond_coeff 1 spring 100 1e6 4 1 0.4 broken 2\n"
                       "bond_coeff 2 contact 100 0.4");
    commands(R"(
      velocity all create 1e-6 4928459 loop geom
      compute kinetic all ke
      thermo_style custom step c_kinetic
    )");
    command("fix int all gear damping 1.0 " + gear_args);
    command(fmt::format("timestep {:.17g}", dt));
  };
  // kinetic energy after 3000 steps (or once it grew a millionfold) over the initial one
  auto growth = [&](const std::string &gear_args, double dt) {
    lattice(gear_args, dt);
    command("run 0");
    const double initial = evaluate("c_kinetic");
    double ratio = 1.0;
    for (int chunk = 0; chunk < 600 && ratio < 1e6; chunk++) {
      command("run 5");
      ratio = evaluate("c_kinetic") / initial;
    }
    return ratio;
  };
  const double omega = std::sqrt(6 * 100.0);
  for (auto law : {gear::ForceLaw::position, gear::ForceLaw::velocity}) {
    const std::string args = fmt::format("order 4 c0 {}", law_name(law));
    const double zeta = 1.0 / (2 * omega);
    const double damped = (double) gear::stability_limit(4, law, zeta) / omega;
    const double undamped = (double) gear::stability_limit(4, law, 0.0L) / omega;
    ASSERT_LT(1.01 * damped, undamped);
    // past the damped limit, below the undamped one: the damping is seen
    lattice(args, 1.01 * damped);
    EXPECT_LAMMPS_ERROR(command("run 10"),
                        fmt::format("timestep .* is beyond the stability limit {:.6g} of the "
                                    "order 4 scheme .*omega_max = {:.6g}, from the bond "
                                    "style; damping ratio {:.4g} from keyword damping\\): "
                                    "use timestep < .*, or run anyway with fix int \\.\\.\\. "
                                    "stability warn",
                                    damped, omega, zeta));
    EXPECT_GT(growth(args + " stability warn", 1.02 * damped), 1e6) << law_name(law);
    EXPECT_LT(growth(args, 0.98 * damped), 10.0) << law_name(law);
  }
}

// From 90 % of the limit the fix warns; below, it only reports the limit.
TEST_F(FixGearTest, TimestepNearTheLatticeLimitIsAWarning)
{
  const double omega = std::sqrt(6 * 100.0);
  const double limit = (double) gear::stability_limit(4, gear::ForceLaw::position, 0.0L) / omega;
  auto log_of_setup = [&](double fraction) {
    triangular_lattice("p p p", "0 6 0 3 -0.5 0.5", 2, 2026,
                       "bond_coeff 1 spring 100 1e6 4 1 0.4 broken 2\n"
                       "bond_coeff 2 contact 100 0.4");
    command("fix int all gear");
    command(fmt::format("timestep {:.17g}", fraction * limit));
    return logged("run 0", "near_limit.log");
  };
  const std::string warned = log_of_setup(0.95);
  EXPECT_TRUE(std::regex_search(
      warned,
      std::regex(fmt::format("WARNING: Fix gear int: timestep .* is 95 % of the "
                             "stability limit {:.6g} of the order 4 scheme \\(undamped",
                             limit))))
      << warned;
  const std::string quiet = log_of_setup(0.85);
  EXPECT_TRUE(std::regex_search(quiet, std::regex("Fix gear int: order 4 c0 position is stable")))
      << quiet;
  EXPECT_EQ(quiet.find("WARNING: Fix gear"), std::string::npos) << quiet;
}

// A drag another fix applies is not in the limit: fix gear says so once, naming the fix
TEST_F(FixGearTest, FixViscousOnItsAtomsIsNamedInAWarning)
{
  triangular_lattice("p p p", "0 6 0 3 -0.5 0.5", 2, 2026,
                     "bond_coeff 1 spring 100 1e6 4 1 0.4 broken 2\n"
                     "bond_coeff 2 contact 100 0.4");
  command("fix damp all viscous 1.0");
  command("fix int all gear");
  command("timestep 0.001");
  const std::string log = logged("run 0", "viscous_warning.log");
  EXPECT_TRUE(std::regex_search(
      log,
      std::regex("WARNING: Fix gear int: fix viscous damp damps [0-9]+ of its atoms; the "
                 "stability limit counts only fix gear's own damping")))
      << log;
  EXPECT_TRUE(std::regex_search(log, std::regex("\\(undamped; highest frequency"))) << log;
  EXPECT_EQ(logged("run 0", "viscous_again.log").find("fix viscous damp damps"), std::string::npos);
}
