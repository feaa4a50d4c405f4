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
   The ply's load along x and the segmentation cracks that relieve it, free of
   LAMMPS so that they are tested on their own (unittest/test_ply_load.cpp).

   N(x) is the x-force the ply's matrix springs (and the contacts of broken
   ones) carry across the vertical line at x; a bin holds its mean over the bin.
   The undamaged ply at the same matrix strain carries k (r0 - l0) in each
   horizontal spring: n = N / N0 is the fraction of its load the ply still
   carries. Once a crack relieves the ply beside it, that ply shrinks towards
   its free length and its load falls to nothing, at the crack and between
   cracks alike; the crack's opening stays. So cracks are counted by their
   openings between relieved stretches of ply (relief_cracks), the load is the
   measure of how much the ply still carries (saturation).

   A crack that crosses the ply at an angle spreads its opening over the bins
   it crosses, where the other rows have relaxed: the mean over the rows of a
   vertical cut sees no opening there. Each row's strain is therefore kept,
   and the same rule is applied along inclined cuts (cut_strain: row j read
   row_shift bins aside), up to an angle from the vertical; a crack found
   along several cuts is one crack (same_crack), counted along the least
   inclined cut that sees it.
------------------------------------------------------------------------- */

#ifndef PYROCRACK_PLY_LOAD_H
#define PYROCRACK_PLY_LOAD_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pyrocrack::load {

// The x-force a bond of tension T along (dx, dy) passes across any vertical line it crosses.
inline double axial_force(double tension, double dx, double r)
{
  return r > 0.0 ? tension * std::fabs(dx) / r : 0.0;
}

// What a horizontal spring of the undamaged ply carries at the same matrix strain: the ply's
// x positions are held at the lattice spacing r0 and it shrinks freely in y, so the horizontal
// springs are stretched from l0 to r0 and the diagonals are at their rest length (unloaded).
inline double undamaged_tension(double k, double r0, double l0)
{
  return k * (r0 - l0);
}

// A horizontal spring of the lattice (rows along x) against a diagonal one (at +-60 degrees).
inline bool is_horizontal(double dx, double dy)
{
  return std::fabs(dy) < std::fabs(dx);
}

// count equal bins over [lo, hi] (or the periodic line of that length), as close to `wanted`
// wide as fits
struct Bins {
  double lo = 0.0, width = 1.0;
  int count = 0;
  bool periodic = false;

  static Bins over(double lo, double hi, double wanted, bool periodic)
  {
    Bins bins;
    bins.lo = lo;
    bins.periodic = periodic;
    bins.count = std::max(1, (int) std::lround((hi - lo) / wanted));
    bins.width = hi > lo ? (hi - lo) / bins.count : wanted;
    return bins;
  }
  double centre(int b) const { return lo + (b + 0.5) * width; }
  // the bin of x (wrapped on a periodic line, the end bins beyond the ends of an open one)
  int of(double x) const
  {
    int b = (int) std::floor((x - lo) / width);
    if (periodic) return ((b % count) + count) % count;
    return std::min(count - 1, std::max(0, b));
  }
  double length() const { return count * width; }

  // f(bin, fraction of the bin covered) for each bin that [xa, xb] (xa <= xb) overlaps; on a
  // periodic line the interval may cross its ends
  template <class F> void for_each_overlap(double xa, double xb, F &&f) const
  {
    if (periodic) {
      const double shift = std::floor((xa - lo) / length()) * length();
      xa -= shift;
      xb -= shift;
      if (xb > lo + length()) {
        overlaps(lo, xb - length(), f);
        xb = lo + length();
      }
    }
    overlaps(xa, xb, f);
  }

 private:
  template <class F> void overlaps(double xa, double xb, F &f) const
  {
    const int first = std::max(0, (int) std::floor((xa - lo) / width));
    const int last = std::min(count - 1, (int) std::floor((xb - lo) / width));
    for (int b = first; b <= last; ++b) {
      const double covered = std::min(xb, lo + (b + 1) * width) - std::max(xa, lo + b * width);
      if (covered > 0.0) f(b, covered / width);
    }
  }
};

