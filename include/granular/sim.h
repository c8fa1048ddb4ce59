/**
 * @file sim.h
 * @brief A simulation: a network, a geometric model, an integrator and time.
 *
 * Two geometric models of the same network (docs/theory.md):
 * - GRN_MODEL_AXIAL: a grain with an axis moves only along it (one degree of
 *   freedom), a grain without one moves in the plane; overlaps are linear in
 *   the displacements: z = z0 - n.(u_j - u_i), n the contact's unit normal
 *   at rest. Exact for collinear contacts, linearised at junctions.
 * - GRN_MODEL_PLANAR: every grain moves in the plane; overlaps from exact
 *   centre distances z = r_i + r_j - |x_j + u_j - x_i - u_i|.
 *
 * State is held as displacements u from the network's reference positions
 * and velocities. Grains start at rest with zero displacement at t = 0.
 *
 * Robustness: every check_interval steps and at the end of every stepping
 * call the state is checked for non-finite values, and at every 16th of
 * these checks (every 16 check_interval steps) and at the end of every
 * stepping call for a relative energy error above max_energy_error; either
 * stops the simulation with GRN_EUNSTABLE and a message naming the step and
 * the grain. Getters never return non-finite
 * numbers: they report GRN_EUNSTABLE instead. After that error the
 * simulation only steps again after grn_sim_reset().
 */
#ifndef GRANULAR_SIM_H
#define GRANULAR_SIM_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/integrator.h"
#include "granular/network.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Geometric model (see the file comment). */
typedef enum grn_model {
    GRN_MODEL_AXIAL = 0,
    GRN_MODEL_PLANAR = 1
} grn_model;

/** Simulation options. Start from GRN_SIM_OPTIONS_INIT. */
typedef struct grn_sim_options {
    size_t struct_size;                    /**< sizeof(grn_sim_options) */
    grn_model model;                       /**< default GRN_MODEL_AXIAL */
    const grn_integrator_type *integrator; /**< NULL: velocity Verlet */
    double dt;                             /**< step, s, > 0; default 1e-9 */
    /**
     * Relative energy error treated as a blow-up, > 0 (inf: never); default
     * 1. Checked every 16 check_interval steps and at the end of every
     * stepping call, as grn_probe_energy_error() measures it: the ledger's
     * balance |E + D - W - E0| over max(E0, D, |W|).
     */
    double max_energy_error;
    /** Steps between full-state checks, >= 1; default 64. */
    unsigned check_interval;
    /**
     * 1 (default): chain grains at rest or in free flight whose contacts are
     * open cost nothing per step and wake before a neighbour touches them,
     * in either model; each junction (grains outside chains) sleeps with
     * its chain neighbours while their contacts are open and parting (at
     * rest or in free flight), and wakes when a wave comes near it.
     * Overlaps and speeds at the level of the rounding of the displacements
     * (what a wave leaves behind it) count as open and at rest.
     * Results agree with dense stepping to round-off.
     * Needs an integrator with GRN_INTEGRATOR_SPARSE (all but gear5);
     * otherwise every grain is stepped.
     * 0: every grain is stepped.
     */
    int sleep;
    /**
     * Error tolerances of an adaptive integrator (grn_integrator_set_tolerance()),
     * in the units of the state (m, m/s); finite, >= 0. Both 0 (the
     * default): the integrator's defaults. Ignored by fixed-step methods.
     */
    double rtol, atol;
} grn_sim_options;

/** Default options: axial model, velocity Verlet, dt = 1e-9 s (the paper's). */
#define GRN_SIM_OPTIONS_INIT                                                   \
    {sizeof(grn_sim_options), GRN_MODEL_AXIAL, NULL, 1e-9, 1.0, 64u, 1, 0.0, 0.0}

/** Opaque simulation handle. */
typedef struct grn_sim grn_sim;

/**
 * Create a simulation of a network (copied: the network may be destroyed
 * afterwards). opts may be NULL for the defaults.
 * @return GRN_OK, GRN_EINVAL (bad option, empty network, repeated contact
 *         pair, contact between two grains at the same place), GRN_EVERSION
 *         (struct_size or vtable version) or GRN_ENOMEM
 */
