/*
 * Velocity Verlet (kick-drift-kick), the paper's method:
 *   v += a dt/2;  q += v dt;  a = a(q);  v += a dt/2.
 * Second order, symplectic, time reversible. The acceleration at the end of
 * a step is kept for the next one, so each step costs one force evaluation.
 * A velocity-dependent force (damped contacts) is evaluated at the end of
 * the step with the predicted velocity v_{n+1/2} + a_n h/2, which is
 * v_{n+1} to O(h^2): the method stays second order with drag (for forces of
 * q alone the prediction is not read and nothing changes).
 * Steps only the ranges of a sparse system (GRN_INTEGRATOR_SPARSE).
 */
#include "granular/integrator.h"
#include "integrator_internal.h"

/* Workspace: the accelerations a[0 .. n-1], then the predicted velocities. */
static size_t verlet_workspace(size_t n) { return grn__workspace_bytes(0, 2, n); }

static int verlet_init(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                       double t, const double *q, const double *v)
{
    stats->force_evals++;
    return sys->accel(sys->ctx, t, q, v, (double *)ws);
}

/* Half kick and drift; vp receives the predicted end-of-step velocity. */
static void kick_drift(size_t b, size_t e, double *restrict q, double *restrict v,
                       double *restrict vp, const double *restrict a, double half, double h)
{
    for (size_t i = b; i < e; i++) {
        v[i] += half * a[i];
        q[i] += h * v[i];
        vp[i] = v[i] + half * a[i];
    }
}

static void kick(size_t b, size_t e, double *restrict v, const double *restrict a, double half)
{
    for (size_t i = b; i < e; i++)
        v[i] += half * a[i];
}

GRN_VECTOR_BODY int verlet_step_body(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                                     double *t, double *q, double *v, double *dt)
{
    double *a = ws, *vp = a + sys->n;
    const size_t nr = grn__range_count(sys);
    const double h = *dt, half = 0.5 * h;
    size_t b, e;
    for (size_t r = 0; r < nr; r++) {
        grn__range(sys, r, &b, &e);
        kick_drift(b, e, q, v, vp, a, half, h);
    }
    stats->force_evals++;
    int rc = sys->accel(sys->ctx, *t + h, q, vp, a);
    if (rc != GRN_OK)
        return rc;
    for (size_t r = 0; r < nr; r++) {
        grn__range(sys, r, &b, &e);
        kick(b, e, v, a, half);
    }
    *t += h;
    stats->steps++;
    return GRN_OK;
}

GRN_VECTOR_CLONES(int, verlet_step,
                  (void *ws, const grn_system *sys, grn_integrator_stats *stats, double *t,
                   double *q, double *v, double *dt),
                  (ws, sys, stats, t, q, v, dt))

static const grn_integrator_type verlet_type = {
    GRN_INTEGRATOR_TYPE_ABI,
    "verlet",
    2,
    GRN_INTEGRATOR_SYMPLECTIC | GRN_INTEGRATOR_SYMMETRIC | GRN_INTEGRATOR_SPARSE |
        GRN_INTEGRATOR_END_STATE_EVAL,
    verlet_workspace,
    verlet_init,
    verlet_step,
    NULL,
    1u,
    0.0,
};

const grn_integrator_type *const grn_integrator_verlet = &verlet_type;
