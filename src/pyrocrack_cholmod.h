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

// The quasi-static solver's factorisation by CHOLMOD (SuiteSparse): a simplicial LDL' factor,
// ordered once by AMD, refactorised numerically on the same pattern, and downdated by
// cholmod_updown when a spring breaks (no LAMMPS dependency).

#ifndef PYROCRACK_CHOLMOD_H
#define PYROCRACK_CHOLMOD_H

#include "pyrocrack_quasistatic.h"

#include <memory>

namespace pyrocrack {
namespace quasistatic {

  class CholmodFactorisation : public Factorisation {
   public:
    CholmodFactorisation();
    ~CholmodFactorisation() override;
    CholmodFactorisation(const CholmodFactorisation &) = delete;
    CholmodFactorisation &operator=(const CholmodFactorisation &) = delete;

    void analyse(int n, const std::vector<int> &colptr, const std::vector<int> &rowind) override;
    bool factorise(const std::vector<double> &values) override;
    void solve(const std::vector<double> &rhs, std::vector<double> &x) override;
    bool modify(bool update, int count, const int *rows, const double *values) override;
    double factor_entries() const override;
    double memory_bytes() const override;

   private:
    struct Impl;
    std::unique_ptr<Impl> impl;
  };

}    // namespace quasistatic
}    // namespace pyrocrack

#endif
