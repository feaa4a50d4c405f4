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
   Contributing authors: the PYROCRACK developers; the model is that of
   F. K. Wittel et al., Comput. Mater. Sci. 28 (2003) 1-15
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   PYROCRACK: fix gear, the Gear predictor-corrector integrator in Nordsieck form.
   The scheme and its coefficients live in pyrocrack_gear.h; docs/fix_gear.rst has the
   derivation of the accuracy and the stability limits.
------------------------------------------------------------------------- */

#include "fix_gear.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "output.h"
#include "pyrocrack_bond_styles.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace gear = pyrocrack::gear;

static constexpr double UNKNOWN = std::numeric_limits<double>::quiet_NaN();

/* ---------------------------------------------------------------------- */

FixGear::FixGear(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), order(4), reset_flag(0), stability_error(1), reported_limit(0.0),
    damping(0.0), viscous_warned(false), law(gear::ForceLaw::position), deriv(nullptr),
    dt_state(0.0), stale(true), first_step(true), nonfinite(false), reference(nullptr),
    reference_valid(false)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "fix gear", error);

  std::vector<std::string> given;
  int iarg = 3;
  while (iarg < narg) {
    if (std::find(given.begin(), given.end(), arg[iarg]) != given.end())
      error->all(FLERR, iarg, "Fix gear: keyword {} is given twice", arg[iarg]);
    given.emplace_back(arg[iarg]);
    if (strcmp(arg[iarg], "order") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix gear order", error);
      order = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (order < gear::min_order || order > gear::max_order)
        error->all(FLERR, iarg + 1, "Fix gear: order {} is out of range: use {} to {}", order,
                   gear::min_order, gear::max_order);
      iarg += 2;
    } else if (strcmp(arg[iarg], "c0") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix gear c0", error);
      if (strcmp(arg[iarg + 1], "position") == 0)
        law = gear::ForceLaw::position;
      else if (strcmp(arg[iarg + 1], "velocity") == 0)
        law = gear::ForceLaw::velocity;
      else
        error->all(FLERR, iarg + 1, "Fix gear: c0 must be position or velocity, not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "reset") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix gear reset", error);
      reset_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "stability") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix gear stability", error);
      if (strcmp(arg[iarg + 1], "error") == 0)
        stability_error = 1;
      else if (strcmp(arg[iarg + 1], "warn") == 0)
        stability_error = 0;
      else
        error->all(FLERR, iarg + 1, "Fix gear: stability must be error or warn, not {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix gear damping", error);
      damping = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (damping < 0.0)
        error->all(FLERR, iarg + 1, "Fix gear: damping must be >= 0, not {}", arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Fix gear: unknown keyword {}", arg[iarg]);
    }
  }

  c = gear::corrector(order, law);
  nvalues = (order - 1) * 3;
  time_integrate = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = nvalues;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixGear::~FixGear()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(deriv);
  if (reference && modify->nfix) modify->delete_fix(id + std::string("_REFERENCE"));
}

/* ----------------------------------------------------------------------
   per-atom positions and velocities at the end of a run, migrating with the atoms (STORE/ATOM),
   to notice velocity, set or displace_atoms between runs
------------------------------------------------------------------------- */

void FixGear::post_constructor()
{
  reference = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{}_REFERENCE {} STORE/ATOM 6 0 0 0", id, group->names[igroup])));
}

void FixGear::post_run()
{
  double **x = atom->x, **v = atom->v, **ref = reference->astore;
  for (int i = 0; i < atom->nlocal; i++) {
    domain->unmap(x[i], atom->image[i], ref[i]);
    for (int d = 0; d < 3; d++) ref[i][3 + d] = v[i][d];
  }
  reference_valid = true;
}

