/**
 * @file quasiparticle.h
 * @brief Quasi-particle theory of a solitary wave crossing a Y junction.
 *
 * The paper's model (Eqs. 2-5, derived in full in docs/theory.md): the
 * solitary wave in each chain is a quasi-particle whose effective mass is a
 * fixed multiple of that chain's grain mass. n branch chains meet the main
 * chain (MC) at one junction grain, each at the angle alpha to the MC's
 * axis. Conserving the momentum along the MC's axis and the kinetic energy,
 * the n branch quasi-particles act on the MC's axis as one particle of mass
 *
 *     M = n mu cos^2(alpha) m,
 *
 * m the MC quasi-particle's mass and mu = (branch grain mass) / (MC grain
 * mass). The mass factor is incident mass over target mass:
 *
 *     beta+ = M / m = n mu cos^2(alpha)   (wave from the branches into the MC)
 *     beta- = 1 / beta+                   (wave from the MC into the branches)
 *
 * and the fraction of the incident energy that is transmitted is
 *
 *     gamma_T(beta) = 1                      for beta >= 1,
 *     gamma_T(beta) = 4 beta / (1 + beta)^2  for beta <  1,
 *
 * gamma_R = 1 - gamma_T. The paper's Y junction is n = 2, mu = 1:
 * beta+ = 2 cos^2(alpha).
 *
 * Angles are in radians, alpha_rad (the library's angles carry their unit
 * in their name: the Y builder's alpha_deg is in degrees;
 * grn_quasiparticle_deg_to_rad() converts). The theory accepts
 * 0 <= alpha_rad < pi/2; geometry restricts it further (two branches of
 * equal grains in a plane need alpha >= 30 degrees, or their first grains
 * overlap), which is checked by the Y builder, not here.
 *
 * Every function is pure: no state, safe from any thread. Results go to
 * out-parameters, which are left untouched when a call fails.
 */
#ifndef GRANULAR_QUASIPARTICLE_H
#define GRANULAR_QUASIPARTICLE_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * A junction for the quasi-particle model: how many branches and how heavy
 * their grains are. Start from GRN_QUASIPARTICLE_PARAMS_INIT.
 */
typedef struct grn_quasiparticle_params {
    size_t struct_size;  /**< sizeof(grn_quasiparticle_params), set by the INIT macro */
    unsigned n_branches; /**< branches sharing the junction, >= 1; default 2 */
    /** Branch grain mass / MC grain mass, finite and > 0; default 1. */
    double mass_ratio;
} grn_quasiparticle_params;

/** Defaults: the paper's Y junction, two branches of the MC's grains. */
#define GRN_QUASIPARTICLE_PARAMS_INIT                                          \
    {sizeof(grn_quasiparticle_params), 2u, 1.0}

/**
 * Theory values at one branch angle. "+" is the wave coming from the
 * branches (all struck at once) into the MC, "-" the wave coming from the
 * MC into the branches.
 */
typedef struct grn_quasiparticle_result {
    double beta_plus;     /**< n mu cos^2(alpha) */
    double beta_minus;    /**< 1 / beta_plus */
    double gamma_t_plus;  /**< gamma_T(beta_plus) */
    double gamma_t_minus; /**< gamma_T(beta_minus) */
    double gamma_r_plus;  /**< 1 - gamma_t_plus */
    double gamma_r_minus; /**< 1 - gamma_t_minus */
    /** gamma_t_minus / gamma_t_plus: > 1 when the MC-to-branch direction passes more. */
    double ratio;
    /**
     * eta = (gamma_t_minus - gamma_t_plus) / (gamma_t_minus + gamma_t_plus),
     * in (-1, 1) (in floating point [-1, 1]: +-1 by rounding when one
     * transmission is below 1e-16 of the other); 0 for a symmetric
     * junction (beta = 1). The paper does not
     * define its "rectification efficiency"; this and ratio are the
     * library's measures (docs/theory.md, "Rectification measures").
     */
    double eta;
} grn_quasiparticle_result;

/**
 * Convert an angle from degrees to radians: radians = degrees * pi / 180.
 * Any finite angle is accepted (the theory's range is checked where the
 * angle is used).
 * @param degrees finite
 * @param radians receives the angle in radians
 * @return GRN_OK or GRN_EINVAL (NULL or non-finite)
 */
GRN_API int grn_quasiparticle_deg_to_rad(double degrees, double *radians);

