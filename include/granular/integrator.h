/**
 * @file integrator.h
 * @brief Time integrators for second-order systems q'' = a(t, q, v).
 *
 * An integrator type is a const vtable (name, order, properties, workspace
 * size, init, step) that works on a generic state: n positions, n
 * velocities and an acceleration callback (grn_system). The same method can
 * therefore be tested on a harmonic oscillator and run on a granular chain.
 * An integrator object (grn_integrator) is an instance of a type with its
 * workspace and counters.
 */
#ifndef GRANULAR_INTEGRATOR_H
#define GRANULAR_INTEGRATOR_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * ABI version of grn_integrator_type. Version 1 ends with `step`; version 2
 * adds `set_tolerance`, version 3 `reach`, version 4 `idle_growth`. Types of any of these
 * versions are accepted; a field that a type's version does not have is
 * treated as NULL or 0.
 */
#define GRN_INTEGRATOR_TYPE_ABI 4u

/** Default relative tolerance of adaptive methods (see grn_integrator_set_tolerance()). */
#define GRN_INTEGRATOR_DEFAULT_RTOL 1e-9
/** Default absolute tolerance of adaptive methods (see grn_integrator_set_tolerance()). */
#define GRN_INTEGRATOR_DEFAULT_ATOL 1e-12

/** Property flags of an integrator type. */
enum grn_integrator_flags {
    GRN_INTEGRATOR_SYMPLECTIC = 1u << 0, /**< preserves phase-space volume */
    GRN_INTEGRATOR_SYMMETRIC = 1u << 1,  /**< time reversible */
    GRN_INTEGRATOR_ADAPTIVE = 1u << 2,   /**< chooses its own step size */
    GRN_INTEGRATOR_VELOCITY_FREE = 1u << 3, /**< needs a() independent of v */
    GRN_INTEGRATOR_SPARSE = 1u << 4, /**< honours grn_system::ranges */
    /** the last force evaluation of a step is at the state the step
     *  returns (positions exactly, velocities to the method's order): what
     *  that evaluation found (the contacts' dissipated powers) describes the
     *  end of the step, and the simulation need not evaluate it again */
    GRN_INTEGRATOR_END_STATE_EVAL = 1u << 5
};

/**
 * Acceleration callback: a[i] = d^2 q_i / dt^2 at (t, q, v) for i < n.
 * Returns GRN_OK or an error status, which stops the step.
 */
typedef int (*grn_accel_fn)(void *ctx, double t, const double *q,
                            const double *v, double *a);

/**
 * A second-order system of n degrees of freedom.
 *
 * Optionally only some degrees of freedom move: when n_ranges > 0, the
 * half-open index ranges [ranges[2k], ranges[2k+1]), sorted and disjoint,
 * list them, and every other degree of freedom has zero acceleration and is
 * left untouched by the step (the caller advances it). Only integrator types
 * with GRN_INTEGRATOR_SPARSE honour this; the callback then needs to fill a
 * only inside the ranges and may read q, v only there. n_ranges = 0 (a
 * zero-initialised struct) means all n.
 */
typedef struct grn_system {
    size_t n;              /**< degrees of freedom, >= 1 */
    grn_accel_fn accel;    /**< never NULL */
    void *ctx;             /**< passed to accel */
    size_t n_ranges;       /**< 0: every degree of freedom moves */
    const size_t *ranges;  /**< 2 * n_ranges indices, see above */
} grn_system;

/** Counters kept by an integrator object. */
typedef struct grn_integrator_stats {
    unsigned long long steps;       /**< accepted steps */
    unsigned long long rejected;    /**< rejected steps (adaptive methods) */
    unsigned long long force_evals; /**< calls of the acceleration callback */
} grn_integrator_stats;

/**
 * Integrator vtable. Const; only ever grows at the end; starts with the ABI
 * version. Workspace memory is allocated by grn_integrator_create() with
 * workspace_size(n) bytes, aligned for double, and zero-filled.
 */
