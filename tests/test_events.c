/*
 * Located events (sim.h: grn_sim_advance_to_event()): exact times where the
 * motion is free flight, agreement to 1e-12 of the step with an
 * independent dense-output reference (the quintic Hermite of the recorded
 * end states), contact closing against the analytic time within the bound
 * of the force switched on inside the step, region energy levels, and the
 * search's refusals.
 */
#include "test_util.h"

#include "granular/restitution.h"

/* ---- an oscillator: a grain between two walls with linear contacts -------- */

#define OSC_M 1e-3  /* kg */
#define OSC_R 2e-3  /* m */
#define OSC_GAP 1.9e-3 /* wall distance from the grain's centre: z0 = 1e-4 m */
#define OSC_K 1e5   /* N/m, each contact */

typedef struct oscillator {
    grn_network *net;
    grn_sim *sim;
    double omega; /* sqrt(2 k / m) */
} oscillator;

static oscillator oscillator_make(double dt)
{
    oscillator o;
    assert_ok(grn_network_create(&o.net));
    const double x[2] = {1.0, 0.0}, minus_x[2] = {-1.0, 0.0};
    const double left[2] = {-OSC_GAP, 0.0}, right[2] = {OSC_GAP, 0.0}, centre[2] = {0.0, 0.0};
    size_t wl, wr, g, region;
    assert_ok(grn_network_add_wall(o.net, left, x, &wl));
    assert_ok(grn_network_add_wall(o.net, right, minus_x, &wr));
    assert_ok(grn_network_add_grain(o.net, OSC_M, OSC_R, centre, x, &g));
    grn_force_law law;
    assert_ok(grn_force_law_linear(OSC_K, &law));
    assert_ok(grn_network_add_contact(o.net, wl, g, &law, NULL));
    assert_ok(grn_network_add_contact(o.net, g, wr, &law, NULL));
    assert_ok(grn_network_add_region(o.net, "ball", 1, &g, &region));
    grn_sim_options opt = GRN_SIM_OPTIONS_INIT;
    opt.dt = dt;
    assert_ok(grn_sim_create(&o.sim, o.net, &opt));
    o.omega = sqrt(2.0 * OSC_K / OSC_M);
    return o;
}

static void oscillator_free(oscillator *o)
{
    grn_sim_destroy(o->sim);
    grn_network_destroy(o->net);
}

/* The grain's recorded states, one per step (an observer). */
typedef struct recording {
    size_t n, cap;
    double t[4096], q[4096], v[4096];
} recording;

static int record_grain(void *ctx, const grn_sim *sim)
{
    recording *r = ctx;
    if (r->n == r->cap)
        return GRN_ENOMEM;
    double u[2], v[2];
    assert_ok(grn_sim_time(sim, &r->t[r->n]));
    assert_ok(grn_sim_displacement(sim, 2, u));
    assert_ok(grn_sim_velocity(sim, 2, v));
    r->q[r->n] = u[0];
    r->v[r->n] = v[0];
    r->n++;
    return GRN_OK;
}

/* The test's own dense output in the power basis: q the quintic with q,
 * q', q'' at both ends (a = -2 k q / m, the oscillator's law), v the cubic
 * with v, v' at both ends; which = 0: q, 1: v, 2: dv/dt, at s in [0, h]. */
