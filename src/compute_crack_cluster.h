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
   compute crack/cluster: cracks of broken matrix springs on the dual lattice,
   segmentation and open/closed cracks, and the porosity balance of the paper.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crack/cluster,ComputeCrackCluster);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRACK_CLUSTER_H
#define LMP_COMPUTE_CRACK_CLUSTER_H

#include "compute.h"

#include "pyrocrack_crack_graph.h"
#include "pyrocrack_delamination.h"
#include "pyrocrack_ply_load.h"

#include <array>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeCrackCluster : public Compute {
 public:
  ComputeCrackCluster(class LAMMPS *, int, char **);
  ~ComputeCrackCluster() override;
  void init() override;
  void setup() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_peratom() override;
  void compute_local() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // indices of the per-side arrays; public so that the .cpp file can size its side tables
  enum SideIndex { TOP, BOTTOM, LEFT, RIGHT, NSIDES };

 private:
  enum EdgeClass { OTHER, MATRIX, MATRIX_BROKEN, INTERFACE, INTERFACE_BROKEN };

  class BondSpringWeibull *bond;
  std::vector<char> matrix_listed, interface_listed;    // per bond type, as given
  std::vector<int> edge_class;                          // per bond type
  std::vector<int> spring_of;                           // per bond type: its l0 comes from here
  std::string side_group[NSIDES];
  int side_bit[NSIDES];
  unsigned outside;
  bool outside_given;
  double thickness_user, length_user;    // 0: measured
  bool periodic_x;
  // span inside: a crack touches a side with a spring inside its boundary row; span reach (the
  // paper's): springs with a fibre of the top or bottom row are left out, a crack reaching them
  // touches that side
  enum SpanRule { SPAN_INSIDE, SPAN_REACH } span_rule;
  // join rhombus: one intact spring between broken ones does not split a crack
  bool join_rhombus;
  // segmentation relief (the default): openings between stretches of ply they relieved, from
  // the strain profile; cluster: the crack clusters that span (span and join decide)
  enum SegmentationRule { SEG_RELIEF, SEG_CLUSTER } segmentation_rule;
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

  // per atom, owned and ghost: the bonds stored with it (ghosts' positions are LAMMPS's own,
  // current at the end of a step also under fix gear, which corrects them in final_integrate)
  int nmax, maxbond;
  int *nstored;
  tagint **stored_partner;
  int **stored_type;
  double *crack_of_atom;

  // per owned broken matrix spring: its atoms (local indices) and the local array row
  std::vector<int> crack_atoms;
  int maxlocal;
  double **local_rows;
  int nlocal_rows;
  bool local_rows_current;    // filled from the last analysis (only when an output asks)

  // what an analysis builds, kept between analyses so that their memory is reused
  struct Workspace {
    pyrocrack::crack::LocalLattice lattice;
    std::vector<int> edge_type;    // per edge: its bond type
    std::vector<double> ymid;      // per owned crack edge: y of its midpoint
    pyrocrack::crack::PieceFinder cracks, network;
    std::vector<char> member, intact;    // per vertex, per edge (the strict check)
    std::vector<pyrocrack::crack::Key> tag;
    std::vector<unsigned> vertex_sides;
    // the last analysis's pieces (owned by `cracks`) and cracks across ranks, for the local rows
    const pyrocrack::crack::LocalPieces *pieces = nullptr;
    pyrocrack::crack::MergedCracks merged;
    // the ply's profile along x: integrals over each bin of the load carried (N) and the load
    // of the undamaged ply (N0) (PROFILE_SUMS per bin), then per row and bin the strain, the
    // free shrinkage and the bin's cover (ROW_SUMS)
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

  // the keywords' parsers: each reads its keyword at arg[iarg] and what follows, and moves iarg on
  using KeywordParser = void (ComputeCrackCluster::*)(int &iarg, int narg, char **arg);
  struct Keyword {
    const char *name;
    KeywordParser parse;
  };
  static const std::vector<Keyword> &keywords();
  void parse_keywords(int narg, char **arg);
  const char *value_of(int iarg, int narg, char **arg) const;
  int choice_of(int iarg, int narg, char **arg, const std::vector<const char *> &choices) const;
  void parse_matrix(int &iarg, int narg, char **arg);
  void parse_interface(int &iarg, int narg, char **arg);
  void parse_side(int &iarg, int narg, char **arg);
  void parse_outside(int &iarg, int narg, char **arg);
  void parse_join(int &iarg, int narg, char **arg);
  void parse_span(int &iarg, int narg, char **arg);
  void parse_segmentation(int &iarg, int narg, char **arg);
  void parse_bin(int &iarg, int narg, char **arg);
  void parse_relief_fraction(int &iarg, int narg, char **arg);
  void parse_through(int &iarg, int narg, char **arg);
  void parse_incline(int &iarg, int narg, char **arg);
  void parse_delamination(int &iarg, int narg, char **arg);
  void parse_stretch(int &iarg, int narg, char **arg);
  void parse_extent(int &iarg, int narg, char **arg);
  void parse_types(int &iarg, int narg, char **arg, std::vector<char> &listed, const char *what);
  bool is_keyword(const char *word) const;
  unsigned boundary_rows_of(int mask) const;
  void classify_bond_types();
  void require_rhombus_ghosts();
  void check_side_groups();
  void grow_peratom();
  void analyse();
  void gather_ghost_bonds();
  void build_lattice(bigint maxtag, pyrocrack::crack::LocalLattice &lattice,
                     std::vector<int> &edge_type) const;
  double held_stretch();
  void measure_owned_springs(pyrocrack::crack::LocalLattice &lattice,
                             const std::vector<int> &edge_type, std::vector<double> &ymid,
                             double *sums);
  double measure_broken_spring(int i, int j, double l0, double *mid) const;
  pyrocrack::crack::MergedCracks merge_across_ranks(const pyrocrack::crack::LocalPieces &local);
  void tally_crack(const pyrocrack::crack::Piece &piece, double *sums, double *maxes) const;
  void tally_side_atoms(double *sums) const;
  void choose_bins();
  void count_rows();
  void place_rows();
  int profile_index(int row, int bin, int what) const;
  int interface_index(int bin, int what) const;
  void deposit_interface(int ply_atom, int what);
  void find_delaminations(double t);
  double spring_delta(int i, int j, double *delta, int &from) const;
  void deposit_profile(int i, int j, int type);
  void reduce_profile();
  void fill_profile_rows();
  std::array<double, 2> count_network_pieces(const pyrocrack::crack::LocalLattice &lattice,
                                             const std::vector<int> &edge_type);
  void fill_global_vector(const double *total, const double *maxima,
                          const std::array<double, 2> &network_pieces);
  void fill_local_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