typedef struct grn_integrator_type {
    unsigned abi_version; /**< GRN_INTEGRATOR_TYPE_ABI */
    const char *name;     /**< unique, e.g. "verlet" */
    int order;            /**< global order of accuracy */
    unsigned flags;       /**< grn_integrator_flags */
    /** Bytes of workspace for n degrees of freedom. */
    size_t (*workspace_size)(size_t n);
    /**
     * Prepare for stepping from (t, q, v): called before the first step and
     * whenever the state was changed from outside. May evaluate a().
     */
    int (*init)(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                double t, const double *q, const double *v);
    /**
     * Advance (t, q, v) by one step. *dt holds the step to try; a fixed-step
     * method takes it as it is. An adaptive method may take a smaller step
     * (*t tells how far it got) and stores the step it proposes next in *dt.
     * On error the state may be partly updated; the caller restores it.
     */
    int (*step)(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                double *t, double *q, double *v, double *dt);
    /**
     * (ABI 2) Set the error tolerances of an adaptive method (the accepted
     * error per step is stated at grn_integrator_set_tolerance()). Called
     * with finite rtol >= 0,
     * atol >= 0, not both zero, at any time after the workspace was made;
     * the values survive init. A zero-filled workspace means the defaults
     * GRN_INTEGRATOR_DEFAULT_RTOL and GRN_INTEGRATOR_DEFAULT_ATOL.
     * NULL for fixed-step methods.
     */
    int (*set_tolerance)(void *ws, double rtol, double atol);
    /**
     * (ABI 3) How many contacts a disturbance can cross within one step (per
     * attempt for adaptive methods): one plus the number of force
     * evaluations whose result still moves positions in the same step
     * (velocity Verlet 1, position Verlet 2). An upper bound is fine. At
     * least 1 for a GRN_INTEGRATOR_SPARSE type: sleeping grains are woken
     * that many contacts ahead of any motion, and early enough for force
     * evaluations at positions up to 4 h |v| from the step's start (plus
     * 2 h^2 |a|): a sparse type's sub-steps may drift up to 4 h (the
     * built-in methods drift at most h, the triple jump of velocity Verlet
     * 1.35 h).
     */
    unsigned reach;
    /**
     * (ABI 4) Adaptive types: the factor by which the proposed step grows
     * after a step whose error estimate is zero (dopri5: 5). A simulation
     * whose grains all sleep takes no step of the method and grows the
     * step by this factor, as the method would over grains at rest. 0 (or
     * an older type): 2.
     */
    double idle_growth;
} grn_integrator_type;

/*
 * Built-in methods (docs/integrators.md). "Evaluations" is the number of
 * acceleration callbacks per step once started.
 */

/** Velocity Verlet (kick-drift-kick), order 2, symplectic and symmetric; 1 evaluation. */
GRN_API extern const grn_integrator_type *const grn_integrator_verlet;

/**
 * Position Verlet (drift-kick-drift), order 2, symplectic and symmetric;
 * 1 evaluation, at the half-step position.
 */
GRN_API extern const grn_integrator_type *const grn_integrator_position_verlet;

/**
 * Forest-Ruth / Yoshida triple jump of position Verlet, order 4,
 * symplectic and symmetric, needs a() independent of v; 3 evaluations.
 */
GRN_API extern const grn_integrator_type *const grn_integrator_forest_ruth;

/**
 * Yoshida's sixth-order composition (solution A) of seven position Verlet
 * steps, order 6, symplectic and symmetric, needs a() independent of v;
 * 7 evaluations.
 */
GRN_API extern const grn_integrator_type *const grn_integrator_yoshida6;

/** Classical Runge-Kutta, order 4; 4 evaluations. */
GRN_API extern const grn_integrator_type *const grn_integrator_rk4;

/**
 * Dormand-Prince 5(4) with adaptive step size (local extrapolation, FSAL),
 * order 5; 6 evaluations per attempted step. Tolerances: see
 * grn_integrator_set_tolerance().
 */
GRN_API extern const grn_integrator_type *const grn_integrator_dopri5;

/**
 * Gear's six-value predictor-corrector for second-order equations in
 * Nordsieck form, order 5; 1 evaluation per step, 12 more in the first step
 * after a reset (to start the higher derivatives).
 */
