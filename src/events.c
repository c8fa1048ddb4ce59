/*
 * Located events (sim.h: grn_sim_advance_to_event()). Between two steps the
 * state is interpolated from each dof's q, v and a at both ends (hermite()
 * below); an event's function on it is solved for its root by the Illinois
 * variant of regula falsi, which keeps a bracket and converges
 * superlinearly.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "granular/probe.h"
#include "kernel.h"
#include "sim_internal.h"
#include "sleep.h"

#define ROOT_TOL 1e-13 /* bracket width, in units of the step */
#define ROOT_ITERATIONS 200

/* The search: both ends of the current step and the interpolated state. */
typedef struct search {
    grn_sim *s;
    size_t n;
    const grn_event *ev;
    double t0, t1;
    double *q0, *v0, *a0, *q1, *v1, *a1; /* n_dof each */
    double *qi, *vi, *ai;                 /* the state at a trial time */
    double *g0, *g1;                      /* each event's value at both ends */
    double *block;                        /* the allocation they all live in */
} search;

static void free_search(search *x)
{
    free(x->block);
    free(x->g0);
}

static int alloc_search(search *x)
{
    const size_t nd = x->s->n_dof ? x->s->n_dof : 1;
    x->block = malloc(9 * nd * sizeof(double));
    x->g0 = malloc(2 * x->n * sizeof(double));
    if (!x->block || !x->g0) {
        free_search(x);
        return GRN_ENOMEM;
    }
    double *p = x->block;
    double **arrays[] = {&x->q0, &x->v0, &x->a0, &x->q1, &x->v1, &x->a1, &x->qi, &x->vi, &x->ai};
    for (size_t k = 0; k < 9; k++)
        *arrays[k] = p + k * nd;
    x->g1 = x->g0 + x->n;
    return GRN_OK;
}

/* The state at u = theta h in a step of h from the ends' q, v, a. q: the
 * quintic Hermite of q, v, a, with the basis in theta H0 = 1 - 10 t^3 + 15
 * t^4 - 6 t^5 (q0), H1 = t - 6 t^3 + 8 t^4 - 3 t^5 (h v0), H2 = (t^2 - 3 t^3
 * + 3 t^4 - t^5)/2 (h^2 a0) and their mirror images for the other end
 * (error O(h^6)). v and a: the cubic Hermite of v and a (error O(h^4)),
 * not the derivatives of the quintic: a method of order p returns v and q
 * consistent only to O(h^p), and the quintic's derivative would carry that
 * mismatch as a wiggle within the step (a speed maximum of velocity Verlet
 * would move by 3 % of the step at w h = 0.03). Both are exact for free
 * flight. */
static void hermite(double th, double h, double q0, double v0, double a0, double q1, double v1,
                    double a1, double *q, double *v, double *a)
{
    const double t = th, u = 1.0 - th;
    const double t2 = t * t, t3 = t2 * t, u2 = u * u, u3 = u2 * u;
    const double H0t = u3 * (1.0 + 3.0 * t + 6.0 * t2), H0u = t3 * (1.0 + 3.0 * u + 6.0 * u2);
    const double H1t = t * u3 * (1.0 + 3.0 * t), H1u = u * t3 * (1.0 + 3.0 * u);
    const double H2t = 0.5 * t2 * u3, H2u = 0.5 * u2 * t3;
    *q = H0t * q0 + H0u * q1 + h * (H1t * v0 - H1u * v1) + h * h * (H2t * a0 + H2u * a1);
    /* cubic Hermite: h00 = (1 + 2t) u^2, h10 = t u^2, h01 = t^2 (3 - 2t), h11 = -t^2 u */
    *v = (1.0 + 2.0 * t) * u2 * v0 + h * t * u2 * a0 + t2 * (3.0 - 2.0 * t) * v1 - h * t2 * u * a1;
    *a = 6.0 * t * u * (v1 - v0) / h + u * (1.0 - 3.0 * t) * a0 + t * (3.0 * t - 2.0) * a1;
}

/* The interpolated state at time t0 + th (t1 - t0) into qi, vi, ai. */
static void interpolate(search *x, double th)
{
    const double h = x->t1 - x->t0;
    for (size_t d = 0; d < x->s->n_dof; d++)
        hermite(th, h, x->q0[d], x->v0[d], x->a0[d], x->q1[d], x->v1[d], x->a1[d], &x->qi[d],
                 &x->vi[d], &x->ai[d]);
}

/* d(|v|^2 / 2)/dt of grain g: v . a over its dofs. */
static double speed_rate(const grn_sim *s, size_t g, const double *v, const double *a)
{
    double r = 0.0;
    for (unsigned c = 0; c < s->ndof[g]; c++)
        r += v[s->dof0[g] + c] * a[s->dof0[g] + c];
    return r;
}

static double grain_speed(const grn_sim *s, size_t g, const double *v)
{
    const double *x = v + s->dof0[g];
    return s->ndof[g] == 1 ? fabs(x[0]) : hypot(x[0], x[1]);
}

