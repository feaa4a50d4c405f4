// Shared GoogleTest fixture: LAMMPS's own LAMMPSTest (unittest/testing/core.h of the tree built
// against: the instance, command(), HIDE_OUTPUT) with the PYROCRACK styles: the plugin loaded, or
// nothing to load when they are compiled into LAMMPS and PYROCRACK_PLUGIN is empty.
#ifndef PYROCRACK_LAMMPS_TEST_H
#define PYROCRACK_LAMMPS_TEST_H

#include "testing/core.h"

#include <mpi.h>

#include <regex>
#include <sstream>
#include <string>

class LammpsTest : public LAMMPSTest {
 protected:
  bool load_plugin = true;

  LammpsTest()
  {
    testbinary = "PyrocrackTest";
    args = {"-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
  }

  void InitSystem() override
  {
    if (load_plugin && *PYROCRACK_PLUGIN) command(std::string("plugin load ") + PYROCRACK_PLUGIN);
  }

  // a fresh instance, e.g. before read_restart
  void reopen()
  {
    TearDown();
    SetUp();
  }

  // one command per line; unlike the library interface, an error propagates as an exception
  void commands(const std::string &block)
  {
    std::istringstream lines(block);
    std::string line;
    while (std::getline(lines, line))
      if (line.find_first_not_of(" \t") != std::string::npos) command(line);
  }

  // The tests' triangular lattice of spring/weibull springs (spacing 1, lattice hex): `boundary`
  // and `box` (the region's arguments) set its size, `coeffs` are the bond_coeff lines (type 1
  // is the spring create_bonds makes), `before` commands come first (e.g. newton).
  void triangular_lattice(const std::string &boundary, const std::string &box, int bond_types,
                          int seed, const std::string &coeffs, const std::string &before = "")
  {
    reopen();
    commands(fmt::format(R"(
      {}
      units lj
      dimension 2
      atom_style bond
      atom_modify map array
      boundary {}
      lattice hex 1.1547005383792517
      region box block {}
      create_box 1 box bond/types {} extra/bond/per/atom 8
      create_atoms 1 box
      mass 1 1.0
      bond_style spring/weibull seed {}
      {}
      pair_style zero 1.2
      pair_coeff * *
      create_bonds many all all 1 0.9 1.1
      pair_style none
      comm_modify cutoff 2.5
    )",
                         before, boundary, box, bond_types, seed, coeffs));
  }

  double evaluate(const std::string &expression)
  {
    command("variable pyrocrack_test_eval equal " + expression);
    return get_variable_value("pyrocrack_test_eval");
  }
};

// A command must fail with a LAMMPS ERROR whose message matches the regex.
#define EXPECT_LAMMPS_ERROR(statement, pattern)                                      \
  do {                                                                               \
    bool pyrocrack_threw = false;                                                    \
    try {                                                                            \
      statement;                                                                     \
    } catch (LAMMPS_NS::LAMMPSException & e) {                                       \
      pyrocrack_threw = true;                                                        \
      EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(pattern)))     \
          << "error message was: " << e.what();                                      \
    }                                                                                \
    EXPECT_TRUE(pyrocrack_threw) << "expected a LAMMPS ERROR matching: " << pattern; \
  } while (0)

#endif