// atoms of the group that the last run integrated and whose position or velocity is not what it
// ended with; positions
// are compared unwrapped, to round-off of the box size (setup wraps them into the box again)
bigint FixGear::moved_since_last_run()
{
  double **x = atom->x, **v = atom->v, **ref = reference->astore;
  const double tolerance = 1e-10 * (domain->xprd + domain->yprd + domain->zprd);
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    // atoms created since (their derivatives unknown) are initialised on their own
    if (!(atom->mask[i] & groupbit) || std::isnan(deriv[i][0])) continue;
    double unwrapped[3];
    domain->unmap(x[i], atom->image[i], unwrapped);
    bool changed = false;
    for (int d = 0; d < 3; d++)
      changed |= std::fabs(unwrapped[d] - ref[i][d]) > tolerance || v[i][d] != ref[i][3 + d];
    if (changed) ++mine;
  }
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

int FixGear::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= FINAL_INTEGRATE;
  if (damping > 0.0) mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixGear::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, Error::NOLASTLINE,
               "Fix gear: run_style respa is not supported: its corrector needs the total force "
               "once per step");
  if (dt_state != update->dt) rescale(update->dt);
  choose_kernels();
  update_type_scales();
}

// dt^2 / (2 m) per atom type for the corrector: per run (masses may be set between runs) and
// per timestep change, not per step
void FixGear::update_type_scales()
{
  const double half_dt2 = 0.5 * update->dt * update->dt * force->ftm2v;
  scale_of_type.assign(atom->ntypes + 1, 0.0);
  if (atom->rmass) return;
  for (int t = 1; t <= atom->ntypes; t++) scale_of_type[t] = half_dt2 / atom->mass[t];
}

// the order- and dimension-specific predictor and corrector, chosen once per run
void FixGear::choose_kernels()
{
  const bool flat = domain->dimension == 2;
  switch (order) {
    case 2:
      predict_kernel = flat ? &FixGear::predict<2, 2> : &FixGear::predict<2, 3>;
      correct_kernel = flat ? &FixGear::correct<2, 2> : &FixGear::correct<2, 3>;
      break;
    case 3:
      predict_kernel = flat ? &FixGear::predict<3, 2> : &FixGear::predict<3, 3>;
      correct_kernel = flat ? &FixGear::correct<3, 2> : &FixGear::correct<3, 3>;
      break;
    case 4:
      predict_kernel = flat ? &FixGear::predict<4, 2> : &FixGear::predict<4, 3>;
      correct_kernel = flat ? &FixGear::correct<4, 2> : &FixGear::correct<4, 3>;
      break;
    default:
      predict_kernel = flat ? &FixGear::predict<5, 2> : &FixGear::predict<5, 3>;
      correct_kernel = flat ? &FixGear::correct<5, 2> : &FixGear::correct<5, 3>;
      break;
  }
}

/* ---------------------------------------------------------------------- */

void FixGear::setup(int vflag)
{
  if (damping > 0.0) post_force(vflag);
  first_step = true;
  check_timestep();
  if (!reference_valid || reset_flag || stale) return;
  const bigint moved = moved_since_last_run();
  if (moved == 0) return;
  if (comm->me == 0)
    error->warning(FLERR,
                   "Fix gear {}: {} atoms moved or changed velocity since the last run (velocity, "
                   "set, displace_atoms?): their stored derivatives no longer fit, all are "
                   "re-initialised",
                   id, moved);
  stale = true;
}

/* ----------------------------------------------------------------------
   the largest stable timestep u*(order, c0, zeta) / omega_max, with the highest frequency of
   the bond network as the bond style estimates it (bond_style spring/weibull offers it; other
   styles do not, and then nothing is checked) and the largest damping ratio
   zeta = gamma / (2 m omega_max) of the fix's own drag (keyword damping) on its atoms (damping
   lowers the limit: at zeta = 0.02 by 7 % for order 4)
------------------------------------------------------------------------- */

double FixGear::damping_ratio(double omega) const
{
  if (damping <= 0.0) return 0.0;    // the same on every rank
  double most = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double mass = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    if (mass > 0.0) most = std::max(most, damping / (2.0 * mass * omega));
  }
  double all = 0.0;
  MPI_Allreduce(&most, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all * force->ftm2v;
}

