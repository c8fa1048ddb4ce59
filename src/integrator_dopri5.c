/*
 * Dormand-Prince 5(4) with adaptive step size, for y = (q, v),
 * y' = (v, a(t, q, v)).
 *
 * Tableau: J. R. Dormand and P. J. Prince, "A family of embedded Runge-Kutta
 * formulae", J. Comput. Appl. Math. 6 (1980) 19-26 (RK5(4)7M); as printed in
 * E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary Differential
 * Equations I, 2nd ed., Springer 1993, Table II.5.2. The step is advanced
 * with the fifth-order weights (local extrapolation); the seventh stage is
 * evaluated at the new state, so it is the next step's first (FSAL): six
 * force evaluations per attempted step.
 *
 * Error control (Hairer-Norsett-Wanner, Sec. II.4): the difference of the
 * fifth- and fourth-order solutions e is measured as
 *     err = sqrt( (1/2n) sum_i (e_i / sc_i)^2 ),  sc_i = atol + rtol max(|y_i|, |y_i'|).
 * The step is accepted when err <= 1. The next step is
 *     h' = h min(FAC_MAX, max(FAC_MIN, SAFETY err^(-1/5))),
 * with the growth capped at 1 right after a rejection; a rejected step is
 * retried with h' until one is accepted. The exponent 1/5 is 1/(4 + 1), the
 * order of the embedded error estimate plus one.
 *
 * A sparse system is stepped over its ranges only; the error norm still
 * divides by 2n, since a degree of freedom at rest or in free flight has no
 * error, so sparse and dense stepping choose the same steps.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "integrator_internal.h"

#define STAGES 7
#define SAFETY 0.9
#define FAC_MIN 0.2
#define FAC_MAX GRN__DOPRI5_FAC_MAX

static const double dp_c[STAGES] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};

/* Row s holds a_{s,j} for j < s; row 6 is the fifth-order weights b. */
static const double dp_a[STAGES][STAGES - 1] = {
    {0},
    {1.0 / 5.0},
    {3.0 / 40.0, 9.0 / 40.0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
};

/* Fifth- minus fourth-order weights, b_j - b*_j. */
static const double dp_e[STAGES] = {
    71.0 / 57600.0,      0.0,           -71.0 / 16695.0, 71.0 / 1920.0,
    -17253.0 / 339200.0, 22.0 / 525.0,  -1.0 / 40.0,
};

typedef struct dopri5_ws {
    double rtol, atol;
    int tol_set;  /* 0 in a zero-filled workspace: use the defaults */
    double data[]; /* V[7], A[7] (stage velocities and accelerations), qs: 15 n */
} dopri5_ws;

enum { DP_V = 0, DP_A = STAGES, DP_QS = 2 * STAGES, DP_ARRAYS };

static size_t dopri5_workspace(size_t n)
{
    return grn__workspace_bytes(offsetof(dopri5_ws, data), DP_ARRAYS, n);
}

static int dopri5_set_tolerance(void *ws, double rtol, double atol)
{
    dopri5_ws *w = ws;
    w->rtol = rtol;
    w->atol = atol;
    w->tol_set = 1;
    return GRN_OK;
}

static double *stage_v(dopri5_ws *w, size_t n, int s) { return w->data + (DP_V + s) * n; }
static double *stage_a(dopri5_ws *w, size_t n, int s) { return w->data + (DP_A + s) * n; }

static int dopri5_init(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                       double t, const double *q, const double *v)
{
    dopri5_ws *w = ws;
    const size_t n = sys->n;
    memcpy(stage_v(w, n, 0), v, n * sizeof(double));
    stats->force_evals++;
    return sys->accel(sys->ctx, t, q, v, stage_a(w, n, 0));
}

/* Stages 2..7 of a step of size h from (t, q, v); stage 1 is in place. On
 * return the stage-7 position (the new q) is in qs. */
static int run_stages(dopri5_ws *w, const grn_system *sys, grn_integrator_stats *stats,
                      double t, const double *q, double h)
{
    const size_t n = sys->n;
    double *qs = w->data + DP_QS * n;
    size_t b, e;
    for (int s = 1; s < STAGES; s++) {
        double *vs = stage_v(w, n, s);
        for (size_t r = 0; r < grn__range_count(sys); r++) {
            grn__range(sys, r, &b, &e);
            for (size_t i = b; i < e; i++) {
                double dq = 0.0, dv = 0.0;
                for (int j = 0; j < s; j++) {
                    dq += dp_a[s][j] * stage_v(w, n, j)[i];
                    dv += dp_a[s][j] * stage_a(w, n, j)[i];
                }
                qs[i] = q[i] + h * dq;
                vs[i] = stage_v(w, n, 0)[i] + h * dv;
            }
        }
        stats->force_evals++;
        int rc = sys->accel(sys->ctx, t + dp_c[s] * h, qs, vs, stage_a(w, n, s));
        if (rc != GRN_OK)
            return rc;
    }
    return GRN_OK;
}

static double scaled_sq(double e, double y0, double y1, double rtol, double atol)
{
    double r = e / (atol + rtol * fmax(fabs(y0), fabs(y1)));
    return r * r;
}

/* The scaled RMS error of the step just computed (NaN if non-finite). */
static double error_norm(dopri5_ws *w, const grn_system *sys, const double *q, double h,
                         double rtol, double atol)
{
    const size_t n = sys->n;
    const double *qs = w->data + DP_QS * n;
    const double *v0 = stage_v(w, n, 0), *v1 = stage_v(w, n, STAGES - 1);
    double sum = 0.0;
    size_t b, e;
    for (size_t r = 0; r < grn__range_count(sys); r++) {
        grn__range(sys, r, &b, &e);
        for (size_t i = b; i < e; i++) {
            double eq = 0.0, ev = 0.0;
            for (int j = 0; j < STAGES; j++) {
                eq += dp_e[j] * stage_v(w, n, j)[i];
                ev += dp_e[j] * stage_a(w, n, j)[i];
            }
            sum += scaled_sq(h * eq, q[i], qs[i], rtol, atol);
            sum += scaled_sq(h * ev, v0[i], v1[i], rtol, atol);
        }
    }
    return sqrt(sum / (double)(2 * n));
}

static double step_factor(double err, double fac_max)
{
    if (!(err > 0.0))
        return fac_max; /* zero error; NaN is handled by the caller */
    return fmin(fac_max, fmax(FAC_MIN, SAFETY * pow(err, -0.2)));
}

static int dopri5_step(void *ws, const grn_system *sys, grn_integrator_stats *stats,
                       double *t, double *q, double *v, double *dt)
{
    dopri5_ws *w = ws;
    const size_t n = sys->n;
    const double rtol = w->tol_set ? w->rtol : GRN_INTEGRATOR_DEFAULT_RTOL;
    const double atol = w->tol_set ? w->atol : GRN_INTEGRATOR_DEFAULT_ATOL;
    double h = *dt, fac_max = FAC_MAX;
    for (;;) {
        int rc = run_stages(w, sys, stats, *t, q, h);
        if (rc != GRN_OK)
            return rc;
        double err = error_norm(w, sys, q, h, rtol, atol);
        if (err <= 1.0) {
            grn__copy_ranges(sys, q, w->data + DP_QS * n);
            grn__copy_ranges(sys, v, stage_v(w, n, STAGES - 1));
            grn__copy_ranges(sys, stage_v(w, n, 0), v);
            grn__copy_ranges(sys, stage_a(w, n, 0), stage_a(w, n, STAGES - 1));
            *t += h;
            double next = h * step_factor(err, fac_max);
            *dt = isfinite(next) ? next : h;
            stats->steps++;
            return GRN_OK;
        }
        stats->rejected++;
        h *= isnan(err) ? FAC_MIN : step_factor(err, 1.0);
        fac_max = 1.0;
        if (!(h > 16.0 * DBL_EPSILON * fabs(*t)) || !(h >= DBL_MIN))
            return GRN_EUNSTABLE; /* the step size collapsed */
    }
}

static const grn_integrator_type dopri5_type = {
    GRN_INTEGRATOR_TYPE_ABI, "dopri5", 5,
    GRN_INTEGRATOR_ADAPTIVE | GRN_INTEGRATOR_SPARSE | GRN_INTEGRATOR_END_STATE_EVAL,
    dopri5_workspace,        dopri5_init, dopri5_step, dopri5_set_tolerance, 7u,
    FAC_MAX, /* the growth at zero error */
};

const grn_integrator_type *const grn_integrator_dopri5 = &dopri5_type;
