/*
 * Sleeping grains (sim.h, grn_sim_options::sleep): a run with sleeping grains
 * must agree with dense stepping to round-off, for every integrator that
 * supports it, on the paper's chain and on the three Y scenes; no contact
 * may ever close with a sleeping grain (late wakes); and sleeping must
 * actually happen.
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <cmocka.h>

#include "granular/granular.h"
#include "test_util.h"
#include "integrator_symplectic.h"
#include "sim_internal.h"

#define VIMP 1.0

static grn_sim *make_model_sim(const grn_network *net, grn_model model,
                               const grn_integrator_type *type, double dt, int sleep)
{
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.model = model;
    o.integrator = type;
    o.dt = dt;
    o.sleep = sleep;
    grn_sim *sim = NULL;
    assert_int_equal(grn_sim_create(&sim, net, &o), GRN_OK);
    return sim;
}

static grn_sim *make_sim(const grn_network *net, const grn_integrator_type *type, double dt,
                         int sleep)
{
    return make_model_sim(net, GRN_MODEL_AXIAL, type, dt, sleep);
}

/* A straight chain of n of the paper's grains. */
static grn_network *make_chain(size_t n)
{
    grn_network *net = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = n;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    assert_int_equal(grn_chain_add(net, &spec, NULL), GRN_OK);
    return net;
}

/* Largest velocity and displacement differences between two runs. */
static void state_difference(const grn_sim *a, const grn_sim *b, double *dv, double *du)
{
    size_t n;
    assert_int_equal(grn_sim_grain_count(a, &n), GRN_OK);
    *dv = *du = 0.0;
    for (size_t g = 0; g < n; g++) {
        double v1[2], v2[2], u1[2], u2[2];
        assert_int_equal(grn_sim_velocity(a, g, v1), GRN_OK);
        assert_int_equal(grn_sim_velocity(b, g, v2), GRN_OK);
        assert_int_equal(grn_sim_displacement(a, g, u1), GRN_OK);
        assert_int_equal(grn_sim_displacement(b, g, u2), GRN_OK);
        for (int c = 0; c < 2; c++) {
            *dv = fmax(*dv, fabs(v1[c] - v2[c]));
            *du = fmax(*du, fabs(u1[c] - u2[c]));
        }
    }
}

static double largest_displacement(const grn_sim *sim)
{
    size_t n;
    double umax = 0.0;
    assert_int_equal(grn_sim_grain_count(sim, &n), GRN_OK);
    for (size_t g = 0; g < n; g++) {
        double u[2];
        assert_int_equal(grn_sim_displacement(sim, g, u), GRN_OK);
        umax = fmax(umax, hypot(u[0], u[1]));
    }
    return umax;
}

/*
 * Both runs make the same arithmetic on awake grains; a sleeping grain keeps
 * its velocity exactly and its position differs from the sum of per-step
 * drifts by the rounding of those sums: at most one rounding of |u| per step,
 * so |du| <= steps * eps * max|u| (times 2 for the final product q + v t).
 * Velocities agree to the rounding of the speeds they carry, unless a
 * collision amplifies those position roundings: extra_dv and extra_du allow
 * for that (see test_y_scenes_sleeping_match_dense).
 */
static void assert_same_state(const grn_sim *dense, const grn_sim *sleepy, double steps,
                              double extra_dv, double extra_du)
{
    double dv, du;
    state_difference(dense, sleepy, &dv, &du);
    const double du_tol = fmax(2.0 * steps * DBL_EPSILON * largest_displacement(dense), extra_du);
    const double dv_tol = fmax(64.0 * DBL_EPSILON * VIMP, extra_dv);
    if (dv > dv_tol || du > du_tol)
        fail_msg("sleeping differs from dense by dv %.3g (allowed %.3g), du %.3g (allowed %.3g)",
                 dv, dv_tol, du, du_tol);
}

/* Awake dofs of sim now. */
static size_t awake_now(const grn_sim *sim)
{
    size_t awake;
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    return awake;
}

/* Chain net struck at grain 0, stepped to t_end by every sparse integrator,
 * dense and sleeping, both in the same `calls` advance_to calls (so with the
 * same last steps): the states must agree, no wake may come late, and with
 * max_awake > 0 no more dofs may be awake at the end of a call (not checked
 * for adaptive methods: their steps grow, so their grains never sleep still). */
static void chain_against_dense(const grn_network *net, double dt, double t_end, int calls,
                                size_t max_awake)
{
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *type;
        assert_int_equal(grn_integrator_type_at(i, &type), GRN_OK);
        if (!(type->flags & GRN_INTEGRATOR_SPARSE))
            continue;
        grn_sim *dense = make_sim(net, type, dt, 0), *sleepy = make_sim(net, type, dt, 1);
        assert_int_equal(grn_sim_strike_chain(dense, 0, VIMP), GRN_OK);
        assert_int_equal(grn_sim_strike_chain(sleepy, 0, VIMP), GRN_OK);
        for (int k = 1; k <= calls; k++) {
            const double t = t_end * k / calls;
            assert_int_equal(grn_sim_advance_to(dense, t), GRN_OK);
            assert_int_equal(grn_sim_advance_to(sleepy, t), GRN_OK);
            const int adaptive = (type->flags & GRN_INTEGRATOR_ADAPTIVE) != 0;
            if (max_awake > 0 && !adaptive && awake_now(sleepy) > max_awake)
                fail_msg("%s: %zu dofs awake at %g s", type->name, awake_now(sleepy), t);
        }
        assert_same_state(dense, sleepy, t_end / dt, 0.0, 0.0);
        if (sleepy->sleep.late_wakes != 0)
            fail_msg("%s: %llu late wakes", type->name, sleepy->sleep.late_wakes);
        grn_sim_destroy(dense);
        grn_sim_destroy(sleepy);
    }
}

/* Every sparse integrator on the paper's chain for 100 us: the wave, the
 * striker's tail and the free flight of the far end after ~96 us. */
static void test_chain_sleeping_matches_dense_for_every_sparse_method(void **state)
{
    (void)state;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, NULL);
    chain_against_dense(net, 2e-9, 100e-6, 1, 0);
    grn_network_destroy(net);
}

/* While the wave is in the chain only the grains it touches, its precursor
 * margin and the striker's tail are awake. */
static void test_chain_sleeping_steps_only_the_wave(void **state)
{
    (void)state;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, NULL);
    grn_sim *sim = make_sim(net, grn_integrator_verlet, 1e-9, 1);
    size_t awake;
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    assert_int_equal(awake, 50); /* before the first step every grain counts */
    assert_int_equal(grn_sim_strike_chain(sim, 0, VIMP), GRN_OK);
    assert_int_equal(grn_sim_step(sim, 1), GRN_OK);
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    assert_true(awake <= 3); /* the striker, its neighbour and the one ahead */
    assert_int_equal(grn_sim_advance_to(sim, 20e-6), GRN_OK);
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    assert_true(awake > 5 && awake < 40); /* the peak has passed grain 40 */
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Until the wave comes near it, the junction of a Y is at rest: the hub
 * (junction grain, the pinned grains of each chain, their contacts) sleeps,
 * and the Y steps exactly the grains a lone chain would step for the same
 * wave. After the wave has reached the junction the hub is awake. */