// a drag that another fix applies (fix viscous, fix langevin, ...) is not in the stability limit:
// only the fix's own damping is known to it. Said once, for a fix viscous on the fix's atoms
void FixGear::warn_of_other_damping()
{
  if (viscous_warned) return;
  for (auto *fix : modify->get_fix_by_style("^viscous")) {
    bigint mine = 0, shared = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & fix->groupbit)) ++mine;
    MPI_Allreduce(&mine, &shared, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (shared > 0 && comm->me == 0)
      error->warning(FLERR,
                     "Fix gear {}: fix {} {} damps {} of its atoms; the stability limit counts "
                     "only fix gear's own damping (keyword damping applies the same drag)",
                     id, fix->style, fix->id, shared);
    viscous_warned |= shared > 0;
  }
}

// the highest frequency of the bond network, from every bond style that offers it through
// extract("omega_max") (bond_style spring/weibull does; in bond_style hybrid, each sub-style
// asked); 0 when none does
double FixGear::bonds_omega_max() const
{
  double most = 0.0;
  for (Bond *style : pyrocrack::bond_styles(force)) {
    int dim = -1;
    const auto *omega = static_cast<double *>(style->extract("omega_max", dim));
    if (omega && dim == 0 && *omega > most) most = *omega;
  }
  return most;
}

void FixGear::check_timestep()
{
  const double omega_max = bonds_omega_max();
  if (!(omega_max > 0.0)) return;
  warn_of_other_damping();
  const double zeta = damping_ratio(omega_max);
  const double limit = (double) gear::stability_limit(order, law, zeta) / omega_max;
  const double dt = update->dt;
  const std::string damped = zeta > 0.0
      ? fmt::format("damping ratio {:.4g} from keyword damping", zeta)
      : std::string("undamped");
  if (comm->me == 0 && limit != reported_limit)
    utils::logmesg(lmp,
                   "Fix gear {}: order {} c0 {} is stable for timestep < {:.6g} ({}; highest "
                   "frequency of the bonds omega_max = {:.6g})\n",
                   id, order, law == gear::ForceLaw::position ? "position" : "velocity", limit,
                   damped, omega_max);
  reported_limit = limit;
  if (dt > limit && stability_error)
    error->all(FLERR, Error::NOLASTLINE,
               "Fix gear {}: timestep {} is beyond the stability limit {:.6g} of the order {} "
               "scheme for this bond network (omega_max = {:.6g}, from the bond style; {}): use "
               "timestep < {:.4g}, or run anyway with fix {} ... stability warn (a deck that "
               "sets the keyword from a variable: -var name warn)",
               id, dt, limit, order, omega_max, damped, 0.9 * limit, id);
  if (dt > 0.9 * limit && comm->me == 0)
    error->warning(FLERR,
                   "Fix gear {}: timestep {} is {:.0f} % of the stability limit {:.6g} of the "
                   "order {} scheme ({}; docs: fix gear, stability)",
                   id, dt, 100.0 * dt / limit, limit, order, damped);
}

/* ----------------------------------------------------------------------
   the drag -gamma v of keyword damping on the fix's atoms, with fix viscous's operations and in
   the place among the fixes where a fix viscous defined next would act: the fixes defined after
   this one (fix aveforce, fix addforce, ...) see the damped force, and the corrector
   integrates it
------------------------------------------------------------------------- */

void FixGear::post_force(int /*vflag*/)
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  const double drag = damping;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    f[i][0] -= drag * v[i][0];
    f[i][1] -= drag * v[i][1];
    f[i][2] -= drag * v[i][2];
  }
}

/* ----------------------------------------------------------------------
   a minimisation moves atoms without updating the derivatives
------------------------------------------------------------------------- */

void FixGear::min_setup(int /*vflag*/)
{
  stale = true;
}

