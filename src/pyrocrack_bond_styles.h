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

// The bond styles of a run as other styles ask them through Bond::extract(): the defined style,
// or each sub-style of bond_style hybrid; and the first that offers pyrocrack::SpringLattice.

#ifndef PYROCRACK_BOND_STYLES_H
#define PYROCRACK_BOND_STYLES_H

#include "bond.h"
#include "bond_hybrid.h"
#include "force.h"

#include "pyrocrack_spring_lattice.h"

#include <vector>

namespace pyrocrack {

inline std::vector<LAMMPS_NS::Bond *> bond_styles(LAMMPS_NS::Force *force)
{
  std::vector<LAMMPS_NS::Bond *> styles;
  if (auto *hybrid = dynamic_cast<LAMMPS_NS::BondHybrid *>(force->bond))
    styles.assign(hybrid->styles, hybrid->styles + hybrid->nstyles);
  else if (force->bond)
    styles.push_back(force->bond);
  return styles;
}

// the spring lattice a bond style offers (extract("spring_lattice")), nullptr when none does;
// `style` gets the style that offers it
inline SpringLattice *spring_lattice_of(LAMMPS_NS::Force *force, LAMMPS_NS::Bond **style = nullptr)
{
  for (LAMMPS_NS::Bond *bond : bond_styles(force)) {
    int dim = -1;
    auto *lattice = static_cast<SpringLattice *>(bond->extract("spring_lattice", dim));
    if (lattice && dim == 0) {
      if (style) *style = bond;
      return lattice;
    }
  }
  return nullptr;
}

}    // namespace pyrocrack

#endif