static void test_quiet_junction_sleeps(void **state)
{
    (void)state;
    grn_yjunction_layout layout = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *y = tu_paper_y(60.0, &layout);
    grn_network *chain = tu_paper_chain(GRN_PAPER_HERTZ_K, NULL);
    grn_sim *sy = make_sim(y, grn_integrator_verlet, 1e-9, 1);
    grn_sim *sc = make_sim(chain, grn_integrator_verlet, 1e-9, 1);
    assert_int_equal(grn_yjunction_strike(sy, &layout, GRN_YJUNCTION_MINUS, VIMP), GRN_OK);
    assert_int_equal(grn_sim_strike_chain(sc, 0, VIMP), GRN_OK);
    size_t awake_y, awake_c;
    for (int k = 1; k <= 4; k++) {
        assert_int_equal(grn_sim_advance_to(sy, 5e-6 * k), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sc, 5e-6 * k), GRN_OK);
        assert_int_equal(grn_sim_awake_count(sy, &awake_y), GRN_OK);
        assert_int_equal(grn_sim_awake_count(sc, &awake_c), GRN_OK);
        assert_int_equal(awake_y, awake_c);
    }
    assert_int_equal(grn_sim_advance_to(sy, 90e-6), GRN_OK);
    assert_int_equal(grn_sim_awake_count(sy, &awake_y), GRN_OK);
    assert_true(awake_y >= 8); /* junction (2 dofs) and two pinned grains per chain */
    if (sy->sleep.late_wakes != 0)
        fail_msg("%llu late wakes", sy->sleep.late_wakes);
    grn_sim_destroy(sy);
    grn_sim_destroy(sc);
    grn_network_destroy(y);
    grn_network_destroy(chain);
}

/* gear5 keeps derivative history per dof and cannot sleep grains. */
static void test_a_method_without_ranges_steps_every_grain(void **state)
{
    (void)state;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, NULL);
    grn_sim *sim = make_sim(net, grn_integrator_gear5, 1e-9, 1);
    assert_int_equal(grn_sim_strike_chain(sim, 0, VIMP), GRN_OK);
    assert_int_equal(grn_sim_step(sim, 100), GRN_OK);
    size_t awake;
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    assert_int_equal(awake, 50);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A dense run whose striker starts displaced by the round-off of the
 * coordinates (eps times the Y's extent, ~0.25 m): how much a rounding of
 * the positions changes the result once gaps open and close at the junction. */
static grn_sim *perturbed_dense(const grn_network *net, grn_model model,
                                const grn_yjunction_layout *layout, grn_yjunction_scene scene)
{
    grn_sim *sim = make_model_sim(net, model, grn_integrator_verlet, 1e-9, 0);
    assert_int_equal(grn_yjunction_strike(sim, layout, scene, VIMP), GRN_OK);
    grn_yjunction_chain struck = scene == GRN_YJUNCTION_MINUS ? GRN_YJUNCTION_MC : GRN_YJUNCTION_TBC;
    size_t g;
    assert_int_equal(grn_yjunction_grain(layout, struck, layout->n[struck], &g), GRN_OK);
    double axis[2], extent = (double)(layout->n[0] + layout->n[1]) * layout->diameter;
    assert_int_equal(grn_network_grain(net, g, NULL, NULL, NULL, axis), GRN_OK);
    const double u[2] = {axis[0] * DBL_EPSILON * extent, axis[1] * DBL_EPSILON * extent};
    assert_int_equal(grn_sim_set_displacement(sim, g, u), GRN_OK);
    return sim;
}

/* The Y, each scene run to 150 us (through the junction and well into the
 * output chains), dense against sleeping. Near the junction gaps open and
 * close, and a collision amplifies the rounding of a position (sleeping
 * grains are placed by q + v t, dense ones by a sum of drifts); sleeping
 * must differ from dense by no more than a dense run whose striker starts
 * one coordinate rounding away. */
static void check_y_scenes(grn_model model, double alpha)
{
    grn_yjunction_layout layout = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = tu_paper_y(alpha, &layout);
    const double dt = 1e-9, t_end = 150e-6;
    const grn_yjunction_scene scenes[] = {GRN_YJUNCTION_PLUS, GRN_YJUNCTION_MINUS,
                                          GRN_YJUNCTION_SINGLE};
    for (size_t k = 0; k < sizeof scenes / sizeof scenes[0]; k++) {
        grn_sim *dense = make_model_sim(net, model, grn_integrator_verlet, dt, 0);
        grn_sim *sleepy = make_model_sim(net, model, grn_integrator_verlet, dt, 1);
        grn_sim *nudged = perturbed_dense(net, model, &layout, scenes[k]);
        assert_int_equal(grn_yjunction_strike(dense, &layout, scenes[k], VIMP), GRN_OK);
        assert_int_equal(grn_yjunction_strike(sleepy, &layout, scenes[k], VIMP), GRN_OK);
        assert_int_equal(grn_sim_advance_to(dense, 40e-6), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sleepy, 40e-6), GRN_OK);
        size_t awake, all;
        assert_int_equal(grn_sim_awake_count(sleepy, &awake), GRN_OK);
        assert_int_equal(grn_sim_dof_count(sleepy, &all), GRN_OK);
        assert_true(awake < all / 2); /* the waves are short: most grains sleep */
        assert_int_equal(grn_sim_advance_to(dense, t_end), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sleepy, t_end), GRN_OK);
        assert_int_equal(grn_sim_advance_to(nudged, t_end), GRN_OK);
        double dv_nudge, du_nudge;
        state_difference(dense, nudged, &dv_nudge, &du_nudge);
        assert_same_state(dense, sleepy, t_end / dt, dv_nudge, du_nudge);
        if (sleepy->sleep.late_wakes != 0)
            fail_msg("scene %d: %llu late wakes", (int)scenes[k], sleepy->sleep.late_wakes);
        double e1, e2;
        assert_int_equal(grn_probe_energy_error(dense, &e1), GRN_OK);
        assert_int_equal(grn_probe_energy_error(sleepy, &e2), GRN_OK);
        assert_true(fabs(e1 - e2) <= 1e-12);
        grn_sim_destroy(dense);
        grn_sim_destroy(sleepy);
        grn_sim_destroy(nudged);
    }
    grn_network_destroy(net);
}

static void test_y_scenes_sleeping_match_dense(void **state)
{
    (void)state;
    check_y_scenes(GRN_MODEL_AXIAL, 60.0);
}

/* The planar model at 60 degrees and at 85 degrees, where in "-" the
 * junction grain is driven into the branches' wedge and the branch grains
 * move across their axes (sleeping in the plane uses the exact overlaps and
 * the rate of the centres' distance). */
static void test_planar_y_scenes_sleeping_match_dense(void **state)
{
    (void)state;
    check_y_scenes(GRN_MODEL_PLANAR, 60.0);
    check_y_scenes(GRN_MODEL_PLANAR, 85.0);
}

/* An n-grain chain with every grain moving, its contacts closed and open,
 * compressed along (and in the plane across) the axis, stepped `steps`
 * times densely and with sleeping grains, all of them awake in one window:
 * every displacement, velocity and acceleration must have the same bits
 * (the accelerations show a force one rounding off, which the velocities
 * mostly round away). The dense simulation is told its vectors are 2 wide,
 * so that it takes the branching and grouped loops on every machine (with
 * wider vectors dense runs take the two-pass loops too: kernel.c). */