GRN_API int grn_sim_create(grn_sim **out, const grn_network *net,
                           const grn_sim_options *opts);

/** Destroy a simulation and every probe attached to it; NULL is a no-op. */
GRN_API void grn_sim_destroy(grn_sim *sim);

/** Last error message of this simulation ("" if none). */
GRN_API const char *grn_sim_last_error(const grn_sim *sim);

/**
 * Record a message as the simulation's last error and return `status`, as
 * grn_network_set_error() does for a network: for measurements and launches
 * written on top of the library.
 */
GRN_API int grn_sim_set_error(grn_sim *sim, int status, const char *fmt, ...)
    GRN_PRINTF_LIKE(3, 4);

/** The model in use. */
GRN_API int grn_sim_model(const grn_sim *sim, grn_model *model);
/** Number of grains. */
GRN_API int grn_sim_grain_count(const grn_sim *sim, size_t *count);
/** Number of degrees of freedom of the integrated state. */
GRN_API int grn_sim_dof_count(const grn_sim *sim, size_t *count);
/** Current time, s. */
GRN_API int grn_sim_time(const grn_sim *sim, double *t);
/** Time step, s. */
GRN_API int grn_sim_dt(const grn_sim *sim, double *dt);
/** Change the time step (finite, > 0). A longer step wakes every sleeping grain. */
GRN_API int grn_sim_set_dt(grn_sim *sim, double dt);
/** The integrator type in use. */
GRN_API int grn_sim_integrator(const grn_sim *sim, const grn_integrator_type **type);
/** Integrator counters (steps, force evaluations). */
GRN_API int grn_sim_stats(const grn_sim *sim, grn_integrator_stats *stats);

/**
 * Whether grain g is a junction grain: its contacts are not all collinear.
 * Only contacts between grains that move along different axes are
 * linearised by the axial model; junction grains are where that happens.
 */
GRN_API int grn_sim_is_junction(const grn_sim *sim, size_t g, int *is_junction);

/**
 * Grain g as the simulation holds it: its mass (kg), radius (m) and
 * reference position (m), the values grn_network_grain() reports (a wall:
 * mass INFINITY, radius 0, a point of its plane). Any output may be NULL.
 * @return GRN_OK, GRN_EINVAL (sim NULL) or GRN_ERANGE (no such grain)
 */
GRN_API int grn_sim_grain(const grn_sim *sim, size_t g, double *mass, double *radius,
                          double ref[2]);

/** Number of chains the simulation's network declared (grn_chain_add()). */
GRN_API int grn_sim_chain_count(const grn_sim *sim, size_t *count);

/**
 * Chain `chain` of the simulation: its grains 1 .. n (chain.h) are the
 * simulation's grains first .. first + n - 1 (the striker is the last),
 * laid along the unit vector axis (from grain 1 toward grain n). Any
 * output may be NULL.
 * @return GRN_OK, GRN_EINVAL (sim NULL) or GRN_ERANGE (no such chain)
 */
GRN_API int grn_sim_chain(const grn_sim *sim, size_t chain, size_t *first, size_t *n,
                          double axis[2]);

/** Number of contacts the simulation copied (the network's, in its order). */
GRN_API int grn_sim_contact_count(const grn_sim *sim, size_t *count);

/**
 * Contact c of the simulation: its grains i and j and its law, as
 * grn_network_contact() reports them for the network it was created from
 * (same index). Any output may be NULL.
 * @return GRN_OK, GRN_EINVAL (sim NULL) or GRN_ERANGE (no such contact)
 */
GRN_API int grn_sim_contact(const grn_sim *sim, size_t c, size_t *i, size_t *j,
                            grn_force_law *law);

/** Back to rest: zero displacements and velocities, t = 0, errors cleared. */
GRN_API int grn_sim_reset(grn_sim *sim);

/**
 * Set grain g's velocity (m/s). In the axial model a grain with an axis
 * accepts only velocities along it (relative tolerance 1e-12).
 * @return GRN_OK, GRN_EINVAL (NULL, non-finite, off-axis, overflowing), GRN_ERANGE or
 *         GRN_ESTATE (the simulation is unstable: grn_sim_reset() first)
 */