/* ----------------------------------------------------------------------
   the timestep changed (timestep command, fix dt/reset): the scaled derivatives
   dt^k / k! x^(k) follow by the factor (dt_new / dt_old)^k
------------------------------------------------------------------------- */

void FixGear::reset_dt()
{
  if (dt_state != update->dt) rescale(update->dt);
  update_type_scales();
}

void FixGear::rescale(double dt_new)
{
  if (dt_state > 0.0) {
    const double ratio = dt_new / dt_state;
    const int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal; i++) {
      double factor = ratio;
      for (int k = 2; k <= order; k++) {
        factor *= ratio;
        for (int d = 0; d < 3; d++) deriv[i][slot(k, d)] *= factor;
      }
    }
  }
  dt_state = dt_new;
}

/* ----------------------------------------------------------------------
   acceleration from the current forces, higher derivatives zero. Done at the first
   initial_integrate of a run rather than in setup(), so that every post_force fix has
   already acted on the setup forces whatever the order of the fix commands.
------------------------------------------------------------------------- */

void FixGear::initialise_derivatives()
{
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  const double half_dt2 = 0.5 * dt * dt * force->ftm2v;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      // atoms outside the group get fresh derivatives whenever they join it
      set_arrays(i);
      continue;
    }
    if (!stale && !reset_flag && !std::isnan(deriv[i][0])) continue;
    const double scale = half_dt2 / (rmass ? rmass[i] : mass[type[i]]);
    for (int d = 0; d < 3; d++) deriv[i][slot(2, d)] = scale * f[i][d];
    for (int m = 3; m < nvalues; m++) deriv[i][m] = 0.0;
  }
  stale = false;
  dt_state = dt;
}

/* ---------------------------------------------------------------------- */

void FixGear::initial_integrate(int /*vflag*/)
{
  if (first_step) {
    initialise_derivatives();
    first_step = false;
  }
  (this->*predict_kernel)();
}

/* ----------------------------------------------------------------------
   Taylor (Pascal) step of z = (x, dt v, deriv) for every integrated component.
   All three components are predicted in a fixed-width block (z components are zero in 2d)
   and only the integrated ones stored: a loop over a runtime dimension with a per-component
   scratch vector defeats store forwarding and ran three times slower.
------------------------------------------------------------------------- */