/**
 * Mass factor of the wave coming from the branches,
 * beta+ = n mu cos^2(alpha)  (paper Eq. 4 for n = 2, mu = 1).
 *
 * So that both beta+ and beta- = 1/beta+ are normal doubles, the result
 * must lie in [DBL_MIN, 1/DBL_MIN] (about [2.2e-308, 4.5e307]).
 *
 * @param alpha_rad  branch angle to the MC's axis, radians, 0 <= alpha_rad < pi/2
 *                   (the double nearest pi/2 is rejected)
 * @param n_branches number of branches, >= 1
 * @param mass_ratio branch grain mass / MC grain mass, > 0
 * @param beta_plus  receives beta+
 * @return GRN_OK, GRN_EINVAL (NULL, alpha_rad or mass_ratio NaN or infinite) or
 *         GRN_EDOMAIN (alpha_rad outside [0, pi/2), n_branches = 0,
 *         mass_ratio <= 0, or beta+ outside the range above)
 */
GRN_API int grn_quasiparticle_mass_factor(double alpha_rad, unsigned n_branches,
                                          double mass_ratio, double *beta_plus);

/**
 * Fraction of its kinetic energy that a moving particle of mass m1 gives
 * to a particle of mass m2 at rest in one head-on elastic collision:
 * T = 4 beta / (1 + beta)^2 with beta = m1 / m2. Valid for every beta > 0
 * and symmetric: T(beta) = T(1/beta). gamma_T uses it for beta < 1.
 * @param beta       finite, > 0
 * @param fraction   receives T, in (0, 1]
 * @return GRN_OK, GRN_EINVAL (NULL, NaN or infinite) or GRN_EDOMAIN (beta <= 0)
 */
GRN_API int grn_quasiparticle_collision_transfer(double beta, double *fraction);

/**
 * Transmission coefficient of the quasi-particle model (paper Eq. 5):
 * gamma_T = 1 for beta >= 1, 4 beta / (1 + beta)^2 for beta < 1.
 * Continuous at beta = 1. That a heavy incident quasi-particle (beta >= 1)
 * transmits everything is the model's assumption (docs/theory.md).
 * @param beta     mass factor, finite, > 0
 * @param gamma_t  receives gamma_T, in (0, 1]
 * @return GRN_OK, GRN_EINVAL (NULL, NaN or infinite) or GRN_EDOMAIN (beta <= 0)
 */
GRN_API int grn_quasiparticle_gamma_t(double beta, double *gamma_t);

/**
 * Reflection coefficient gamma_R = 1 - gamma_T: 0 for beta >= 1,
 * ((1 - beta) / (1 + beta))^2 for beta < 1 (evaluated in that form, free
 * of cancellation near beta = 1).
 * @param beta     mass factor, finite, > 0
 * @param gamma_r  receives gamma_R, in [0, 1] (1 only by rounding, for beta below
 *                 about 1e-16)
 * @return GRN_OK, GRN_EINVAL (NULL, NaN or infinite) or GRN_EDOMAIN (beta <= 0)
 */
GRN_API int grn_quasiparticle_gamma_r(double beta, double *gamma_r);

/**
 * All theory values at one branch angle (see grn_quasiparticle_result).
 * @param alpha_rad branch angle, radians, 0 <= alpha_rad < pi/2
 * @param params the junction, or NULL for the paper's (n = 2, mu = 1);
 *               read only during the call
 * @param out    receives the values
 * @return GRN_OK, GRN_EINVAL (out NULL, alpha_rad or mass_ratio NaN or
 *         infinite), GRN_EVERSION (params->struct_size is not
 *         sizeof(grn_quasiparticle_params)) or GRN_EDOMAIN (as
 *         grn_quasiparticle_mass_factor())
 */
GRN_API int grn_quasiparticle_evaluate(double alpha_rad,
                                       const grn_quasiparticle_params *params,
                                       grn_quasiparticle_result *out);


/* ---- asymmetric Ys and stars ------------------------------------------------ */

/** Most branches of a star in the theory (as GRN_JUNCTION_MAX_BRANCHES). */
#define GRN_QUASIPARTICLE_MAX_BRANCHES 8

/**
 * A star junction for the quasi-particle theory (docs/theory.md, "Stars
 * and asymmetric Ys"): a main chain (MC) running into the junction along
 * +x and n branches leaving it at angle_deg[k] (degrees from +x, positive
 * counter-clockwise, as the builder's junction.h). Only mass ratios
 * matter: a chain's quasi-particle mass is a fixed multiple of its grain
 * mass, the same multiple in every Hertz chain. Start from
 * GRN_QUASIPARTICLE_STAR_INIT.
 */
typedef struct grn_quasiparticle_star {
    size_t struct_size;  /**< sizeof(grn_quasiparticle_star), set by the INIT macro */
    unsigned n_branches; /**< 1..GRN_QUASIPARTICLE_MAX_BRANCHES; default 2 */
    /** Branch angles, degrees, finite, -180 < angle < 180; default {60, -60}. */
    double angle_deg[GRN_QUASIPARTICLE_MAX_BRANCHES];
    /** Grain masses, finite and > 0, any unit: [0] the MC, [k] branch k; default 1. */
    double mass[GRN_QUASIPARTICLE_MAX_BRANCHES + 1];
} grn_quasiparticle_star;