static void check_hertz_loops_agree(grn_model model, size_t n, unsigned long long steps)
{
    const int planar = model == GRN_MODEL_PLANAR;
    grn_network *net = make_chain(n);
    grn_sim *sims[2] = {make_model_sim(net, model, grn_integrator_verlet, 1e-9, 0),
                        make_model_sim(net, model, grn_integrator_verlet, 1e-9, 1)};
    sims[0]->plan.vector_doubles = 2;
    for (size_t g = 0; g < n; g++) {
        /* the end contacts pressed by 5e-7 m, so that no end grain flies off */
        const size_t inner = g == 0 ? 1 : g == n - 1 ? n - 2 : g;
        const double x = (double)inner, press = g == 0 ? 5e-7 : g == n - 1 ? -5e-7 : 0.0;
        const double across = planar ? 3e-7 * cos(0.7 * (double)g) : 0.0;
        const double u[2] = {1e-6 * sin(1.3 * x) + press, across};
        const double v[2] = {0.1 * cos((double)g), planar ? 0.05 * sin(2.0 * (double)g) : 0.0};
        for (int k = 0; k < 2; k++) {
            assert_int_equal(grn_sim_set_displacement(sims[k], g, u), GRN_OK);
            assert_int_equal(grn_sim_set_velocity(sims[k], g, v), GRN_OK);
        }
    }
    for (int k = 0; k < 2; k++)
        assert_int_equal(grn_sim_step(sims[k], steps), GRN_OK);
    size_t awake;
    assert_int_equal(grn_sim_awake_count(sims[1], &awake), GRN_OK);
    assert_int_equal(awake, (planar ? 2 : 1) * n); /* one window: the two-pass loop */
    for (size_t g = 0; g < n; g++) {
        double u[2][2], v[2][2];
        for (int k = 0; k < 2; k++) {
            assert_int_equal(grn_sim_displacement(sims[k], g, u[k]), GRN_OK);
            assert_int_equal(grn_sim_velocity(sims[k], g, v[k]), GRN_OK);
        }
        assert_memory_equal(u[0], u[1], sizeof u[0]);
        assert_memory_equal(v[0], v[1], sizeof v[0]);
    }
    assert_memory_equal(sims[0]->plan.last_a, sims[1]->plan.last_a, awake * sizeof(double));
    grn_sim_destroy(sims[0]);
    grn_sim_destroy(sims[1]);
    grn_network_destroy(net);
}

/* The two planar Hertz loops agree bit for bit: the awake window of
 * sleeping grains takes the two-pass one, dense stepping here the
 * branching one. Checked to fail when the two-pass loop's force is one
 * rounding larger. */
static void test_planar_loops_agree_bit_for_bit(void **state)
{
    (void)state;
    check_hertz_loops_agree(GRN_MODEL_PLANAR, 24, 12);
}

/* The two axial Hertz loops agree bit for bit: sleeping grains' window
 * takes the two-pass one; dense stepping of this mostly closed chain takes
 * it too, but for the grouped one at the first and every 64th force
 * evaluation. 63 steps:
 * the last of their 64 evaluations is a grouped one. Checked to fail when
 * the grouped loop computes k sqrt(z) z for k z sqrt(z). */
static void test_axial_loops_agree_bit_for_bit(void **state)
{
    (void)state;
    check_hertz_loops_agree(GRN_MODEL_AXIAL, 48, 63);
}

/* A sleeping grain in free flight is advanced exactly: a lone two-grain
 * chain whose grains fly apart sleeps at once, and after a long time each
 * position is q0 + v t to the rounding of that product. */
static void check_free_flight(grn_model model, const double v0[2], const double v1[2])
{
    grn_network *net = make_chain(2);
    grn_sim *sim = make_model_sim(net, model, grn_integrator_verlet, 1e-9, 1);
    assert_int_equal(grn_sim_set_velocity(sim, 0, v0), GRN_OK);
    assert_int_equal(grn_sim_set_velocity(sim, 1, v1), GRN_OK);
    assert_int_equal(grn_sim_step(sim, 1000), GRN_OK);
    size_t awake;
    assert_int_equal(grn_sim_awake_count(sim, &awake), GRN_OK);
    assert_int_equal(awake, 0);
    const double t = 1e-3;
    assert_int_equal(grn_sim_advance_to(sim, t), GRN_OK);
    const double *v[2] = {v0, v1};
    for (size_t g = 0; g < 2; g++) {
        double u[2];
        assert_int_equal(grn_sim_displacement(sim, g, u), GRN_OK);
        for (int c = 0; c < (model == GRN_MODEL_PLANAR ? 2 : 1); c++)
            assert_true(fabs(u[c] - v[g][c] * t) <= 4.0 * DBL_EPSILON * fabs(v[g][c]) * t);
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_free_flight_is_exact(void **state)
{
    (void)state;
    const double v0[2] = {-0.25, 0.0}, v1[2] = {0.5, 0.0};
    check_free_flight(GRN_MODEL_AXIAL, v0, v1);
}

/* In the plane the two grains also drift across the chain's axis; their
 * distance grows from the start, so both sleep and fly on exactly. */
static void test_planar_free_flight_is_exact(void **state)
{
    (void)state;
    const double v0[2] = {-0.25, 0.125}, v1[2] = {0.5, -0.375};
    check_free_flight(GRN_MODEL_PLANAR, v0, v1);
}

/*
 * Behind a wave the grains are left at rest to round-off: overlaps and
 * speeds that are the rounding its passage left in their displacements
 * (src/sleep.c). They sleep, so a long chain keeps about the wave's grains
 * awake however far the wave has run (with only overlaps above 0 counting
 * as open, every grain behind the wave stayed awake: over 100 here at the
 * end). A 200-grain chain run to 0.3 ms by every sparse method, against
 * dense stepping.
 */
static void test_chain_tail_sleeps_behind_the_wave(void **state)
{
    (void)state;
    grn_network *net = make_chain(200);
    chain_against_dense(net, 2e-9, 0.3e-3, 6, 40);
    grn_network_destroy(net);
}

/* A grain whose drift per step rounds away stays where it is under dense
 * stepping (u + v h == u); asleep, it must too (it sleeps still), where
 * free flight would move it by v t. Grain 1 of a two-grain chain, displaced
 * by 1 um away from grain 0 with 1e-15 m/s (a drift of 1e-24 m against a
 * rounding of 2e-22 m), for 1 ms. */
static void check_still_grain(grn_model model)
{
    grn_network *net = make_chain(2);
    const int planar = model == GRN_MODEL_PLANAR;
    const double u1[2] = {1e-6, planar ? 1e-6 : 0.0}, v1[2] = {1e-15, planar ? -1e-15 : 0.0};
    grn_sim *sims[2] = {make_model_sim(net, model, grn_integrator_verlet, 1e-9, 0),
                        make_model_sim(net, model, grn_integrator_verlet, 1e-9, 1)};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(grn_sim_set_displacement(sims[k], 1, u1), GRN_OK);
        assert_int_equal(grn_sim_set_velocity(sims[k], 1, v1), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sims[k], 1e-3), GRN_OK);
    }
    assert_int_equal(awake_now(sims[1]), 0);
    double u[2][2];
    for (int k = 0; k < 2; k++) {
        double v[2];
        assert_int_equal(grn_sim_displacement(sims[k], 1, u[k]), GRN_OK);
        assert_int_equal(grn_sim_velocity(sims[k], 1, v), GRN_OK);
        assert_true(u[k][0] == u1[0] && u[k][1] == u1[1]);
        assert_true(v[0] == v1[0] && v[1] == v1[1]);
    }
    /* with steps of 0.1 ms the drift (1e-19 m) no longer rounds away: the
     * grain must move as it does densely, 1e-17 m in 100 steps */
    for (int k = 0; k < 2; k++) {
        assert_int_equal(grn_sim_set_dt(sims[k], 1e-4), GRN_OK);
        assert_int_equal(grn_sim_step(sims[k], 100), GRN_OK);
        assert_int_equal(grn_sim_displacement(sims[k], 1, u[k]), GRN_OK);
    }
    assert_true(fabs(u[0][0] - u1[0] - 1e-17) < 1e-19);
    for (int c = 0; c < 2; c++)
        assert_near(u[1][c], u[0][c], 100.0 * DBL_EPSILON * fabs(u1[c]));
    for (int k = 0; k < 2; k++)
        grn_sim_destroy(sims[k]);
    grn_network_destroy(net);
}