static double reference_dense(const recording *r, size_t k, double s, int which)
{
    const double h = r->t[k + 1] - r->t[k];
    const double w2 = 2.0 * OSC_K / OSC_M;
    const double q0 = r->q[k], v0 = r->v[k], a0 = -w2 * q0;
    const double q1 = r->q[k + 1], v1 = r->v[k + 1], a1 = -w2 * q1;
    if (which == 0) {
        /* q(s) = q0 + v0 s + a0 s^2/2 + c3 s^3 + c4 s^4 + c5 s^5, the three
         * conditions at s = h solved in closed form */
        const double A = (q1 - q0 - v0 * h - 0.5 * a0 * h * h) / (h * h * h);
        const double B = (v1 - v0 - a0 * h) / (h * h);
        const double C = (a1 - a0) / h;
        const double c3 = 10.0 * A - 4.0 * B + 0.5 * C;
        const double c4 = (-15.0 * A + 7.0 * B - C) / h;
        const double c5 = (6.0 * A - 3.0 * B + 0.5 * C) / (h * h);
        return q0 + s * (v0 + s * (0.5 * a0 + s * (c3 + s * (c4 + s * c5))));
    }
    /* v(s) = v0 + a0 s + d2 s^2 + d3 s^3 */
    const double d2 = (3.0 * (v1 - v0) / h - 2.0 * a0 - a1) / h;
    const double d3 = (2.0 * (v0 - v1) / h + a0 + a1) / (h * h);
    if (which == 1)
        return v0 + s * (a0 + s * (d2 + s * d3));
    return a0 + s * (2.0 * d2 + s * 3.0 * d3);
}

/* The speed maximum of the oscillator (x = X0 cos(w t), from rest at X0)
 * agrees with the bisected root of the reference dense output's v a to
 * 1e-12 of the step, and with the physics (w t = pi/2) to Verlet's phase
 * error, (w h)^2/24 of the time per unit time, and the interpolation's,
 * O((w h)^4) of the step. */
