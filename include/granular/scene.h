/**
 * @file scene.h
 * @brief The measurement protocol: how much of a solitary wave crosses a Y.
 *
 * One call runs a scene of a Y (yjunction.h) and returns the energy
 * partition with its error estimates (docs/yjunction.md):
 *
 * 1. Strike the scene's incident chains (grn_yjunction_strike()) and step
 *    until grain timing_grain (30) of the first incident chain passes its
 *    first velocity maximum: that is t0.
 * 2. At t0, the incident energy E^I is the energy (kinetic plus half of each
 *    contact, probe.h) of grains 1..lead_grains (40) of every incident
 *    chain: the leading solitary wave(s) without the striker's residual
 *    tail. The tail is E_rest = E_total(t0) - E^I.
 * 3. Step on for settle_tau time units tau = (m / (k sqrt(v_imp)))^(2/5)
 *    (for a power law F = k z^p, tau = (m v^(1-p) / k)^(1/(p+1))), so the
 *    protocol is the same in dimensionless time for any k and v_imp.
 * 4. At t_end: E^T = energy of the output chains (grains 1..N), E^R = energy
 *    of the incident chains minus E_rest, E^J = energy of grain 0, and
 *    gamma_X = E^X / E^I. By construction gamma_T + gamma_R + gamma_J - 1
 *    is the energy drift between t0 and t_end over E^I.
 *
 * The default settle time, 75 tau, is chosen for the paper's scene
 * (N = 50, grains 30 and 40): the partition has settled by then in every
 * scene that settles at all (the last junction collisions end by about
 * 72 tau), and it ends before the earliest event that would spoil the
 * bookkeeping: a transmitted wave reaching the far end of a 50-grain output
 * chain (89 tau at the earliest, "+" at small alpha) and a reflected wave
 * running back past grain 40 into the tail (82 tau at the earliest, "+"
 * at 85 degrees). The result reports both events (far_end_fraction,
 * tail_exchange) and how much gamma_T still moves (gamma_t_drift), so a
 * run whose numbers are not settled or not clean says so.
 *
 * Model: axial, planar, or auto (the default). Auto runs the axial model
 * and keeps it when its linearisation error stays below auto_threshold;
 * otherwise (the axial run stops as soon as its error passes the
 * threshold) it runs the planar model and reports that (docs/yjunction.md
 * for the rule and the evidence). The linearisation error is the largest,
 * over the run and over the contacts between grains that move along
 * different axes, of the overlap the axial model gets wrong,
 * dz = |x_j - x_i| - L - n.(u_j - u_i) ~ |du_perp|^2 / (2 L),
 * relative to the incident wave's largest contact overlap at t0.
 */
#ifndef GRANULAR_SCENE_H
#define GRANULAR_SCENE_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/integrator.h"
#include "granular/network.h"
#include "granular/sim.h"
#include "granular/yjunction.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Geometric model of a measurement. */
typedef enum grn_scene_model {
    GRN_SCENE_MODEL_AUTO = 0,   /**< axial while it is accurate, else planar */
    GRN_SCENE_MODEL_AXIAL = 1,  /**< GRN_MODEL_AXIAL */
    GRN_SCENE_MODEL_PLANAR = 2  /**< GRN_MODEL_PLANAR */
} grn_scene_model;

/** Default settle time after t0, in tau (see the file comment). */
#define GRN_SCENE_SETTLE_TAU 75.0
/** Default window over which gamma_t_drift is measured, in tau. */
#define GRN_SCENE_DRIFT_TAU 10.0
/**
 * Default auto-model threshold on the linearisation error. Over the paper's
 * sweep at v_imp = 0.01, 1 and 10 m/s the axial gamma_T differed from the
 * planar one by at most 0.72 times the axial linearisation error, so an
 * axial result that auto keeps is within about 1e-3 of the planar one.
 */
#define GRN_SCENE_AUTO_THRESHOLD 1e-3

