/**
 * @file solitary.h
 * @brief The exact solitary wave of a chain of equal grains with a power-law
 *        contact, and its launch on a chain of a simulation.
 *
 * A chain of equal grains of mass m joined by contacts F = k z^p (p > 1;
 * Hertz: p = 3/2), without precompression, carries a travelling wave of
 * compression: the strains r_j = u_j - u_{j+1} (the overlap of the contact
 * between grains j and j+1, u the displacements along the axis) and the
 * grain velocities are
 *
 *     r_j(t) = a R(j + 1/2 - s0 - c t),   v_j(t) = (a / T) W(j - s0 - c t),
 *
 * with the profiles R and W of the dimensionless chain m = k = 1 whose wave
 * moves one grain per unit time, solutions of the advance-delay equation
 *
 *     R''(x) = f(R(x + 1)) - 2 f(R(x)) + f(R(x - 1)),   f(z) = z^p,     (1)
 *     W(x) = integral_{x-1/2}^{x+1/2} f(R(y)) dy                        (2)
 *
 * (Eq. 2 is Newton's law of a grain, m dv_j/dt = F(r_{j-1}) - F(r_j),
 * integrated along the wave). R and W are even and peak at x = 0, so the
 * strain and the velocity peak at the same place s0 + c t along the chain
 * (in grain numbers: grain j sits at j, the contact j, j+1 at j + 1/2).
 *
 * Scaling. If R solves Eq. 1 then a R solves m c^2 (a R)'' = k Delta f(a R)
 * with c^2 = (k / m) a^{p-1}: every amplitude is the same profile with
 *
 *     strain unit a (m),   time unit T = sqrt(m a^{1-p} / k) (s),
 *     speed c = 1 / T grains per second (c d in m/s for grains of
 *     diameter d), velocity unit a / T (m/s), energy unit k a^{p+1} (J).
 *
 * A wave of peak grain speed v_peak has a = (v_peak / (W(0) sqrt(k/m)))^{2/(p+1)},
 * so c = sqrt(k/m)^{2/(p+1)} (v_peak / W(0))^{(p-1)/(p+1)}: for Hertz,
 * c ~ v_peak^{1/5} and T ~ m^{2/5} k^{-2/5} v_peak^{-1/5} (the time unit tau
 * of docs/theory.md up to a constant).
 *
 * Method (docs/solitary-wave.md): Eq. 1 in its integral form
 * R = Lambda * f(R), Lambda(x) = max(0, 1 - |x|) the hat function, is solved
 * on a periodic grid of points_per_grain points per grain over
 * [-half_width, half_width) by Petviashvili's iteration
 *
 *     R <- S^{p/(p-1)} M f(R),   S = <R, R> / <R, M f(R)>,
 *     M(q) = (2 sin(q/2) / q)^2  (the hat function's Fourier transform),
 *
 * with the library's FFT (spectrum.h); W = B f(R), B(q) = 2 sin(q/2) / q.
 * The profiles are then trigonometric interpolants: spectrally accurate at
 * any offset. The tails fall faster than exponentially (R(x + 1) ~ R(x)^p),
 * so a window of 8 grains either side holds the Hertz wave to round-off:
 * R(4) = 4.7e-9 R(0), R(5) = 1.0e-15 R(0).
 *
 * The profile object is immutable once made: any number of threads may
 * sample it at once.
 */
#ifndef GRANULAR_SOLITARY_H
#define GRANULAR_SOLITARY_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Options of grn_solitary_create(). Start from GRN_SOLITARY_OPTIONS_INIT. */
typedef struct grn_solitary_options {
    size_t struct_size;        /**< sizeof(grn_solitary_options) */
    double exponent;           /**< p of F = k z^p, 1 < p <= 16; default 1.5 (Hertz) */
    /** grid points per grain, even, 4 .. 1024, or 0 (default: 16, doubled
     * until the top quarter of the spectrum of f(R) is below round-off, at
     * most 1024; Hertz needs 16) */
    unsigned points_per_grain;
    /** half the periodic window, grains, 0 (default: 8, doubled until the
     * outer quarter of the window is below round-off, at most 256) or
     * 2 .. 256 */
    unsigned half_width;
    /** stop when max|R - Lambda * f(R)| / R(0) is at or below this, finite,
     * 1e-15 .. 1e-6; default 1e-14 */
    double tolerance;
    unsigned max_iterations;   /**< >= 1; default 2000 */
} grn_solitary_options;