static void test_speed_maximum_matches_the_dense_output(void **state)
{
    (void)state;
    const double dt = 2e-6; /* w h = 0.028 */
    oscillator o = oscillator_make(dt);
    const double x0[2] = {5e-5, 0.0};
    assert_ok(grn_sim_set_displacement(o.sim, 2, x0));
    recording *r = test_calloc(1, sizeof *r);
    r->cap = 4096;
    grn_observer obs = GRN_OBSERVER_INIT;
    obs.step = record_grain;
    obs.ctx = r;
    size_t id;
    assert_ok(grn_sim_add_observer(o.sim, &obs, &id));
    r->t[0] = 0.0, r->q[0] = x0[0], r->v[0] = 0.0, r->n = 1;
    grn_event ev = GRN_EVENT_INIT;
    ev.kind = GRN_EVENT_SPEED_MAX;
    ev.index = 2;
    ev.level = 1e-3 * x0[0] * o.omega;
    grn_event_hit hit;
    assert_ok(grn_sim_advance_to_event(o.sim, 1, &ev, 1.0, &hit));
    assert_int_equal(hit.event, 0);
    /* the step of the hit is the last recorded one */
    const size_t k = r->n - 2;
    assert_true(r->t[k] == hit.t_step[0] && r->t[k + 1] == hit.t_step[1]);
    const double h = hit.t_step[1] - hit.t_step[0];
    double lo = 0.0, hi = h;
    for (int it = 0; it < 200; it++) {
        const double mid = 0.5 * (lo + hi);
        const double g = reference_dense(r, k, mid, 1) * reference_dense(r, k, mid, 2);
        if (g > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    assert_near(hit.t - hit.t_step[0], 0.5 * (lo + hi), 1e-12 * h);
    assert_near(hit.value, fabs(reference_dense(r, k, hit.t - hit.t_step[0], 1)),
                1e-12 * hit.value);
    const double t_exact = 0.5 * 3.14159265358979323846 / o.omega, wh = o.omega * dt;
    assert_near(hit.t, t_exact, wh * wh / 24.0 * t_exact * 1.5 + 1e-12 * dt);
    assert_ok(grn_sim_remove_observer(o.sim, id));
    test_free(r);
    oscillator_free(&o);
}

/* The grain's displacement: a user event function. */
static double displacement_of_the_ball(void *ctx, const grn_sim *sim)
{
    (void)ctx;
    double u[2];
    assert_ok(grn_sim_displacement(sim, 2, u));
    return u[0];
}

/* The oscillator's displacement passing through 0 (a user event) agrees
 * with the bisected root of the reference quintic to 1e-12 of the step. */
static void test_position_crossing_matches_the_dense_output(void **state)
{
    (void)state;
    oscillator o = oscillator_make(2e-6);
    const double x0[2] = {5e-5, 0.0};
    assert_ok(grn_sim_set_displacement(o.sim, 2, x0));
    recording *r = test_calloc(1, sizeof *r);
    r->cap = 4096;
    grn_observer obs = GRN_OBSERVER_INIT;
    obs.step = record_grain;
    obs.ctx = r;
    assert_ok(grn_sim_add_observer(o.sim, &obs, NULL));
    r->t[0] = 0.0, r->q[0] = x0[0], r->v[0] = 0.0, r->n = 1;
    grn_event ev = GRN_EVENT_INIT;
    ev.g = displacement_of_the_ball;
    ev.direction = -1;
    grn_event_hit hit;
    assert_ok(grn_sim_advance_to_event(o.sim, 1, &ev, 1.0, &hit));
    const size_t k = r->n - 2;
    const double h = hit.t_step[1] - hit.t_step[0];
    double lo = 0.0, hi = h;
    for (int it = 0; it < 200; it++) {
        const double mid = 0.5 * (lo + hi);
        if (reference_dense(r, k, mid, 0) > 0.0)
            lo = mid;
        else
            hi = mid;
    }
    assert_near(hit.t - hit.t_step[0], 0.5 * (lo + hi), 1e-12 * h);
    assert_near(hit.value, 0.0, 1e-12 * x0[0]);
    test_free(r);
    oscillator_free(&o);
}

/* A user event on free flight is exact: a grain flying at v crosses X at
 * X / v to 1e-12 of the step (the interpolant is exact for linear motion). */
static double crossing(void *ctx, const grn_sim *sim)
{
    double u[2];
    assert_ok(grn_sim_displacement(sim, 0, u));
    return u[0] - *(const double *)ctx;
}

static void test_user_event_in_free_flight_is_exact(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double p[2] = {0.0, 0.0}, x[2] = {1.0, 0.0};
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, p, x, NULL));
    grn_sim_options opt = GRN_SIM_OPTIONS_INIT;
    opt.dt = 1e-3;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &opt));
    const double v[2] = {0.37, 0.0};
    assert_ok(grn_sim_set_velocity(sim, 0, v));
    double X = 0.123456;
    grn_event ev = GRN_EVENT_INIT;
    ev.g = crossing;
    ev.ctx = &X;
    ev.direction = 1;
    grn_event_hit hit;
    assert_ok(grn_sim_advance_to_event(sim, 1, &ev, 10.0, &hit));
    /* the step ends' positions carry the round-off of one addition per
     * step: n ulps after n steps */
    const double n_steps = X / v[0] / opt.dt;
    assert_near(hit.t, X / v[0], 1e-12 * opt.dt + n_steps * 2.0 * DBL_EPSILON * X / v[0]);
    assert_true(hit.t_step[0] <= hit.t && hit.t <= hit.t_step[1]);
    double t_now;
    assert_ok(grn_sim_time(sim, &t_now));
    assert_true(t_now == hit.t_step[1]);
    /* falling through: not in the rising direction; nothing before the limit */
    ev.direction = -1;
    X = 0.5;
    assert_status(grn_sim_advance_to_event(sim, 1, &ev, 2.0, &hit), GRN_ENOEVENT);
    assert_ok(grn_sim_time(sim, &t_now));
    assert_true(t_now == 2.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Two grains close a gap: the contact-closing event is at gap / v within
 * the bound of the Hertz force switched on inside the step (the motion
 * leaves the straight line by at most (k/m_eff) (v h)^{3/2} h^2 / 2 there),
 * and the opening event at the Hertz contact time 3.218 (m_eff^2 / (k^2 v))
 * ^{1/5} (grn_restitution_hertz()) within Verlet's error. */
static void test_contact_events_of_a_collision(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec c = GRN_CHAIN_SPEC_INIT;
    c.n = 2;
    size_t chain;
    assert_ok(grn_chain_add(net, &c, &chain));
    grn_sim_options opt = GRN_SIM_OPTIONS_INIT;
    opt.dt = 1e-9;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &opt));
    const double gap = 3e-8, vimp = 0.1;
    const double u[2] = {-gap, 0.0}, v[2] = {vimp, 0.0};
    assert_ok(grn_sim_set_displacement(sim, 0, u));
    assert_ok(grn_sim_set_velocity(sim, 0, v));
    grn_event ev[2] = {GRN_EVENT_INIT, GRN_EVENT_INIT};
    ev[0].kind = GRN_EVENT_CONTACT_CLOSES;
    ev[1].kind = GRN_EVENT_CONTACT_OPENS;
    grn_event_hit hit;
    assert_ok(grn_sim_advance_to_event(sim, 2, ev, 1e-3, &hit));
    assert_int_equal(hit.event, 0);
    const double m_eff = 0.5 * c.mass, k = c.law.params[0], h = opt.dt;
    const double bound = k / m_eff * pow(vimp * h, 1.5) * h * h / 2.0 / vimp;
    assert_near(hit.t, gap / vimp, bound + 1e-12 * h + 8.0 * DBL_EPSILON * gap / vimp);
    const double t_close = hit.t;
    assert_ok(grn_sim_advance_to_event(sim, 2, ev, 1e-3, &hit));
    assert_int_equal(hit.event, 1);
    double t_contact, z_max;
    assert_ok(grn_restitution_hertz(k, m_eff, vimp, &t_contact, &z_max));
    /* Verlet's error in the contact time, of order (h / t_c)^2 t_c, and the
     * closing time's bound above */
    assert_near(hit.t - t_close, t_contact, 10.0 * h * h / t_contact + 2.0 * bound + 1e-12 * h);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A region's energy crossing a level: located where the interpolated energy
 * equals it, inside a step whose ends bracket it. */