GRN_API int grn_sim_set_velocity(grn_sim *sim, size_t g, const double v[2]);

/** Set grain g's displacement from its reference position (m); as above,
 * same return codes. */
GRN_API int grn_sim_set_displacement(grn_sim *sim, size_t g, const double u[2]);

/** Grain g's velocity. @return GRN_OK, GRN_EINVAL, GRN_ERANGE or GRN_EUNSTABLE */
GRN_API int grn_sim_velocity(const grn_sim *sim, size_t g, double v[2]);

/** Grain g's displacement from its reference position. */
GRN_API int grn_sim_displacement(const grn_sim *sim, size_t g, double u[2]);

/**
 * Striker: grain n of the chain gets speed vimp toward the chain's start
 * (velocity -vimp * axis). vimp finite and > 0.
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE (no such chain) or GRN_ESTATE
 */
GRN_API int grn_sim_strike_chain(grn_sim *sim, size_t chain, double vimp);

/**
 * Take n steps of dt. An adaptive integrator takes n steps of the sizes its
 * error control chooses (growing without bound where its error is zero,
 * such as a chain at rest, asleep or not): prefer grn_sim_advance_to() with
 * it.
 * @return GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM (a probe could not grow) or
 *         GRN_EINVAL
 */
GRN_API int grn_sim_step(grn_sim *sim, unsigned long long n);

/**
 * Advance to time t_end (>= current time): steps of dt, the last one
 * shortened so that the time is t_end.
 * @return GRN_OK, GRN_EINVAL (NULL, t_end not finite or before the current
 *         time), GRN_EUNSTABLE or GRN_ENOMEM (a probe could not grow)
 */
GRN_API int grn_sim_advance_to(grn_sim *sim, double t_end);

/**
 * Step until grain g's speed passes its first maximum, and report when and
 * how large it was: the peak is located by a parabola through the last
 * three samples, so its time and value are not limited to the step grid.
 * The simulation stops one step after the peak. A maximum counts only when
 * the speed exceeds 1e-6 of the largest grain speed at the call (so round-
 * off ripples ahead of a wave are ignored).
 * @param t_limit  give up at this time (> current time)
 * @param t_peak   receives the time of the maximum (may be NULL)
 * @param v_peak   receives the maximal speed (may be NULL)
 * @return GRN_OK, GRN_ENOEVENT (t_limit reached), GRN_EUNSTABLE,
 *         GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_sim_advance_to_peak(grn_sim *sim, size_t g, double t_limit,
                                    double *t_peak, double *v_peak);

/** What an observer's step callback returns to end the stepping call after
 * this step (a positive value: not an error; the call returns GRN_OK). */
#define GRN_OBSERVER_STOP 1

/**
 * An observer of a simulation: `step` runs after every `stride` steps of
 * any stepping call, with every grain's state up to date (sleeping grains
 * included), and may read the simulation through any const call of this
 * header and probe.h. It returns GRN_OK to go on, GRN_OBSERVER_STOP to end
 * the stepping call after this step, or an error status, which ends the
 * call with that status (GRN_EUNSTABLE marks the simulation unstable).
 * `restart` (may be NULL) runs when the state is set from outside (reset,
 * the setters, a new step size): the observer starts afresh from that
 * state. `destroy` (may be NULL) runs when the simulation is destroyed with
 * the observer still attached, so an observer may own its context.
 */
typedef struct grn_observer {
    size_t struct_size; /**< sizeof(grn_observer) */
    int (*step)(void *ctx, const grn_sim *sim);
    void (*restart)(void *ctx, const grn_sim *sim);
    void (*destroy)(void *ctx);
    void *ctx;
    size_t stride; /**< steps between calls, >= 1 */
} grn_observer;

/** An observer that does nothing yet: fill `step` (and `ctx`). */
#define GRN_OBSERVER_INIT {sizeof(grn_observer), NULL, NULL, NULL, NULL, 1}