GRN_API extern const grn_integrator_type *const grn_integrator_gear5;

/**
 * Find a registered integrator type by name.
 * @return GRN_OK, GRN_EINVAL or GRN_ENOTFOUND
 */
GRN_API int grn_integrator_find(const char *name,
                                const grn_integrator_type **type);

/** Number of registered integrator types. */
GRN_API size_t grn_integrator_type_count(void);

/**
 * The i-th registered integrator type (0 <= i < grn_integrator_type_count()).
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_integrator_type_at(size_t i, const grn_integrator_type **type);

/** Opaque integrator object. */
typedef struct grn_integrator grn_integrator;

/**
 * Create an integrator of the given type for n degrees of freedom.
 * @return GRN_OK, GRN_EINVAL, GRN_EVERSION or GRN_ENOMEM
 */
GRN_API int grn_integrator_create(grn_integrator **out,
                                  const grn_integrator_type *type, size_t n);

/** Destroy an integrator; NULL is a no-op. */
GRN_API void grn_integrator_destroy(grn_integrator *it);

/** The integrator's type. */
GRN_API const grn_integrator_type *grn_integrator_get_type(const grn_integrator *it);

/** Last error message of this integrator ("" if none). */
GRN_API const char *grn_integrator_last_error(const grn_integrator *it);

/**
 * Prepare to step sys from (t, q, v). Must be called before the first step
 * and after any outside change of q or v. GRN_EINVAL also for a system
 * whose ranges (grn_system::ranges) are NULL, empty, unsorted, overlapping
 * or beyond n (here and in grn_integrator_step()).
 * @return GRN_OK, GRN_EINVAL or the callback's status
 */
GRN_API int grn_integrator_reset(grn_integrator *it, const grn_system *sys,
                                 double t, const double *q, const double *v);

/**
 * One step (see grn_integrator_type::step). Invalid arguments are rejected
 * before anything changes. If the callback fails mid-step, q and v may be
 * partly advanced: reset them before stepping again.
 * @return GRN_OK, GRN_EINVAL, GRN_ESTATE (no reset yet, or a failed step
 *         since) or the callback's status
 */
GRN_API int grn_integrator_step(grn_integrator *it, const grn_system *sys,
                                double *t, double *q, double *v, double *dt);

/** Counters since creation. @return GRN_OK or GRN_EINVAL */
GRN_API int grn_integrator_stats_get(const grn_integrator *it,
                                     grn_integrator_stats *stats);

/**
 * Set the error tolerances of an adaptive integrator. A step is accepted
 * when its error estimate e (one entry per component of y = (q, v))
 * satisfies
 *     sqrt( (1/2n) sum_i (e_i / (atol + rtol max(|y_i|, |y_i'|)))^2 ) <= 1,
 * y' the new state. Positions and velocities share atol, so state them in
 * units where both are of order one, or choose atol accordingly.
 * Defaults: rtol = GRN_INTEGRATOR_DEFAULT_RTOL (1e-9), atol =
 * GRN_INTEGRATOR_DEFAULT_ATOL (1e-12). Tolerances below round-off make the
 * step size collapse, which a step reports as GRN_EUNSTABLE. The setting
 * survives grn_integrator_reset().
 * @param rtol  relative tolerance, finite, >= 0
 * @param atol  absolute tolerance, finite, >= 0; rtol and atol not both 0
 * @return GRN_OK, GRN_EINVAL (NULL, non-finite, negative, both zero) or
 *         GRN_EUNSUPPORTED (a fixed-step type)
 */
GRN_API int grn_integrator_set_tolerance(grn_integrator *it, double rtol,
                                         double atol);

/**
 * The tolerances in force (the defaults until grn_integrator_set_tolerance()).
 * @return GRN_OK, GRN_EINVAL (NULL) or GRN_EUNSUPPORTED (a fixed-step type;
 *         outputs untouched)
 */
GRN_API int grn_integrator_get_tolerance(const grn_integrator *it, double *rtol,
                                         double *atol);

#ifdef __cplusplus
}
#endif

#endif
