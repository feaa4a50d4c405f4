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

// Quenched Weibull breaking thresholds from a counter-based hash (no LAMMPS dependency).
//
// The threshold of a spring is a pure function of (seed, bond type, smaller atom ID, larger
// atom ID): the same for any number of MPI ranks, any atom order, after restarts, and whichever
// atom stores the bond.

#ifndef PYROCRACK_WEIBULL_H
#define PYROCRACK_WEIBULL_H

#include <cmath>
#include <cstdint>

namespace pyrocrack {

// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform deviate in the open interval (0, 1) for one spring.
inline double spring_uniform(std::uint64_t seed, int type, std::int64_t tag_a, std::int64_t tag_b)
{
  const auto lo = static_cast<std::uint64_t>(tag_a < tag_b ? tag_a : tag_b);
  const auto hi = static_cast<std::uint64_t>(tag_a < tag_b ? tag_b : tag_a);
  std::uint64_t h = mix64(seed);
  h = mix64(h ^ static_cast<std::uint64_t>(type));
  h = mix64(h ^ lo);
  h = mix64(h ^ hi);
  // 53 random bits, centred in their bin so that neither 0 nor 1 can occur
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

// Inverse of the Weibull law P(F) = 1 - exp(-(F/F0)^m).
inline double weibull_quantile(double u, double f0, double m)
{
  return f0 * std::pow(-std::log1p(-u), 1.0 / m);
}

inline double spring_threshold(std::uint64_t seed, int type, std::int64_t tag_a, std::int64_t tag_b,
                               double f0, double m)
{
  return weibull_quantile(spring_uniform(seed, type, tag_a, tag_b), f0, m);
}

// Stress-free rest length of a matrix spring (paper, Eq. Kantenlange2): the fibre core of
// length rcore = 2 r_f does not shrink, the matrix part r0 - rcore shrinks by the strain eps.
constexpr double rest_length(double r0, double rcore, double eps)
{
  return rcore + (r0 - rcore) * (1.0 - eps);
}

// Tension (positive when pulling) of a spring of stiffness k and rest length l0 at length r,
// and of a repulsive-only contact of stiffness kc and length d (docs/bond_spring_weibull.rst).
constexpr double spring_tension(double k, double r, double l0)
{
  return k * (r - l0);
}
constexpr double contact_tension(double kc, double r, double d)
{
  return r < d ? -kc * (d - r) : 0.0;
}

// One bond type's law as bond_coeff gave it: a spring (k, F0, m, r0, rcore, its broken type and
// its current matrix strain eps) or a contact (kc, d). What other parts of the package (run_style
// quasistatic) read of the bond style, so that they evaluate the same functions as its kernel.
struct BondLaw {
  bool spring = false;
  double k = 0.0, f0 = 0.0, m = 0.0, r0 = 0.0, rcore = 0.0, eps = 0.0;
  int broken = 0;
  double kc = 0.0, d = 0.0;

  double rest_length_at(double strain) const { return pyrocrack::rest_length(r0, rcore, strain); }
  // d l0 / d eps: the matrix part shrinks
  double rest_length_rate() const { return -(r0 - rcore); }
};

}    // namespace pyrocrack

#endif
