// compute crack/cluster and compute ply/load through the LAMMPS C++ API: the area balance of an
// undamaged lattice, agreement with the bond style's broken springs after a shrinkage run,
// recomputation after the configuration changes, the output kinds, and the error messages. Crack
// patterns against the Python reference at 1, 2 and 4 ranks:
// unittest/mpi/test_crack_cluster_ranks.py.
#include "lammps_test.h"

#include "atom.h"
#include "compute.h"
#include "fix.h"
#include "modify.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace {

const double RCORE = 0.4;

class ComputeCrackClusterTest : public LammpsTest {
 protected:
  // 12 atoms per row, 8 rows of spacing 1; x periodic or not; bond type 1 breaks into 2,
  // type 3 (unused by the lattice) into 4
  void lattice(bool periodic_x, double eps = 0.0, double f0 = 1e9)
  {
    triangular_lattice(periodic_x ? "p f p" : "f f p", "-0.01 11.99 -0.01 3.9 -0.5 0.5", 4, 5,
                       fmt::format("bond_coeff 1 spring 100 {} 4 1.0 {} broken 2 eps {}\n"
                                   "bond_coeff 3 spring 100 1e9 4 1.0 {} broken 4\n"
                                   "bond_coeff 2 contact 100 0.5\nbond_coeff 4 contact 100 0.5",
                                   f0, RCORE, eps, RCORE));
    commands(R"(
      region top block INF INF 5.9 INF INF INF units box
      region top_rows block INF INF 0.1 INF INF INF units box
      region everything block INF INF INF INF INF INF units box
      region bottom block INF INF INF 0.1 INF INF units box
      region left block INF 0.6 INF INF INF INF units box
      region right block 10.9 INF INF INF INF INF units box
      group top region top
      group bottom region bottom
      group left region left
      group right region right
    )");
  }
  double out(int n) { return element("cc", n); }
  // element n (1-based) of a compute's global vector, read from the compute: a LAMMPS variable
  // cannot hold the NaN of an undefined element (the spacing without two cracks)
  double element(const std::string &id, int n)
  {
    Compute *compute = lmp->modify->get_compute_by_id(id);
    compute->compute_vector();
    return compute->vector[n - 1];
  }
  void analyse(const std::string &options)
  {
    command("compute cc all crack/cluster " + options);
    command("thermo_style custom step c_cc[1]");
    command("run 0 post no");
  }
};

const double ROW = std::sqrt(3.0) / 2.0;

}    // namespace

TEST_F(ComputeCrackClusterTest, UndamagedStressFreeLatticeHasNoPorosity)
{
  lattice(true);
  analyse("top top bottom bottom");
  EXPECT_DOUBLE_EQ(out(1), 12 * 8 + 7 * 24);    // horizontal springs + two per atom between rows
  EXPECT_DOUBLE_EQ(out(2), 0.0);
  EXPECT_DOUBLE_EQ(out(4), 0.0);
  EXPECT_NEAR(out(9), 12.0 * 7 * ROW, 1e-9);
  EXPECT_NEAR(out(10), out(9), 1e-9);
  EXPECT_NEAR(out(13), 0.0, 1e-12);
  EXPECT_NEAR(out(17), 7 * ROW, 1e-12);
  EXPECT_DOUBLE_EQ(out(18), 12.0);

  lattice(false);
  analyse("top top bottom bottom left left right right");
  EXPECT_DOUBLE_EQ(out(1), 11 * 8 + 7 * 23);
  EXPECT_NEAR(out(9), 11.0 * 7 * ROW, 1e-9);
  EXPECT_NEAR(out(10), out(9), 1e-9);
  EXPECT_NEAR(out(18), 11.0, 1e-12);
  EXPECT_DOUBLE_EQ(out(19), 1.0);    // one piece of intact network
  EXPECT_DOUBLE_EQ(out(20), 1.0);    // that holds the top and the bottom row
}

