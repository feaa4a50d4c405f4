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
   PYROCRACK: the base of the ply's analyses (compute crack/cluster, compute ply/load). It
   carries what both read: the matrix and interface spring types of a bond style that offers
   pyrocrack::SpringLattice, the groups of the ply's four boundary rows and columns, the ply's
   thickness and length measured from them, and the keyword table their parsers share. Not a
   style itself (as bond_bpm.cpp is the base of the BPM bond styles).
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_PLY_H
#define LMP_COMPUTE_PLY_H

#include "atom.h"
#include "compute.h"

#include "pyrocrack_spring_lattice.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputePly : public Compute {
 public:
  ComputePly(class LAMMPS *, int, char **);
  void init() override;

  enum SideIndex { TOP, BOTTOM, LEFT, RIGHT, NSIDES };
  // the sides' atom counts and coordinate sums and the group's atoms, NSIDE_SUMS values that a
  // derived style sums in its own reduction (tally_side_atoms, extent_of)
  enum { SIDE_COUNT = 0, SIDE_SUM = NSIDES, GROUP_ATOMS = 2 * NSIDES, NSIDE_SUMS };

 protected:
  enum EdgeClass { OTHER, MATRIX, MATRIX_BROKEN, INTERFACE, INTERFACE_BROKEN };

  class Bond *bond_style;                               // the style that offers the springs
  pyrocrack::SpringLattice *springs;                    // from init()
  std::vector<char> matrix_listed, interface_listed;    // per bond type, as given
  std::vector<int> edge_class;                          // per bond type, from init()
  std::vector<int> spring_of;    // per bond type: the spring type its l0 comes from
  std::string side_group[NSIDES];
  int side_bit[NSIDES];
  double thickness_user, length_user;    // 0: measured
  bool periodic_x;

  // The keywords: each parser reads its keyword at arg[iarg] and what follows, and moves iarg
  // on. The table holds the shared keywords (matrix, interface, top, bottom, left, right,
  // thickness, length); a derived style adds its own before it calls parse_keywords()
  using Parser = std::function<void(int &iarg, int narg, char **arg)>;
  struct Keyword {
    const char *name;
    Parser parse;
  };
  std::vector<Keyword> keywords;
  void parse_keywords(int narg, char **arg);
  bool is_keyword(const char *word) const;
  const char *value_of(int iarg, int narg, char **arg) const;
  int choice_of(int iarg, int narg, char **arg, const std::vector<const char *> &choices) const;
  double fraction_of(int iarg, int narg, char **arg) const;    // in (0, 1]

  void tally_side_atoms(double *sums) const;
  struct Extent {
    double thickness_measured;    // mean y of the top row less that of the bottom row
    double width;                 // mean x of the right column less that of the left (or the box)
    double t, l;                  // the thickness and the length the outputs use
    double atoms_per_row, rows;
  };
  Extent extent_of(const double *side_sums) const;

  // the top and bottom sides whose boundary row holds an atom of `mask` (masks or-ed)
  unsigned boundary_rows_of(int mask) const;
  // the spring from the atom with the smaller ID (`from`) to the nearest image of the other, so
  // that every rank computes it from the same numbers; returns its length
  double spring_delta(int i, int j, double *delta, int &from) const;
  // the local index of atom ID `tag` (-1: none here): Atom::map's answer without its virtual
  // call where the map is an array (an analysis looks up every bond's atoms)
  int local_index(tagint tag) const
  {
    return atom->map_style == Atom::MAP_ARRAY ? atom->get_map_array()[tag] : atom->map(tag);
  }
  int class_of(int type) const { return type > 0 ? edge_class[type] : OTHER; }
  // "top", "bottom", "left", "right", and the side a keyword names (-1: none)
  static const char *side_name(int side);
  static int side_index(const char *word);

 private:
  void parse_types(int &iarg, int narg, char **arg, std::vector<char> &listed, const char *what);
  void check_sides_given();
  void check_side_groups();
  void classify_bond_types();
};

}    // namespace LAMMPS_NS

#endif