/** Defaults: Hertz, automatic grid and window, residual 1e-14. */
#define GRN_SOLITARY_OPTIONS_INIT                                              \
    {sizeof(grn_solitary_options), 1.5, 0u, 0u, 1e-14, 2000u}

/** What grn_solitary_get_info() reports, dimensionless (m = k = 1, c = 1). */
typedef struct grn_solitary_info {
    size_t struct_size;   /**< sizeof(grn_solitary_info): set it (GRN_SOLITARY_INFO_INIT) */
    double exponent;      /**< p */
    double peak_strain;   /**< R(0) (1.48735937434939 for Hertz) */
    double peak_velocity; /**< W(0) */
    /** energy of the wave on the lattice: sum over grains of W^2 / 2 plus sum
     * over contacts of R^{p+1} / (p + 1), the same at every position */
    double energy;
    /** half-extent, grains: beyond it R and W are below DBL_EPSILON of
     * their peaks (round-off), and grn_solitary_sample() gives 0 there */
    double tail;
    /** max |R - Lambda * f(R)| / R(0) on the grid at the end (Eq. 1's
     * residual in its integral form) */
    double residual;
    unsigned iterations;  /**< Petviashvili iterations taken */
    size_t points;        /**< grid points */
    double half_width;    /**< half the window used, grains */
} grn_solitary_info;

/** An info struct ready for grn_solitary_get_info(). */
#define GRN_SOLITARY_INFO_INIT                                                 \
    {sizeof(grn_solitary_info), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0u, 0u, 0.0}

/** Direction of a launched wave along its chain. */
typedef enum grn_solitary_direction {
    GRN_SOLITARY_TOWARD_FIRST = -1, /**< toward grain 1 (velocity -axis) */
    GRN_SOLITARY_TOWARD_LAST = 1    /**< toward grain n (velocity +axis) */
} grn_solitary_direction;

/** Opaque, immutable solitary-wave profile. */
typedef struct grn_solitary grn_solitary;

/**
 * Compute the profile of the exponent opts->exponent (method in the file
 * comment). Cost: a few hundred FFTs of 256 to 4096 points (a
 * few milliseconds for Hertz). opts may be NULL for the defaults.
 * @param out receives the profile (NULL on failure); grn_solitary_destroy() it
 * @return GRN_OK; GRN_EINVAL (out NULL, an option out of its range);
 *         GRN_EVERSION (struct_size); GRN_EDOMAIN (the wave does not fit in
 *         256 grains either side or is not resolved by 1024 points per
 *         grain, or a given half_width or points_per_grain is too small); GRN_EUNSTABLE (the iteration did not reach the tolerance
 *         within max_iterations); GRN_ENOMEM
 */
GRN_API int grn_solitary_create(grn_solitary **out, const grn_solitary_options *opts);

/** Destroy a profile; NULL is a no-op. */
GRN_API void grn_solitary_destroy(grn_solitary *w);

/**
 * Dimensionless figures of the profile (see grn_solitary_info).
 * @return GRN_OK, GRN_EINVAL (NULL) or GRN_EVERSION (info->struct_size)
 */
GRN_API int grn_solitary_get_info(const grn_solitary *w, grn_solitary_info *info);

/**
 * The dimensionless profile at `offset` grains from its peak: the strain
 * R(offset) of a contact there and the velocity W(offset) of a grain there
 * (m = k = 1, speed 1). Exactly 0 beyond the tail (grn_solitary_info::tail).
 * Cost O(points) cosines.
 * @param strain, velocity  receive the values (either may be NULL)
 * @return GRN_OK or GRN_EINVAL (w NULL, offset not finite)
 */
