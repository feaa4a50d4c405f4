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
   Contributing authors: the PYROCRACK developers; the model is that of
   F. K. Wittel et al., Comput. Mater. Sci. 28 (2003) 1-15
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PYROCRACK: fix gear, the Gear predictor-corrector integrator in Nordsieck form
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(gear,FixGear);
// clang-format on
#else

#ifndef LMP_FIX_GEAR_H
#define LMP_FIX_GEAR_H

#include "fix.h"

#include "pyrocrack_gear.h"

#include <array>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixGear : public Fix {
 public:
  FixGear(class LAMMPS *, int, char **);
  ~FixGear() override;
  int setmask() override;
  void post_constructor() override;
  void post_run() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void min_setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  int order;                // highest derivative carried (N); N - 1 levels are stored per atom
  int nvalues;              // (N - 1) * 3 doubles per atom in deriv
  int reset_flag;           // 1: re-initialise the derivatives at the start of every run
  int stability_error;      // 1: a timestep past the estimated stability limit is an error
  double reported_limit;    // the limit last written to the log (reported again when it changes)
  double damping;           // gamma of the drag -gamma v on the fix's atoms (keyword damping)
  bool viscous_warned;      // the warning of another fix's drag was given
  pyrocrack::gear::ForceLaw law;
  std::array<double, pyrocrack::gear::max_values> c;

  // deriv[i][(k-2)*3 + d] = dt^k / k! d^k x_d / dt^k for k = 2 .. N: the scaled Nordsieck
  // components beyond velocity. A NaN in deriv[i][0] marks an atom whose derivatives are unknown.
  double **deriv;
  double dt_state;                      // timestep the stored derivatives are scaled with
  std::vector<double> scale_of_type;    // dt^2 / (2 m) per atom type, for the corrector
  bool stale;                           // all derivatives must be re-initialised at the next step
  bool first_step;                      // the next initial_integrate is the first of a run
  bool nonfinite;                       // a corrected value on this rank was not finite
  class FixStoreAtom *reference;    // x (unwrapped) and v of each atom at the end of the last run
  bool reference_valid;             // a run has ended since this fix was made (or read back)

  // where derivative k (2 .. N) of component d is kept in deriv[i]
  static constexpr int slot(int k, int d) { return (k - 2) * 3 + d; }
  void (FixGear::*predict_kernel)() = nullptr;
  bool (FixGear::*correct_kernel)() = nullptr;
  void choose_kernels();
  void update_type_scales();
  void initialise_derivatives();
  void check_timestep();
  bool finiteness_check_due() const;
  void check_finite();
  double damping_ratio(double omega) const;
  void warn_of_other_damping();
  double bonds_omega_max() const;
  bigint moved_since_last_run();
  void rescale(double);
  template <int N, int DIM> void predict();
  template <int N, int DIM> bool correct();
};

}    // namespace LAMMPS_NS

#endif
#endif