// Sums of doubles rounded to multiples of `quantum` and added as 64-bit integers: integer
// addition is associative, so a sum reduced over any number of ranks in any order has the
// same bits, and so does every decision taken from it.
class ExactSums {
 public:
  ExactSums() = default;
  // quantum: the resolution, e.g. 2^-40 of the largest value one term can take
  void reset(int n, double quantum_)
  {
    quantum = quantum_;
    int exponent;
    // a power of two's inverse is exact: multiplying by it gives the quotient's bits, at a
    // fraction of a division's cost (the profile takes a few per spring)
    per_unit = std::frexp(quantum, &exponent) == 0.5 ? 1.0 / quantum : 0.0;
    sums.assign(n, 0);
  }
  // false when the term is too large for the integers (only a nonsensical quantum does that)
  bool add(int i, double value)
  {
    const double units = std::nearbyint(per_unit != 0.0 ? value * per_unit : value / quantum);
    if (!(std::fabs(units) < 0x1.0p61)) return false;
    sums[i] += (std::int64_t) units;
    return true;
  }
  double value(int i) const { return (double) sums[i] * quantum; }
  std::vector<std::int64_t> &raw() { return sums; }
  int size() const { return (int) sums.size(); }

 private:
  double quantum = 1.0;
  double per_unit = 1.0;    // 1 / quantum where that is exact, else 0
  std::vector<std::int64_t> sums;
};

// The ply's x-strain relative to its held length, in units of the matrix's free shrinkage
// strain: e = 0 where the ply is held at the lattice spacing (undamaged), -1 where it has
// shrunk freely (relaxed), e > 0 only where a crack has opened. A horizontal spring spanning
// dx (lattice length r0) adds (dx - r0) / dx of strain over its span: summed over the rows,
// the bin holds the mean displacement gradient, exact for any zig-zag of the crack.
inline double span_strain(double dx, double r0)
{
  return dx > 0.0 ? (dx - r0) / dx : 0.0;
}
inline double free_shrinkage(double r0, double l0)
{
  return (r0 - l0) / r0;
}

// An opening: a run of bins [first, last] where e > 0, its opening in units of the free
// shrinkage (the length of ply whose shrinkage it takes up, sum of e times the bin width), its
// position (the e-weighted mean of the bin centres) and the least load fraction through it.
// shift: the cut family it was found on (row_shift), 0 for vertical cuts.
struct Opening {
  int first, last;
  double opening, x, load;
  int shift = 0;
};

// A stretch of ply between two openings (or an opening and an end): its bins, the contraction
// it took (minus the sum of e times the width), how far it relaxed at most (its least e) and
// the most load fraction it carries.
struct Stretch {
  int first, last;    // empty when last < first
  double contraction, least, load;
  bool empty() const { return last < first; }
};

// The thresholds of relieves(), each 1/2 by default, and whether a crack must open in both
// halves of the ply's rows along its cut (opens_through; docs/compute_crack_cluster.rst).
struct Relief {
  double relaxed = 0.5, share = 0.5, cut = 0.5;
  bool through = true;
};

inline std::vector<Opening> find_openings(const std::vector<double> &e,
                                          const std::vector<double> &n, const Bins &bins)
{
  std::vector<Opening> openings;
  const int size = (int) e.size();
  for (int b = 0; b < size;) {
    if (!(e[b] > 0.0)) {
      ++b;
      continue;
    }
    Opening o{b, b, 0.0, 0.0, n[b]};
    double weighted = 0.0;
    for (; b < size && e[b] > 0.0; ++b) {
      o.last = b;
      o.opening += e[b] * bins.width;
      o.load = std::min(o.load, n[b]);
      weighted += e[b] * bins.centre(b);
    }
    o.x = weighted / (o.opening / bins.width);
    openings.push_back(o);
  }
  return openings;
}

// the stretches before, between and after the openings: one more than there are openings
inline std::vector<Stretch> stretches_between(const std::vector<double> &e,
                                              const std::vector<double> &n, const Bins &bins,
                                              const std::vector<Opening> &openings)
{
  std::vector<Stretch> stretches;
  int first = 0;
  for (std::size_t k = 0; k <= openings.size(); ++k) {
    const int last = k < openings.size() ? openings[k].first - 1 : (int) e.size() - 1;
    Stretch s{first, last, 0.0, 0.0, 0.0};
    for (int b = first; b <= last; ++b) {
      s.contraction -= e[b] * bins.width;
      s.least = std::min(s.least, e[b]);
      s.load = std::max(s.load, n[b]);
    }
    stretches.push_back(s);
    if (k < openings.size()) first = openings[k].last + 1;
  }
  return stretches;
}