/** Options of a measurement. Start from GRN_SCENE_OPTIONS_INIT. */
typedef struct grn_scene_options {
    size_t struct_size;          /**< sizeof(grn_scene_options) */
    grn_yjunction_scene scene;   /**< default GRN_YJUNCTION_PLUS */
    double vimp;                 /**< impact speed, m/s, finite, > 0; default 1 */
    grn_scene_model model;       /**< default GRN_SCENE_MODEL_AUTO */
    /** Integrator type; NULL: velocity Verlet. */
    const grn_integrator_type *integrator;
    double dt;                   /**< time step, s, finite, > 0; default 1e-9 */
    /** Grain of the first incident chain whose first velocity maximum is t0; default 30. */
    size_t timing_grain;
    /** E^I counts incident grains 1..lead_grains; timing_grain < lead_grains < N; default 40. */
    size_t lead_grains;
    double settle_tau;           /**< t_end - t0, in tau, finite, > drift_tau; default 75 */
    double drift_tau;            /**< window of gamma_t_drift, in tau, finite, > 0; default 10 */
    /** Auto: largest linearisation error the axial model may have, finite, > 0; default 1e-3. */
    double auto_threshold;
    /** 1 (default): sleeping grains (grn_sim_options::sleep); 0: step every grain. */
    int sleep;
} grn_scene_options;

/** The paper's protocol: "+", v_imp = 1 m/s, auto model, velocity Verlet, dt = 1e-9 s. */
#define GRN_SCENE_OPTIONS_INIT                                                 \
    {sizeof(grn_scene_options), GRN_YJUNCTION_PLUS, 1.0, GRN_SCENE_MODEL_AUTO, \
     NULL, 1e-9, 30, 40, GRN_SCENE_SETTLE_TAU, GRN_SCENE_DRIFT_TAU,            \
     GRN_SCENE_AUTO_THRESHOLD, 1}

/** Result of a measurement. Set struct_size (GRN_SCENE_RESULT_INIT) before the call. */
typedef struct grn_scene_result {
    size_t struct_size;          /**< sizeof(grn_scene_result) */
    grn_yjunction_scene scene;   /**< the scene run */
    grn_model model;             /**< the model the numbers come from */
    double gamma_t;              /**< E^T / E^I */
    double gamma_r;              /**< E^R / E^I */
    double gamma_j;              /**< E^J / E^I */
    /**
     * Reflection measured directly: energy of incident grains 1..lead_grains
     * at t_end over E^I. gamma_r - gamma_r_direct is tail_exchange plus the
     * energy outside the incident chains at t0 (the wave's precursor, far
     * below round-off for the paper's scene).
     */
    double gamma_r_direct;
    double e_incident;           /**< E^I, J */
    double e_striker;            /**< kinetic energy given to the strikers, J */
    double leading_fraction;     /**< E^I / e_striker */
    double e_chain[GRN_YJUNCTION_CHAINS]; /**< energy of MC, TBC, BBC at t_end, J */
    double e_junction;           /**< energy of grain 0 at t_end, J */
    /** Largest relative energy error |E - E0| / E0 seen (at t0 and t_end). */
    double energy_error;
    /** Largest junction-grain displacement / d (grn_sim_junction_displacement()). */
    double junction_disp_over_d;
    /** Axial linearisation error (file comment), sampled about 20 times per tau. */
    double linearisation_error;
    double z_wave;               /**< largest overlap of the incident wave at t0, m */
    /** gamma_T(t_end) - gamma_T(t_end - drift_tau): how far from settled. */
    double gamma_t_drift;
    /**
     * Energy gained by the incident chains' tails (grains beyond lead_grains)
     * since t0, over E^I: > 0 when reflected energy reached the tail, < 0
     * when tail energy moved toward the junction (it bounds the tail's leak
     * into gamma_T).
     */
    double tail_exchange;
    /** Energy of the far-end grains (grain N) of the output chains at t_end, over E^I. */
    double far_end_fraction;
    double tau;                  /**< time unit, s */
    double t0;                   /**< time of the maximum at timing_grain, s */
    double t_end;                /**< time of the final energies, s */
    unsigned long long steps;    /**< integrator steps, all runs */
    double cpu_s;                /**< processor time of the measuring thread, all runs */
    /** Runs made: 1, or 2 when auto ran the axial model and then the planar one. */
    unsigned runs;
    /**
     * Auto only: the axial run's linearisation error that decided (else 0).
     * The axial run stops once its error passes auto_threshold, so for a
     * planar result this is the error at that moment, not over the run.
     */
    double auto_axial_error;
    /**
     * Kinetic energy, over E^I, of the chain grains next to the junction
     * whose contact with it is open at t_end but closing: energy still on
     * its way into the junction, which gamma_R counts as reflected. Above
     * ~1e-3 the partition has not settled even if gamma_t_drift is small.
     */
    double approaching_fraction;
} grn_scene_result;

