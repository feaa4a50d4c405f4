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
   segmentation and open/closed cracks, and the porosity balance of the paper (the ply's
   load, the count by relief and delamination: compute ply/load).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crack/cluster,ComputeCrackCluster);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRACK_CLUSTER_H
#define LMP_COMPUTE_CRACK_CLUSTER_H

#include "compute_ply.h"

#include "pyrocrack_crack_graph.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class ComputeCrackCluster : public ComputePly {
 public:
  ComputeCrackCluster(class LAMMPS *, int, char **);
  ~ComputeCrackCluster() override;
  void init() override;
  void setup() override;
  void compute_vector() override;
  void compute_peratom() override;
  void compute_local() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  unsigned outside;
  bool outside_given;
  // span inside: a crack touches a side with a spring inside its boundary row; span reach (the
  // paper's): springs with a fibre of the top or bottom row are left out, a crack reaching them
  // touches that side
  enum SpanRule { SPAN_INSIDE, SPAN_REACH } span_rule;
  // join rhombus: one intact spring between broken ones does not split a crack
  bool join_rhombus;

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
    // what the lattice was built from, and per edge the stored bond it is (atom, slot) and
    // whether it is a crack once broken: a lattice whose springs only broke is refreshed from
    // these instead of rebuilt (the analysis's largest part once)
    struct Key {
      bigint neighbor_builds, maxtag, stored_bonds, partner_sum;
      int nlocal, nghost;
      bool operator==(const Key &o) const
      {
        return neighbor_builds == o.neighbor_builds && maxtag == o.maxtag &&
            stored_bonds == o.stored_bonds && partner_sum == o.partner_sum && nlocal == o.nlocal &&
            nghost == o.nghost;
      }
    } built_from{};
    std::vector<std::array<int, 2>> edge_slot;
    std::vector<char> may_crack;
    double memory_usage() const;
  } work;

  void parse_outside(int &iarg, int narg, char **arg);
  void require_rhombus_ghosts();
  void grow_peratom();
  void analyse();
  void gather_ghost_bonds();
  void build_lattice(bigint maxtag, pyrocrack::crack::LocalLattice &lattice,
                     std::vector<int> &edge_type);
  Workspace::Key lattice_key(bigint maxtag) const;
  void refresh_edge_types(pyrocrack::crack::LocalLattice &lattice,
                          std::vector<int> &edge_type) const;
  void measure_owned_springs(pyrocrack::crack::LocalLattice &lattice,
                             const std::vector<int> &edge_type, std::vector<double> &ymid,
                             double *sums);
  double measure_broken_spring(int i, int j, double l0, double *mid) const;
  pyrocrack::crack::MergedCracks merge_across_ranks(const pyrocrack::crack::LocalPieces &local);
  void tally_crack(const pyrocrack::crack::Piece &piece, double *sums, double *maxes) const;
  std::array<double, 2> count_network_pieces(const pyrocrack::crack::LocalLattice &lattice,
                                             const std::vector<int> &edge_type);
  void fill_global_vector(const double *total, const double *maxima,
                          const std::array<double, 2> &network_pieces);
  void fill_local_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
