/* Simulation state, shared with the probe module. Not installed. */
#ifndef GRN_SIM_INTERNAL_H
#define GRN_SIM_INTERNAL_H

#include "granular/sim.h"
#include "internal.h"
#include "observe.h"

/* Contacts are evaluated in blocks of this many, so overlaps and forces stay
 * in a small buffer in cache and each block costs one law call. */
#define GRN_BLOCK 256

/* Pinned intervals kept per run (sleep.c): touched grains beyond this many
 * separate groups are joined into the last interval (more grains stay
 * awake, none is missed). Two cover an axial run joined to something at
 * both ends. */
#define GRN_RUN_PINS 3
/* Awake windows kept per run (sleep.c): one per wave, such as two waves
 * running toward each other. A grain woken away from every window opens
 * a window of its own while there is room, and otherwise joins the nearest
 * one (the grains in between wake too: more stay awake, none is missed). */
#define GRN_RUN_WINDOWS 3
/* Most intervals grn__run_intervals() returns: the windows and the pins. */
#define GRN_RUN_INTERVALS (GRN_RUN_WINDOWS + GRN_RUN_PINS)

/* Awake grains lo .. hi of a run (a closed interval, never empty). */
typedef struct grn__window {
    size_t lo, hi;
} grn__window;

/* Pinned grains lo .. hi of a run (a closed interval), part of hub `hub`
 * (sleep.c), awake or asleep with it. */
typedef struct grn__pin {
    size_t lo, hi;
    size_t hub;
    int awake;
} grn__pin;

/* A hub (sleep.c): a connected group of the grains outside runs, the
 * pinned grains and the general contacts between them, asleep or awake as
 * a whole. Its dofs outside runs are hub_dofs[dof0 .. dof0 + n_dofs - 1],
 * its general contacts hub_general[gen0 ..] (sorted by law), its pins
 * hub_pins[pin0 ..] (run index, pin index pairs). */
typedef struct grn__hub {
    size_t dof0, n_dofs, gen0, n_general, pin0, n_pins;
    int awake;
} grn__hub;

/* A run: contacts c0..c0+count-1 joining consecutive grains 0..count of a
 * chain, whose dofs are d0 + stride k (+1 in the plane). Axial model
 * (stride 1): the grains move along one axis and contact k has overlap
 * z0 + q[k] - q[k+1]. Planar model (stride 2): contact k has rest
 * separation s = L (nx, ny) (rest_len, normal) and the overlap of
 * planar_overlap() in kernel.c. Evaluated by dedicated loops; the "grains"
 * of a run are what its awake window counts. */
typedef struct grn__run {
    size_t d0, count, c0;
    size_t stride;    /* dofs per grain: 1 (axial) or 2 (planar) */
    size_t law;
    int shares_first; /* grain 0 is also written by an earlier run: add to it */
    int shares_last;  /* grain count likewise */
    int uniform;      /* all z0, inverse masses (and planar rest separations) equal */
    double z0, im;    /* the uniform values */
    double sx, sy, L; /* planar, uniform: the rest separation and its length */
    double z_open; /* overlaps up to this count as open: the least z_open of its contacts */
    int mostly_closed; /* dense: groups closed over CLOSED_SHARE at the last look (kernel.c) */
    /* awake grains (0 .. count, grain k has dofs d0 + stride k ...): the
     * windows win[0 .. n_win-1] (sorted, with a grain outside them between
     * two), which grow, shrink and split with the motion (sleep.c), and the
     * pinned intervals pins[0 .. n_pins-1] (sorted, apart), which touch
     * contacts outside the run and sleep only with their hub (sleep.c).
     * grn__run_intervals() merges the windows with the awake pins. */
    grn__window win[GRN_RUN_WINDOWS];
    size_t n_win;
    grn__pin pins[GRN_RUN_PINS];
    size_t n_pins;
} grn__run;

/* Append [lo, hi] to the sorted intervals iv[0 .. 2n-1], merged with the
 * last where they touch; returns the new count. */