GRN_API int grn_solitary_sample(const grn_solitary *w, double offset, double *strain,
                                double *velocity);

/**
 * Units of the wave of peak grain speed v_peak on a chain of grains of
 * mass m with contacts F = k z^p (file comment): strain = strain_unit R,
 * velocity = (strain_unit / time_unit) W, speed = 1 / time_unit grains per
 * second, energy = k strain_unit^{p+1} times the dimensionless energy.
 * @param mass     kg, finite and > 0
 * @param k        N/m^p, finite and > 0
 * @param v_peak   m/s, finite and > 0
 * @param strain_unit  receives a, m (may be NULL)
 * @param time_unit    receives T, s (may be NULL)
 * @return GRN_OK, GRN_EINVAL (NULL w, an argument not finite and > 0) or
 *         GRN_EDOMAIN (a or T overflows or underflows to 0)
 */
GRN_API int grn_solitary_scale(const grn_solitary *w, double mass, double k, double v_peak,
                               double *strain_unit, double *time_unit);

/**
 * The exact speed of the wave of peak grain speed v_peak, in grains per
 * second: c = 1 / T of grn_solitary_scale() (multiply by the grain
 * spacing for m/s). Arguments and return codes as grn_solitary_scale().
 */
GRN_API int grn_solitary_speed(const grn_solitary *w, double mass, double k, double v_peak,
                               double *grains_per_second);

/**
 * Place the wave on chain `chain` of a simulation, at the current time:
 * its peak at `center` (in grain numbers 1 .. n of the chain, any real: a
 * whole number puts the velocity peak on that grain, a half the strain
 * peak on that contact), moving toward grain n (GRN_SOLITARY_TOWARD_LAST)
 * or grain 1 (GRN_SOLITARY_TOWARD_FIRST), its peak grain speed v_peak.
 * Every grain of the chain gets the wave's velocity along the axis and a
 * displacement that makes its strains the wave's: the grains ahead of the
 * wave are at rest where they were, those behind it at rest displaced by
 * the wave's total compression (sum of its strains) in the direction of
 * motion. Nothing else changes.
 *
 * Refused, with a message on the simulation, unless: the chain's grains
 * have equal masses (relative 1e-12) and are free; consecutive grains
 * barely touch (no gap, no precompression: the distance of their
 * reference positions is the sum of their radii within 64 ulps); every
 * contact between consecutive grains has one and the same conservative
 * law F = k z^p (Hertz, or power with p equal to the profile's exponent);
 * no other contact touches a grain of the chain except at grains 1 and n;
 * and the tails fit: center - 1/2 > tail and n + 1/2 - center > tail
 * (grn_solitary_info::tail), so that the strain a contact beyond either
 * end of the chain would feel, and the velocity of a grain beyond it, are
 * below round-off of the peak.
 *
 * Works in both models (a straight chain is exact in either).
 * @return GRN_OK; GRN_EINVAL (NULL w or sim, center not finite, a bad
 *         direction, v_peak not finite and > 0, a chain that breaks a rule
 *         above); GRN_ERANGE (no such chain); GRN_EDOMAIN (the tails do
 *         not fit, or the wave's scale or energy overflows); GRN_ESTATE (the
 *         simulation is unstable); GRN_ENOMEM. On failure the chain's
 *         grains keep their displacements and velocities.
 */
GRN_API int grn_solitary_place(const grn_solitary *w, grn_sim *sim, size_t chain,
                               double center, grn_solitary_direction direction,
                               double v_peak);

/**
 * grn_solitary_place() with the profile of the chain's own exponent
 * (default options), made for the call and destroyed after it: the
 * one-call launch of an exact solitary wave. Same rules and return codes
 * (and GRN_EUNSTABLE from grn_solitary_create(), which the defaults never
 * give for 1 < p <= 16).
 */
GRN_API int grn_solitary_launch(grn_sim *sim, size_t chain, double center,
                                grn_solitary_direction direction, double v_peak);

#ifdef __cplusplus
}
#endif

#endif
