/**
 * @file transmission.h
 * @brief A converged transmission measurement over any network.
 *
 * The user names the incident chains (network chain indices, chain.h),
 * their launch, the output ports (network region indices) and optionally a
 * junction region. One call (docs/transmission.md):
 *
 * 1. Launches the incident waves: a striker at the far end (grain n) of
 *    each incident chain (grn_sim_strike_chain()), or the user's launch
 *    function, and steps until grain timing_grain of the first incident
 *    chain passes its first velocity maximum: that is t0.
 * 2. At t0 the incident energy E^I is the energy (kinetic plus half of each
 *    contact, probe.h) of grains 1..lead_grains of every incident chain:
 *    the leading wave(s) without the striker's residual tail. The rest,
 *    E_rest = E_total(t0) - E^I, stays out of every share.
 * 3. Steps on in chunks of check_tau time units tau and after each chunk
 *    takes the partition: gamma_port[k] = E(port k) / E^I,
 *    gamma_r = (E(incident chains) - E_rest) / E^I, gamma_j = E(junction)
 *    / E^I, gamma_d = (D(t) - D(t0)) / E^I (the ledger's dissipation,
 *    grn_sim_ledger()). The run ends, settled, at the first check where
 *    (a) every share moved by at most tolerance over the last window_tau,
 *    (b) the energy approaching the junction is at most tolerance,
 *    (c) the junction holds at most tolerance or is in free flight (none
 *    of its contacts closed), and (d) the energy error is at most
 *    tolerance. It ends unsettled at cap_tau after t0, or as soon as
 *    energy reaches the far end of a chain that is not incident or the
 *    striker's tail gives energy toward the junction (either spoils the
 *    bookkeeping from then on).
 *
 * Chain-length rule: the run never lengthens the network. A wave needs
 * about one tau per grain (Hertz, docs/transmission.md), so output chains
 * of n grains allow settling times up to about n tau; a run that reaches a
 * far end first says so (GRN_TRANSMISSION_FAR_END) and the caller builds
 * longer chains (examples/ydiode.c doubles them).
 *
 * With fixed_tau > 0 the run instead ends exactly at t0 + fixed_tau (the
 * paper's fixed window) and reports its verdict there.
 */
#ifndef GRANULAR_TRANSMISSION_H
#define GRANULAR_TRANSMISSION_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/network.h"
#include "granular/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most incident chains of one measurement. */
#define GRN_TRANSMISSION_MAX_INCIDENT 16
/** Most output ports of one measurement. */
#define GRN_TRANSMISSION_MAX_PORTS 16

/** Default settling tolerance, as a fraction of E^I. */
#define GRN_TRANSMISSION_TOLERANCE 1e-5
/** Default window over which the partition must be steady, in tau. */
#define GRN_TRANSMISSION_WINDOW_TAU 10.0
/** Default longest run after t0, in tau. */
#define GRN_TRANSMISSION_CAP_TAU 2000.0
/** Default interval between partition checks, in tau. */
#define GRN_TRANSMISSION_CHECK_TAU 1.0

/** How the incident waves are launched. */
typedef enum grn_transmission_launch_kind {
    /** grain n of every incident chain gets vimp toward the junction */
    GRN_TRANSMISSION_LAUNCH_STRIKER = 0,
    /** the options' launch function sets the initial state */
    GRN_TRANSMISSION_LAUNCH_CALLBACK = 1
} grn_transmission_launch_kind;

/**
 * A user's launch: set the initial state of a simulation at rest at t = 0
 * (grn_sim_set_velocity(), grn_sim_set_displacement(), ...). Return GRN_OK
 * or an error code, which the measurement returns.
 */
typedef int (*grn_transmission_launch_fn)(void *ctx, grn_sim *sim);

/** Why a run is not settled (bits of grn_transmission_result::reasons). */
typedef enum grn_transmission_reason {
    GRN_TRANSMISSION_DRIFTING = 1,     /**< a share still moved by more than tolerance */
    GRN_TRANSMISSION_APPROACHING = 2,  /**< energy still flying into the junction */
    GRN_TRANSMISSION_JUNCTION_HELD = 4, /**< the junction holds energy in a closed contact */
    GRN_TRANSMISSION_FAR_END = 8,      /**< energy reached the far end of a chain */
    GRN_TRANSMISSION_TAIL = 16,        /**< the striker's tail gave energy toward the junction */
    GRN_TRANSMISSION_ENERGY_ERROR = 32 /**< the energy error exceeds the tolerance */
} grn_transmission_reason;