// A segmentation crack by what it does: an opening that takes up its share of the ply's
// shrinkage and relieves the ply's load. Its share: at least `share` of the shrinkage due to it,
// half of each neighbouring stretch's contraction (the other half is its other neighbour's; the
// openings together take up all of it), so that a small opening inside a segment that another
// crack relieved is not counted. Relieving the load, either way:
// - the ply beside it has given up its load: each stretch has somewhere shrunk by more than
//   `relaxed` of its free shrinkage (a horizontal spring carries 1 + e of its undamaged load, so
//   1/2: it carries less than half, closer to free than to held), which a held ply does only
//   beside a crack through it; the only sign left once the ply is relieved, when the load is
//   nothing at the cracks and between them alike;
// - the load through it is at most `cut` of what the ply carries on either side of it (1/2: it
//   takes out more than it lets through), the sign of a crack whose bridges still hold while
//   the ply beside it carries its load (tension on both sides: a ply whose load is gone, or
//   pushed by contacts, has none left to cut).
// An opening at an end of the ply (an empty stretch beside it) is the ply's end coming loose,
// not a crack in it.
inline bool relieves(const Opening &opening, const Stretch &before, const Stretch &after,
                     const Relief &thresholds)
{
  if (before.empty() || after.empty()) return false;
  if (opening.opening < thresholds.share * 0.5 * (before.contraction + after.contraction))
    return false;
  const bool relaxed = before.least <= -thresholds.relaxed && after.least <= -thresholds.relaxed;
  const double beside = std::min(before.load, after.load);
  const bool cut = beside > 0.0 && opening.load <= thresholds.cut * beside;
  return relaxed || cut;
}

// The counted cracks of a strain profile e, in order along x (on a periodic line: from the
// first bin that is not open, positions wrapped into the line).
inline std::vector<Opening> relief_cracks(const std::vector<double> &e,
                                          const std::vector<double> &n, const Bins &bins,
                                          const Relief &thresholds)
{
  int start = 0;
  if (bins.periodic) {
    while (start < (int) e.size() && e[start] > 0.0) ++start;
    if (start == (int) e.size()) return {};    // open everywhere: no ply between openings
  }
  const auto rotate = [start](const std::vector<double> &v) {
    std::vector<double> r(v.begin() + start, v.end());
    r.insert(r.end(), v.begin(), v.begin() + start);
    return r;
  };
  const std::vector<double> strain = rotate(e), load = rotate(n);
  Bins shifted = bins;
  shifted.lo = bins.lo + start * bins.width;

  const auto openings = find_openings(strain, load, shifted);
  auto stretches = stretches_between(strain, load, shifted, openings);
  if (bins.periodic && !openings.empty()) {
    // the stretches after the last opening and before the first are one stretch of the ring
    Stretch &first = stretches.front(), &last = stretches.back();
    const Stretch ring{first.first, first.last + (last.last - last.first + 1),
                       first.contraction + last.contraction, std::min(first.least, last.least),
                       std::max(first.load, last.load)};
    first = last = ring;
  }
  std::vector<Opening> cracks;
  for (std::size_t k = 0; k < openings.size(); ++k)
    if (relieves(openings[k], stretches[k], stretches[k + 1], thresholds)) {
      Opening c = openings[k];
      if (bins.periodic && c.x >= bins.lo + bins.length()) c.x -= bins.length();
      c.first = (c.first + start) % (int) e.size();
      c.last = (c.last + start) % (int) e.size();
      cracks.push_back(c);
    }
  return cracks;
}

// The ply's rows: bands one row height high about the lattice's rows, the lowest at y0, so that
// a horizontal spring's row is its midpoint's nearest row.
struct Rows {
  double y0 = 0.0, height = 1.0;
  int count = 1;
  // `count` rows from the bottom row's mean height to the top row's, as the ply is now: its
  // height shrinks with the matrix (by 3 % at eps^m = 0.25), and bands of the undeformed row
  // height would put two rows into one band near the top
  static Rows between(double bottom, double top, int count)
  {
    Rows rows;
    rows.count = count;
    rows.y0 = bottom;
    if (count > 1 && top > bottom) rows.height = (top - bottom) / (count - 1);
    return rows;
  }
  int of(double y) const
  {
    const int row = (int) std::floor((y - y0) / height + 0.5);
    return std::min(count - 1, std::max(0, row));
  }
};