/**
 * Attach an observer (copied). Several may be attached; they run in the
 * order they were attached.
 * @param id receives the observer's id for grn_sim_remove_observer() (may
 *           be NULL); ids are never reused
 * @return GRN_OK, GRN_EINVAL (NULL, no step callback, stride 0),
 *         GRN_EVERSION (struct_size) or GRN_ENOMEM
 */
GRN_API int grn_sim_add_observer(grn_sim *sim, const grn_observer *observer, size_t *id);

/**
 * Detach observer `id` (its destroy is not called: the caller owns its
 * context again). The last error message stays as it was, so that the
 * clean-up after a failed stepping call keeps that call's message.
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE (no such observer attached)
 */
GRN_API int grn_sim_remove_observer(grn_sim *sim, size_t id);

/**
 * Contact c's overlap z (m) in the current state, as the force law sees it
 * (positive: closed, the grains press on each other; negative: a gap). In
 * the planar model z = r_i + r_j - |x_j - x_i| (a wall: the sphere's
 * distance to the plane); in the axial model the linearised overlap along
 * the rest normal (docs/physics.md).
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE or GRN_EUNSTABLE (not finite)
 */
GRN_API int grn_sim_contact_overlap(const grn_sim *sim, size_t c, double *z);

/**
 * A borrowed, read-only view of the integrated state: n_dof displacements
 * q (m) and velocities v (m/s); grain g owns dofs dof0[g] .. dof0[g] +
 * ndof[g] - 1 (ndof 1: along the unit axis axis[2g], axis[2g + 1]; 2: the
 * plane's x and y). Valid until the next call that changes the simulation;
 * up to date between stepping calls and inside observers (every grain,
 * sleeping ones too).
 */
typedef struct grn_state_view {
    size_t n_dof, n_grains;
    const double *q, *v;
    const size_t *dof0;
    const unsigned char *ndof;
    const double *axis;
} grn_state_view;

/** Fill a view of the simulation's state. @return GRN_OK or GRN_EINVAL */
GRN_API int grn_sim_state_view(const grn_sim *sim, grn_state_view *view);

/** What an event watches (grn_event). */
typedef enum grn_event_kind {
    /** grain `index`'s speed passes a maximum above `level` m/s: d|v|/dt
     *  goes from positive to negative */
    GRN_EVENT_SPEED_MAX = 0,
    /** contact `index` closes: its overlap (grn_sim_contact_overlap()) rises
     *  through 0 */
    GRN_EVENT_CONTACT_CLOSES = 1,
    /** contact `index` opens: its overlap falls through 0 */
    GRN_EVENT_CONTACT_OPENS = 2,
    /** region `index`'s energy (grn_probe_region_energy()) crosses `level`
     *  J, in `direction` */
    GRN_EVENT_REGION_ENERGY = 3,
    /** the user's g(ctx, sim) crosses 0 in `direction` */
    GRN_EVENT_USER = 4
} grn_event_kind;

/**
 * An event function: a smooth function of the state, read through the
 * simulation's const calls (getters, state view, probes' energies). During
 * the search the simulation shows the state interpolated at a trial time
 * (grn_sim_time() reports that time).
 */
typedef double (*grn_event_fn)(void *ctx, const grn_sim *sim);

/** An event to look for (grn_sim_advance_to_event()). */
typedef struct grn_event {
    size_t struct_size;  /**< sizeof(grn_event) */
    grn_event_kind kind;
    size_t index;        /**< grain, contact or region, by kind */
    double level;        /**< REGION_ENERGY: J; SPEED_MAX: least speed, m/s */
    int direction;       /**< REGION_ENERGY, USER: +1 rising, -1 falling, 0 either */
    grn_event_fn g;      /**< USER: the function */
    void *ctx;           /**< USER: its context */
} grn_event;

/** An event of no kind yet: set kind and what it needs. */
#define GRN_EVENT_INIT {sizeof(grn_event), GRN_EVENT_USER, 0, 0.0, 0, NULL, NULL}

