/*
 * Sleeping grains: a chain grain whose contacts are open and stay open (at
 * rest, or in free flight away from its neighbours) is not stepped; it wakes
 * before a neighbour can touch it. Each run of chain contacts (axial or
 * planar, sim_internal.h) keeps one awake window of consecutive grains.
 * Internal module.
 */
#ifndef GRN_SLEEP_H
#define GRN_SLEEP_H

#include "sim_internal.h"

/* Allocate the per-dof sleep data and the pins. GRN_OK or GRN_ENOMEM. */
int grn__sleep_setup(grn_sim *sim);

/* Forget every sleeping dof without bringing it up to date (the state was
 * overwritten: grn_sim_reset()); windows full. */
void grn__sleep_forget(grn_sim *sim);

/* Every dof awake (full windows), sleeping dofs brought up to date. */
void grn__sleep_wake_all(grn_sim *sim);

/* Put to sleep what may sleep at the current state (after a force
 * evaluation at this state). GRN_OK or GRN_ENOMEM. */
int grn__sleep_settle(grn_sim *sim);

/* After a step: every SETTLE_EVERY steps, grn__sleep_settle(). */
int grn__sleep_after_step(grn_sim *sim);

/* Wake every sleeping dof that a neighbour may touch during the next step
 * of size h. */
void grn__sleep_wake_before_step(grn_sim *sim, double h);

/* Free the bookkeeping's arrays (the struct itself is the sim's). */
void grn__sleep_free(grn__sleep *sleep);

/* Bring the positions of sleeping dofs in free flight up to the current
 * time, so that the state arrays hold the exact state. */
void grn__sleep_sync(grn_sim *sim);

/* The awake ranges for the integrator (rebuilt when windows changed).
 * GRN_OK or GRN_ENOMEM. */
int grn__sleep_ranges(grn_sim *sim, size_t *n_ranges, const size_t **ranges);

/* Number of awake dofs. */
size_t grn__sleep_awake_count(const grn_sim *sim);

#endif
