/**
 * @file force.h
 * @brief Contact force laws: overlap z -> force, potential energy, stiffness.
 *
 * A force law is a plain value (grn_force_law): a pointer to a const type
 * vtable plus up to GRN_FORCE_MAX_PARAMS parameters. Laws are evaluated in
 * batches, one call per group of contacts that share a law, never one
 * indirect call per contact. Every law returns zero force, energy and
 * stiffness for z <= 0: contacts carry no tension. A simulation counts an
 * overlap up to eps^2 (r_i + r_j) (eps = DBL_EPSILON, about 1e-34 m for
 * millimetre grains) as open and hands its law z = 0 (docs/theory.md).
 *
 * Built-in laws (z > 0):
 * - Hertz:  F = k z^{3/2},  U = (2/5) k z^{5/2},  dF/dz = (3/2) k z^{1/2}
 * - power:  F = k z^p,      U = k z^{p+1}/(p+1),  dF/dz = p k z^{p-1}, p >= 1
 * - linear: F = k z,        U = k z^2 / 2,        dF/dz = k
 */
#ifndef GRANULAR_FORCE_H
#define GRANULAR_FORCE_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** ABI version of grn_force_law_type; a type must carry this value. */
#define GRN_FORCE_LAW_TYPE_ABI 1u
/** Largest number of parameters a force law may have. */
#define GRN_FORCE_MAX_PARAMS 4
/** The paper's quoted Hertz constant, N/m^{3/2} (see grn_force_hertz_k()). */
#define GRN_PAPER_HERTZ_K 1.58e11

/**
 * Force-law vtable. Const, only ever grows at the end, starts with the ABI
 * version. A user may define a law of their own by filling one of these.
 */
typedef struct grn_force_law_type {
    unsigned abi_version; /**< GRN_FORCE_LAW_TYPE_ABI */
    const char *name;     /**< unique name, e.g. "hertz" */
    unsigned n_params;    /**< number of entries of params used */
    /** Check parameters; return GRN_OK or GRN_EINVAL. */
    int (*validate)(const double *params);
    /**
     * Batch evaluation: for i < n, force[i] = F(z[i]), energy[i] = U(z[i]),
     * stiffness[i] = dF/dz(z[i]). Any output pointer may be NULL. Must give 0
     * for z <= 0 and must not fail: parameters were validated before.
     */
    void (*eval)(const double *params, size_t n, const double *z, double *force,
                 double *energy, double *stiffness);
} grn_force_law_type;

/** A force law with its parameters. Copied by value wherever it is used. */
typedef struct grn_force_law {
    const grn_force_law_type *type;       /**< never NULL in a valid law */
    double params[GRN_FORCE_MAX_PARAMS];  /**< meaning defined by the type */
} grn_force_law;

/** Hertz law, params[0] = k. */
GRN_API extern const grn_force_law_type *const grn_force_hertz;
/** Power law, params[0] = k, params[1] = p. */
GRN_API extern const grn_force_law_type *const grn_force_power;
/** Linear spring (one-sided), params[0] = k. */
GRN_API extern const grn_force_law_type *const grn_force_linear;

/**
 * Hertz law F = k z^{3/2}.
 * @param k   stiffness, finite and > 0 (N/m^{3/2})
 * @param out receives the law
 * @return GRN_OK, or GRN_EINVAL (out is then untouched)
 */
GRN_API int grn_force_law_hertz(double k, grn_force_law *out);

/**
 * Power law F = k z^p.
 * @param k finite and > 0
 * @param p finite and >= 1 (below 1 the stiffness is infinite at contact)
 */
GRN_API int grn_force_law_power(double k, double p, grn_force_law *out);

/** One-sided linear spring F = k z, k finite and > 0. */
GRN_API int grn_force_law_linear(double k, grn_force_law *out);

/**
 * Check a law: non-NULL type with the right ABI version, parameters valid.
 * @return GRN_OK, GRN_EINVAL or GRN_EVERSION
 */
GRN_API int grn_force_law_validate(const grn_force_law *law);

/**
 * Evaluate a law on n overlaps (see grn_force_law_type::eval). Any of
 * force, energy, stiffness may be NULL; z must be non-NULL when n > 0.
 * @return GRN_OK, GRN_EINVAL or GRN_EVERSION
 */
GRN_API int grn_force_law_eval(const grn_force_law *law, size_t n,
                               const double *z, double *force, double *energy,
                               double *stiffness);

/**
 * Find a built-in law type by name ("hertz", "power", "linear").
 * @return GRN_OK, GRN_EINVAL (NULL argument) or GRN_ENOTFOUND
 */
GRN_API int grn_force_find(const char *name, const grn_force_law_type **out);

/**
 * Hertz constant of two identical elastic spheres, in SI units:
 * k = Y d^{1/2} / 3 with Y = E / (1 - nu^2)  (paper, Eq. 1 and text).
 *
 * For the paper's steel (E = 193e9 Pa, nu = 0.3, d = 5.0e-3 m) this gives
 * k = 5.0e9 N/m^{3/2}. The paper's quoted k = 1.58e11 (GRN_PAPER_HERTZ_K) is
 * the same formula evaluated with d in millimetres; the paper scene keeps it
 * as its default so that its time axes are reproduced. Dimensionless results
 * do not depend on k (see docs/theory.md).
 *
 * @param E        Young's modulus, Pa, finite and > 0
 * @param nu       Poisson ratio, finite, -1 < nu < 0.5
 * @param diameter sphere diameter, m, finite and > 0
 * @param k        receives k in N/m^{3/2}
 * @return GRN_OK, GRN_EINVAL or GRN_EDOMAIN (k overflows or underflows to 0)
 */
GRN_API int grn_force_hertz_k(double E, double nu, double diameter, double *k);

#ifdef __cplusplus
}
#endif

#endif
