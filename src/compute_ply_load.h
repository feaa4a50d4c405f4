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
   PYROCRACK: discrete-element transverse cracking during pyrolysis.
   compute ply/load: the load the ply carries along x, the segmentation cracks it shows by
   relief, the delaminations beside them and the ply's stress (the cracks as clusters of
   broken springs: compute crack/cluster).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ply/load,ComputePlyLoad);
// clang-format on
#else

#ifndef LMP_COMPUTE_PLY_LOAD_H
#define LMP_COMPUTE_PLY_LOAD_H

#include "compute_ply.h"

#include "pyrocrack_delamination.h"
#include "pyrocrack_ply_load.h"

#include <cstdint>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputePlyLoad : public ComputePly {
 public:
  ComputePlyLoad(class LAMMPS *, int, char **);
  ~ComputePlyLoad() override;
  void init() override;
  void setup() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

 private:
  double bin_wanted;                 // profile bin width as given, 0: the lattice spacing
  bool bins_unknown;                 // no lattice spacing when the compute was defined
  pyrocrack::load::Relief relief;    // its thresholds (pyrocrack::load::relieves)
  double incline;                    // the inclined cuts' largest angle from the vertical (rad)
  double delamination_length;        // a delamination's least length, in ply thicknesses
  // the x-strain at which the outer plies hold the ply (keyword stretch: an equal-style
  // variable; none: 0, the pyrolysis scene)
  std::string stretch_name;
  int stretch_var;
  pyrocrack::load::Bins bins;
  int row_count;                 // the ply's rows (1: one band when incline is 0), from init()
  pyrocrack::load::Rows rows;    // where they are, at each analysis

  bigint analysed_step;

  // what an analysis builds, kept between analyses so that their memory is reused: the ply's
  // profile along x: integrals over each bin of the load carried (N) and the load of the
  // undamaged ply (N0) (PROFILE_SUMS per bin), then per row and bin the strain, the free
  // shrinkage and the bin's cover (ROW_SUMS), then per bin the interface springs
  struct Workspace {
    pyrocrack::load::ExactSums profile;
    double stretch = 0.0;    // the held x-strain of this analysis
    std::vector<std::int64_t> profile_total;
    std::vector<double> load, strain;                 // per bin: N / N0, strain / free shrinkage
    std::vector<double> row_strain, row_shrinkage;    // per row and bin, for the inclined cuts
    int first_row = 0, last_row = 0;                  // the rows with horizontal springs
    std::vector<pyrocrack::load::Opening> relief;
    // per interface (top, bottom): the debonds beside a segmentation crack
    std::vector<pyrocrack::delamination::Debond> delaminations[2];
    double force_scale = 1.0;    // the bond style's, the unit of the load sums
    double memory_usage() const;
  } work;
  double **profile_rows;

  void parse_bin(int &iarg, int narg, char **arg);
  void parse_incline(int &iarg, int narg, char **arg);
  void parse_delamination(int &iarg, int narg, char **arg);
  void parse_stretch(int &iarg, int narg, char **arg);
  void choose_bins();
  void count_rows();
  void place_rows();
  int profile_index(int row, int bin, int what) const;
  int interface_index(int bin, int what) const;
  void analyse();
  double held_stretch();
  void deposit_owned_springs(double *sums);
  void deposit_interface(int ply_atom, int what);
  void deposit_profile(int i, int j, int type);
  void reduce_profile();
  void find_delaminations(double t);
  void fill_global_vector(const double *total);
  void fill_profile_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
