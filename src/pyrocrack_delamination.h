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
   PYROCRACK: delaminations along the ply's interfaces, free of LAMMPS so that
   they are tested on their own (unittest/test_delamination.cpp).

   A broken interface spring is not a delamination: the Weibull thresholds
   break isolated ones anywhere, and a segmentation crack that reaches an
   interface breaks one or two at its foot. A delamination is a debond that has
   grown along the interface from a segmentation crack (the paper's "crack
   deflection of the segmentation cracks"; the MMD's delaminations emanate
   from the crack tips): a run of bins along the interface in which every
   interface spring is broken, at least a given length long, that reaches the
   foot of a segmentation crack (where the crack meets that interface).
------------------------------------------------------------------------- */

#ifndef PYROCRACK_DELAMINATION_H
#define PYROCRACK_DELAMINATION_H

#include <cmath>
#include <cstdint>
#include <vector>

#include "pyrocrack_ply_load.h"

namespace pyrocrack::delamination {

using load::Bins;
using load::Opening;

// A run of debonded bins [first, last] along one interface (on a periodic line it may wrap:
// last < first) and its length along x.
struct Debond {
  int first, last;
  double length;
};

inline int bins_in(const Debond &d, const Bins &bins)
{
  return (d.last - d.first + bins.count) % bins.count + 1;
}

// The runs of bins where the interface has broken springs and no intact one; a bin without
// interface springs (bins narrower than the spacing) neither starts nor ends a run. intact,
// broken: the interface springs per bin, binned by the x of their ply atom.
inline std::vector<Debond> debonds(const std::vector<std::int64_t> &intact,
                                   const std::vector<std::int64_t> &broken, const Bins &bins)
{
  const int n = bins.count;
  std::vector<Debond> runs;
  int first = -1, last = -1;
  const auto close = [&] {
    if (first >= 0) runs.push_back({first, last, (last - first + 1) * bins.width});
    first = -1;
  };
  for (int b = 0; b < n; ++b) {
    if (intact[b] > 0) {
      close();
    } else if (broken[b] > 0) {
      if (first < 0) first = b;
      last = b;
    }
  }
  close();
  // on a periodic line a run through the ends is one run
  if (bins.periodic && runs.size() > 1) {
    const bool open_start = [&] {
      for (int b = 0; b < runs.front().first; ++b)
        if (intact[b] > 0) return false;
      return true;
    }();
    const bool open_end = [&] {
      for (int b = runs.back().last + 1; b < n; ++b)
        if (intact[b] > 0) return false;
      return true;
    }();
    if (open_start && open_end) {
      Debond &wrapped = runs.front();
      wrapped.first = runs.back().first;
      wrapped.length = bins_in(wrapped, bins) * bins.width;
      runs.pop_back();
    }
  }
  return runs;
}

// Where a crack meets the interface of ply row `row` (first or last): its cut's x there.
inline double foot(const Opening &crack, int row, int first, int last, const Bins &bins)
{
  return crack.x + bins.width * load::row_shift(crack.shift, row, first, last);
}

// The distance along x from x to the nearest bin centre of the run (0 inside it).
inline double distance_to(const Debond &d, double x, const Bins &bins)
{
  double best = INFINITY;
  for (int k = 0, b = d.first; k < bins_in(d, bins); ++k, b = (b + 1) % bins.count) {
    double apart = bins.centre(b) - x;
    if (bins.periodic) apart -= bins.length() * std::nearbyint(apart / bins.length());
    best = std::fmin(best, std::fabs(apart));
  }
  return best;
}

// The debonds that are delaminations: at least min_length long, and within one bin plus half
// the crack's opening width of the foot of a crack at this interface (the reach of
// load::same_crack: the debond touches the crack's opening). row: the interface's ply row.
inline std::vector<Debond> delaminations(const std::vector<Debond> &runs,
                                         const std::vector<Opening> &cracks, int row, int first,
                                         int last, double min_length, const Bins &bins)
{
  std::vector<Debond> found;
  for (const Debond &d : runs) {
    if (d.length < min_length) continue;
    for (const Opening &c : cracks) {
      const double reach = bins.width * (1.0 + 0.5 * load::bins_wide(c, bins));
      if (distance_to(d, foot(c, row, first, last, bins), bins) <= reach) {
        found.push_back(d);
        break;
      }
    }
  }
  return found;
}

inline double total_length(const std::vector<Debond> &runs)
{
  double sum = 0.0;
  for (const Debond &d : runs) sum += d.length;
  return sum;
}

}    // namespace pyrocrack::delamination

#endif