// the strict check: pulling the east half away breaks every spring across x = 5.7 and splits
// the ply into two segments. Left in place, the bottom row keeps its spring across the cut: one
// piece, not a segmentation crack by the strict rule, one by the paper's (span reach)
TEST_F(ComputeCrackClusterTest, NetworkPiecesCountSegmentsOfTheIntactNetwork)
{
  for (const bool bottom_holds : {false, true}) {
    lattice(false, 0.0, 1.0);
    command("region east block 5.7 INF INF INF INF INF units box");
    command(bottom_holds ? "region pulled intersect 2 east top_rows"
                         : "region pulled intersect 2 east everything");
    command("group pulled region pulled");
    command("displace_atoms pulled move 0.3 0 0 units box");
    command("run 1 post no");
    analyse("top top bottom bottom left left right right");
    // element 6: the cluster rule's count (the count by relief, compute ply/load's, needs a
    // matrix shrinkage to relieve; tested in mpi/test_segmentation_patterns.py)
    if (bottom_holds) {
      EXPECT_DOUBLE_EQ(out(6), 0.0);
      EXPECT_DOUBLE_EQ(out(19), 1.0);
      EXPECT_DOUBLE_EQ(out(20), 1.0);
      command("compute paper all crack/cluster top top bottom bottom left left right right "
              "span reach");
      command("run 0 post no");
      EXPECT_DOUBLE_EQ(evaluate("c_paper[6]"), 1.0);
      EXPECT_DOUBLE_EQ(evaluate("c_paper[19]"), 1.0);
    } else {
      EXPECT_DOUBLE_EQ(out(2), 8.0 + 7.0);    // a horizontal spring per row, a diagonal per band
      EXPECT_DOUBLE_EQ(out(6), 1.0);
      EXPECT_DOUBLE_EQ(out(19), 2.0);
      EXPECT_DOUBLE_EQ(out(20), 2.0);
    }
  }
}

// bond_style hybrid: the springs are spring/weibull types, other bonds (here harmonic) are lattice
// edges of no class; breaking and the crack count work as with spring/weibull alone
TEST_F(ComputeCrackClusterTest, WorksUnderBondStyleHybrid)
{
  reopen();
  commands(R"(
    units lj
    dimension 2
    atom_style bond
    boundary f f p
    lattice hex 1.1547005383792517
    region box block -0.01 11.99 -0.01 3.9 -0.5 0.5
    create_box 1 box bond/types 3 extra/bond/per/atom 8
    create_atoms 1 box
    mass 1 1.0
    bond_style hybrid spring/weibull seed 5 harmonic
    bond_coeff 1 spring/weibull spring 100 1.0 4 1.0 0.3 broken 2
    bond_coeff 2 spring/weibull contact 100 0.5
    bond_coeff 3 harmonic 100.0 1.0
    pair_style zero 1.2
    pair_coeff * *
    comm_modify cutoff 2.5
    region low block INF INF INF 1.0 INF INF units box
    group low region low
    create_bonds many low low 3 0.9 1.1
    special_bonds lj/coul 0.0 1.0 1.0
    create_bonds many all all 1 0.9 1.1
    pair_style none
    region top block INF INF 5.9 INF INF INF units box
    region bottom block INF INF INF 0.1 INF INF units box
    region left block INF 0.6 INF INF INF INF units box
    region right block 10.9 INF INF INF INF INF units box
    group top region top
    group bottom region bottom
    group left region left
    group right region right
    region east block 5.7 INF INF INF INF INF units box
    group east region east
    displace_atoms east move 0.3 0 0 units box
    run 1 post no
  )");
  analyse("top top bottom bottom left left right right");
  // 8 rows of 12: the harmonic bonds of rows 0 and 1 (11 + 11 along them, 23 between) are no
  // springs and hold; the springs across x = 5.7 above them broke: one per row 2..7, one
  // diagonal per band from 1-2 to 6-7
  EXPECT_DOUBLE_EQ(out(1), 11 * 8 + 7 * 23 - (11 + 11 + 23));
  EXPECT_DOUBLE_EQ(out(2), 6.0 + 6.0);
  EXPECT_DOUBLE_EQ(out(4), 1.0);
  EXPECT_DOUBLE_EQ(out(6), 0.0);
  command("compute pl all ply/load top top bottom bottom left left right right");
  command("run 0 post no");
  EXPECT_NEAR(element("pl", 13), out(17), 1e-12);    // the same ply: the same thickness
}

TEST_F(ComputeCrackClusterTest, RecomputedWhenTheConfigurationChanges)
{
  lattice(true);
  analyse("top top bottom bottom");
  const double area = out(9);
  command("displace_atoms top move 0 0.5 0 units box");
  command("run 0 post no");
  EXPECT_NEAR(out(9) - area, 0.5 * 12.0, 1e-9);
  EXPECT_NEAR(out(17), 7 * ROW + 0.5, 1e-12);
}