/** Initialiser of a result to be filled. */
#define GRN_SCENE_RESULT_INIT                                                  \
    {sizeof(grn_scene_result), GRN_YJUNCTION_PLUS, GRN_MODEL_AXIAL, 0.0, 0.0,  \
     0.0, 0.0, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0}, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,   \
     0.0, 0.0, 0.0, 0.0, 0.0, 0, 0.0, 0, 0.0, 0.0}

/** Name of a model: "auto", "axial", "planar", or NULL for an unknown value. */
GRN_API const char *grn_scene_model_name(grn_scene_model model);

/**
 * Model by name ("auto", "axial", "planar").
 * @return GRN_OK, GRN_EINVAL (NULL) or GRN_ENOTFOUND
 */
GRN_API int grn_scene_model_find(const char *name, grn_scene_model *model);

/**
 * Time unit of a Y's chains for an impact speed: tau = (m / (k sqrt(v)))^(2/5)
 * for Hertz (m the MC grain mass), (m v^(1-p) / k)^(1/(p+1)) for a power
 * law, (m / k)^(1/2) for a linear spring.
 * @return GRN_OK, GRN_EINVAL (NULL, bad vimp, bad layout) or
 *         GRN_EUNSUPPORTED (a law of the user's own type)
 */
GRN_API int grn_scene_tau(const grn_yjunction_layout *layout, double vimp, double *tau);

/**
 * Run the protocol on a network that holds a Y (file comment). Creates the
 * simulation(s) it needs and frees them. Validation: NULL (GRN_EINVAL),
 * struct sizes (GRN_EVERSION), an unknown scene or model, sleep not 0 or 1,
 * vimp, dt, settle_tau, drift_tau or auto_threshold not finite and > 0
 * (GRN_EINVAL),
 * timing_grain and lead_grains not 1 <= timing_grain < lead_grains < N of
 * every incident chain (GRN_EDOMAIN); a window of 2^63 steps of dt or more,
 * or an incident wave with no overlap at t0 (GRN_EDOMAIN, when the run gets
 * there); a layout whose chains are not the network's (GRN_ERANGE).
 * @param message if not NULL, receives a description of a failure
 *                (message_size bytes, NUL-terminated; "" on success)
 * @return GRN_OK, a validation error, GRN_EUNSTABLE, GRN_ENOEVENT (no
 *         maximum at timing_grain), GRN_EUNSUPPORTED (tau of a user law) or
 *         GRN_ENOMEM; on error *out is untouched
 */
GRN_API int grn_scene_measure(const grn_network *net, const grn_yjunction_layout *layout,
                              const grn_scene_options *opts, grn_scene_result *out,
                              char *message, size_t message_size);

/**
 * Run the protocol on a simulation of a network holding the Y, in the
 * simulation's own model (opts->model must be auto or that model), with the
 * simulation's own integrator and time step (opts->integrator and opts->dt
 * are not used). The simulation is reset first (grn_sim_reset()); trace
 * probes attached to it record the whole run, which is how a caller gets
 * time series of a measured run. The failure message is in
 * grn_sim_last_error().
 * @return as grn_scene_measure(), GRN_EINVAL also for a model mismatch
 */
GRN_API int grn_scene_measure_sim(grn_sim *sim, const grn_yjunction_layout *layout,
                                  const grn_scene_options *opts, grn_scene_result *out);

#ifdef __cplusplus
}
#endif

#endif
