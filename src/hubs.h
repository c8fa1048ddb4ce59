/*
 * The hubs of a simulation (sim_internal.h): the grains outside runs, the
 * pinned grains of runs and the general contacts between them, grouped into
 * connected hubs that sleep and wake one by one (sleep.c). Internal module.
 */
#ifndef GRN_HUBS_H
#define GRN_HUBS_H

#include "sim_internal.h"

/* Group the hub grains into connected hubs: two grains share a hub when a
 * general contact joins them, when they lie in one pinned interval, or when
 * they are one grain (shared by two runs). Needs the kernel plan and the
 * runs' pins. Every hub and pin starts awake. GRN_OK or GRN_ENOMEM. */
int grn__hubs_setup(grn_sim *sim);

#endif