// The compute keeps its working storage between analyses: after the lattice changed (springs
// broke, then atoms inside the ply and their bonds were deleted) it reports what a compute
// defined afresh does.
TEST_F(ComputeCrackClusterTest, ReusedStorageGivesWhatAFreshComputeGives)
{
  const std::string options = "top top bottom bottom left left right right";
  lattice(false, 0.0, 1.0);
  analyse(options);
  commands(R"(
    region east block 5.7 INF INF INF INF INF units box
    group east region east
    displace_atoms east move 0.3 0 0 units box
    run 1 post no
    region hole block 1.5 4.6 0.5 2.8 INF INF units box
  )");
  command("compute load all ply/load " + options);
  command("run 0 post no");
  for (const char *change : {"", "delete_atoms region hole bond yes"}) {
    command(change);
    command("compute fresh all crack/cluster " + options);
    command("compute fresh_load all ply/load " + options);
    command("run 0 post no");
    EXPECT_GT(out(2), 0.0);    // broken springs
    for (const auto &pair : {std::pair<std::string, std::string>{"cc", "fresh"},
                             std::pair<std::string, std::string>{"load", "fresh_load"}}) {
      const int size = lmp->modify->get_compute_by_id(pair.first)->size_vector;
      for (int n = 1; n <= size; ++n) {
        const double reused = element(pair.first, n), fresh = element(pair.second, n);
        // the same, or both undefined (the spacing without two cracks is NaN)
        EXPECT_TRUE(reused == fresh || (std::isnan(reused) && std::isnan(fresh)))
            << pair.first << " element " << n << change << ": " << reused << " against " << fresh;
      }
    }
    command("uncompute fresh");
    command("uncompute fresh_load");
  }
}

// The compute keeps the lattice between analyses while only springs break: atoms sorted by
// LAMMPS between two analyses (a neighbour list build) make it build the lattice anew. Moving
// atoms sorted on every step give the cracks that the same motion unsorted gives (to rounding:
// the forces add in another order), where a lattice kept from before a sort would pair the
// wrong atoms (the springs cut by a displacement, then made unbreakable: the motion alone
// changes the cracks).
TEST_F(ComputeCrackClusterTest, FollowsAtomsSortedBetweenAnalyses)
{
  std::vector<double> seen[2];
  bool sorted[2];
  for (int sort : {1, 0}) {
    command("clear");
    lattice(true, 0.0, 1.0);
    commands(R"(
      region east block 5.7 INF INF INF INF INF units box
      group east region east
      displace_atoms east move 0.3 0 0 units box
      run 1 post no
      bond_coeff 1 spring 100 1e9 4 1.0 0.4 broken 2
      neigh_modify every 1 delay 0 check no
      velocity all create 5.0 4928 loop geom
      velocity all set NULL 0.0 NULL
      fix along_x all setforce NULL 0.0 NULL
      fix move all nve
      timestep 0.02
      compute cc all crack/cluster top top bottom bottom
      thermo 1
      thermo_style custom step c_cc[2] c_cc[4] c_cc[9]
      fix seen all vector 1 c_cc[2] c_cc[4] c_cc[9] c_cc[13]
    )");
    command(sort ? "atom_modify sort 1 0.4" : "atom_modify sort 0 0.0");
    const std::vector<tagint> before(lmp->atom->tag, lmp->atom->tag + lmp->atom->nlocal);
    command("run 12 post no");
    sorted[sort] = !std::equal(before.begin(), before.end(), lmp->atom->tag);
    Fix *record = lmp->modify->get_fix_by_id("seen");
    for (int row = 0; row < 12; ++row)
      for (int column = 0; column < 4; ++column)
        seen[sort].push_back(record->compute_array(row, column));
  }
  ASSERT_TRUE(sorted[1] && !sorted[0]);
  EXPECT_GT(seen[1][4 * 11], 0.0);        // broken springs
  EXPECT_GT(seen[1][4 * 11 + 2], 0.0);    // crack area
  for (std::size_t n = 0; n < seen[0].size(); ++n)
    EXPECT_NEAR(seen[1][n], seen[0][n], 1e-9 * (1.0 + std::fabs(seen[0][n])))
        << "step " << n / 4 + 1 << ", column " << n % 4;
}