static inline size_t grn__append_interval(size_t *iv, size_t n, size_t lo, size_t hi)
{
    if (n > 0 && lo <= iv[2 * n - 1] + 1) {
        if (hi > iv[2 * n - 1])
            iv[2 * n - 1] = hi;
        return n;
    }
    iv[2 * n] = lo;
    iv[2 * n + 1] = hi;
    return n + 1;
}

/* The awake grains of a run as at most GRN_RUN_INTERVALS disjoint intervals
 * [iv[2k], iv[2k+1]] (grain indices in the run, inclusive), sorted, merged
 * where they touch, so that every contact between two awake grains lies
 * inside one interval: the (sorted) windows and awake pins merged in one
 * pass. */
static inline size_t grn__run_intervals(const grn__run *r, size_t iv[2 * GRN_RUN_INTERVALS])
{
    size_t n = 0, w = 0;
    for (size_t p = 0; p < r->n_pins; p++) {
        const grn__pin *pin = &r->pins[p];
        if (!pin->awake)
            continue;
        for (; w < r->n_win && r->win[w].lo < pin->lo; w++)
            n = grn__append_interval(iv, n, r->win[w].lo, r->win[w].hi);
        n = grn__append_interval(iv, n, pin->lo, pin->hi);
    }
    for (; w < r->n_win; w++)
        n = grn__append_interval(iv, n, r->win[w].lo, r->win[w].hi);
    return n;
}

/* A window edge (sleep.c): the contact k0 of run `run` that joins an awake
 * interval to the sleeping grain beyond it, looked at in direction dir (+1:
 * the interval lies at k0 + 1 and beyond, the sleeping grain is k0; -1: the
 * interval lies at k0 and before, the sleeping grain is k0 + 1). */
typedef struct grn__edge {
    size_t run, k0;
    int dir;
} grn__edge;

/* A driver of a fixed grain or a wall (sim.c): its motion u(t) along `dir`
 * (unit), written into the body's dofs with the components comp[]. */
typedef struct grn__drive {
    size_t body;
    grn_drive spec;
    double comp[2];
    double work, power; /* work done on the grains since the reference; power now */
} grn__drive;

/* The force kernel's compiled plan (kernel.c): runs of chain contacts
 * and the remaining "general" contacts grouped by law, the dofs no run
 * writes, its scratch and its record of the last evaluation. */
typedef struct grn__plan {
    unsigned vector_doubles; /* grn__vector_doubles(): which runs take two-pass loops */
    grn__run *runs;
    size_t n_runs;
    size_t *general;  /* contacts outside runs, sorted by law */
    size_t n_general;
    size_t *zero_dofs; /* dofs not written by any run: cleared before forces */
    size_t n_zero_dofs;
    const double *last_a; /* accelerations of the last force evaluation */
    unsigned evals;       /* force evaluations, counted modulo 2^32 */
    /* scratch: overlaps, forces (fbuf[0] carries the force of the previous
     * block's last contact), contact normals (planar model), overlap rates
     * and dissipated powers of a block (dissipative laws) */
    double zbuf[GRN_BLOCK], fbuf[GRN_BLOCK + 1], nbuf[2 * GRN_BLOCK];
    double rbuf[GRN_BLOCK], pbuf[GRN_BLOCK];
} grn__plan;

/* The sleep bookkeeping (sleep.c, the hubs in hubs.c). The kernel reads
 * the awake lists (sleeping, ranges_dirty, active_runs, awake_hubs,
 * run_iv) to evaluate only what is awake. */