static int record_energy(void *ctx, const grn_sim *sim)
{
    double *e = ctx;
    e[0] = e[1];
    return grn_probe_region_energy(sim, 0, &e[1]);
}

static void test_region_energy_level(void **state)
{
    (void)state;
    oscillator o = oscillator_make(2e-6);
    /* energy of the ball's region: its kinetic energy and half of each
     * wall contact's; started moving at the centre, it falls as the ball
     * presses into a wall */
    const double v[2] = {0.05, 0.0};
    assert_ok(grn_sim_set_velocity(o.sim, 2, v));
    double e0;
    assert_ok(grn_probe_region_energy(o.sim, 0, &e0));
    double ends[2] = {e0, e0};
    grn_observer obs = GRN_OBSERVER_INIT;
    obs.step = record_energy;
    obs.ctx = ends;
    assert_ok(grn_sim_add_observer(o.sim, &obs, NULL));
    grn_event ev = GRN_EVENT_INIT;
    ev.kind = GRN_EVENT_REGION_ENERGY;
    /* it falls by k x^2 / 2, at most half the kinetic energy */
    ev.level = e0 - 0.25 * 0.5 * OSC_M * v[0] * v[0];
    ev.direction = -1;
    grn_event_hit hit;
    assert_ok(grn_sim_advance_to_event(o.sim, 1, &ev, 1.0, &hit));
    assert_true(ends[0] > ev.level && ends[1] <= ev.level);
    assert_near(hit.value, ev.level, 1e-12 * e0);
    oscillator_free(&o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_speed_maximum_matches_the_dense_output),
        cmocka_unit_test(test_position_crossing_matches_the_dense_output),
        cmocka_unit_test(test_user_event_in_free_flight_is_exact),
        cmocka_unit_test(test_contact_events_of_a_collision),
        cmocka_unit_test(test_region_energy_level),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