static void test_still_grain_stays_put(void **state)
{
    (void)state;
    check_still_grain(GRN_MODEL_AXIAL);
    check_still_grain(GRN_MODEL_PLANAR);
}

/* Chains of n grains joined end to end by loose junction grains (two dofs
 * in both models), bending by 0.5 rad at each junction and back at the
 * next: in the axial model the middle chains are runs with a junction at
 * both ends. */
static grn_network *make_zigzag(size_t chains, size_t n)
{
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const grn_force_law law = {grn_force_hertz, {GRN_PAPER_HERTZ_K, 0.0, 0.0, 0.0}};
    double origin[2] = {0.0, 0.0};
    size_t junction = GRN_NONE;
    for (size_t c = 0; c < chains; c++) {
        grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
        spec.n = n;
        spec.axis[0] = cos(c % 2 ? 0.5 : 0.0);
        spec.axis[1] = sin(c % 2 ? 0.5 : 0.0);
        spec.origin[0] = origin[0];
        spec.origin[1] = origin[1];
        spec.attach_to = junction;
        size_t chain, last;
        assert_int_equal(grn_chain_add(net, &spec, &chain), GRN_OK);
        if (c + 1 == chains)
            break;
        assert_int_equal(grn_chain_grain(net, chain, n, &last), GRN_OK);
        for (int k = 0; k < 2; k++)
            origin[k] += (double)(n + 1) * spec.diameter * spec.axis[k];
        assert_int_equal(grn_network_add_grain(net, spec.mass, 0.5 * spec.diameter, origin, NULL,
                                               &junction),
                         GRN_OK);
        assert_int_equal(grn_network_add_contact(net, last, junction, &law, NULL), GRN_OK);
    }
    return net;
}

/* A chain of n grains along x with side chains of n_side grains at 60
 * degrees, attached to the grains listed in at[0 .. n_at-1]. */
static grn_network *make_comb(size_t n, const size_t *at, size_t n_at, size_t n_side)
{
    grn_network *net = make_chain(n);
    for (size_t k = 0; k < n_at; k++) {
        grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
        spec.n = n_side;
        spec.axis[0] = 0.5;
        spec.axis[1] = sqrt(0.75);
        assert_int_equal(grn_chain_grain(net, 0, at[k], &spec.attach_to), GRN_OK);
        assert_int_equal(grn_network_grain(net, spec.attach_to, NULL, NULL, spec.origin, NULL),
                         GRN_OK);
        assert_int_equal(grn_chain_add(net, &spec, NULL), GRN_OK);
    }
    return net;
}

/* Dense, sleeping and nudged runs (sims[0 .. 2], started alike, the nudged
 * one with its striker one coordinate rounding away) stepped to t_end with
 * velocity Verlet at dt in `calls` calls: no more than max_awake dofs awake
 * at the end of any call, no late wake, and the sleeping state as close to
 * the dense one as the nudged one is (collisions at the junctions amplify
 * roundings: check_y_scenes()). Destroys the runs. */
static void runs_against_dense(grn_sim *sims[3], double dt, double t_end, int calls,
                               size_t max_awake)
{
    for (int c = 1; c <= calls; c++) {
        for (int k = 0; k < 3; k++)
            assert_int_equal(grn_sim_advance_to(sims[k], t_end * c / calls), GRN_OK);
        if (awake_now(sims[1]) > max_awake)
            fail_msg("%zu dofs awake at %g s", awake_now(sims[1]), t_end * c / calls);
    }
    double dv_nudge, du_nudge;
    state_difference(sims[0], sims[2], &dv_nudge, &du_nudge);
    assert_same_state(sims[0], sims[1], t_end / dt, dv_nudge, du_nudge);
    if (sims[1]->sleep.late_wakes != 0)
        fail_msg("%llu late wakes", sims[1]->sleep.late_wakes);
    for (int k = 0; k < 3; k++)
        grn_sim_destroy(sims[k]);
}

/* Move grain g of the nudged run one coordinate rounding of the network's
 * extent along axis. */
static void nudge_grain(const grn_network *net, grn_sim *nudged, size_t g, const double axis[2])
{
    size_t n;
    assert_int_equal(grn_network_grain_count(net, &n), GRN_OK);
    const double extent = (double)n * TU_DIAMETER;
    const double nudge[2] = {DBL_EPSILON * extent * axis[0], DBL_EPSILON * extent * axis[1]};
    assert_int_equal(grn_sim_set_displacement(nudged, g, nudge), GRN_OK);
}

/* Chain `struck` of net struck (runs_against_dense()). */
static void network_against_dense(const grn_network *net, size_t struck, grn_model model,
                                  double t_end, int calls, size_t max_awake)
{
    const double dt = 1e-9;
    grn_sim *sims[3];
    for (int k = 0; k < 3; k++) {
        sims[k] = make_model_sim(net, model, grn_integrator_verlet, dt, k == 1);
        assert_int_equal(grn_sim_strike_chain(sims[k], struck, VIMP), GRN_OK);
    }
    size_t striker, n_struck;
    double axis[2];
    assert_int_equal(grn_chain_layout(net, struck, &n_struck, axis), GRN_OK);
    assert_int_equal(grn_chain_grain(net, struck, n_struck, &striker), GRN_OK);
    nudge_grain(net, sims[2], striker, axis);
    runs_against_dense(sims, dt, t_end, calls, max_awake);
}

/* Grain grain[k] of chain chain[k] of net (k < n) set moving at VIMP along
 * its chain's axis, toward the chain's last grain for sign[k] = +1 and its
 * first for -1; the nudged run's first striker moved (runs_against_dense()). */
static void strikes_against_dense(const grn_network *net, const size_t *chain,
                                  const size_t *grain, const double *sign, size_t n,
                                  double t_end, int calls, size_t max_awake)
{
    const double dt = 1e-9;
    grn_sim *sims[3];
    double first_axis[2] = {0.0, 0.0};
    size_t first = 0;
    for (int k = 0; k < 3; k++)
        sims[k] = make_model_sim(net, GRN_MODEL_AXIAL, grn_integrator_verlet, dt, k == 1);
    for (size_t j = 0; j < n; j++) {
        size_t g;
        double axis[2];
        assert_int_equal(grn_chain_layout(net, chain[j], NULL, axis), GRN_OK);
        assert_int_equal(grn_chain_grain(net, chain[j], grain[j], &g), GRN_OK);
        const double v[2] = {sign[j] * VIMP * axis[0], sign[j] * VIMP * axis[1]};
        for (int k = 0; k < 3; k++)
            assert_int_equal(grn_sim_set_velocity(sims[k], g, v), GRN_OK);
        if (j == 0) {
            first = g;
            first_axis[0] = axis[0];
            first_axis[1] = axis[1];
        }
    }
    nudge_grain(net, sims[2], first, first_axis);
    runs_against_dense(sims, dt, t_end, calls, max_awake);
}

