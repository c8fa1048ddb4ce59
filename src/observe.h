/*
 * Observers of a simulation (sim.h: grn_sim_add_observer()): the list the
 * simulation owns, run after steps and told when the state is set from
 * outside. Internal module; the simulation holds one grn__observers.
 */
#ifndef GRN_OBSERVE_H
#define GRN_OBSERVE_H

#include <stddef.h>

#include "granular/sim.h"

/* One attached observer and the steps left to its next call. */
typedef struct grn__observer {
    grn_observer spec;
    size_t id;
    size_t countdown;
} grn__observer;

typedef struct grn__observers {
    grn__observer *list;
    size_t n, cap;
    size_t next_id; /* ids are never reused */
} grn__observers;

/* Append a copy of spec (validated by the caller); its id in *id.
 * GRN_OK or GRN_ENOMEM. */
int grn__observers_add(grn__observers *obs, const grn_observer *spec, size_t *id);

/* Detach observer id without calling its destroy. GRN_OK or GRN_ERANGE. */
int grn__observers_remove(grn__observers *obs, size_t id);

/* The observers whose stride has come round after a step: the first that
 * returns something other than GRN_OK ends the round; *stop is set when
 * that was GRN_OBSERVER_STOP (then GRN_OK is returned). */
int grn__observers_after_step(grn__observers *obs, const grn_sim *sim, int *stop);

/* Whether an observer is due after the next step (the simulation brings
 * sleeping grains up to date first). */
int grn__observers_due(const grn__observers *obs);

/* Tell every observer that the state was set from outside. */
void grn__observers_restart(const grn__observers *obs, const grn_sim *sim);

/* Detach every observer, calling its destroy, and free the list. */
void grn__observers_destroy(grn__observers *obs);

#endif
