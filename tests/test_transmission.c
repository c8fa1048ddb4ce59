/*
 * The transmission measurement (transmission.h): a straight chain passes
 * the whole wave, the paper's Y in a fixed window gives what the Y scene
 * gives, a case that settles late is unsettled under a short cap and
 * settled under a long one (at the value a longer run confirms), a launch
 * callback is the striker when it strikes, and the reasons are named.
 *
 * Where a tolerance is not round-off it is derived in the test's comment.
 */
#include "granular/granular.h"
#include "test_util.h"

/* Two chains of the paper's grains on one line: chain a (n_a grains)
 * along -x from the origin, chain b (n_b grains) along +x, its grain 1
 * touching a's grain 1. Regions "a" and "b". */
static grn_network *straight_line(size_t n_a, size_t n_b, size_t *a, size_t *b)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec s = GRN_CHAIN_SPEC_INIT;
    s.n = n_a;
    s.axis[0] = -1.0;
    s.origin[0] = TU_DIAMETER;
    s.region = "a";
    assert_ok(grn_chain_add(net, &s, a));
    grn_chain_spec t = GRN_CHAIN_SPEC_INIT;
    t.n = n_b;
    t.origin[0] = 0.0;
    t.attach_to = tu_chain_grain(net, *a, 1);
    t.region = "b";
    assert_ok(grn_chain_add(net, &t, b));
    return net;
}

static size_t region_of(const grn_network *net, const char *name)
{
    size_t r = 0;
    assert_ok(grn_network_find_region(net, name, &r));
    return r;
}

/* The symmetric Y's options for a scene (MC, TBC, BBC; grain 0 the junction). */
static grn_transmission_options y_options(const grn_yjunction_layout *y, grn_yjunction_scene scene)
{
    grn_yjunction_roles roles;
    assert_ok(grn_yjunction_scene_roles(scene, &roles));
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    o.n_incident = roles.n_incident;
    for (size_t k = 0; k < roles.n_incident; k++)
        o.incident[k] = y->chain[roles.incident[k]];
    o.n_ports = roles.n_output;
    for (size_t k = 0; k < roles.n_output; k++)
        o.port[k] = y->region[roles.output[k]];
    o.junction_region = y->junction_region;
    return o;
}

static grn_transmission_result measure(grn_sim *sim, const grn_network *net,
                                       const grn_transmission_options *o)
{
    grn_transmission_result r = GRN_TRANSMISSION_RESULT_INIT;
    int rc = grn_transmission_measure(sim, net, o, &r);
    if (rc != GRN_OK)
        print_error("%s\n", grn_sim_last_error(sim));
    assert_int_equal(rc, GRN_OK);
    return r;
}

/*
 * A straight chain built of two chains: the joint is a contact like every
 * other, so the wave crosses it whole. gamma_T = 1 - gamma_R + (E(t_end) -
 * E(t0)) / E^I; the energy change is within 2 energy_error E0 with E0 / E^I
 * below 1.01 (the leading wave carries > 99 % of the striker's energy), and
 * gamma_R is what is still behind the joint: at most the tolerance once
 * the partition has settled (nothing moves toward the joint).
 */