/* A chain struck at both ends carries two waves toward each other. Each
 * keeps a window of its own and the grains between them sleep (the first
 * look splits the whole-chain window around them): no more than the two
 * waves' grains are awake at ten looks before they meet (with one window
 * per run, or without the split, all 100 grains stay awake). */
static void test_waves_from_both_ends_sleep_apart(void **state)
{
    (void)state;
    const size_t n = 100;
    grn_network *net = make_chain(n);
    const size_t chain[2] = {0, 0}, grain[2] = {1, n};
    const double sign[2] = {1.0, -1.0};
    strikes_against_dense(net, chain, grain, sign, 2, 6e-5, 10, 40);
    grn_network_destroy(net);
}

/* Waves from both free ends of three chains joined by two junctions enter
 * the middle chain from both its ends: the grain woken next to the second
 * junction opens a window of its own, and the middle chain's grains between
 * the waves sleep. At most 32 dofs are awake at 40 looks in 0.1 ms; when a
 * grain woken away from the window joins it instead, up to 48 (the whole
 * middle chain). */
static void test_waves_into_a_chain_from_both_ends_keep_apart(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(3, 30);
    const size_t chain[2] = {0, 2}, grain[2] = {1, 30};
    const double sign[2] = {1.0, -1.0};
    strikes_against_dense(net, chain, grain, sign, 2, 1e-4, 40, 36);
    grn_network_destroy(net);
}

/* A wave through two junctions (axial model; the last chain struck at its
 * free end) and off the first chain's free end by 0.2 ms: no more than the
 * wave's grains are awake at any of ten looks, since the middle chain's
 * grains between its pinned ends sleep and each junction's hub sleeps in
 * free flight once the wave has kicked it out of line (with one pinned
 * interval per run, all 30 grains of the middle chain were awake while the
 * wave crossed it: up to 42 dofs). */
static void test_chain_between_two_junctions_sleeps(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(3, 30);
    network_against_dense(net, 2, GRN_MODEL_AXIAL, 0.2e-3, 10, 12);
    grn_network_destroy(net);
}

static size_t awake_hubs(const grn_sim *sim)
{
    size_t n = 0;
    for (size_t h = 0; h < sim->sleep.n_hubs; h++)
        n += sim->sleep.hubs[h].awake != 0;
    return n;
}

static double grain_speed(const grn_sim *sim, size_t g)
{
    double v[2];
    assert_int_equal(grn_sim_velocity(sim, g, v), GRN_OK);
    return hypot(v[0], v[1]);
}

/* Each junction of a network is a hub of its own: a wave wakes the hubs it
 * reaches and no other, and a junction it has kicked out of line sleeps in
 * free flight once its contacts part (four 30-grain chains, three
 * junctions, the last chain struck at its free end: at 90 us the wave has
 * crossed the third junction and is halfway to the second; by 0.3 ms it has
 * left the network and every grain sleeps). */
static void test_hubs_wake_one_by_one(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(4, 30);
    grn_sim *sim = make_sim(net, grn_integrator_verlet, 1e-9, 1);
    assert_int_equal(sim->sleep.n_hubs, 3);
    size_t junction[3];
    for (size_t c = 0; c < 3; c++) {
        assert_int_equal(grn_chain_grain(net, c, 30, &junction[c]), GRN_OK);
        junction[c]++; /* added right after chain c */
    }
    assert_int_equal(grn_sim_strike_chain(sim, 3, VIMP), GRN_OK);
    assert_int_equal(grn_sim_advance_to(sim, 40e-6), GRN_OK);
    assert_int_equal(awake_hubs(sim), 0);
    assert_int_equal(grn_sim_advance_to(sim, 90e-6), GRN_OK);
    assert_true(grain_speed(sim, junction[2]) > 0.01);
    assert_true(grain_speed(sim, junction[0]) == 0.0 && grain_speed(sim, junction[1]) == 0.0);
    assert_int_equal(awake_hubs(sim), 0);
    assert_true(awake_now(sim) <= 12); /* the wave alone */
    grn_sim_destroy(sim);
    network_against_dense(net, 3, GRN_MODEL_AXIAL, 0.3e-3, 3, 12);
    grn_network_destroy(net);
}

/* The junction of two 10-grain chains (make_zigzag(2, 10): grain 10) set
 * off by u_out from its rest place along the bisector that takes it away
 * from both neighbours, with v_out that way (u and v receive the vectors),
 * then stepped to t_end, dense (sims[0]) and sleeping (sims[1]). */
static void run_junction_off_line(const grn_network *net, double u_out, double v_out,
                                  double t_end, grn_sim *sims[2], double u[2], double v[2])
{
    const size_t junction = 10; /* added right after the first chain */
    const double out[2] = {-(cos(0.5) - 1.0), -sin(0.5)}, len = hypot(out[0], out[1]);
    for (int k = 0; k < 2; k++) {
        u[k] = u_out * out[k] / len;
        v[k] = v_out * out[k] / len;
    }
    for (int k = 0; k < 2; k++) {
        sims[k] = make_sim(net, grn_integrator_verlet, 1e-9, k);
        assert_int_equal(grn_sim_set_displacement(sims[k], junction, u), GRN_OK);
        assert_int_equal(grn_sim_set_velocity(sims[k], junction, v), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sims[k], t_end), GRN_OK);
    }
}

/* A hub sleeps again once dense stepping would leave it where it is: the
 * junction of two 10-grain chains (axial model) displaced by 1 um away from
 * both its neighbours, with 1e-15 m/s that way (a drift per step far below
 * a rounding of its displacement), keeps that state exactly, dense and
 * sleeping; the hub, woken when the state was set, sleeps, and with it
 * every dof. */
static void test_still_junction_sleeps(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(2, 10);
    grn_sim *sims[2];
    double u[2], v[2];
    run_junction_off_line(net, 1e-6, 1e-15, 1e-4, sims, u, v);
    for (int k = 0; k < 2; k++) {
        double uk[2], vk[2];
        assert_int_equal(grn_sim_displacement(sims[k], 10, uk), GRN_OK);
        assert_int_equal(grn_sim_velocity(sims[k], 10, vk), GRN_OK);
        assert_true(uk[0] == u[0] && uk[1] == u[1] && vk[0] == v[0] && vk[1] == v[1]);
    }
    assert_int_equal(sims[1]->sleep.n_hubs, 1);
    assert_int_equal(awake_hubs(sims[1]), 0);
    assert_int_equal(awake_now(sims[1]), 0);
    for (int k = 0; k < 2; k++)
        grn_sim_destroy(sims[k]);
    grn_network_destroy(net);
}

/* Grain g of net displaced by u from rest: dense and sleeping runs of 2000
 * steps must agree, with g moving (a contact of the hub is closed). */
