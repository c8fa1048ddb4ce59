/*
 * Force kernels of the simulation: the evaluation plan (runs of chain
 * contacts and the remaining "general" contacts, grouped by law) and the
 * loops that turn displacements into accelerations. Internal module.
 */
#ifndef GRN_KERNEL_H
#define GRN_KERNEL_H

#include "sim_internal.h"

/* Build runs, the general contact list and the list of dofs to clear.
 * Needs the sim's grains, dofs and contacts set up. GRN_OK or GRN_ENOMEM. */
int grn__kernel_plan(grn_sim *sim);

/* Free what grn__kernel_plan() allocated (the struct itself is the sim's). */
void grn__kernel_free(grn__plan *plan);

/* a = accelerations at displacements q and velocities v (which only the
 * dissipative laws read). */
void grn__kernel_accel(grn_sim *sim, const double *q, const double *v, double *a);

/* Power dissipated by the contacts at (q, v), W (0 without dissipative
 * laws); each contact's dissipated energy grows by the trapezoidal rule over
 * the step h just taken (h = 0 at the ledger's reference). */
double grn__kernel_power(grn_sim *sim, const double *q, const double *v, double h);

/* grn__kernel_power() from the powers the last force evaluation recorded
 * (sim.h: power_recordable), for an integrator whose last evaluation is at
 * the state it returns: the same trapezoidal accounting, no second pass. */
double grn__kernel_power_recorded(grn_sim *sim, double h);

/* Force magnitude of contact c at (q, v) and its direction n, the unit
 * normal from grain i to grain j (current in the planar model, at rest in
 * the axial one and for walls). */
double grn__kernel_contact_force(const grn_sim *sim, size_t c, const double *q, const double *v,
                                 double n[2]);

/* Add contact c's force on grain g (one of its two grains), at the sim's
 * current state, to F. */
void grn__kernel_force_on(const grn_sim *sim, size_t c, size_t g, double F[2]);

/* Overlaps z[k] of contacts c0 .. c0+n-1 at the sim's current state. */
void grn__kernel_overlaps(const grn_sim *sim, size_t c0, size_t n, double *z);

#endif