TEST_F(ComputeCrackClusterTest, OutputKindsAndUserLengths)
{
  lattice(true);
  analyse("top top bottom bottom thickness 2 length 48");
  Compute *cc = lmp->modify->get_compute_by_id("cc");
  ASSERT_NE(cc, nullptr);
  EXPECT_EQ(cc->vector_flag, 1);
  EXPECT_EQ(cc->size_vector, 20);
  EXPECT_EQ(cc->extvector, 0);
  EXPECT_EQ(cc->array_flag, 0);
  EXPECT_EQ(cc->peratom_flag, 1);
  EXPECT_EQ(cc->size_peratom_cols, 0);
  EXPECT_EQ(cc->local_flag, 1);
  EXPECT_EQ(cc->size_local_cols, 8);
  EXPECT_DOUBLE_EQ(out(17), 2.0);
  EXPECT_DOUBLE_EQ(out(18), 48.0);

  command("compute pl all ply/load top top bottom bottom thickness 2 length 48");
  command("run 0 post no");
  Compute *pl = lmp->modify->get_compute_by_id("pl");
  ASSERT_NE(pl, nullptr);
  EXPECT_EQ(pl->vector_flag, 1);
  EXPECT_EQ(pl->size_vector, 14);
  EXPECT_EQ(pl->extvector, 0);
  EXPECT_EQ(pl->array_flag, 1);    // the profile along x: 12 bins of the 12-spacing periodic box
  EXPECT_EQ(pl->size_array_rows, 12);
  EXPECT_EQ(pl->size_array_cols, 6);
  EXPECT_EQ(pl->extarray, 0);
  EXPECT_EQ(pl->peratom_flag, 0);
  EXPECT_EQ(pl->local_flag, 0);
  EXPECT_NEAR(evaluate("c_pl[3][1]"), -0.01 + 2.5, 1e-12);    // the third bin's centre
  EXPECT_DOUBLE_EQ(evaluate("c_pl[3][2]"), 1.0);              // zero strain: undamaged and held
  EXPECT_DOUBLE_EQ(evaluate("c_pl[3][4]"), 0.0);
  EXPECT_DOUBLE_EQ(element("pl", 1), 1.0);
  EXPECT_DOUBLE_EQ(element("pl", 13), 2.0);
  EXPECT_DOUBLE_EQ(element("pl", 14), 48.0);
}