static void check_pressed_hub_grain(const grn_network *net, size_t g, const double u[2])
{
    grn_sim *sims[2] = {make_sim(net, grn_integrator_verlet, 1e-9, 0),
                        make_sim(net, grn_integrator_verlet, 1e-9, 1)};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(grn_sim_set_displacement(sims[k], g, u), GRN_OK);
        assert_int_equal(grn_sim_step(sims[k], 2000), GRN_OK);
    }
    double v[2];
    assert_int_equal(grn_sim_velocity(sims[1], g, v), GRN_OK);
    assert_true(hypot(v[0], v[1]) > 0.0);
    assert_true(awake_hubs(sims[1]) == 1);
    assert_same_state(sims[0], sims[1], 2000.0, 0.0, 0.0);
    for (int k = 0; k < 2; k++)
        grn_sim_destroy(sims[k]);
}

/* A hub at rest sleeps only if its contacts are open: the junction of two
 * 10-grain chains pressed 1 nm into the first chain's last grain, and that
 * grain (pinned) pressed 1 nm into the one before it, both at rest, must
 * move as they do densely. */
static void test_pressed_hub_stays_awake(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(2, 10);
    size_t last;
    assert_int_equal(grn_chain_grain(net, 0, 10, &last), GRN_OK);
    const double into_chain[2] = {-1e-9, 0.0};
    check_pressed_hub_grain(net, last + 1, into_chain); /* the junction */
    check_pressed_hub_grain(net, last, into_chain);
    grn_network_destroy(net);
}

/* An overlap at the rounding of the displacements counts as open for a
 * hub as for a chain's contact: the first of two 10-grain chains and the
 * junction shifted by 1 mm along x (every contact of the chain exactly at
 * rest), the junction 1e-17 m further, into the chain's last grain (1e-17
 * m is 45 roundings of the 2 mm the two displacements sum to; its force,
 * 5e-15 N, moves the grains by 1e-23 m in 2 us). The hub sleeps, and the
 * state agrees with dense stepping to round-off. */
static void test_hub_overlap_at_rounding_sleeps(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(2, 10);
    size_t last;
    assert_int_equal(grn_chain_grain(net, 0, 10, &last), GRN_OK);
    grn_sim *sims[2] = {make_sim(net, grn_integrator_verlet, 1e-9, 0),
                        make_sim(net, grn_integrator_verlet, 1e-9, 1)};
    const double shift[2] = {-1e-3, 0.0}, junction[2] = {-1e-3 - 1e-17, 0.0};
    for (int k = 0; k < 2; k++) {
        for (size_t g = 0; g <= last; g++)
            assert_int_equal(grn_sim_set_displacement(sims[k], g, shift), GRN_OK);
        assert_int_equal(grn_sim_set_displacement(sims[k], last + 1, junction), GRN_OK);
        assert_int_equal(grn_sim_step(sims[k], 2000), GRN_OK);
    }
    assert_int_equal(awake_hubs(sims[1]), 0);
    assert_int_equal(awake_now(sims[1]), 0);
    assert_same_state(sims[0], sims[1], 2000.0, 0.0, 0.0);
    for (int k = 0; k < 2; k++)
        grn_sim_destroy(sims[k]);
    grn_network_destroy(net);
}

/* A hub in free flight sleeps only if its contacts part: the junction of
 * two 10-grain chains (axial model) 1 um away from both neighbours,
 * flying back at 1 cm/s, hits them after 0.1 ms. Dense and sleeping must
 * agree at 0.2 ms, the collision included (its hub may sleep only if no
 * contact of it closes: there is no per-step check of its contacts). */
static void test_flying_junction_comes_back(void **state)
{
    (void)state;
    grn_network *net = make_zigzag(2, 10);
    grn_sim *sims[2];
    double u[2], v[2];
    run_junction_off_line(net, 1e-6, -1e-2, 0.2e-3, sims, u, v);
    assert_true(grain_speed(sims[0], 9) > 1e-4); /* the collision came (4e-4 m/s) */
    assert_same_state(sims[0], sims[1], 2e5, 0.0, 0.0);
    for (int k = 0; k < 2; k++)
        grn_sim_destroy(sims[k]);
    grn_network_destroy(net);
}

/* Two runs that share a grain: a 29-grain chain whose last grain is
 * joined to a 30th by a stiffer contact (2 k, another law, so another run
 * starting at the shared grain 28). A wave from grain 0 throws the end
 * grains off; the hub of grains 27-29 (pinned in both runs) sleeps in
 * flight, and the shared grain must go to sleep once (visited twice, it was
 * listed twice among the flyers and its kinetic energy counted twice).
 * Energy error as dense stepping's; the state as close to it as a dense
 * run with grain 15 displaced by one rounding of the coordinates (the
 * reflected wave opens and closes gaps there, which amplifies roundings:
 * 6e-11 m/s from that one, 3e-13 from the same at grain 0). */
static void test_shared_grain_sleeps_once(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 29;
    assert_int_equal(grn_chain_add(net, &spec, NULL), GRN_OK);
    const double pos[2] = {30.0 * spec.diameter, 0.0}, axis[2] = {1.0, 0.0};
    size_t end;
    assert_int_equal(grn_network_add_grain(net, spec.mass, 0.5 * spec.diameter, pos, axis, &end),
                     GRN_OK);
    const grn_force_law stiff = {grn_force_hertz, {2.0 * GRN_PAPER_HERTZ_K, 0.0, 0.0, 0.0}};
    assert_int_equal(grn_network_add_contact(net, end - 1, end, &stiff, NULL), GRN_OK);
    grn_sim *sims[3] = {make_sim(net, grn_integrator_verlet, 1e-9, 0),
                        make_sim(net, grn_integrator_verlet, 1e-9, 1),
                        make_sim(net, grn_integrator_verlet, 1e-9, 0)};
    const double v0[2] = {VIMP, 0.0}, nudge[2] = {DBL_EPSILON * 30.0 * spec.diameter, 0.0};
    assert_int_equal(grn_sim_set_displacement(sims[2], 15, nudge), GRN_OK);
    double e[3];
    for (int k = 0; k < 3; k++) {
        assert_int_equal(grn_sim_set_velocity(sims[k], 0, v0), GRN_OK);
        assert_int_equal(grn_sim_advance_to(sims[k], 0.2e-3), GRN_OK);
        assert_int_equal(grn_probe_energy_error(sims[k], &e[k]), GRN_OK);
    }
    assert_int_equal(sims[1]->plan.n_runs, 2);
    assert_int_equal(sims[1]->sleep.n_hubs, 1);
    assert_int_equal(awake_hubs(sims[1]), 0);
    size_t listed = 0;
    for (size_t k = 0; k < sims[1]->sleep.n_flyers; k++)
        listed += sims[1]->sleep.flyers[k] == sims[1]->dof0[end - 1];
    assert_int_equal(listed, 1);
    assert_true(grain_speed(sims[0], end) > 0.5 * VIMP); /* thrown off */
    assert_true(fabs(e[0] - e[1]) <= 1e-12);
    double dv_nudge, du_nudge;
    state_difference(sims[0], sims[2], &dv_nudge, &du_nudge);
    assert_same_state(sims[0], sims[1], 2e5, dv_nudge, du_nudge);
    for (int k = 0; k < 3; k++)
        grn_sim_destroy(sims[k]);
    grn_network_destroy(net);
}

/* Side chains on the grains 10, 20, 30 and 40 of a 50-grain chain, struck
 * at its free grain 50. In the
 * plane the main chain is one run with four groups of pinned grains in its
 * middle: three pinned intervals, the last two groups joined (grains 29 to
 * 41); in the axial model each attachment is a junction and the main chain
 * splits into runs pinned at their ends. Against dense stepping in both
 * models; at most 70 dofs are awake in the plane (the side chains' waves
 * and the pins), 35 in the axial model. */