// How many bins a cut at `angle` (radians from the vertical) moves across the ply's rows
// first..last: the largest shift of the cut families.
inline int max_shift(double angle, int first, int last, double row_height, double bin_width)
{
  if (last <= first || !(angle > 0.0)) return 0;
  return (int) std::floor(std::tan(angle) * (last - first) * row_height / bin_width + 1e-9);
}

// The cut family `shift` moves by `shift` bins from the lowest ply row (first) to the highest
// (last), about the middle: row j is read this many bins aside. Rounded half up, the same in
// the Python reference.
inline int row_shift(int shift, int row, int first, int last)
{
  if (last <= first) return 0;
  return (int) std::floor(shift * (row - 0.5 * (first + last)) / (last - first) + 0.5);
}

// e along the cuts of one family: per bin b (the cut's position at mid-height), the strain sums
// of rows first..last at b + row_shift over their shrinkage sums; sums[row * nbins + bin]. A
// cut past an end of a non-periodic ply has fewer rows; where none has shrinkage, e = 0.
inline std::vector<double> cut_strain(const std::vector<double> &strain,
                                      const std::vector<double> &shrinkage, int nbins, int first,
                                      int last, int shift, bool periodic)
{
  std::vector<double> e(nbins, 0.0), free(nbins, 0.0);
  // row `row` read from bin b + aside, for the bins [from, to) whose reading lies on the line
  const auto add_row = [&](int row, int aside, int from, int to) {
    const std::ptrdiff_t start = (std::ptrdiff_t) row * nbins + aside;
    for (int b = from; b < to; ++b) {
      e[b] += strain[start + b];
      free[b] += shrinkage[start + b];
    }
  };
  for (int row = first; row <= last; ++row) {
    int aside = row_shift(shift, row, first, last);
    if (!periodic) {
      add_row(row, aside, std::max(0, -aside), std::min(nbins, nbins - aside));
      continue;
    }
    aside = ((aside % nbins) + nbins) % nbins;
    add_row(row, aside, 0, nbins - aside);                // read at b + aside
    add_row(row, aside - nbins, nbins - aside, nbins);    // read past the end: wrapped
  }
  for (int b = 0; b < nbins; ++b) e[b] = free[b] > 0.0 ? e[b] / free[b] : 0.0;
  return e;
}

// Whether ply lies beside an opening along its cut in every row (the bin before its first and
// after its last, read row_shift bins aside): an inclined cut that leaves the ply beside an
// opening reads the ply's end, which comes loose, not a crack in it (the vertical cuts' rule:
// an empty stretch beside an opening). A periodic ply has no ends.
inline bool inside_the_ply(const Opening &o, const std::vector<double> &shrinkage, const Bins &bins,
                           int first, int last)
{
  if (bins.periodic) return true;
  for (int row = first; row <= last; ++row) {
    const int aside = row_shift(o.shift, row, first, last);
    const int before = o.first + aside - 1, after = o.last + aside + 1;
    if (before < 0 || after >= bins.count) return false;
    if (!(shrinkage[(std::size_t) row * bins.count + before] > 0.0) ||
        !(shrinkage[(std::size_t) row * bins.count + after] > 0.0))
      return false;
  }
  return true;
}

// How many bins an opening covers (on a periodic line it may wrap).
inline int bins_wide(const Opening &o, const Bins &bins)
{
  return (o.last - o.first + bins.count) % bins.count + 1;
}

