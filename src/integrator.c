/*
 * Integrator registry and integrator objects. Each method lives in its own
 * src/integrator_<name>.c and is listed once in `registry` below.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "granular/integrator.h"
#include "integrator_internal.h"

/* Addresses of the exported type pointers: constant expressions. */
static const grn_integrator_type *const *const registry[] = {
    &grn_integrator_verlet,
    &grn_integrator_position_verlet,
    &grn_integrator_forest_ruth,
    &grn_integrator_yoshida6,
    &grn_integrator_rk4,
    &grn_integrator_dopri5,
    &grn_integrator_gear5,
};

#define REGISTRY_SIZE (sizeof registry / sizeof registry[0])

size_t grn_integrator_type_count(void) { return REGISTRY_SIZE; }

int grn_integrator_type_at(size_t i, const grn_integrator_type **type)
{
    if (!type)
        return GRN_EINVAL;
    if (i >= REGISTRY_SIZE)
        return GRN_ERANGE;
    *type = *registry[i];
    return GRN_OK;
}

int grn_integrator_find(const char *name, const grn_integrator_type **type)
{
    if (!name || !type)
        return GRN_EINVAL;
    for (size_t i = 0; i < REGISTRY_SIZE; i++)
        if (strcmp((*registry[i])->name, name) == 0) {
            *type = *registry[i];
            return GRN_OK;
        }
    return GRN_ENOTFOUND;
}

int grn__integrator_type_check(const grn_integrator_type *type)
{
    if (!type)
        return GRN_EINVAL;
    if (type->abi_version < 1u || type->abi_version > GRN_INTEGRATOR_TYPE_ABI)
        return GRN_EVERSION;
    if (!type->name || !type->workspace_size || !type->init || !type->step ||
        type->order < 1)
        return GRN_EINVAL;
    /* An adaptive type of ABI 2 or later must take tolerances. */
    if (type->abi_version >= 2u && (type->flags & GRN_INTEGRATOR_ADAPTIVE) &&
        !type->set_tolerance)
        return GRN_EINVAL;
    /* A sparse type of ABI 3 or later must say how far a step reaches. */
    if (type->abi_version >= 3u && (type->flags & GRN_INTEGRATOR_SPARSE) &&
        type->reach < 1)
        return GRN_EINVAL;
    return GRN_OK;
}

int grn_integrator_create(grn_integrator **out, const grn_integrator_type *type,
                          size_t n)
{
    if (!out)
        return GRN_EINVAL;
    *out = NULL;
    int rc = grn__integrator_type_check(type);
    if (rc != GRN_OK)
        return rc;
    if (n == 0)
        return GRN_EINVAL;
    const size_t bytes = type->workspace_size(n);
    if (bytes == SIZE_MAX) /* does not fit (grn__workspace_bytes()) */
        return GRN_ENOMEM;
    grn_integrator *it = calloc(1, sizeof *it);
    if (!it)
        return GRN_ENOMEM;
    if (bytes > 0) {
        it->ws = calloc(1, bytes);
        if (!it->ws) {
            free(it);
            return GRN_ENOMEM;
        }
    }
    it->type = type;
    it->n = n;
    it->rtol = GRN_INTEGRATOR_DEFAULT_RTOL;
    it->atol = GRN_INTEGRATOR_DEFAULT_ATOL;
    *out = it;
    return GRN_OK;
}

void grn_integrator_destroy(grn_integrator *it)
{
    if (!it)
        return;
    free(it->ws);
    free(it);
}

const grn_integrator_type *grn_integrator_get_type(const grn_integrator *it)
{
    return it ? it->type : NULL;
}

const char *grn_integrator_last_error(const grn_integrator *it)
{
    return it ? it->err : "NULL integrator";
}

/* The ranges of a sparse system: sorted, disjoint, non-empty, within n. */
static int check_ranges(grn_integrator *it, const grn_system *sys)
{
    if (sys->n_ranges == 0)
        return GRN_OK;
    if (!sys->ranges)
        return grn__fail(it->err, GRN_EINVAL, "%zu ranges but a NULL range list", sys->n_ranges);
    size_t end = 0;
    for (size_t k = 0; k < sys->n_ranges; k++) {
        size_t b = sys->ranges[2 * k], e = sys->ranges[2 * k + 1];
        if (b < end || b >= e || e > sys->n)
            return grn__fail(it->err, GRN_EINVAL,
                             "range %zu [%zu, %zu) is empty, unsorted or beyond %zu dofs", k, b,
                             e, sys->n);
        end = e;
    }
    return GRN_OK;
}