/** Where an event was found. */
typedef struct grn_event_hit {
    size_t event;   /**< its index in the list searched */
    double t;       /**< the located time, s */
    double value;   /**< SPEED_MAX: the peak speed (m/s); REGION_ENERGY: the
                         region's energy (J); CONTACT_*: the overlap (m); USER:
                         g; each at t (about 0 or `level` but for the speed) */
    double t_step[2]; /**< the step it lies in (t_step[1]: the time now) */
} grn_event_hit;

/**
 * Step until the first of n events happens, and locate it between steps
 * (as ARKODE's root finding does): between two steps the displacements
 * are the quintic Hermite interpolant of q, v and a at both ends (error
 * O(h^6)) and the velocities the cubic Hermite of v and a (O(h^4)), both
 * exact for free flight and below the error of the methods' own steps;
 * the event's function on that state is solved for its root by the
 * Illinois method to 1e-13 of the step. The simulation stands at the end of the
 * step in which the event lies (hit->t_step[1]); steps are of dt, the last
 * shortened to land on t_limit. A search costs one force evaluation per
 * step more and a copy of the state per step.
 * @return GRN_OK, GRN_ENOEVENT (t_limit reached: the simulation is at
 *         t_limit), GRN_EINVAL (NULL, no events, a bad event, t_limit not
 *         after now), GRN_EVERSION (struct_size), GRN_ERANGE (index),
 *         GRN_EUNSTABLE, GRN_ENOMEM
 */
GRN_API int grn_sim_advance_to_event(grn_sim *sim, size_t n, const grn_event *events,
                                     double t_limit, grn_event_hit *hit);

/**
 * Number of degrees of freedom the last step stepped: all of them unless
 * grains sleep (grn_sim_options::sleep), else those awake then; all of
 * them before the first step after a reset. A grain whose state is set
 * through the API wakes at the next step, and counts from then on.
 * @return GRN_OK or GRN_EINVAL
 */
GRN_API int grn_sim_awake_count(const grn_sim *sim, size_t *awake_dofs);

/**
 * Validity of the axial model: the largest displacement, relative to its
 * diameter, that any junction grain has reached since the last change of
 * the initial state (0 when there is no junction grain). Reported in both
 * models; the axial model's linearisation error grows as its square.
 */
GRN_API int grn_sim_junction_displacement(const grn_sim *sim, double *max_over_d);

/**
 * A constant external force on grain g (a static load), N, as a plane
 * vector; (0, 0) removes it. In the axial model a grain that moves along
 * an axis feels the force's component along it (the rest is taken by the
 * constraint). A loaded grain never sleeps. Its work enters the ledger
 * exactly (F . displacement). A change from outside: the ledger starts
 * again from the current state.
 * @return GRN_OK, GRN_EINVAL (NULL, non-finite, a fixed grain or wall),
 *         GRN_ERANGE, GRN_ENOMEM or GRN_ESTATE (unstable simulation)
 */
GRN_API int grn_sim_set_force(grn_sim *sim, size_t g, const double force[2]);

/**
 * A uniform body force: every free grain feels m * accel (gravity:
 * (0, -9.81) m/s^2); (0, 0) removes it. Every grain it acts on is loaded
 * (never sleeps). As grn_sim_set_force() otherwise.
 * @return GRN_OK, GRN_EINVAL, GRN_ENOMEM or GRN_ESTATE
 */
GRN_API int grn_sim_set_body_force(grn_sim *sim, const double accel[2]);

/** Kinds of prescribed motion (grn_drive). */
typedef enum grn_drive_kind {
    /** u(t) = amplitude sin(omega t + phase) */
    GRN_DRIVE_HARMONIC = 1,
    /** u(t) = amplitude sin(pi (t - start) / duration) for start <= t <= start +
     * duration, 0 otherwise: one pulse out and back */
    GRN_DRIVE_HALF_SINE = 2,
    /** u(t), u'(t), u''(t) from the user's function */
    GRN_DRIVE_CALLBACK = 3
} grn_drive_kind;

/**
 * A user's motion: fill *u (m), *v (m/s) and *a (m/s^2) at time t (a lets
 * every integrator keep its order between steps; the body's state is set
 * from u and v after each step). Return GRN_OK, or an error code that stops
 * the step (the simulation is then unstable).
 */
