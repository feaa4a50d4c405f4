/* ----------------------------------------------------------------------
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

#include "pyrocrack_cholmod.h"

#include <suitesparse/cholmod.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace pyrocrack {
namespace quasistatic {

  struct CholmodFactorisation::Impl {
    cholmod_common common;
    cholmod_sparse *matrix = nullptr;      // the pattern, upper triangle, with the values
    cholmod_factor *symbolic = nullptr;    // the analysis, copied for every factorisation
    cholmod_factor *factor = nullptr;
    cholmod_dense *b = nullptr, *x = nullptr, *y = nullptr, *e = nullptr;
    std::vector<int> inverse;            // where a row of the matrix is in the factor
    cholmod_sparse *column = nullptr;    // the downdate's vector, permuted
    int n = 0;

    Impl()
    {
      cholmod_start(&common);
      common.supernodal = CHOLMOD_SIMPLICIAL;    // cholmod_updown works on simplicial LDL'
      common.final_ll = 0;
      common.nmethods = 1;
      common.method[0].ordering = CHOLMOD_AMD;
      common.postorder = 1;
      common.print = 0;
      common.error_handler = nullptr;
    }
    ~Impl()
    {
      cholmod_free_sparse(&matrix, &common);
      cholmod_free_sparse(&column, &common);
      cholmod_free_factor(&factor, &common);
      cholmod_free_factor(&symbolic, &common);
      cholmod_free_dense(&b, &common);
      cholmod_free_dense(&x, &common);
      cholmod_free_dense(&y, &common);
      cholmod_free_dense(&e, &common);
      cholmod_finish(&common);
    }
    void check(const char *what)
    {
      if (common.status < CHOLMOD_OK)
        throw std::runtime_error(std::string("CHOLMOD ") + what + " failed (status " +
                                 std::to_string(common.status) + ")");
    }
  };

  CholmodFactorisation::CholmodFactorisation() : impl(new Impl) {}
  CholmodFactorisation::~CholmodFactorisation() = default;

  void CholmodFactorisation::analyse(int n, const std::vector<int> &colptr,
                                     const std::vector<int> &rowind)
  {
    Impl &m = *impl;
    m.n = n;
    const std::size_t nnz = rowind.size();
    m.matrix = cholmod_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &m.common);
    m.check("allocate");
    std::copy(colptr.begin(), colptr.end(), static_cast<int *>(m.matrix->p));
    std::copy(rowind.begin(), rowind.end(), static_cast<int *>(m.matrix->i));
    std::fill_n(static_cast<double *>(m.matrix->x), nnz, 0.0);
    m.symbolic = cholmod_analyze(m.matrix, &m.common);
    m.check("analyse");
    const int *perm = static_cast<const int *>(m.symbolic->Perm);
    m.inverse.resize(n);
    for (int k = 0; k < n; ++k) m.inverse[perm[k]] = k;
    m.b = cholmod_zeros(n, 1, CHOLMOD_REAL, &m.common);
    m.column = cholmod_allocate_sparse(n, 1, 4, 1, 1, 0, CHOLMOD_REAL, &m.common);
    m.check("allocate");
  }

  bool CholmodFactorisation::factorise(const std::vector<double> &values)
  {
    Impl &m = *impl;
    std::copy(values.begin(), values.end(), static_cast<double *>(m.matrix->x));
    cholmod_free_factor(&m.factor, &m.common);
    m.factor = cholmod_copy_factor(m.symbolic, &m.common);
    m.check("copy_factor");
    cholmod_factorize(m.matrix, m.factor, &m.common);
    if (m.common.status == CHOLMOD_NOT_POSDEF) return false;
    m.check("factorize");
    return true;
  }

  void CholmodFactorisation::solve(const std::vector<double> &rhs, std::vector<double> &out)
  {
    Impl &m = *impl;
    std::copy(rhs.begin(), rhs.end(), static_cast<double *>(m.b->x));
    cholmod_solve2(CHOLMOD_A, m.factor, m.b, nullptr, &m.x, nullptr, &m.y, &m.e, &m.common);
    m.check("solve");
    const double *x = static_cast<const double *>(m.x->x);
    out.assign(x, x + m.n);
  }

  bool CholmodFactorisation::modify(bool update, int count, const int *rows, const double *values)
  {
    Impl &m = *impl;
    std::vector<std::pair<int, double>> entries;
    for (int k = 0; k < count; ++k) entries.emplace_back(m.inverse[rows[k]], values[k]);
    std::sort(entries.begin(), entries.end());
    int *p = static_cast<int *>(m.column->p);
    int *i = static_cast<int *>(m.column->i);
    double *x = static_cast<double *>(m.column->x);
    p[0] = 0;
    p[1] = count;
    for (int k = 0; k < count; ++k) {
      i[k] = entries[k].first;
      x[k] = entries[k].second;
    }
    const int ok = cholmod_updown(update ? 1 : 0, m.column, m.factor, &m.common);
    if (!ok || m.common.status != CHOLMOD_OK) return false;
    // a downdate that leaves a non-positive pivot is not a factor of a positive definite matrix
    const int *lp = static_cast<const int *>(m.factor->p);
    const double *lx = static_cast<const double *>(m.factor->x);
    for (int column = 0; column < m.n; ++column)
      if (!(lx[lp[column]] > 0.0)) return false;
    return true;
  }

  double CholmodFactorisation::factor_entries() const
  {
    const cholmod_factor *f = impl->factor ? impl->factor : impl->symbolic;
    if (f == nullptr) return 0.0;
    if (f->xtype == CHOLMOD_PATTERN) {
      double sum = 0.0;
      const int *colcount = static_cast<const int *>(f->ColCount);
      for (std::size_t k = 0; k < f->n; ++k) sum += colcount[k];
      return sum;
    }
    const int *nz = static_cast<const int *>(f->nz);
    double sum = 0.0;
    for (std::size_t k = 0; k < f->n; ++k) sum += nz[k];
    return sum;
  }

  double CholmodFactorisation::memory_bytes() const
  {
    return (double) impl->common.memory_inuse;
  }

}    // namespace quasistatic
}    // namespace pyrocrack