/* Event e's function at the simulation's current q, v (accelerations a)
 * into *g. GRN_OK, GRN_ENOMEM (a region's energy) or GRN_EUNSTABLE (not
 * finite). */
static int event_value(const grn_sim *s, const grn_event *e, const double *a, double *g)
{
    double z = 0.0;
    int rc = GRN_OK;
    switch (e->kind) {
    case GRN_EVENT_SPEED_MAX:
        z = speed_rate(s, e->index, s->v, a);
        break;
    case GRN_EVENT_CONTACT_CLOSES:
    case GRN_EVENT_CONTACT_OPENS:
        grn__kernel_overlaps(s, e->index, 1, &z);
        break;
    case GRN_EVENT_REGION_ENERGY:
        rc = grn_probe_region_energy(s, e->index, &z);
        z -= e->level;
        break;
    case GRN_EVENT_USER:
        z = e->g(e->ctx, s);
        break;
    }
    if (rc != GRN_OK)
        return rc;
    *g = z;
    return isfinite(z) ? GRN_OK : GRN_EUNSTABLE;
}

/* A failed evaluation as the search's status, with its message. */
static int evaluation_failed(grn_sim *s, int rc)
{
    if (rc == GRN_ENOMEM)
        return grn__fail(s->err, GRN_ENOMEM, "out of memory for a region's energy");
    return grn__sim_fail_unstable(s, "an event function is not finite");
}

/* Whether the values at the ends of the step bracket event e. */
static int crosses(const grn_event *e, double g0, double g1)
{
    int dir = e->direction;
    switch (e->kind) {
    case GRN_EVENT_SPEED_MAX:
    case GRN_EVENT_CONTACT_OPENS:
        dir = -1;
        break;
    case GRN_EVENT_CONTACT_CLOSES:
        dir = 1;
        break;
    default:
        break;
    }
    const int up = g0 < 0.0 && g1 >= 0.0, down = g0 > 0.0 && g1 <= 0.0;
    return dir > 0 ? up : dir < 0 ? down : up || down;
}

/* Event e on the interpolated state at th into *g: the simulation shows
 * that state (q, v and time swapped in) while its function runs. */
static int value_at(search *x, const grn_event *e, double th, double *g)
{
    grn_sim *s = x->s;
    interpolate(x, th);
    double *q = s->q, *v = s->v;
    const double t = s->t;
    s->q = x->qi;
    s->v = x->vi;
    s->t = x->t0 + th * (x->t1 - x->t0);
    const int rc = event_value(s, e, x->ai, g);
    s->q = q;
    s->v = v;
    s->t = t;
    return rc;
}

/* Root of e's function in the step, in units of the step, into *root:
 * Illinois. GRN_OK or the status of a failed evaluation. */
static int locate(search *x, const grn_event *e, double g0, double g1, double *root)
{
    double lo = 0.0, hi = 1.0, flo = g0, fhi = g1;
    int side = 0;
    for (int it = 0; it < ROOT_ITERATIONS && hi - lo > ROOT_TOL; it++) {
        double th = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(th > lo && th < hi))
            th = 0.5 * (lo + hi);
        double f;
        const int rc = value_at(x, e, th, &f);
        if (rc != GRN_OK)
            return rc;
        if (f == 0.0) {
            *root = th;
            return GRN_OK;
        }
        if ((f > 0.0) == (fhi > 0.0)) {
            hi = th, fhi = f;
            if (side == 1)
                flo *= 0.5; /* Illinois: the stale end's value halved */
            side = 1;
        } else {
            lo = th, flo = f;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        }
    }
    *root = 0.5 * (lo + hi);
    return GRN_OK;
}

/* The end state of the step in q1, v1, a1 and each event's value there. */
static int take_end(search *x, double *q, double *v, double *a, double *g)
{
    grn_sim *s = x->s;
    if (s->sleep.sleeping)
        grn__sleep_sync(s);
    int rc = grn__sim_accel_now(s, a);
    if (rc != GRN_OK)
        return grn__sim_fail_unstable(s, "a driver's motion failed or is not finite");
    memcpy(q, s->q, s->n_dof * sizeof(double));
    memcpy(v, s->v, s->n_dof * sizeof(double));
    for (size_t k = 0; k < x->n; k++) {
        rc = event_value(s, &x->ev[k], a, &g[k]);
        if (rc != GRN_OK)
            return evaluation_failed(s, rc);
    }
    return GRN_OK;
}

/* The earliest event in the step just taken, if any, in *hit: 1 found, 0
 * none, or the status of a failed evaluation. */
static int earliest(search *x, grn_event_hit *hit)
{
    int found = 0;
    for (size_t k = 0; k < x->n; k++) {
        const grn_event *e = &x->ev[k];
        if (!crosses(e, x->g0[k], x->g1[k]))
            continue;
        double th, value;
        int rc = locate(x, e, x->g0[k], x->g1[k], &th);
        if (rc == GRN_OK)
            rc = value_at(x, e, th, &value);
        if (rc != GRN_OK)
            return evaluation_failed(x->s, rc);
        const double t = x->t0 + th * (x->t1 - x->t0);
        if (found && !(t < hit->t))
            continue;
        if (e->kind == GRN_EVENT_SPEED_MAX) {
            value = grain_speed(x->s, e->index, x->vi); /* value_at() left the state at th */
            if (!(value > e->level))
                continue;
        } else if (e->kind == GRN_EVENT_REGION_ENERGY) {
            value += e->level;
        }
        hit->event = k;
        hit->t = t;
        hit->value = value;
        hit->t_step[0] = x->t0;
        hit->t_step[1] = x->t1;
        found = 1;
    }
    return found;
}