// Whether an opening is open through the ply along its cut: the span strain summed over its bins
// and the rows of each half of the ply (first..middle, middle+1..last) is positive in both. A
// crack through the ply opens in every row; a held or relaxed ply has e <= 0, so a half that
// shows no opening is not cracked there. Along a cut that crosses a crack over part of the
// thickness only (a leaning band read by a steeper cut, the arm of a branch beside its trunk),
// the half crack's opening can take up a relieved ply's shrinkage; it is the same crack as the
// one the other cut reads, or no through crack at all. One row (no inclined cuts) has no
// halves: true.
inline bool opens_through(const Opening &o, const std::vector<double> &strain, const Bins &bins,
                          int first, int last)
{
  if (last <= first) return true;
  const int middle = (first + last) / 2;
  double lower = 0.0, upper = 0.0;
  for (int row = first; row <= last; ++row) {
    const int aside = row_shift(o.shift, row, first, last);
    double &half = row <= middle ? lower : upper;
    for (int k = 0; k < bins_wide(o, bins); ++k) {
      int at = (o.first + k) % bins.count + aside;
      if (bins.periodic)
        at = ((at % bins.count) + bins.count) % bins.count;
      else if (at < 0 || at >= bins.count)
        continue;
      half += strain[(std::size_t) row * bins.count + at];
    }
  }
  return lower > 0.0 && upper > 0.0;
}

// Whether two cracks are one: their cuts come, in some row, within one bin plus half their
// widths of each other (their openings touch or overlap there). A crack found along a vertical
// and an inclined cut, or the two arms of a V or an X, are one crack.
inline bool same_crack(const Opening &a, const Opening &b, const Bins &bins, int first, int last)
{
  const double reach = bins.width * (1.0 + 0.5 * (bins_wide(a, bins) + bins_wide(b, bins)));
  // no row moves a cut by more than |shift| / 2 + 1/2 bins: cuts further apart at mid-height
  // than that, both ways, plus the reach never meet
  double apart = a.x - b.x;
  if (bins.periodic) apart -= bins.length() * std::nearbyint(apart / bins.length());
  const double most = bins.width * (0.5 * (std::abs(a.shift) + std::abs(b.shift)) + 1.0);
  if (std::fabs(apart) > reach + most) return false;
  for (int row = first; row <= last; ++row) {
    double d = a.x - b.x +
        bins.width * (row_shift(a.shift, row, first, last) - row_shift(b.shift, row, first, last));
    if (bins.periodic) d -= bins.length() * std::nearbyint(d / bins.length());
    if (std::fabs(d) <= reach) return true;
  }
  return false;
}

// The counted cracks along vertical and inclined cuts, in order along x. Every family's counted
// cracks (relief_cracks; the vertical cuts with the load n, the inclined ones by the strain
// alone: the load profile is that of vertical lines) are candidates, taken vertical first, then
// by growing inclination (-1, +1, -2, ...; along x within a family); one that is the same crack
// as one taken (same_crack) is left out. A crack the vertical cuts see is counted as they see
// it; one smeared over their bins is counted along the cut that follows it. Two inclined cracks
// that overlap along x inside the ply are one opening to the vertical cuts, and one crack here.
// strain, shrinkage: the rows' sums (cut_strain).
inline std::vector<Opening> inclined_relief_cracks(const std::vector<double> &strain,
                                                   const std::vector<double> &shrinkage,
                                                   const std::vector<double> &n, const Bins &bins,
                                                   int first, int last, int shifts,
                                                   const Relief &thresholds)
{
  const std::vector<double> unloaded(bins.count, 0.0);
  std::vector<Opening> candidates;
  for (int shift = -shifts; shift <= shifts; ++shift) {
    const auto e = cut_strain(strain, shrinkage, bins.count, first, last, shift, bins.periodic);
    for (Opening c : relief_cracks(e, shift == 0 ? n : unloaded, bins, thresholds)) {
      c.shift = shift;
      if ((shift == 0 || inside_the_ply(c, shrinkage, bins, first, last)) &&
          (!thresholds.through || opens_through(c, strain, bins, first, last)))
        candidates.push_back(c);
    }
  }
  const auto less_inclined = [](const Opening &a, const Opening &b) {
    if (std::abs(a.shift) != std::abs(b.shift)) return std::abs(a.shift) < std::abs(b.shift);
    if (a.shift != b.shift) return a.shift < b.shift;
    return a.x < b.x;
  };
  std::sort(candidates.begin(), candidates.end(), less_inclined);
  std::vector<Opening> cracks;
  for (const Opening &c : candidates) {
    const bool known = std::any_of(cracks.begin(), cracks.end(), [&](const Opening &o) {
      return same_crack(o, c, bins, first, last);
    });
    if (!known) cracks.push_back(c);
  }
  std::sort(cracks.begin(), cracks.end(), [](const Opening &a, const Opening &b) {
    return a.x < b.x;
  });
  return cracks;
}

}    // namespace pyrocrack::load

#endif
