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
   Contributing authors: the PYROCRACK developers
------------------------------------------------------------------------- */

// What the ply's analyses (compute crack/cluster, compute ply/load) and the quasi-static solver
// (run_style quasistatic) ask of a bond style whose springs break into contacts. A bond style
// offers it through Bond::extract("spring_lattice") (dim 0), as bond_style spring/weibull does;
// a style that does not offer it is refused by name. No LAMMPS dependency: type indices are
// LAMMPS's bond types 1..nbondtypes.

#ifndef PYROCRACK_SPRING_LATTICE_H
#define PYROCRACK_SPRING_LATTICE_H

#include "pyrocrack_weibull.h"

#include <cstdint>

namespace pyrocrack {

class SpringLattice {
 public:
  virtual bool is_spring(int type) const = 0;
  // the broken (contact) type a spring type turns into
  virtual int broken_type_of(int spring_type) const = 0;
  // the spring type a broken type came from, 0 if no spring breaks into it
  virtual int spring_type_of(int broken) const = 0;
  // the current stress-free rest length l0 of a spring type
  virtual double rest_length(int spring_type) const = 0;
  // the lattice spacing r0 and the stiffness k of a spring type
  virtual double lattice_spacing(int spring_type) const = 0;
  virtual double spring_stiffness(int spring_type) const = 0;
  // tension (positive when pulling) of a bond of this type at length r
  virtual double tension(int type, double r) const = 0;
  // the largest force scale of any type: what one bond's force stays well below
  virtual double force_scale() const = 0;
  // the whole law of a bond type, for solvers that evaluate it themselves
  virtual BondLaw law(int type) const = 0;
  // the breaking threshold of the spring of this type between these two atoms
  virtual double threshold(int spring_type, std::int64_t tag1, std::int64_t tag2) const = 0;

 protected:
  // the bond style owns it; nobody deletes it through this interface
  ~SpringLattice() = default;
};

}    // namespace pyrocrack

#endif