static void test_side_chains_pin_only_their_grains(void **state)
{
    (void)state;
    const size_t at[] = {10, 20, 30, 40};
    grn_network *net = make_comb(50, at, 4, 8);
    grn_sim *sim = make_model_sim(net, GRN_MODEL_PLANAR, grn_integrator_verlet, 1e-9, 1);
    const grn__run *main_run = &sim->plan.runs[0];
    assert_int_equal(main_run->count, 49);
    assert_int_equal(main_run->n_pins, 3);
    const size_t want[3][2] = {{8, 10}, {18, 20}, {28, 40}}; /* run grain = chain grain - 1 */
    for (int p = 0; p < 3; p++) {
        assert_int_equal(main_run->pins[p].lo, want[p][0]);
        assert_int_equal(main_run->pins[p].hi, want[p][1]);
    }
    grn_sim_destroy(sim);
    network_against_dense(net, 0, GRN_MODEL_PLANAR, 0.12e-3, 6, 72);
    network_against_dense(net, 0, GRN_MODEL_AXIAL, 0.12e-3, 6, 36);
    grn_network_destroy(net);
}

/*
 * A branch attached at grain 3 of a chain (60 degrees up), linear springs
 * and steps of omega dt = 0.03 to 0.25, grain 1 set moving into the
 * junction at t = 0: within one step of a composed or Runge-Kutta method
 * the disturbance crosses the chain's contacts, the junction grain and the
 * branch's first contacts (one contact per stage: grn_integrator_type::reach).
 * A window edge of the branch looks no further than its run, so its pin
 * must hold `reach` grains past the junction; with the junction's neighbours
 * alone, forest_ruth, yoshida6 and dopri5 closed a contact with a sleeping
 * branch grain (a late wake) and dopri5 differed from dense by 1e-7 m/s.
 * Every sparse method, both models, against dense stepping: the linear
 * contacts open and close at the junction, so fixed steps may differ by as
 * much as a dense run whose moving grain starts one coordinate rounding
 * away (check_y_scenes()); dopri5 must agree to round-off.
 */
static void test_disturbance_crosses_a_junction_within_a_step(void **state)
{
    (void)state;
    grn_network *net = NULL;
    grn_chain_spec chain = GRN_CHAIN_SPEC_INIT, branch = GRN_CHAIN_SPEC_INIT;
    chain.n = 30;
    assert_int_equal(grn_force_law_linear(2.5e7, &chain.law), GRN_OK);
    branch.law = chain.law;
    branch.n = 10;
    branch.attach_to = 3;
    branch.origin[0] = 3.0 * chain.diameter;
    branch.axis[0] = 0.5;
    branch.axis[1] = sqrt(0.75);
    assert_int_equal(grn_network_create(&net), GRN_OK);
    assert_int_equal(grn_chain_add(net, &chain, NULL), GRN_OK);
    assert_int_equal(grn_chain_add(net, &branch, NULL), GRN_OK);
    const grn_model models[] = {GRN_MODEL_AXIAL, GRN_MODEL_PLANAR};
    const double steps[] = {1e-7, 8e-7}, t_end = 300e-6, kick[2] = {VIMP, 0.0};
    const double nudge[2] = {DBL_EPSILON * (double)chain.n * chain.diameter, 0.0};
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *type;
        assert_int_equal(grn_integrator_type_at(i, &type), GRN_OK);
        if (!(type->flags & GRN_INTEGRATOR_SPARSE))
            continue;
        for (size_t m = 0; m < 2; m++)
            for (size_t h = 0; h < 2; h++) {
                grn_sim *dense = make_model_sim(net, models[m], type, steps[h], 0);
                grn_sim *sleepy = make_model_sim(net, models[m], type, steps[h], 1);
                grn_sim *nudged = make_model_sim(net, models[m], type, steps[h], 0);
                assert_int_equal(sleepy->plan.runs[1].pins[0].hi, sleepy->sleep.reach);
                assert_int_equal(grn_sim_set_velocity(dense, 1, kick), GRN_OK);
                assert_int_equal(grn_sim_set_velocity(sleepy, 1, kick), GRN_OK);
                assert_int_equal(grn_sim_set_velocity(nudged, 1, kick), GRN_OK);
                assert_int_equal(grn_sim_set_displacement(nudged, 1, nudge), GRN_OK);
                assert_int_equal(grn_sim_advance_to(dense, t_end), GRN_OK);
                assert_int_equal(grn_sim_advance_to(sleepy, t_end), GRN_OK);
                assert_int_equal(grn_sim_advance_to(nudged, t_end), GRN_OK);
                double dv_nudge, du_nudge;
                state_difference(dense, nudged, &dv_nudge, &du_nudge);
                if (type->flags & GRN_INTEGRATOR_ADAPTIVE)
                    dv_nudge = du_nudge = 0.0; /* a nudge changes its step sequence */
                assert_same_state(dense, sleepy, t_end / steps[h], dv_nudge, du_nudge);
                if (sleepy->sleep.late_wakes != 0)
                    fail_msg("%s, model %d, dt %g: %llu late wakes", type->name, (int)models[m],
                             steps[h], sleepy->sleep.late_wakes);
                grn_sim_destroy(dense);
                grn_sim_destroy(sleepy);
                grn_sim_destroy(nudged);
            }
    }
    grn_network_destroy(net);
}

/*
 * A pressed pair released from rest (a precompressed contact between grains
 * 0 and 1), grain 2 a gap g = 2e-13 m beyond grain 1: at rest, grain 1 has
 * no speed, only the acceleration a = k delta^{3/2} / m = 9.7e3 m/s^2 of
 * the pressed contact (delta = 1e-7 m), which closes a h^2 / 2 = 4.8e-13 m
 * > g in the first step of dt = 1e-8 s. The acceleration part of the wake
 * margin must keep grain 2 awake: velocity Verlet, sleeping against dense
 * stepping, to round-off and without a late wake.
 */
static void test_pressed_grain_at_rest_keeps_its_neighbour_awake(void **state)
{
    (void)state;
    const double dt = 1e-8, t_end = 20e-6;
    grn_network *net = make_chain(3);
    grn_sim *dense = make_sim(net, grn_integrator_verlet, dt, 0);
    grn_sim *sleepy = make_sim(net, grn_integrator_verlet, dt, 1);
    const double pressed[2] = {1e-7, 0.0}, gap[2] = {2e-13, 0.0};
    grn_sim *sims[2] = {dense, sleepy};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(grn_sim_set_displacement(sims[k], 0, pressed), GRN_OK);
        assert_int_equal(grn_sim_set_displacement(sims[k], 2, gap), GRN_OK);
        assert_int_equal(grn_sim_step(sims[k], 1), GRN_OK);
    }
    assert_int_equal(awake_now(sleepy), 3);
    assert_true(tu_ux(dense, 1) - tu_ux(dense, 2) > 0.0); /* grains 1 and 2 touch */
    for (int k = 0; k < 2; k++)
        assert_int_equal(grn_sim_advance_to(sims[k], t_end), GRN_OK);
    assert_same_state(dense, sleepy, t_end / dt, 0.0, 0.0);
    if (sleepy->sleep.late_wakes != 0)
        fail_msg("%llu late wakes", sleepy->sleep.late_wakes);
    grn_sim_destroy(dense);
    grn_sim_destroy(sleepy);
    grn_network_destroy(net);
}