typedef struct grn__sleep {
    int sleeping;         /* grains at rest or in free flight are not stepped */
    unsigned reach;       /* contacts a disturbance crosses in a step */
    double *t_sleep;      /* per dof: time its q was last brought up to date */
    unsigned char *asleep; /* per dof */
    size_t *flyers;       /* asleep dofs with v != 0 (may list woken ones) */
    size_t n_flyers, cap_flyers;
    size_t *ranges;       /* awake dof ranges handed to the integrator */
    size_t n_ranges, cap_ranges;
    int ranges_dirty;     /* the ranges and the three lists below are out of date */
    size_t *active_runs;  /* runs with an awake grain */
    size_t n_active_runs;
    size_t *awake_hubs;   /* hubs awake */
    size_t n_awake_hubs;
    size_t *awake_junctions; /* junction grains awake */
    size_t n_awake_junctions;
    /* grn__run_intervals() of every run, 2 GRN_RUN_INTERVALS entries and a
     * count per run: up to date with the lists (the windows of dense
     * stepping never change) */
    size_t *run_iv, *run_n_iv;
    grn__edge *edges;     /* the window edges, rebuilt when windows changed */
    size_t n_edges;
    int edges_dirty;
    double sleep_ke;      /* kinetic energy of the sleeping dofs */
    /* the hubs: connected groups of the dofs outside runs, the pinned
     * grains and the general contacts between them, each asleep as a whole
     * while at rest */
    grn__hub *hubs;
    size_t n_hubs, n_hubs_asleep;
    size_t *hub_dofs, *hub_general, *hub_pins;
    unsigned long long late_wakes; /* contacts found closed with a sleeping grain */
    unsigned settle_countdown;     /* steps to the next look for sleepers */
    int carve_pending;             /* the next look splits windows */
} grn__sleep;

/* Loads and drivers (loads.c): a loaded or driven dof is restless and
 * never sleeps; f_ext holds each dof's constant external force, from the
 * point forces (force_grain, 2 per grain) and the uniform body
 * acceleration; q_ref the displacements at the ledger's reference. */
typedef struct grn__loads {
    unsigned char *restless;
    double *f_ext, *force_grain, *q_ref;
    double body_accel[2];
    size_t *ext_dofs;
    size_t n_ext_dofs;
    grn__drive *drives;
    size_t n_drives;
} grn__loads;

/* The energy ledger: dissipative laws present; energy dissipated since the
 * reference state (trapezoidal rule over the steps, sim.c) and the power at
 * the current state; per contact (kernel.c; n_contacts each, allocated with
 * dissipative laws) the energy dissipated since the reference, the
 * contacts that dissipated at the last look and their powers, and the
 * powers the last force evaluation recorded (those with p != 0) when every
 * dissipative contact is evaluated by a loop that records them
 * (power_recordable): an integrator whose last evaluation is at its end
 * state (GRN_INTEGRATOR_END_STATE_EVAL) then needs no power pass. */
typedef struct grn__ledger {
    int dissipative;
    double dissipated, power;
    double *contact_dissipated, *hot_power;
    size_t *hot_contacts, n_hot;
    double *rec_power;
    size_t *rec_contacts, n_rec;
    int power_recordable;
} grn__ledger;

struct grn_sim {
    grn_model model;
    double dt;
    double max_energy_error;
    unsigned check_interval;

    /* grains */
    size_t n_grains;
    double *mass, *radius;
    double *ref;      /* reference positions, 2 per grain */
    double *axis;     /* unit axes, 2 per grain ((0, 0): moves in the plane) */
    size_t *dof0;     /* first degree of freedom of each grain */
    unsigned char *ndof; /* 1 (along its axis) or 2 (in the plane) */
    unsigned char *junction_flag;
    /* fixed grains and walls (never moved by forces; their dofs carry an
     * inverse mass of 1 in im so that the kernel's accelerations there are
     * the forces on them, kernel.c), walls, and per contact: its overlap is
     * linear in the displacements (a wall's, in either model) */
    unsigned char *kinematic, *wall, *linear_contact;
    size_t *kin_dofs; /* the dofs of kinematic grains */
    size_t n_kin_dofs;
    size_t *kin_contacts; /* the contacts that touch a kinematic grain */
    size_t n_kin_contacts;

    /* integrated state */
    size_t n_dof;
    double *q, *v, *im; /* displacements, velocities, inverse masses per dof */