/** The paper's Y at 60 degrees. */
#define GRN_QUASIPARTICLE_STAR_INIT                                            \
    {sizeof(grn_quasiparticle_star), 2u, {60.0, -60.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, \
     {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}}

/** Which chains are struck at their far end. */
typedef enum grn_quasiparticle_launch {
    GRN_QUASIPARTICLE_PLUS = 0,  /**< every branch at once (the paper's "+") */
    GRN_QUASIPARTICLE_MINUS = 1, /**< the main chain (the paper's "-") */
    GRN_QUASIPARTICLE_BRANCH = 2 /**< one branch alone */
} grn_quasiparticle_launch;

/**
 * The theory's partition of the incident energy E^I among the chains.
 * Set struct_size (GRN_QUASIPARTICLE_PARTITION_INIT) before the call.
 */
typedef struct grn_quasiparticle_partition {
    size_t struct_size; /**< sizeof(grn_quasiparticle_partition) */
    unsigned n_chains;  /**< 1 + n_branches */
    /**
     * Share of E^I each chain holds at the end: [0] the MC, [k] branch k.
     * For an output chain what it received, for an incident chain what it
     * reflected. The shares sum to 1 (to round-off).
     */
    double gamma[GRN_QUASIPARTICLE_MAX_BRANCHES + 1];
    double gamma_t; /**< sum over the output chains */
    double gamma_r; /**< sum over the incident chains */
    /**
     * Mass factor: the incident side's effective mass along the collision
     * line over the target side's (beta+ or beta- of the symmetric theory);
     * gamma_T of the colliding part is 1 for beta >= 1, 4 beta/(1 + beta)^2
     * below.
     */
    double beta;
    /**
     * Share of E^I that takes part in the collision: 1 when one chain is
     * struck; for "+" the share of the branches' motion that a junction
     * conserving momentum along both axes can pass to the MC (1 for a
     * symmetric star). The rest is reflected.
     */
    double participating;
    /** Chains that stay out of the collision (their contact would pull): a bit per chain. */
    unsigned inactive;
} grn_quasiparticle_partition;

/** Initialiser of a partition to be filled. */
#define GRN_QUASIPARTICLE_PARTITION_INIT                                       \
    {sizeof(grn_quasiparticle_partition), 0u, {0.0}, 0.0, 0.0, 0.0, 0.0, 0u}

/**
 * Quasi-particle partition of a star (docs/theory.md, "Stars and
 * asymmetric Ys"). One side of the collision is a single chain s (the MC
 * for "-" and "+", the struck branch for GRN_QUASIPARTICLE_BRANCH), with
 * outward unit axis e_s and mass m_s; the other side B (the branches for
 * "-" and "+", every other chain for a branch launch) moves as one body:
 * its chains' velocities change by e_k . U for one vector U, so it has the
 * mass tensor M = sum_{k in B} m_k e_k e_k^T. Momentum along both axes and
 * kinetic energy are conserved at a massless junction, which makes the
 * collision one-dimensional along e_s with the effective mass
 *
 *     M_s = 1 / (e_s^T M^+ e_s),   shares of B:  m_k (e_k . u)^2 M_s,  u = M^+ e_s,
 *
 * and the paper's rule: the colliding part is transmitted whole when the
 * incident side is the heavier (beta >= 1) and 4 beta/(1 + beta)^2 of it
 * otherwise. A chain of B whose impulse would pull (e_k . u > 0) leaves
 * the body and takes no part. For two branches (an asymmetric Y) the
 * partition follows from the conservation laws alone. A symmetric star
 * {a, -a} reproduces grn_quasiparticle_evaluate() exactly.
 *
 * @param star   the junction (read only during the call)
 * @param launch which chains are struck
 * @param branch for GRN_QUASIPARTICLE_BRANCH the struck branch, 1..n_branches; else ignored
 * @param out    receives the partition; struct_size set by the caller
 * @return GRN_OK, GRN_EINVAL (NULL, an unknown launch, a branch out of range,
 *         n_branches outside 1..GRN_QUASIPARTICLE_MAX_BRANCHES, an angle or
 *         mass NaN or infinite), GRN_EVERSION (struct_size of star or out)
 *         or GRN_EDOMAIN (an angle outside (-180, 180), a mass <= 0, or a
 *         junction that cannot balance the collision's impulse: the other
 *         side cannot take momentum along e_s, e.g. one branch at a nonzero
 *         angle); *out untouched on failure
 */
GRN_API int grn_quasiparticle_star_partition(const grn_quasiparticle_star *star,
                                             grn_quasiparticle_launch launch, unsigned branch,
                                             grn_quasiparticle_partition *out);

#ifdef __cplusplus
}
#endif

#endif