/** Options of a measurement. Start from GRN_TRANSMISSION_OPTIONS_INIT. */
typedef struct grn_transmission_options {
    size_t struct_size;  /**< sizeof(grn_transmission_options) */
    size_t n_incident;   /**< incident chains, 1..GRN_TRANSMISSION_MAX_INCIDENT */
    /** network chain indices, each once; the first one times t0 */
    size_t incident[GRN_TRANSMISSION_MAX_INCIDENT];
    size_t n_ports;      /**< output ports, 1..GRN_TRANSMISSION_MAX_PORTS */
    size_t port[GRN_TRANSMISSION_MAX_PORTS]; /**< network region indices, each once */
    size_t junction_region; /**< network region index, or GRN_NONE (default) */
    grn_transmission_launch_kind launch; /**< default GRN_TRANSMISSION_LAUNCH_STRIKER */
    /** impact speed, m/s, finite, > 0 (also sets tau for a callback launch); default 1 */
    double vimp;
    grn_transmission_launch_fn launch_fn; /**< callback launch: never NULL */
    void *launch_ctx;                     /**< passed to launch_fn */
    /** grain of the first incident chain whose first velocity maximum is t0; default 30 */
    size_t timing_grain;
    /** E^I counts incident grains 1..lead_grains; timing_grain < lead_grains <= n; default 40 */
    size_t lead_grains;
    double tolerance;   /**< settling tolerance over E^I, finite, > 0; default 1e-5 */
    double window_tau;  /**< steadiness window, tau, finite, > 0; default 10 */
    double cap_tau;     /**< longest run after t0, tau, finite, > window_tau; default 2000 */
    double check_tau;   /**< check interval, tau, finite, 0 < check_tau <= window_tau; default 1 */
    /** > 0: end exactly at t0 + fixed_tau (finite, > window_tau); 0 (default): adaptive */
    double fixed_tau;
    /** time unit, s; 0 (default): from the first incident chain's first contact and grain
     * (grn_stepsize_tau()) */
    double tau;
} grn_transmission_options;

/** Defaults: one striker at 1 m/s, timing grain 30, 40 lead grains, 1e-5 over 10 tau. */
#define GRN_TRANSMISSION_OPTIONS_INIT                                          \
    {sizeof(grn_transmission_options), 0, {0}, 0, {0}, GRN_NONE,               \
     GRN_TRANSMISSION_LAUNCH_STRIKER, 1.0, NULL, NULL, 30, 40,                 \
     GRN_TRANSMISSION_TOLERANCE, GRN_TRANSMISSION_WINDOW_TAU,                  \
     GRN_TRANSMISSION_CAP_TAU, GRN_TRANSMISSION_CHECK_TAU, 0.0, 0.0}

/** Result of a measurement. Set struct_size (GRN_TRANSMISSION_RESULT_INIT) before the call. */
typedef struct grn_transmission_result {
    size_t struct_size;  /**< sizeof(grn_transmission_result) */
    size_t n_ports;      /**< as the options */
    double gamma_port[GRN_TRANSMISSION_MAX_PORTS]; /**< E(port k) / E^I at t_end */
    double gamma_t;      /**< sum of gamma_port */
    double gamma_r;      /**< (E(incident chains) - E_rest) / E^I */
    double gamma_j;      /**< E(junction) / E^I (0 without a junction region) */
    double gamma_d;      /**< energy dissipated since t0 / E^I */
    /** Largest relative energy error seen (grn_probe_energy_error()), at checks and t_end. */
    double energy_error;
    int settled;         /**< 1: settled (file comment), 0: not */
    unsigned reasons;    /**< grn_transmission_reason bits; 0 when settled */
    /** Largest change of any share over the last window, over E^I. */
    double drift;
    /** Energy on its way into the junction, over E^I: 1/2 mu w^2 of its closing contacts
     * (w the closing speed) and of closing gaps between chain grains 2..lead_grains that
     * move toward it. */
    double approaching_fraction;
    /** Energy of the last grain of the chains that are not incident, over E^I. */
    double far_end_fraction;
    /** Energy change of the incident tails (grains beyond lead_grains) since t0, over E^I. */
    double tail_exchange;
    double e_incident;   /**< E^I, J */
    double e_rest;       /**< E_rest, J */
    double tau;          /**< time unit, s */
    double t0;           /**< s */
    double t_end;        /**< s */
    double t_end_tau;    /**< (t_end - t0) / tau */
    unsigned long long steps; /**< integrator steps of the run */
    double cpu_s;        /**< processor time of the run */
} grn_transmission_result;

/** Initialiser of a result to be filled. */
#define GRN_TRANSMISSION_RESULT_INIT                                           \
    {sizeof(grn_transmission_result), 0, {0.0}, 0.0, 0.0, 0.0, 0.0, 0.0, 0,    \
     0u, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0ull, 0.0}

/**
 * Run the measurement (file comment) on a simulation of `net` (the network
 * the simulation was created from: its regions and contacts are read from
 * it). The simulation is reset first; its model, integrator and step are
 * used as they are, and trace probes attached to it record the run.
 * Failure messages are in grn_sim_last_error().
 * @return GRN_OK (also when the run is not settled: see reasons),
 *         GRN_EINVAL (NULL, an option out of range, a repeated chain or
 *         region, a network with other grains than the simulation),
 *         GRN_EVERSION (struct sizes), GRN_ERANGE (a chain or region index
 *         the network has not), GRN_EDOMAIN (timing_grain or lead_grains
 *         beyond an incident chain, more than 2^63 steps), GRN_ENOEVENT (no
 *         maximum at the timing grain), GRN_EUNSUPPORTED (tau of a user's
 *         law: set tau), GRN_EUNSTABLE, GRN_ENOMEM, or the launch
 *         function's code; on error *out is untouched
 */
GRN_API int grn_transmission_measure(grn_sim *sim, const grn_network *net,
                                     const grn_transmission_options *opts,
                                     grn_transmission_result *out);

/**
 * Name of a reason bit ("drifting", "approaching", "junction-held",
 * "far-end", "tail", "energy-error"), or NULL for anything that is not one
 * bit of grn_transmission_reason.
 */
GRN_API const char *grn_transmission_reason_name(unsigned reason);

#ifdef __cplusplus
}
#endif

#endif