TEST_F(ComputeCrackClusterTest, Errors)
{
  lattice(false);
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster"), "needs the top and bottom groups");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom left left"),
                      "both the left and the right group");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom nogroup"),
                      "group nogroup for side bottom does not exist");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom colour 3"),
                      "Compute crack/cluster: unknown keyword colour");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom matrix 1 "
                              "interface 1"),
                      "bond type 1 is listed as matrix and as interface");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom matrix"),
                      "matrix needs one or more bond types");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom thickness 0"),
                      "thickness must be > 0");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom outside left"),
                      "outside side left has no group");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom outside 3"),
                      "outside needs one or more of top, bottom, left, right");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom join square"),
                      "Compute crack/cluster: join must be triangle or rhombus, not square");
  // the profile's keywords are compute ply/load's (issue 28: the compute was split)
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom segmentation "
                              "relief"),
                      "Compute crack/cluster: unknown keyword segmentation");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom bin 1"),
                      "Compute crack/cluster: unknown keyword bin");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom span reach"),
                      "Compute ply/load: unknown keyword span");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom bin -1"),
                      "Compute ply/load: bin must be > 0");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom relaxed 1.5"),
                      "relaxed must be in .0, 1., not 1.5");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom cut 0"),
                      "cut must be in .0, 1., not 0");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom through maybe"),
                      "Expected boolean parameter instead of 'maybe'");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom incline 70"),
                      "incline must be in .0, 60. degrees from the vertical, not 70");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top"),
                      "Compute ply/load: needs the top and bottom groups");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom top"),
                      "Compute ply/load: sides top and bottom name the same group top");
  // issue 28: accepted in silence before (the notched deck then counted 3 cracks for 1)
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom top"),
                      "sides top and bottom name the same group top");
  EXPECT_LAMMPS_ERROR(command("compute cc all crack/cluster top top bottom bottom top bottom"),
                      "keyword top is given twice");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom bin 1e9"),
                      "bin 1000000000 is wider than the box along x");

  command("compute cc all crack/cluster top top bottom bottom");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                      "needs the left and right groups unless x is periodic");
  command("uncompute cc");
  // a ragged left column (two atoms in some rows), an empty group, a side outside the ply
  command("region ragged block INF 1.1 INF 2.0 INF INF units box");
  command("group ragged region ragged");
  command("group ragged union ragged left");
  command("compute cc all crack/cluster top top bottom bottom left ragged right right");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                      "side groups ragged .10 atoms. and right .8 atoms. are not");
  command("uncompute cc");
  command("group nothing empty");
  command("compute cc all crack/cluster top nothing bottom bottom left left right right");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "group nothing for side top is empty");
  command("uncompute cc");
  command("group lower region bottom");
  command("group lower union lower left");
  command("compute cc lower crack/cluster top top bottom bottom left left right right");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "atoms of group top for side top are not in");
  command("uncompute cc");
  command("compute cc all crack/cluster top top bottom bottom left left right right matrix 2");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                      "bond type 2 is not a spring type of bond style spring/weibull");
  command("uncompute cc");
  command("compute cc all crack/cluster top top bottom bottom left left right right interface 1 3");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "no matrix spring types");
  command("uncompute cc");

  lattice(true);
  command("compute cc all crack/cluster top top bottom bottom left left right right");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "left and right groups need a non-periodic x");
  command("uncompute cc");
  EXPECT_LAMMPS_ERROR(command("compute pl all ply/load top top bottom bottom stretch 0.01"),
                      "stretch needs an equal-style variable .v_name., not 0.01");
  command("compute pl all ply/load top top bottom bottom stretch v_nothing");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "variable nothing for stretch does not exist");
  command("uncompute pl");
  // the issue's command: the type list after interface ends at stretch (it read "stretch" as a
  // type range before)
  command("variable held equal 0.0");
  command("compute pl all ply/load matrix 1 stretch v_held interface 3 top top bottom bottom "
          "left left right right");
  command("uncompute pl");
  command("compute pl all ply/load interface 3 stretch v_held top top bottom bottom");
  command("uncompute pl");
  command("variable given index 0.01");
  command("compute pl all ply/load top top bottom bottom stretch v_given");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "variable given for stretch is not equal-style");
  command("uncompute pl");
  command("variable torn equal -1.0");
  command("compute pl all ply/load top top bottom bottom stretch v_torn");
  command("thermo_style custom step c_pl[1]");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                      "stretch variable torn is -1: it must be a finite strain > -1");
  command("uncompute pl");
  command("thermo_style one");
  command("bond_style harmonic");
  command("bond_coeff * 100 1.0");
  for (const char *style : {"crack/cluster", "ply/load"}) {
    command(fmt::format("compute c all {} top top bottom bottom", style));
    EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                        fmt::format("Compute {}: requires a bond style that offers its springs "
                                    ".bond_style spring/weibull, alone or in hybrid., not "
                                    "harmonic",
                                    style));
    command("uncompute c");
  }
  // defined before the springs' coefficients: their lattice spacing sets the bins
  command("compute pl all ply/load top top bottom bottom");
  command("bond_style spring/weibull seed 5");
  command("bond_coeff 1 spring 100 1 4 1.0 0.4 broken 2");
  command("bond_coeff 2 contact 100 0.5");
  command("bond_coeff 3 spring 100 1 4 1.0 0.4 broken 4");
  command("bond_coeff 4 contact 100 0.5");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"),
                      "lattice spacing was not known when the compute was defined");

  reopen();
  commands(R"(
    atom_style bond
    region box block 0 4 0 4 0 4
    create_box 1 box bond/types 2
    mass 1 1.0
    create_atoms 1 single 1 1 1
    group top id 1
    group bottom id 1
    bond_style spring/weibull seed 5
    bond_coeff 1 spring 100 1 4 1.0 0.4 broken 2
    bond_coeff 2 contact 100 0.5
    compute cc all crack/cluster top top bottom bottom
  )");
  EXPECT_LAMMPS_ERROR(command("run 0 post no"), "requires a 2d simulation");
}