    /* contacts */
    size_t n_contacts;
    size_t *ci, *cj, *claw;
    double *z0;       /* rest overlap (snapped to 0 when below round-off) */
    double *z_open;   /* overlaps up to eps^2 (r_i + r_j) count as open (kernel.c) */
    double *normal;   /* unit normal i -> j at rest, 2 per contact */
    double *rest_len; /* |x_j - x_i| at rest */
    size_t *gdof;     /* axial: 4 dof indices per contact */
    double *gcoef;    /* axial: 4 coefficients, z = z0 + sum gcoef * q[gdof] */
    grn_force_law *laws;
    size_t n_laws;

    /* regions and chains copied from the network */
    size_t n_regions;
    size_t *region_n;
    size_t **region_grains;
    size_t n_chains;
    size_t *chain_first, *chain_n;
    double *chain_axis;

    /* junction grains (contacts not collinear) */
    size_t n_junctions;
    size_t *junctions;
    double junction_max2; /* largest (junction displacement / d)^2 so far */

    /* integrator */
    const grn_integrator_type *itype;
    void *ws;
    grn_integrator_stats stats;
    int ready;    /* integrator initialised for the current state */
    int failed;   /* an unstable state was detected */
    double t;     /* current time */
    double t_base;
    unsigned long long k_since_base, steps;
    unsigned check_countdown, energy_countdown; /* steps / checks to the next check */
    double e_ref; /* total energy when stepping started from a changed state */

    /* the parts below each belong to one module, which alone writes them;
     * the others read them through that module's functions or as noted */
    grn__plan plan;           /* kernel.c */
    grn__sleep sleep;         /* sleep.c and hubs.c */
    grn__loads loads;         /* loads.c */
    grn__ledger ledger;       /* the accounts: sim.c; per contact: kernel.c */
    grn__observers observers; /* observe.c */
    int stop_requested;       /* an observer asked to end the stepping call */
    char err[GRN_ERRMSG_SIZE];
};

/* Potential energy of every contact (U must hold n_contacts). */
void grn__sim_contact_energies(const grn_sim *sim, double *U);

/* Velocity of grain g as a plane vector. */
void grn__sim_grain_velocity(const grn_sim *sim, size_t g, double v[2]);

/* Displacement of grain g as a plane vector. */
void grn__sim_grain_displacement(const grn_sim *sim, size_t g, double u[2]);

/* Kinetic plus contact energy of the whole network, computed from the awake
 * part and the sleeping dofs' kinetic energy. GRN_OK or GRN_ENOMEM. */
int grn__sim_total_energy(grn_sim *sim, double *total);

/* Rest separation (sx, sy) and its length L of contact k of a planar run. */
static inline void grn__planar_rest(const grn_sim *s, const grn__run *r, size_t k, double *sx,
                                    double *sy, double *L)
{
    if (r->uniform) {
        *sx = r->sx, *sy = r->sy, *L = r->L;
        return;
    }
    const size_t c = r->c0 + k;
    *L = s->rest_len[c];
    *sx = *L * s->normal[2 * c];
    *sy = *L * s->normal[2 * c + 1];
}

/* Stepping for modules of the core (events.c): set up for the current
 * state (GRN_OK or a status with the message set), one step of h, and the
 * end of a stepping call (sleeping grains brought up to date, checks). */
int grn__sim_begin(grn_sim *sim);
int grn__sim_step_once(grn_sim *sim, double h);
int grn__sim_end(grn_sim *sim, int rc);

/* Accelerations at the current state into a (n_dof): 0 for the dofs of
 * sleeping and kinematic grains. Leaves the force kernel's own record of
 * its last evaluation as it was. GRN_OK or a driver's failure. */
int grn__sim_accel_now(grn_sim *sim, double *a);

/* Mark the simulation unstable, with a message naming the step and the first
 * grain whose state is not finite (if any). Returns GRN_EUNSTABLE. */
int grn__sim_fail_unstable(grn_sim *sim, const char *why);

#endif