static int check_system(grn_integrator *it, const grn_system *sys, const double *q,
                        const double *v)
{
    if (!sys || !q || !v)
        return grn__fail(it->err, GRN_EINVAL, "NULL system or state");
    if (!sys->accel)
        return grn__fail(it->err, GRN_EINVAL, "system has no acceleration callback");
    if (sys->n != it->n)
        return grn__fail(it->err, GRN_EINVAL,
                         "system has %zu degrees of freedom, integrator was made for %zu",
                         sys->n, it->n);
    return check_ranges(it, sys);
}

int grn_integrator_reset(grn_integrator *it, const grn_system *sys, double t,
                         const double *q, const double *v)
{
    if (!it)
        return GRN_EINVAL;
    int rc = check_system(it, sys, q, v);
    if (rc != GRN_OK)
        return rc;
    if (!isfinite(t))
        return grn__fail(it->err, GRN_EINVAL, "time is not finite");
    it->ready = 0;
    rc = it->type->init(it->ws, sys, &it->stats, t, q, v);
    if (rc != GRN_OK)
        return grn__fail(it->err, rc, "%s: initialisation failed: %s", it->type->name,
                         grn_strerror(rc));
    it->ready = 1;
    grn__clear_error(it->err);
    return GRN_OK;
}

int grn_integrator_step(grn_integrator *it, const grn_system *sys, double *t,
                        double *q, double *v, double *dt)
{
    if (!it)
        return GRN_EINVAL;
    int rc = check_system(it, sys, q, v);
    if (rc != GRN_OK)
        return rc;
    if (!t || !dt)
        return grn__fail(it->err, GRN_EINVAL, "NULL time or step");
    if (!isfinite(*t) || !grn__positive(*dt))
        return grn__fail(it->err, GRN_EINVAL, "time must be finite and the step finite and > 0");
    if (!it->ready)
        return grn__fail(it->err, GRN_ESTATE, "integrator not reset since creation or a failed step");
    rc = it->type->step(it->ws, sys, &it->stats, t, q, v, dt);
    if (rc != GRN_OK) {
        it->ready = 0;
        return grn__fail(it->err, rc, "%s: step failed: %s", it->type->name, grn_strerror(rc));
    }
    return GRN_OK;
}

int grn_integrator_stats_get(const grn_integrator *it, grn_integrator_stats *stats)
{
    if (!it || !stats)
        return GRN_EINVAL;
    *stats = it->stats;
    return GRN_OK;
}

int grn_integrator_set_tolerance(grn_integrator *it, double rtol, double atol)
{
    if (!it)
        return GRN_EINVAL;
    grn__set_tolerance_fn set = grn__integrator_set_tolerance_fn(it->type);
    if (!set)
        return grn__fail(it->err, GRN_EUNSUPPORTED, "%s is a fixed-step method: no tolerance",
                         it->type->name);
    if (!isfinite(rtol) || !isfinite(atol) || rtol < 0.0 || atol < 0.0)
        return grn__fail(it->err, GRN_EINVAL, "tolerances must be finite and >= 0");
    if (rtol == 0.0 && atol == 0.0)
        return grn__fail(it->err, GRN_EINVAL, "rtol and atol are both zero");
    int rc = set(it->ws, rtol, atol);
    if (rc != GRN_OK)
        return grn__fail(it->err, rc, "%s: tolerance rejected: %s", it->type->name,
                         grn_strerror(rc));
    it->rtol = rtol;
    it->atol = atol;
    grn__clear_error(it->err);
    return GRN_OK;
}

int grn_integrator_get_tolerance(const grn_integrator *it, double *rtol, double *atol)
{
    if (!it || !rtol || !atol)
        return GRN_EINVAL;
    if (!grn__integrator_set_tolerance_fn(it->type))
        return GRN_EUNSUPPORTED;
    *rtol = it->rtol;
    *atol = it->atol;
    return GRN_OK;
}