static void test_straight_chain_transmits_everything(void **state)
{
    (void)state;
    size_t a, b;
    grn_network *net = straight_line(60, 100, &a, &b);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    o.n_incident = 1;
    o.incident[0] = a;
    o.n_ports = 1;
    o.port[0] = region_of(net, "b");
    grn_transmission_result r = measure(sim, net, &o);
    assert_int_equal(r.settled, 1);
    assert_int_equal(r.reasons, 0);
    assert_int_equal(r.n_ports, 1);
    assert_near(r.gamma_t, r.gamma_port[0], 0.0);
    assert_near(r.gamma_t, 1.0, o.tolerance + 2.0 * 1.01 * r.energy_error);
    assert_below(fabs(r.gamma_r), o.tolerance);
    assert_near(r.gamma_j, 0.0, 0.0);
    assert_below(fabs(r.gamma_d), 1e-15); /* Hertz: nothing dissipates */
    /* it stops at the first steady window after the wave crossed: a wave
     * needs about a tau per grain to the joint (30 grains), about 5 more
     * until its tail has crossed, then the 10 tau window: 45 tau, 60 with a
     * margin (a wave leaving the joint taken for one coming in holds it
     * until it has passed grain 40 of b, 40 tau later) */
    assert_true(r.t_end_tau > 30.0 && r.t_end_tau < 60.0);
    assert_near(r.t_end_tau, (r.t_end - r.t0) / r.tau, 1e-12 * r.t_end_tau);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* An output chain of 10 grains: the wave reaches its far end (about 40 tau
 * after t0) before the partition can be steady over a window (48 tau with
 * a long one), so the run stops there, unsettled, and says why. */
static void test_a_far_end_stops_the_run(void **state)
{
    (void)state;
    size_t a, b;
    grn_network *net = straight_line(60, 10, &a, &b);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    o.n_incident = 1;
    o.incident[0] = a;
    o.n_ports = 1;
    o.port[0] = region_of(net, "b");
    grn_transmission_result r = measure(sim, net, &o);
    assert_int_equal(r.settled, 0);
    assert_true((r.reasons & GRN_TRANSMISSION_FAR_END) != 0);
    assert_true(r.far_end_fraction > o.tolerance);
    assert_true(r.t_end_tau < 48.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/*
 * The paper's Y in the paper's fixed window, axial model: the definitions of
 * t0, E^I, gamma_T, gamma_R and gamma_J are the scene's. The runs differ
 * only in the step sequence: the scene shortens one step at t_end - 10 tau
 * to read its drift, so the trajectories part by one step's local error
 * and the shares by no more than the energy error each run reports (both
 * are the integrator's O(dt^2) error over E^I, E0 / E^I < 1.01).
 */
static void test_fixed_window_is_the_y_scene(void **state)
{
    (void)state;
    const grn_yjunction_scene scenes[] = {GRN_YJUNCTION_PLUS, GRN_YJUNCTION_MINUS};
    for (size_t s = 0; s < 2; s++) {
        grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
        grn_network *net = tu_paper_y(60.0, &y);
        grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
        so.scene = scenes[s];
        so.model = GRN_SCENE_MODEL_AXIAL;
        grn_scene_result sr = GRN_SCENE_RESULT_INIT;
        assert_ok(grn_scene_measure(net, &y, &so, &sr, NULL, 0));
        grn_sim *sim = tu_sim(net, so.dt, GRN_MODEL_AXIAL);
        grn_transmission_options o = y_options(&y, scenes[s]);
        o.fixed_tau = so.settle_tau;
        grn_transmission_result r = measure(sim, net, &o);
        const double tol = 1.01 * (sr.energy_error + r.energy_error) + 1e-12;
        assert_near(r.t0, sr.t0, 0.0);
        assert_near(r.e_incident, sr.e_incident, 1e-12 * sr.e_incident);
        assert_near(r.t_end, sr.t_end, 4.0 * DBL_EPSILON * sr.t_end);
        assert_near(r.gamma_t, sr.gamma_t, tol);
        assert_near(r.gamma_r, sr.gamma_r, tol);
        assert_near(r.gamma_j, sr.gamma_j, tol);
        for (size_t k = 0; k < r.n_ports; k++) {
            grn_yjunction_roles roles;
            grn_yjunction_scene_roles(scenes[s], &roles);
            assert_near(r.gamma_port[k] * r.e_incident, sr.e_chain[roles.output[k]],
                        tol * r.e_incident);
        }
        grn_sim_destroy(sim);
        grn_network_destroy(net);
    }
}

/*
 * 30 degrees "+": after the junction collision (about 50 tau after t0)
 * 5.6e-4 of E^I stays in the branches for 20 tau, moving toward the
 * junction, and crosses into the main chain between 66 and 75 tau. The
 * partition is flat to 1e-5 over the window before that, so only the
 * energy on its way in tells that it has not settled. A cap of 60 tau must
 * end unsettled; the default cap must end settled, at least 75 tau after
 * t0, where the transmission is within the tolerance of a run four times
 * as long.
 */
static void test_a_late_settling_case_is_caught(void **state)
{
    (void)state;
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 30.0;
    yo.n_main = 200;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = NULL;
    assert_ok(grn_yjunction_build(&net, &yo, &y));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_transmission_options o = y_options(&y, GRN_YJUNCTION_PLUS);
    o.cap_tau = 60.0;
    grn_transmission_result early = measure(sim, net, &o);
    assert_int_equal(early.settled, 0);
    assert_true((early.reasons & GRN_TRANSMISSION_APPROACHING) != 0);
    assert_near(early.t_end_tau, 60.0, 1e-9);
    o.cap_tau = GRN_TRANSMISSION_CAP_TAU;
    grn_transmission_result done = measure(sim, net, &o);
    assert_int_equal(done.settled, 1);
    assert_true(done.t_end_tau >= 75.0);
    o.fixed_tau = 4.0 * done.t_end_tau;
    grn_transmission_result later = measure(sim, net, &o);
    assert_near(done.gamma_t, later.gamma_t, o.tolerance);
    /* the early verdict was right to refuse: its value is off by more */
    assert_true(fabs(early.gamma_t - later.gamma_t) > 10.0 * o.tolerance);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/*
 * 65 degrees "-", planar: after the main collision the junction keeps
 * feeding the branches in pulses, and energy trickles in from the main
 * chain for about 175 tau; at single checks in between nothing seems to
 * approach. The settled value must hold: a run twice as long moves gamma_T
 * by no more than the tolerance (an early stop at 150 tau is off by 5e-5).
 */
static void test_a_settled_value_holds(void **state)
{
    (void)state;
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 65.0;
    yo.n_branch = 400;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = NULL;
    assert_ok(grn_yjunction_build(&net, &yo, &y));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_PLANAR);
    grn_transmission_options o = y_options(&y, GRN_YJUNCTION_MINUS);
    grn_transmission_result done = measure(sim, net, &o);
    assert_int_equal(done.settled, 1);
    o.fixed_tau = 2.0 * done.t_end_tau;
    grn_transmission_result later = measure(sim, net, &o);
    assert_near(done.gamma_t, later.gamma_t, o.tolerance);
    assert_near(done.gamma_r, later.gamma_r, o.tolerance);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

typedef struct strike_ctx {
    size_t chain;
    int calls, status;
} strike_ctx;

static int strike_launch(void *ctx, grn_sim *sim)
{
    strike_ctx *c = ctx;
    c->calls++;
    return c->status != GRN_OK ? c->status : grn_sim_strike_chain(sim, c->chain, 1.0);
}

/* A launch function that strikes is the striker, to the last bit; a launch
 * function's error is the measurement's. */
static void test_launch_callback(void **state)
{
    (void)state;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = tu_paper_y(70.0, &y);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_transmission_options o = y_options(&y, GRN_YJUNCTION_MINUS);
    o.cap_tau = 40.0;
    grn_transmission_result a = measure(sim, net, &o);
    strike_ctx ctx = {y.chain[GRN_YJUNCTION_MC], 0, GRN_OK};
    o.launch = GRN_TRANSMISSION_LAUNCH_CALLBACK;
    o.launch_fn = strike_launch;
    o.launch_ctx = &ctx;
    grn_transmission_result b = measure(sim, net, &o);
    assert_int_equal(ctx.calls, 1);
    assert_near(a.gamma_t, b.gamma_t, 0.0);
    assert_near(a.gamma_r, b.gamma_r, 0.0);
    assert_near(a.t_end, b.t_end, 0.0);
    ctx.status = GRN_EDOMAIN;
    grn_transmission_result c = GRN_TRANSMISSION_RESULT_INIT;
    c.gamma_t = TU_SENTINEL;
    assert_status(grn_transmission_measure(sim, net, &o, &c), GRN_EDOMAIN);
    assert_near(c.gamma_t, TU_SENTINEL, 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_reason_names(void **state)
{
    (void)state;
    assert_string_equal(grn_transmission_reason_name(GRN_TRANSMISSION_DRIFTING), "drifting");
    assert_string_equal(grn_transmission_reason_name(GRN_TRANSMISSION_TAIL), "tail");
    assert_string_equal(grn_transmission_reason_name(GRN_TRANSMISSION_ENERGY_ERROR),
                        "energy-error");
    assert_null(grn_transmission_reason_name(0));
    assert_null(grn_transmission_reason_name(3));
    assert_null(grn_transmission_reason_name(64));
}

/*
 * A step far too long for the claimed accuracy (the paper's scene at
 * 2e-8 s has an energy error near 1e-5 and above it at 5e-8 s): the
 * verdict names the energy error, whatever the partition does.
 */
static void test_energy_error_above_the_tolerance_is_flagged(void **state)
{
    (void)state;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = tu_paper_y(45.0, &y);
    grn_sim *sim = tu_sim(net, 1e-7, GRN_MODEL_AXIAL);
    grn_transmission_options o = y_options(&y, GRN_YJUNCTION_MINUS);
    grn_transmission_result r = measure(sim, net, &o);
    assert_true(r.energy_error > o.tolerance);
    assert_int_equal(r.settled, 0);
    assert_true((r.reasons & GRN_TRANSMISSION_ENERGY_ERROR) != 0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_reason_names),
        cmocka_unit_test(test_straight_chain_transmits_everything),
        cmocka_unit_test(test_a_far_end_stops_the_run),
        cmocka_unit_test(test_fixed_window_is_the_y_scene),
        cmocka_unit_test(test_a_late_settling_case_is_caught),
        cmocka_unit_test(test_a_settled_value_holds),
        cmocka_unit_test(test_launch_callback),
        cmocka_unit_test(test_energy_error_above_the_tolerance_is_flagged),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
