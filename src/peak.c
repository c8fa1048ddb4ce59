/*
 * grn_sim_advance_to_peak() (sim.h), written on the public API: an observer
 * watches the grain's speed after every step and ends the stepping call one
 * step after its first maximum; a parabola through the last three samples
 * locates the peak between steps.
 */
#include <math.h>
#include <stddef.h>

#include "granular/sim.h"

typedef struct peak_watch {
    size_t grain;
    double threshold;  /* speeds below this are round-off ripples */
    double t[3], y[3]; /* the last three samples, oldest first */
    int samples;
    int found;
} peak_watch;

/* Speed of grain g from a state view: |v| along its axis or in the plane. */
static double view_speed(const grn_state_view *view, size_t g)
{
    const double *x = view->v + view->dof0[g];
    return view->ndof[g] == 1 ? fabs(x[0]) : hypot(x[0], x[1]);
}

static double largest_speed(const grn_state_view *view)
{
    double m = 0.0;
    for (size_t g = 0; g < view->n_grains; g++) {
        const double sp = view_speed(view, g);
        m = sp > m ? sp : m;
    }
    return m;
}

static int watch_speed(void *ctx, const grn_sim *sim)
{
    peak_watch *w = ctx;
    grn_state_view view;
    double t;
    if (grn_sim_state_view(sim, &view) != GRN_OK || grn_sim_time(sim, &t) != GRN_OK)
        return GRN_EINVAL;
    w->t[0] = w->t[1], w->y[0] = w->y[1];
    w->t[1] = w->t[2], w->y[1] = w->y[2];
    w->t[2] = t, w->y[2] = view_speed(&view, w->grain);
    w->samples += w->samples < 3;
    w->found = w->samples == 3 && w->y[1] > w->threshold && w->y[2] < w->y[1] && w->y[1] >= w->y[0];
    return w->found ? GRN_OBSERVER_STOP : GRN_OK;
}

/* Vertex of the parabola through (t0, y0), (t1, y1), (t2, y2), t0 < t1 < t2,
 * y1 the largest: time and value of the maximum; (t1, y1) itself when the
 * parabola has no finite maximum (no curvature, or a step too short to
 * change the time: t0 == t1 or t1 == t2). */
static void parabola_peak(const double t[3], const double y[3], double *tp, double *yp)
{
    *tp = t[1];
    *yp = y[1];
    double h0 = t[1] - t[0], h1 = t[2] - t[1];
    if (!(h0 > 0.0 && h1 > 0.0))
        return;
    double d0 = (y[1] - y[0]) / h0, d1 = (y[2] - y[1]) / h1;
    double curv = (d1 - d0) / (h0 + h1); /* half the second derivative */
    if (!(curv < 0.0))
        return;
    double slope1 = (d0 * h1 + d1 * h0) / (h0 + h1); /* derivative at t1 */
    double dt = -slope1 / (2.0 * curv);
    const double t_vertex = t[1] + dt, y_vertex = y[1] + slope1 * dt + curv * dt * dt;
    if (isfinite(t_vertex) && isfinite(y_vertex)) {
        *tp = t_vertex;
        *yp = y_vertex;
    }
}

/* Whole steps of dt until the time is at or past t_limit or *found: the
 * limit is a time to give up at, not one to land on, so no step is
 * shortened (a step too long for the method shows as an unstable run, not
 * as a quiet short step). An adaptive method's steps change size: its count
 * is taken again after each call. */
static int steps_past(grn_sim *sim, double t_limit, const int *found)
{
    double t, dt;
    grn_sim_time(sim, &t);
    while (t < t_limit && !*found) {
        grn_sim_dt(sim, &dt);
        const double left = ceil((t_limit - t) / dt);
        const unsigned long long n = left < 1.0 ? 1 : left < 0x1p62 ? (unsigned long long)left : 1ULL << 62;
        const int rc = grn_sim_step(sim, n);
        if (rc != GRN_OK)
            return rc;
        grn_sim_time(sim, &t);
    }
    return GRN_OK;
}

int grn_sim_advance_to_peak(grn_sim *sim, size_t g, double t_limit, double *t_peak,
                            double *v_peak)
{
    if (!sim)
        return GRN_EINVAL;
    size_t n_grains = 0;
    double t_now = 0.0;
    grn_state_view view;
    grn_sim_grain_count(sim, &n_grains);
    grn_sim_time(sim, &t_now);
    grn_sim_state_view(sim, &view);
    if (g >= n_grains)
        return grn_sim_set_error(sim, GRN_ERANGE, "grain %zu: the simulation has %zu grains", g,
                                 n_grains);
    if (!isfinite(t_limit) || !(t_limit > t_now))
        return grn_sim_set_error(sim, GRN_EINVAL, "time limit %g s is not after t = %g s", t_limit,
                                 t_now);
    peak_watch w = {g, 1e-6 * largest_speed(&view), {0.0, 0.0, t_now}, {0.0, 0.0, 0.0}, 1, 0};
    w.y[2] = view_speed(&view, g);
    grn_observer o = GRN_OBSERVER_INIT;
    o.step = watch_speed;
    o.ctx = &w;
    size_t id;
    int rc = grn_sim_add_observer(sim, &o, &id);
    if (rc != GRN_OK)
        return rc;
    rc = steps_past(sim, t_limit, &w.found);
    grn_sim_remove_observer(sim, id);
    if (rc != GRN_OK)
        return rc;
    if (!w.found)
        return grn_sim_set_error(sim, GRN_ENOEVENT,
                                 "grain %zu reached no speed maximum before t = %g s", g, t_limit);
    double tp, yp;
    parabola_peak(w.t, w.y, &tp, &yp);
    if (t_peak)
        *t_peak = tp;
    if (v_peak)
        *v_peak = yp;
    return GRN_OK;
}