typedef int (*grn_motion_fn)(void *ctx, double t, double *u, double *v, double *a);

/** A prescribed motion of a fixed grain or a wall (grn_sim_drive()). */
typedef struct grn_drive {
    size_t struct_size;  /**< sizeof(grn_drive), set by GRN_DRIVE_INIT */
    grn_drive_kind kind; /**< the motion */
    double amplitude;    /**< m, finite (harmonic, half-sine) */
    double omega;        /**< rad/s, finite and >= 0 (harmonic) */
    double phase;        /**< rad, finite (harmonic) */
    double duration;     /**< s, finite and > 0 (half-sine) */
    double start;        /**< s, finite (half-sine) */
    grn_motion_fn motion; /**< (callback) never NULL */
    void *ctx;           /**< passed to motion */
    /** unit direction of the motion (normalised); (0, 0): the body's axis,
     * a wall's normal. A body that moves along an axis (axial model) can
     * only follow its axis. */
    double direction[2];
} grn_drive;

/** Defaults: a harmonic drive of zero amplitude along the body's axis. */
#define GRN_DRIVE_INIT                                                         \
    {sizeof(grn_drive), GRN_DRIVE_HARMONIC, 0.0, 0.0, 0.0, 1.0, 0.0, NULL, NULL, {0.0, 0.0}}

/**
 * Move a fixed grain or a wall with a prescribed motion (a piezo actuator, a
 * pulse): its displacement is u(t) times the direction, from the current
 * time on, exactly after every step (and its acceleration u'' enters the
 * integrator's stages). NULL stops the drive: the body stays fixed where it
 * is. A driven body never sleeps; the work it does on the grains enters
 * the ledger (trapezoidal rule on its power, as the dissipation). A change
 * from outside: the ledger starts again.
 * @return GRN_OK, GRN_EINVAL (not a fixed grain or wall, a bad drive),
 *         GRN_ERANGE, GRN_EVERSION (struct_size), GRN_ENOMEM or GRN_ESTATE
 */
GRN_API int grn_sim_drive(grn_sim *sim, size_t body, const grn_drive *drive);

/**
 * Total contact force on grain g now, N, as a plane vector: what a force
 * sensor in a wall or a fixed grain reads (any grain may be asked). Each
 * contact pushes its grains apart along its normal (the current one in
 * the planar model, the rest one in the axial model and for walls).
 * Brings sleeping grains up to date. O(contacts of fixed grains and
 * walls) for those, O(all contacts) for a free grain.
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE or GRN_EUNSTABLE
 */
GRN_API int grn_sim_body_force(grn_sim *sim, size_t g, double force[2]);

/**
 * Energy ledger of the whole simulation, J. Counted from the reference
 * state: the state when stepping last started after a change from outside
 * (creation, grn_sim_reset(), a setter, a strike).
 */
typedef struct grn_ledger {
    double initial;    /**< E_0: kinetic + elastic energy of the reference state */
    double kinetic;    /**< sum of m v^2 / 2 now */
    double elastic;    /**< sum of the contact potentials U(z) now */
    double dissipated; /**< D: energy the damped contacts dissipated since E_0 */
    double work;       /**< W: work done on the grains since E_0 by loads and drivers */
    /** (E_0 + W - D - E) / max(E_0, D, |W|), E = kinetic + elastic: the
     * integrator's energy error, with dissipation and outside work included
     * (absolute when E_0, D and W are all 0). */
    double closure;
} grn_ledger;

/**
 * The energy ledger now. D is the integral of the contacts' dissipated
 * power P = sum (F - F_el) zdot by the trapezoidal rule over the steps
 * taken (second order in the step; the error is part of the closure).
 * Before the first step the current state is the reference (D = 0).
 * Brings sleeping grains up to date.
 * @return GRN_OK, GRN_EINVAL (NULL argument), GRN_EUNSTABLE (an entry is not
 *         finite, as for speeds whose squares overflow; *out untouched) or
 *         GRN_ENOMEM
 */
GRN_API int grn_sim_ledger(grn_sim *sim, grn_ledger *out);

#ifdef __cplusplus
}
#endif

#endif