/*
 * The wake margin must cover every position at which a step evaluates
 * forces. The triple jump of velocity Verlet (Forest-Ruth in kick-drift-kick
 * form: drifts of w1 h, w0 h, w1 h, w1 = 1 / (2 - 2^(1/3)) = 1.35) is a
 * sparse type the library accepts (integrator.h, grn_integrator_type::reach),
 * and its second evaluation sees every grain 1.35 h v ahead of the step's
 * start. A grain flying at v toward a sleeping one from 20.2 h v away starts
 * a step 1.2 h v from it: the margin of 4 h v wakes the sleeper three steps
 * before (a margin of h v would not, and that step would miss the force of
 * a contact 0.15 h v deep). Every sparse type, with this one, must then
 * agree with dense stepping to round-off, without a late wake.
 */
#define FR_W1 1.3512071919596576340
#define FR_W0 (-1.7024143839193152681)
static const double frkdk_drift[] = {0.0, FR_W1, FR_W0, FR_W1, 0.0};
static const double frkdk_kick[] = {0.5 * FR_W1, 0.5 * (FR_W1 + FR_W0), 0.5 * (FR_W0 + FR_W1),
                                    0.5 * FR_W1};
static const grn__splitting frkdk_table = {4, frkdk_drift, frkdk_kick, 0};
GRN__SPLITTING_TYPE(frkdk, "forest_ruth_kdk", 4,
                    GRN_INTEGRATOR_SYMPLECTIC | GRN_INTEGRATOR_SYMMETRIC |
                        GRN_INTEGRATOR_VELOCITY_FREE);

static void check_flight_into_a_sleeper(const grn_integrator_type *type)
{
    const double dt = 1e-8, gap = 20.2 * dt * VIMP, t_end = 40e-6;
    grn_network *net = make_chain(3);
    grn_sim *dense = make_sim(net, type, dt, 0), *sleepy = make_sim(net, type, dt, 1);
    const double u0[2] = {-gap, 0.0}, v0[2] = {VIMP, 0.0};
    grn_sim *sims[2] = {dense, sleepy};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(grn_sim_set_displacement(sims[k], 0, u0), GRN_OK);
        assert_int_equal(grn_sim_set_velocity(sims[k], 0, v0), GRN_OK);
        assert_int_equal(grn_sim_step(sims[k], 1), GRN_OK);
    }
    if (awake_now(sleepy) != 1) /* grains 1 and 2 sleep: 20 h v > 2 margins */
        fail_msg("%s: %zu dofs awake after the first step", type->name, awake_now(sleepy));
    for (int k = 0; k < 2; k++)
        assert_int_equal(grn_sim_advance_to(sims[k], t_end), GRN_OK);
    assert_true(tu_vx(dense, 2) > 0.5 * VIMP); /* the collision has happened */
    assert_same_state(dense, sleepy, t_end / dt, 0.0, 0.0);
    if (sleepy->sleep.late_wakes != 0)
        fail_msg("%s: %llu late wakes", type->name, sleepy->sleep.late_wakes);
    grn_sim_destroy(dense);
    grn_sim_destroy(sleepy);
    grn_network_destroy(net);
}

static void test_flight_into_a_sleeper_wakes_it_in_time(void **state)
{
    (void)state;
    check_flight_into_a_sleeper(&frkdk_type);
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *type;
        assert_int_equal(grn_integrator_type_at(i, &type), GRN_OK);
        if (type->flags & GRN_INTEGRATOR_SPARSE)
            check_flight_into_a_sleeper(type);
    }
}

/*
 * The late-wake count is what the tests above rely on to see a sleeping
 * grain touched before it woke, so it must count. A type that understates
 * its reach (yoshida6 declared to cross one contact per step where it
 * crosses eight) gets pins and wake checks one contact deep: kicked next to
 * a junction (test_disturbance_crosses_a_junction_within_a_step's network
 * and coarse step), the disturbance reaches sleeping grains beyond the pin
 * within a step, and the count must say so.
 */
static void test_understated_reach_shows_as_late_wakes(void **state)
{
    (void)state;
    grn_integrator_type short_reach = *grn_integrator_yoshida6;
    short_reach.name = "yoshida6_reach_1";
    short_reach.reach = 1;
    grn_network *net = NULL;
    grn_chain_spec chain = GRN_CHAIN_SPEC_INIT, branch = GRN_CHAIN_SPEC_INIT;
    chain.n = 30;
    assert_int_equal(grn_force_law_linear(2.5e7, &chain.law), GRN_OK);
    branch.law = chain.law;
    branch.n = 10;
    branch.attach_to = 3;
    branch.origin[0] = 3.0 * chain.diameter;
    branch.axis[0] = 0.5;
    branch.axis[1] = sqrt(0.75);
    assert_int_equal(grn_network_create(&net), GRN_OK);
    assert_int_equal(grn_chain_add(net, &chain, NULL), GRN_OK);
    assert_int_equal(grn_chain_add(net, &branch, NULL), GRN_OK);
    grn_sim *sleepy = make_sim(net, &short_reach, 8e-7, 1);
    const double kick[2] = {VIMP, 0.0};
    assert_int_equal(grn_sim_set_velocity(sleepy, 1, kick), GRN_OK);
    assert_int_equal(grn_sim_advance_to(sleepy, 300e-6), GRN_OK);
    print_message("    reach understated: %llu late wakes\n", sleepy->sleep.late_wakes);
    assert_true(sleepy->sleep.late_wakes > 0);
    grn_sim_destroy(sleepy);
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_sleeping_matches_dense_for_every_sparse_method),
        cmocka_unit_test(test_chain_sleeping_steps_only_the_wave),
        cmocka_unit_test(test_a_method_without_ranges_steps_every_grain),
        cmocka_unit_test(test_quiet_junction_sleeps),
        cmocka_unit_test(test_y_scenes_sleeping_match_dense),
        cmocka_unit_test(test_planar_y_scenes_sleeping_match_dense),
        cmocka_unit_test(test_free_flight_is_exact),
        cmocka_unit_test(test_planar_free_flight_is_exact),
        cmocka_unit_test(test_planar_loops_agree_bit_for_bit),
        cmocka_unit_test(test_axial_loops_agree_bit_for_bit),
        cmocka_unit_test(test_waves_from_both_ends_sleep_apart),
        cmocka_unit_test(test_waves_into_a_chain_from_both_ends_keep_apart),
        cmocka_unit_test(test_chain_tail_sleeps_behind_the_wave),
        cmocka_unit_test(test_still_grain_stays_put),
        cmocka_unit_test(test_chain_between_two_junctions_sleeps),
        cmocka_unit_test(test_side_chains_pin_only_their_grains),
        cmocka_unit_test(test_disturbance_crosses_a_junction_within_a_step),
        cmocka_unit_test(test_flight_into_a_sleeper_wakes_it_in_time),
        cmocka_unit_test(test_pressed_grain_at_rest_keeps_its_neighbour_awake),
        cmocka_unit_test(test_understated_reach_shows_as_late_wakes),
        cmocka_unit_test(test_hubs_wake_one_by_one),
        cmocka_unit_test(test_still_junction_sleeps),
        cmocka_unit_test(test_pressed_hub_stays_awake),
        cmocka_unit_test(test_hub_overlap_at_rounding_sleeps),
        cmocka_unit_test(test_flying_junction_comes_back),
        cmocka_unit_test(test_shared_grain_sleeps_once),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