static int check_event(grn_sim *s, const grn_event *e, size_t k)
{
    if (e->struct_size != sizeof *e)
        return grn__fail(s->err, GRN_EVERSION, "event %zu: grn_event size %zu, expected %zu", k,
                         e->struct_size, sizeof *e);
    size_t count = 0;
    const char *what = "grain";
    switch (e->kind) {
    case GRN_EVENT_SPEED_MAX:
        count = s->n_grains;
        break;
    case GRN_EVENT_CONTACT_CLOSES:
    case GRN_EVENT_CONTACT_OPENS:
        count = s->n_contacts, what = "contact";
        break;
    case GRN_EVENT_REGION_ENERGY:
        count = s->n_regions, what = "region";
        break;
    case GRN_EVENT_USER:
        if (!e->g)
            return grn__fail(s->err, GRN_EINVAL, "event %zu: a user event needs its function", k);
        count = (size_t)-1; /* its index is not used */
        break;
    default:
        return grn__fail(s->err, GRN_EINVAL, "event %zu: unknown kind %d", k, (int)e->kind);
    }
    if (e->index >= count)
        return grn__fail(s->err, GRN_ERANGE, "event %zu: %s %zu: the simulation has %zu", k, what,
                         e->index, count);
    if (!isfinite(e->level) || e->direction < -1 || e->direction > 1)
        return grn__fail(s->err, GRN_EINVAL,
                         "event %zu: level must be finite and direction -1, 0 or +1", k);
    return GRN_OK;
}

static int check_call(grn_sim *s, size_t n, const grn_event *ev, double t_limit,
                      const grn_event_hit *hit)
{
    if (!ev || n == 0 || !hit)
        return grn__fail(s->err, GRN_EINVAL, "an event search needs events (n >= 1) and a hit");
    for (size_t k = 0; k < n; k++) {
        const int rc = check_event(s, &ev[k], k);
        if (rc != GRN_OK)
            return rc;
    }
    if (!isfinite(t_limit) || !(t_limit > s->t))
        return grn__fail(s->err, GRN_EINVAL, "time limit %g s is not after t = %g s", t_limit, s->t);
    return GRN_OK;
}

/* Steps toward t_limit until an event lies in one. 1: found, 0: none, < 0:
 * a status. */
static int run_search(search *x, double t_limit, grn_event_hit *hit)
{
    grn_sim *s = x->s;
    int rc = take_end(x, x->q0, x->v0, x->a0, x->g0);
    while (rc == GRN_OK && s->t < t_limit) {
        const double left = t_limit - s->t;
        x->t0 = s->t;
        rc = grn__sim_step_once(s, left < s->dt * (1.0 + 1e-9) ? left : s->dt);
        if (rc != GRN_OK)
            break;
        x->t1 = s->t;
        rc = take_end(x, x->q1, x->v1, x->a1, x->g1);
        if (rc != GRN_OK)
            break;
        rc = earliest(x, hit);
        if (rc != 0)
            return rc;
        double *swap[3][2] = {{x->q0, x->q1}, {x->v0, x->v1}, {x->a0, x->a1}};
        x->q0 = swap[0][1], x->q1 = swap[0][0];
        x->v0 = swap[1][1], x->v1 = swap[1][0];
        x->a0 = swap[2][1], x->a1 = swap[2][0];
        memcpy(x->g0, x->g1, x->n * sizeof(double));
    }
    return rc;
}

int grn_sim_advance_to_event(grn_sim *s, size_t n, const grn_event *ev, double t_limit,
                             grn_event_hit *hit)
{
    if (!s)
        return GRN_EINVAL;
    int rc = check_call(s, n, ev, t_limit, hit);
    if (rc != GRN_OK)
        return rc;
    rc = grn__sim_begin(s);
    if (rc != GRN_OK)
        return grn__sim_end(s, rc);
    search x;
    memset(&x, 0, sizeof x);
    x.s = s;
    x.n = n;
    x.ev = ev;
    if (alloc_search(&x) != GRN_OK)
        return grn__sim_end(s, grn__fail(s->err, GRN_ENOMEM, "out of memory for an event search"));
    grn_event_hit found;
    rc = run_search(&x, t_limit, &found);
    free_search(&x);
    const int status = grn__sim_end(s, rc < 0 ? rc : GRN_OK);
    if (status != GRN_OK)
        return status;
    if (rc == 0)
        return grn__fail(s->err, GRN_ENOEVENT, "no event before t = %g s", t_limit);
    *hit = found;
    return GRN_OK;
}