// the Pascal-triangle update of the scaled derivatives, on the DIM components that move (a 2d
// run carries no z state through it)
template <int N, int DIM> void FixGear::predict()
{
  double **x = atom->x;
  double **v = atom->v;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  const double dt = update->dt;
  const double inv_dt = 1.0 / dt;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *di = deriv[i];
    double z[N + 1][DIM];
    for (int d = 0; d < DIM; d++) {
      z[0][d] = x[i][d];
      z[1][d] = dt * v[i][d];
    }
    for (int k = 2; k <= N; k++)
      for (int d = 0; d < DIM; d++) z[k][d] = di[slot(k, d)];
    gear::predict<N>(z);
    for (int d = 0; d < DIM; d++) {
      x[i][d] = z[0][d];
      v[i][d] = z[1][d] * inv_dt;
      for (int k = 2; k <= N; k++) di[slot(k, d)] = z[k][d];
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixGear::final_integrate()
{
  nonfinite |= !(this->*correct_kernel)();
  // the corrector moved the owned atoms after the step's communication: the ghosts follow, so
  // that every compute, dump and fix at the end of the step sees the corrected positions
  comm->forward_comm();
  if (finiteness_check_due()) check_finite();
}

// A non-finite value stays non-finite, so the ranks need to agree only before it could do harm:
// before the next step that may rebuild the neighbour lists (binning a NaN), before output, at
// the end of the run, and at least every CHECK_EVERY steps so that a diverged run stops soon.
// With neigh_modify every 10 that is one collective in ten steps.
bool FixGear::finiteness_check_due() const
{
  constexpr bigint CHECK_EVERY = 100;
  const int next = neighbor->ago + 1;
  const bigint step = update->ntimestep;
  return (next >= neighbor->delay && next % neighbor->every == 0) || step >= update->laststep ||
      step == output->next || step % CHECK_EVERY == 0;
}

void FixGear::check_finite()
{
  int bad = nonfinite ? 1 : 0, anybad = 0;
  MPI_Allreduce(&bad, &anybad, 1, MPI_INT, MPI_MAX, world);
  if (anybad)
    error->all(FLERR, Error::NOLASTLINE,
               "Fix gear {}: non-finite position or velocity by step {}; the timestep {} is "
               "probably beyond the stability limit of the order {} scheme (see the fix gear "
               "documentation), or the forces diverged",
               id, update->ntimestep, update->dt, order);
}

/* ----------------------------------------------------------------------
   delta = dt^2/2 F/m - z_2(predicted), z_k += c_k delta; returns false if a
   corrected position or velocity is not finite
------------------------------------------------------------------------- */

template <int N, int DIM> bool FixGear::correct()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  const double dt = update->dt;
  const double half_dt2 = 0.5 * dt * dt * force->ftm2v;
  // a local copy: the stores into the derivatives could alias the member array and force a
  // reload of every coefficient per component (with the per-type scale below: 79 -> 61
  // instructions per atom-step for order 4 in 2d, callgrind)
  const std::array<double, gear::max_values> coeff = c;
  const double c1_dt = coeff[1] / dt;
  constexpr int stride = slot(3, 0) - slot(2, 0);
  const double *type_scale = scale_of_type.data();    // update_type_scales()

  // a NaN or infinity anywhere makes the sum non-finite; finite values stay far from overflow
  double sum = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double scale = rmass ? half_dt2 / rmass[i] : type_scale[type[i]];
    double *xi = x[i], *vi = v[i], *di = deriv[i];
    const double *fi = f[i];
    for (int d = 0; d < DIM; d++) {
      gear::correct<N>(xi[d], vi[d], di + slot(2, d), stride, scale * fi[d], coeff, c1_dt);
      sum += xi[d] + vi[d];
    }
  }
  return std::isfinite(sum);
}

/* ----------------------------------------------------------------------
   global state: order and the timestep the derivatives are scaled with
------------------------------------------------------------------------- */

void FixGear::write_restart(FILE *fp)
{
  double list[2] = {(double) order, dt_state};
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixGear::restart(char *buf)
{
  auto *list = (double *) buf;
  const int restart_order = static_cast<int>(list[0]);
  if (restart_order != order) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix gear {}: restart file has order {}, this fix order {}: derivatives are "
                     "re-initialised",
                     id, restart_order, order);
    return;
  }
  dt_state = list[1];
  stale = false;
}

/* ---------------------------------------------------------------------- */

double FixGear::memory_usage()
{
  return (double) atom->nmax * nvalues * sizeof(double);
}

void FixGear::grow_arrays(int nmax)
{
  memory->grow(deriv, nmax, nvalues, "gear:deriv");
}

void FixGear::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(deriv[j], deriv[i], nvalues * sizeof(double));
}

void FixGear::set_arrays(int i)
{
  for (int m = 0; m < nvalues; m++) deriv[i][m] = UNKNOWN;
}

int FixGear::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < nvalues; m++) buf[m] = deriv[i][m];
  return nvalues;
}

int FixGear::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < nvalues; m++) deriv[nlocal][m] = buf[m];
  return nvalues;
}

int FixGear::pack_restart(int i, double *buf)
{
  // buf[0] is the count including itself, the convention every fix follows
  buf[0] = nvalues + 1;
  for (int m = 0; m < nvalues; m++) buf[m + 1] = deriv[i][m];
  return nvalues + 1;
}

void FixGear::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != nvalues + 1) return;    // other order: keep unknown
  m++;
  for (int k = 0; k < nvalues; k++) deriv[nlocal][k] = extra[nlocal][m++];
}

int FixGear::size_restart(int /*nlocal*/)
{
  return nvalues + 1;
}

int FixGear::maxsize_restart()
{
  return nvalues + 1;
}
