/*
 * Simulation and probe API (sim.h, probe.h): creation and its checks,
 * getters and setters with bad input (each rejected with its own code, the
 * simulation unchanged and still usable), stepping to a time or a peak,
 * reset, the handling of an unstable run, energy accounting over regions
 * and trace probes.
 */
#include "test_util.h"

#define SMALL_N 5 /* grains of the small chain used where physics does not matter */

/* A chain of n paper grains along +x (regions: none). */
static grn_network *small_chain(size_t n, size_t *chain)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = n;
    assert_ok(grn_chain_add(net, &spec, chain));
    return net;
}

/* Objects of a test that may fail: the teardown frees them even when an
 * assertion ends the test early, so memory checkers report only real leaks. */
typedef struct fixture {
    grn_network *net;
    grn_sim *sim;
} fixture;

static int fixture_setup(void **state)
{
    static const fixture empty = {NULL, NULL};
    fixture *f = test_malloc(sizeof *f);
    *f = empty;
    *state = f;
    return 0;
}

static int fixture_teardown(void **state)
{
    fixture *f = *state;
    grn_sim_destroy(f->sim);
    grn_network_destroy(f->net);
    test_free(f);
    return 0;
}

#define fixture_test(f) cmocka_unit_test_setup_teardown(f, fixture_setup, fixture_teardown)

/* Every grain's velocity and displacement, to compare before and after. */
typedef struct snapshot {
    double t;
    double v[TU_N][2], u[TU_N][2];
    size_t n;
} snapshot;

static snapshot take_snapshot(const grn_sim *sim)
{
    snapshot s;
    memset(&s, 0, sizeof s);
    assert_ok(grn_sim_grain_count(sim, &s.n));
    assert_true(s.n <= TU_N);
    assert_ok(grn_sim_time(sim, &s.t));
    for (size_t g = 0; g < s.n; g++) {
        assert_ok(grn_sim_velocity(sim, g, s.v[g]));
        assert_ok(grn_sim_displacement(sim, g, s.u[g]));
    }
    return s;
}

static void assert_unchanged(const grn_sim *sim, const snapshot *before)
{
    snapshot now = take_snapshot(sim);
    assert_int_equal(now.n, before->n);
    assert_true(now.t == before->t);
    assert_memory_equal(now.v, before->v, sizeof now.v);
    assert_memory_equal(now.u, before->u, sizeof now.u);
}

/* Status of create with the given options; the handle must stay NULL on failure. */
static int create_status(const grn_network *net, const grn_sim_options *o)
{
    grn_sim *sim = (grn_sim *)&sim; /* not NULL, to see that it is reset */
    int rc = grn_sim_create(&sim, net, o);
    if (rc == GRN_OK)
        grn_sim_destroy(sim);
    else
        assert_null(sim);
    return rc;
}

/* ---- creation ------------------------------------------------------------------ */

static void test_create_rejects_null_and_empty_network(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = NULL;
    assert_status(grn_sim_create(NULL, net, NULL), GRN_EINVAL);
    assert_status(create_status(NULL, NULL), GRN_EINVAL);
    grn_network *empty = NULL;
    assert_ok(grn_network_create(&empty));
    assert_status(create_status(empty, NULL), GRN_EINVAL);
    grn_network_destroy(empty);
    assert_ok(grn_sim_create(&sim, net, NULL));
    grn_sim_destroy(sim);
    grn_sim_destroy(NULL);
    grn_network_destroy(net);
}

static void test_create_with_null_options_uses_the_defaults(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, NULL));
    grn_model model = GRN_MODEL_PLANAR;
    double dt = 0.0, t = -1.0;
    size_t n = 0, dof = 0;
    grn_integrator_stats st;
    assert_ok(grn_sim_model(sim, &model));
    assert_ok(grn_sim_dt(sim, &dt));
    assert_ok(grn_sim_time(sim, &t));
    assert_ok(grn_sim_grain_count(sim, &n));
    assert_ok(grn_sim_dof_count(sim, &dof));
    assert_ok(grn_sim_stats(sim, &st));
    assert_int_equal(model, GRN_MODEL_AXIAL);
    assert_true(dt == 1e-9 && t == 0.0);
    assert_int_equal(n, SMALL_N);
    assert_int_equal(dof, SMALL_N); /* one dof per chain grain in the axial model */
    assert_int_equal(st.steps, 0);
    assert_string_equal(grn_sim_last_error(sim), "");
    /* nothing moves: every grain sleeps (the default), so after the first
     * evaluation at the start no force is evaluated; the steps count */
    assert_ok(grn_sim_step(sim, 10));
    assert_ok(grn_sim_stats(sim, &st));
    assert_int_equal(st.steps, 10);
    assert_int_equal(st.force_evals, 1);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_planar_model_has_two_dofs_per_grain(void **state)
{
    (void)state;
    size_t ch, dof = 0;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_PLANAR);
    assert_ok(grn_sim_dof_count(sim, &dof));
    assert_int_equal(dof, 2 * SMALL_N);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_create_rejects_bad_options(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    const grn_sim_options good = GRN_SIM_OPTIONS_INIT;
    grn_sim_options o = good;

    o.struct_size = sizeof(grn_sim_options) - 1;
    assert_status(create_status(net, &o), GRN_EVERSION);
    o.struct_size = 0;
    assert_status(create_status(net, &o), GRN_EVERSION);
    o = good;
    o.model = (grn_model)7;
    assert_status(create_status(net, &o), GRN_EINVAL);

    const double bad_dt[] = {0.0, -1e-9, NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof bad_dt / sizeof bad_dt[0]; i++) {
        o = good;
        o.dt = bad_dt[i];
        assert_status(create_status(net, &o), GRN_EINVAL);
    }
    const double bad_bound[] = {0.0, -1.0, NAN, -INFINITY};
    for (size_t i = 0; i < sizeof bad_bound / sizeof bad_bound[0]; i++) {
        o = good;
        o.max_energy_error = bad_bound[i];
        assert_status(create_status(net, &o), GRN_EINVAL);
    }
    o = good;
    o.check_interval = 0;
    assert_status(create_status(net, &o), GRN_EINVAL);

    grn_integrator_type future = *grn_integrator_verlet;
    future.abi_version = GRN_INTEGRATOR_TYPE_ABI + 1u;
    o = good;
    o.integrator = &future;
    assert_status(create_status(net, &o), GRN_EVERSION);

    o = good;
    o.max_energy_error = INFINITY; /* "inf: never" */
    assert_ok(create_status(net, &o));
    assert_ok(create_status(net, &good));
    grn_network_destroy(net);
}

static void test_create_rejects_repeated_contact_pair(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(3, &ch);
    grn_force_law law;
    assert_ok(grn_force_law_hertz(1e9, &law));
    /* the chain joined 0-1 and 1-2; the same pair reversed */
    assert_ok(grn_network_add_contact(net, 1, 0, &law, NULL));
    assert_status(create_status(net, NULL), GRN_EINVAL);
    grn_network_destroy(net);

    net = small_chain(3, &ch);
    assert_ok(grn_network_add_contact(net, 1, 2, &law, NULL)); /* same order */
    assert_status(create_status(net, NULL), GRN_EINVAL);
    grn_network_destroy(net);
}

static void test_create_rejects_contact_between_coincident_grains(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double p[2] = {0.0, 0.0}, axis[2] = {1.0, 0.0};
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, p, axis, NULL));
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, p, axis, NULL));
    grn_force_law law;
    assert_ok(grn_force_law_hertz(1e9, &law));
    assert_ok(grn_network_add_contact(net, 0, 1, &law, NULL));
    assert_status(create_status(net, NULL), GRN_EINVAL);
    grn_network_destroy(net);
}

static void test_simulation_keeps_its_own_copy_of_the_network(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const double p[2] = {1.0, 1.0};
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, p, NULL, NULL));
    grn_network_destroy(net);
    size_t n = 0;
    assert_ok(grn_sim_grain_count(sim, &n));
    assert_int_equal(n, SMALL_N);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 100));
    grn_sim_destroy(sim);
}

/* network.h: a rest overlap within the coordinates' round-off counts as
 * zero. A barely touching chain laid far from the origin and along a
 * direction that binary fractions do not represent exactly must stay at
 * rest, exactly, in both models. */
static void test_barely_touching_chain_far_from_origin_stays_at_rest(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.origin[0] = 1000.0;
    spec.origin[1] = -300.0;
    spec.axis[0] = 0.6;
    spec.axis[1] = 0.8;
    assert_ok(grn_chain_add(net, &spec, NULL));
    const grn_model models[2] = {GRN_MODEL_AXIAL, GRN_MODEL_PLANAR};
    for (int m = 0; m < 2; m++) {
        grn_sim *sim = tu_sim(net, 1e-9, models[m]);
        assert_ok(grn_sim_step(sim, 1000));
        for (size_t g = 0; g < TU_N; g++) {
            double v[2];
            assert_ok(grn_sim_velocity(sim, g, v));
            assert_true(v[0] == 0.0 && v[1] == 0.0);
        }
        grn_sim_destroy(sim);
    }
    grn_network_destroy(net);
}

/* ---- getters and dt -------------------------------------------------------------- */

/* The simulation reports the grains and chains of the network it copied. */
static void test_grain_and_chain_getters_report_the_network(void **state)
{
    fixture *f = *state;
    assert_ok(grn_network_create(&f->net));
    grn_chain_spec c = GRN_CHAIN_SPEC_INIT;
    c.n = 4;
    c.mass = 2e-3;
    c.diameter = 6e-3;
    c.origin[0] = 1.0;
    c.axis[0] = 0.0;
    c.axis[1] = 1.0;
    size_t first_chain, second_chain;
    assert_ok(grn_chain_add(f->net, &c, &first_chain));
    c.n = 3;
    c.origin[0] = -1.0;
    assert_ok(grn_chain_add(f->net, &c, &second_chain));
    assert_ok(grn_sim_create(&f->sim, f->net, NULL));
    size_t count = 0, first = 99, n = 0;
    double axis[2] = {0.0, 0.0};
    assert_ok(grn_sim_chain_count(f->sim, &count));
    assert_int_equal(count, 2);
    assert_ok(grn_sim_chain(f->sim, second_chain, &first, &n, axis));
    assert_int_equal(first, 4);
    assert_int_equal(n, 3);
    assert_true(axis[0] == 0.0 && axis[1] == 1.0);
    for (size_t g = 0; g < 7; g++) {
        double m, r, ref[2], net_m, net_r, net_ref[2];
        assert_ok(grn_sim_grain(f->sim, g, &m, &r, ref));
        assert_ok(grn_network_grain(f->net, g, &net_m, &net_r, net_ref, NULL));
        assert_true(m == net_m && r == net_r && ref[0] == net_ref[0] && ref[1] == net_ref[1]);
    }
    size_t n_contacts = 0, net_contacts = 0;
    assert_ok(grn_sim_contact_count(f->sim, &n_contacts));
    assert_ok(grn_network_contact_count(f->net, &net_contacts));
    assert_int_equal(n_contacts, net_contacts);
    for (size_t ct = 0; ct < n_contacts; ct++) {
        size_t i, j, net_i, net_j;
        grn_force_law law, net_law;
        assert_ok(grn_sim_contact(f->sim, ct, &i, &j, &law));
        assert_ok(grn_network_contact(f->net, ct, &net_i, &net_j, &net_law));
        assert_true(i == net_i && j == net_j && law.type == net_law.type &&
                    law.params[0] == net_law.params[0]);
    }
    assert_status(grn_sim_contact(f->sim, n_contacts, NULL, NULL, NULL), GRN_ERANGE);
    double ref[2];
    assert_int_equal(grn_sim_set_error(f->sim, GRN_ERANGE, "grain %d", 12), GRN_ERANGE);
    assert_string_equal(grn_sim_last_error(f->sim), "grain 12");
    assert_ok(grn_sim_grain(f->sim, 5, NULL, NULL, ref));
    assert_true(ref[0] == -1.0 && ref[1] == 2 * 6e-3); /* grain 2 of its chain */
}

/* ---- observers ------------------------------------------------------------------ */

typedef struct counting_observer {
    size_t steps, restarts, destroys;
    size_t stop_after; /* return GRN_OBSERVER_STOP at this call (0: never) */
    int fail_with;     /* status returned at stop_after instead, if not 0 */
    double last_t;
} counting_observer;

static int count_step(void *ctx, const grn_sim *sim)
{
    counting_observer *c = ctx;
    c->steps++;
    assert_ok(grn_sim_time(sim, &c->last_t));
    if (c->stop_after && c->steps == c->stop_after)
        return c->fail_with ? c->fail_with : GRN_OBSERVER_STOP;
    return GRN_OK;
}

static void count_restart(void *ctx, const grn_sim *sim)
{
    (void)sim;
    ((counting_observer *)ctx)->restarts++;
}

static void count_destroy(void *ctx) { ((counting_observer *)ctx)->destroys++; }

static grn_observer counting_spec(counting_observer *c, size_t stride)
{
    grn_observer o = GRN_OBSERVER_INIT;
    o.step = count_step;
    o.restart = count_restart;
    o.destroy = count_destroy;
    o.ctx = c;
    o.stride = stride;
    return o;
}

/* An observer runs after every stride steps; GRN_OBSERVER_STOP ends the
 * stepping call after that step with GRN_OK, an error ends it with the
 * error; restart runs on a setter, destroy with the simulation, not on
 * removal. */
static void test_observers_stride_stop_error_restart_destroy(void **state)
{
    fixture *f = *state;
    size_t chain;
    f->net = small_chain(SMALL_N, &chain);
    assert_ok(grn_sim_create(&f->sim, f->net, NULL));
    assert_ok(grn_sim_strike_chain(f->sim, chain, 1.0));
    double dt;
    assert_ok(grn_sim_dt(f->sim, &dt));

    counting_observer every3 = {0, 0, 0, 0, 0, 0.0}, stopper = {0, 0, 0, 4, 0, 0.0};
    grn_observer o3 = counting_spec(&every3, 3), os = counting_spec(&stopper, 1);
    size_t id3, ids;
    assert_ok(grn_sim_add_observer(f->sim, &o3, &id3));
    assert_ok(grn_sim_add_observer(f->sim, &os, &ids));
    assert_true(id3 != ids);
    assert_ok(grn_sim_advance_to(f->sim, 100.0 * dt));
    double t;
    assert_ok(grn_sim_time(f->sim, &t));
    assert_true(t == 4.0 * dt); /* stopped after the fourth step */
    assert_int_equal(stopper.steps, 4);
    assert_int_equal(every3.steps, 1);
    assert_true(every3.last_t == 3.0 * dt);

    assert_ok(grn_sim_remove_observer(f->sim, ids));
    assert_int_equal(stopper.destroys, 0);
    assert_status(grn_sim_remove_observer(f->sim, ids), GRN_ERANGE);
    assert_ok(grn_sim_step(f->sim, 9));
    assert_int_equal(every3.steps, 4);

    counting_observer failing = {0, 0, 0, 2, GRN_EDOMAIN, 0.0};
    grn_observer of = counting_spec(&failing, 1);
    size_t idf;
    assert_ok(grn_sim_add_observer(f->sim, &of, &idf));
    assert_status(grn_sim_step(f->sim, 10), GRN_EDOMAIN);
    assert_int_equal(failing.steps, 2);
    assert_non_null(strstr(grn_sim_last_error(f->sim), "observer"));
    assert_ok(grn_sim_remove_observer(f->sim, idf));

    const double v[2] = {0.5, 0.0};
    assert_ok(grn_sim_set_velocity(f->sim, 0, v));
    assert_int_equal(every3.restarts, 1);
    grn_sim_destroy(f->sim);
    f->sim = NULL;
    assert_int_equal(every3.destroys, 1);
    assert_int_equal(stopper.destroys, 0);
}

/* What an observer reads: the state view agrees with the getters, a
 * sleeping grain in free flight is up to date, and a contact's overlap is
 * the axial chain's z = u_i - u_j. */
typedef struct view_check {
    size_t flyer;
    double v_fly, calls;
} view_check;

static int check_view(void *ctx, const grn_sim *sim)
{
    view_check *c = ctx;
    grn_state_view view;
    assert_ok(grn_sim_state_view(sim, &view));
    double t;
    assert_ok(grn_sim_time(sim, &t));
    for (size_t g = 0; g < view.n_grains; g++) {
        double u[2];
        assert_ok(grn_sim_displacement(sim, g, u));
        assert_true(view.ndof[g] == 1);
        assert_true(view.q[view.dof0[g]] * view.axis[2 * g] == u[0]);
    }
    /* grain `flyer` left the chain at t = 0 and flies freely */
    assert_near(view.q[view.dof0[c->flyer]], -c->v_fly * t, 1e-15 * c->v_fly * t + 1e-300);
    size_t count;
    assert_ok(grn_sim_contact_count(sim, &count));
    for (size_t k = 0; k < count; k++) {
        size_t i, j;
        double z;
        assert_ok(grn_sim_contact(sim, k, &i, &j, NULL));
        assert_ok(grn_sim_contact_overlap(sim, k, &z));
        assert_int_equal(j, i + 1);
        const double expect = view.q[view.dof0[i]] - view.q[view.dof0[j]];
        assert_near(z, expect, 4.0 * DBL_EPSILON * fabs(view.q[view.dof0[i]]) + 1e-300);
    }
    c->calls++;
    return GRN_OK;
}

static void test_observer_reads_an_up_to_date_state(void **state)
{
    fixture *f = *state;
    size_t chain;
    f->net = small_chain(SMALL_N, &chain);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.sleep = 1;
    assert_ok(grn_sim_create(&f->sim, f->net, &o));
    const double v[2] = {-0.3, 0.0}; /* grain 0 flies off the free end */
    assert_ok(grn_sim_set_velocity(f->sim, 0, v));
    view_check c = {0, 0.3, 0};
    grn_observer obs = GRN_OBSERVER_INIT;
    obs.step = check_view;
    obs.ctx = &c;
    obs.stride = 50;
    assert_ok(grn_sim_add_observer(f->sim, &obs, NULL));
    assert_ok(grn_sim_step(f->sim, 1000));
    assert_true(c.calls == 20);
    size_t awake;
    assert_ok(grn_sim_awake_count(f->sim, &awake));
    assert_true(awake < SMALL_N); /* the flyer was asleep while observed */
}

static void test_getters_reject_null(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_model model;
    size_t n;
    double x;
    grn_integrator_stats st;
    int flag;
    assert_status(grn_sim_model(NULL, &model), GRN_EINVAL);
    assert_status(grn_sim_model(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_grain_count(NULL, &n), GRN_EINVAL);
    assert_status(grn_sim_grain_count(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_dof_count(NULL, &n), GRN_EINVAL);
    assert_status(grn_sim_dof_count(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_time(NULL, &x), GRN_EINVAL);
    assert_status(grn_sim_time(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_dt(NULL, &x), GRN_EINVAL);
    assert_status(grn_sim_dt(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_stats(NULL, &st), GRN_EINVAL);
    assert_status(grn_sim_stats(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_is_junction(NULL, 0, &flag), GRN_EINVAL);
    assert_status(grn_sim_is_junction(sim, 0, NULL), GRN_EINVAL);
    assert_status(grn_sim_junction_displacement(NULL, &x), GRN_EINVAL);
    assert_status(grn_sim_junction_displacement(sim, NULL), GRN_EINVAL);
    assert_status(grn_sim_reset(NULL), GRN_EINVAL);
    assert_status(grn_sim_step(NULL, 1), GRN_EINVAL);
    assert_status(grn_sim_advance_to(NULL, 1e-6), GRN_EINVAL);
    assert_status(grn_sim_advance_to_peak(NULL, 0, 1e-6, NULL, NULL), GRN_EINVAL);
    assert_status(grn_sim_strike_chain(NULL, 0, 1.0), GRN_EINVAL);
    assert_status(grn_sim_set_dt(NULL, 1e-9), GRN_EINVAL);
    assert_non_null(grn_sim_last_error(NULL));
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_is_junction_rejects_bad_grain(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    int flag = 42;
    assert_status(grn_sim_is_junction(sim, SMALL_N, &flag), GRN_ERANGE);
    assert_status(grn_sim_is_junction(sim, (size_t)-1, &flag), GRN_ERANGE);
    assert_int_equal(flag, 42);
    assert_ok(grn_sim_is_junction(sim, SMALL_N - 1, &flag));
    assert_int_equal(flag, 0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_set_dt_rejects_bad_steps_and_keeps_dt(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const double bad[] = {0.0, -0.0, -1e-9, NAN, INFINITY, -INFINITY};
    double dt;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_status(grn_sim_set_dt(sim, bad[i]), GRN_EINVAL);
        assert_true(grn_sim_last_error(sim)[0] != '\0');
        assert_ok(grn_sim_dt(sim, &dt));
        assert_true(dt == 1e-9);
    }
    assert_ok(grn_sim_set_dt(sim, 2e-9));
    assert_ok(grn_sim_step(sim, 10));
    double t;
    assert_ok(grn_sim_time(sim, &t));
    assert_near(t, 2e-8, 2.0 * DBL_EPSILON * 2e-8);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- state setters and getters ------------------------------------------------------- */

static void test_set_velocity_rejects_bad_input_and_keeps_state(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 50));
    snapshot before = take_snapshot(sim);

    const double nan_v[2] = {NAN, 0.0}, inf_v[2] = {INFINITY, 0.0}, ninf_v[2] = {0.0, -INFINITY};
    const double off_axis[2] = {0.0, 1.0}, slightly_off[2] = {1.0, 1e-9};
    const double good[2] = {0.5, 0.0};
    assert_status(grn_sim_set_velocity(sim, 0, NULL), GRN_EINVAL);
    assert_status(grn_sim_set_velocity(sim, 0, nan_v), GRN_EINVAL);
    assert_status(grn_sim_set_velocity(sim, 0, inf_v), GRN_EINVAL);
    assert_status(grn_sim_set_velocity(sim, 0, ninf_v), GRN_EINVAL);
    assert_status(grn_sim_set_velocity(sim, 0, off_axis), GRN_EINVAL);
    assert_status(grn_sim_set_velocity(sim, 0, slightly_off), GRN_EINVAL);
    assert_true(grn_sim_last_error(sim)[0] != '\0');
    assert_status(grn_sim_set_velocity(sim, SMALL_N, good), GRN_ERANGE);
    assert_status(grn_sim_set_velocity(sim, (size_t)-1, good), GRN_ERANGE);
    assert_status(grn_sim_set_velocity(NULL, 0, good), GRN_EINVAL);
    assert_unchanged(sim, &before);

    /* usable: a valid call sets exactly the given velocity */
    assert_ok(grn_sim_set_velocity(sim, 0, good));
    double v[2];
    assert_ok(grn_sim_velocity(sim, 0, v));
    assert_true(v[0] == 0.5 && v[1] == 0.0);
    assert_ok(grn_sim_step(sim, 10));
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* sim.h: an off-axis component up to 1e-12 of the vector is round-off and
 * accepted (the velocity is then taken along the axis). */
static void test_set_velocity_accepts_roundoff_off_axis(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const double v_in[2] = {1.0, 1e-13};
    assert_ok(grn_sim_set_velocity(sim, 2, v_in));
    double v[2];
    assert_ok(grn_sim_velocity(sim, 2, v));
    assert_true(v[0] == 1.0 && v[1] == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_planar_model_accepts_any_direction(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_PLANAR);
    const double v_in[2] = {0.25, -0.75}, u_in[2] = {1e-7, 2e-7};
    double v[2], u[2];
    assert_ok(grn_sim_set_velocity(sim, 1, v_in));
    assert_ok(grn_sim_set_displacement(sim, 1, u_in));
    assert_ok(grn_sim_velocity(sim, 1, v));
    assert_ok(grn_sim_displacement(sim, 1, u));
    assert_memory_equal(v, v_in, sizeof v);
    assert_memory_equal(u, u_in, sizeof u);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_set_displacement_rejects_bad_input_and_keeps_state(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    snapshot before = take_snapshot(sim);
    const double nan_u[2] = {0.0, NAN}, inf_u[2] = {-INFINITY, 0.0}, off_axis[2] = {1e-7, 1e-7};
    const double good[2] = {1e-7, 0.0};
    assert_status(grn_sim_set_displacement(sim, 1, NULL), GRN_EINVAL);
    assert_status(grn_sim_set_displacement(sim, 1, nan_u), GRN_EINVAL);
    assert_status(grn_sim_set_displacement(sim, 1, inf_u), GRN_EINVAL);
    assert_status(grn_sim_set_displacement(sim, 1, off_axis), GRN_EINVAL);
    assert_status(grn_sim_set_displacement(sim, SMALL_N, good), GRN_ERANGE);
    assert_status(grn_sim_set_displacement(NULL, 1, good), GRN_EINVAL);
    assert_unchanged(sim, &before);
    /* a valid displacement of grain 0 toward grain 1 compresses their
     * contact: stepping then pushes grain 1 forward */
    assert_ok(grn_sim_set_displacement(sim, 0, good));
    assert_ok(grn_sim_step(sim, 10));
    assert_true(tu_vx(sim, 1) > 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_state_getters_reject_bad_input_and_leave_outputs(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    double x[2] = {TU_SENTINEL, TU_SENTINEL};
    assert_status(grn_sim_velocity(sim, SMALL_N, x), GRN_ERANGE);
    assert_status(grn_sim_displacement(sim, SMALL_N, x), GRN_ERANGE);
    assert_status(grn_sim_velocity(NULL, 0, x), GRN_EINVAL);
    assert_status(grn_sim_displacement(NULL, 0, x), GRN_EINVAL);
    assert_true(x[0] == TU_SENTINEL && x[1] == TU_SENTINEL);
    assert_status(grn_sim_velocity(sim, 0, NULL), GRN_EINVAL);
    assert_status(grn_sim_displacement(sim, 0, NULL), GRN_EINVAL);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Getters take the simulation as const and never write to it (status.h): a
 * failed getter leaves the last message of a failed non-const call as it
 * was, so that several threads may read one simulation at once. */
static void test_failed_getters_leave_the_last_message(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_status(grn_sim_strike_chain(sim, ch + 1, 1.0), GRN_ERANGE);
    char before[256];
    snprintf(before, sizeof before, "%s", grn_sim_last_error(sim));
    assert_true(before[0] != '\0');
    double x[2];
    int flag;
    assert_status(grn_sim_velocity(sim, SMALL_N, x), GRN_ERANGE);
    assert_status(grn_sim_displacement(sim, SMALL_N, x), GRN_ERANGE);
    assert_status(grn_sim_is_junction(sim, SMALL_N, &flag), GRN_ERANGE);
    assert_string_equal(grn_sim_last_error(sim), before);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_strike_chain_sets_the_striker_and_rejects_bad_input(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    snapshot before = take_snapshot(sim);
    const double bad[] = {0.0, -1.0, NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_status(grn_sim_strike_chain(sim, ch, bad[i]), GRN_EINVAL);
    assert_status(grn_sim_strike_chain(sim, ch + 1, 1.0), GRN_ERANGE);
    assert_unchanged(sim, &before);
    assert_ok(grn_sim_strike_chain(sim, ch, 2.5));
    /* grain n moves at vimp toward the chain's start: -vimp * axis */
    double v[2];
    assert_ok(grn_sim_velocity(sim, tu_chain_grain(net, ch, SMALL_N), v));
    assert_true(v[0] == -2.5 && v[1] == 0.0);
    for (size_t k = 1; k < SMALL_N; k++)
        assert_true(tu_vx(sim, tu_chain_grain(net, ch, k)) == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- stepping to a time ---------------------------------------------------------------- */

static void test_step_counts_steps_and_time(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 1000));
    assert_ok(grn_sim_step(sim, 0));
    double t;
    assert_ok(grn_sim_time(sim, &t));
    /* t = k dt, one rounding */
    assert_near(t, 1000.0 * 1e-9, DBL_EPSILON * 1e-6);
    assert_int_equal(tu_steps(sim), 1000);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* sim.h: "the last one shortened so that the time is t_end" - exactly. */
static void test_advance_to_lands_exactly_on_t_end(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    /* multiples of dt, fractions of it, and values that k*dt misses by an ulp */
    const double targets[] = {7e-9, 2.5e-8, 3.3e-7, 1e-6, 1.0000000001e-6, 1.23456789e-5, 3e-5};
    double t;
    for (size_t i = 0; i < sizeof targets / sizeof targets[0]; i++) {
        assert_ok(grn_sim_advance_to(sim, targets[i]));
        assert_ok(grn_sim_time(sim, &t));
        assert_true(t == targets[i]);
    }
    /* t_end equal to the current time: nothing to do */
    assert_ok(grn_sim_advance_to(sim, t));
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A t_end a hair (well below 1e-9 dt) after the current time must still be
 * reached exactly. */
static void test_advance_to_lands_exactly_on_t_end_a_hair_ahead(void **state)
{
    fixture *f = *state;
    size_t ch;
    grn_network *net = f->net = small_chain(SMALL_N, &ch);
    grn_sim *sim = f->sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 1000));
    double t0, t;
    assert_ok(grn_sim_time(sim, &t0));
    const double target = nextafter(t0, INFINITY);
    assert_ok(grn_sim_advance_to(sim, target));
    assert_ok(grn_sim_time(sim, &t));
    if (t != target)
        print_error("advance_to(%.17g) from %.17g stopped at %.17g\n", target, t0, t);
    assert_true(t == target);
}

static void test_advance_to_rejects_past_or_nonfinite_time(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_advance_to(sim, 1e-7));
    snapshot before = take_snapshot(sim);
    const double bad[] = {5e-8, -1.0, NAN, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_status(grn_sim_advance_to(sim, bad[i]), GRN_EINVAL);
    assert_unchanged(sim, &before);
    assert_ok(grn_sim_advance_to(sim, 2e-7));
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- stepping to a peak ------------------------------------------------------------------- */

static void test_advance_to_peak_rejects_bad_input(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 10));
    snapshot before = take_snapshot(sim);
    double tp = TU_SENTINEL, vp = TU_SENTINEL;
    assert_status(grn_sim_advance_to_peak(sim, SMALL_N, 1e-5, &tp, &vp), GRN_ERANGE);
    assert_status(grn_sim_advance_to_peak(sim, 0, before.t, &tp, &vp), GRN_EINVAL);
    assert_status(grn_sim_advance_to_peak(sim, 0, 0.0, &tp, &vp), GRN_EINVAL);
    assert_status(grn_sim_advance_to_peak(sim, 0, NAN, &tp, &vp), GRN_EINVAL);
    assert_status(grn_sim_advance_to_peak(sim, 0, INFINITY, &tp, &vp), GRN_EINVAL);
    assert_true(tp == TU_SENTINEL && vp == TU_SENTINEL);
    assert_unchanged(sim, &before);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* The wave needs ~40 us to reach grain 30 of the paper chain and longer
 * for grain 1: by 10 us grain 1 has not moved beyond round-off. */
static void test_advance_to_peak_reports_no_event_before_limit(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    double tp = TU_SENTINEL, vp = TU_SENTINEL, t;
    assert_status(grn_sim_advance_to_peak(sim, tu_chain_grain(net, ch, 1), 10e-6, &tp, &vp),
                  GRN_ENOEVENT);
    assert_true(tp == TU_SENTINEL && vp == TU_SENTINEL);
    assert_ok(grn_sim_time(sim, &t));
    assert_true(t >= 10e-6 && t < 10e-6 + 2e-9);
    assert_true(grn_sim_last_error(sim)[0] != '\0');
    /* a chain at rest has no maximum anywhere */
    assert_ok(grn_sim_reset(sim));
    assert_status(grn_sim_advance_to_peak(sim, tu_chain_grain(net, ch, 30), 1e-6, &tp, &vp),
                  GRN_ENOEVENT);
    /* still usable: the wave does reach grain 30 */
    assert_ok(grn_sim_reset(sim));
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_advance_to_peak(sim, tu_chain_grain(net, ch, 30), 1e-4, &tp, &vp));
    assert_true(vp > 0.0 && vp < 1.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- reset ---------------------------------------------------------------------------- */

static void test_reset_restores_rest_and_reproduces_a_run(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const size_t g30 = tu_chain_grain(net, ch, 30);
    double t1, v1, t2, v2;
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_advance_to_peak(sim, g30, 1e-4, &t1, &v1));

    assert_ok(grn_sim_reset(sim));
    double t, err, jd, ek, ep;
    assert_ok(grn_sim_time(sim, &t));
    assert_true(t == 0.0);
    for (size_t g = 0; g < TU_N; g++) {
        double v[2], u[2];
        assert_ok(grn_sim_velocity(sim, g, v));
        assert_ok(grn_sim_displacement(sim, g, u));
        assert_true(v[0] == 0.0 && v[1] == 0.0 && u[0] == 0.0 && u[1] == 0.0);
    }
    assert_ok(grn_probe_energy(sim, &ek, &ep));
    assert_true(ek == 0.0 && ep == 0.0);
    assert_ok(grn_probe_energy_error(sim, &err));
    assert_true(err == 0.0);
    assert_ok(grn_sim_junction_displacement(sim, &jd));
    assert_true(jd == 0.0);
    assert_string_equal(grn_sim_last_error(sim), "");

    /* the same run again gives the same numbers, bit for bit */
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_advance_to_peak(sim, g30, 1e-4, &t2, &v2));
    assert_true(t2 == t1 && v2 == v1);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- unstable runs --------------------------------------------------------------------- */

/* dt = 1e-5 s is ~6 tau: the first step drives an overlap of 1e-5 m, eight
 * times the largest physical one, and the state overflows within a few
 * steps. */
#define UNSTABLE_DT 1e-5

/* The step number the message names ("... step N ..."). */
static unsigned long long step_in_message(const char *msg)
{
    const char *p = strstr(msg, "step ");
    assert_non_null(p);
    unsigned long long n = 0;
    assert_int_equal(sscanf(p + 5, "%llu", &n), 1);
    return n;
}

/* Every getter and probe either succeeds with finite numbers or reports
 * GRN_EUNSTABLE with its outputs untouched. */
static void assert_no_nonfinite_output(const grn_sim *sim)
{
    size_t n;
    assert_ok(grn_sim_grain_count(sim, &n));
    for (size_t g = 0; g < n; g++) {
        double v[2] = {TU_SENTINEL, TU_SENTINEL}, u[2] = {TU_SENTINEL, TU_SENTINEL};
        int rc = grn_sim_velocity(sim, g, v);
        if (rc == GRN_OK)
            assert_true(isfinite(v[0]) && isfinite(v[1]));
        else
            assert_true(rc == GRN_EUNSTABLE && v[0] == TU_SENTINEL && v[1] == TU_SENTINEL);
        rc = grn_sim_displacement(sim, g, u);
        if (rc == GRN_OK)
            assert_true(isfinite(u[0]) && isfinite(u[1]));
        else
            assert_true(rc == GRN_EUNSTABLE && u[0] == TU_SENTINEL && u[1] == TU_SENTINEL);
    }
    double ek = TU_SENTINEL, ep = TU_SENTINEL, err = TU_SENTINEL, e = TU_SENTINEL, jd = TU_SENTINEL;
    int rc = grn_probe_energy(sim, &ek, &ep);
    assert_true(rc == GRN_OK ? isfinite(ek) && isfinite(ep)
                             : rc == GRN_EUNSTABLE && ek == TU_SENTINEL && ep == TU_SENTINEL);
    rc = grn_probe_energy_error(sim, &err);
    assert_true(rc == GRN_OK ? isfinite(err) : rc == GRN_EUNSTABLE && err == TU_SENTINEL);
    const size_t all[3] = {0, 1, 2};
    rc = grn_probe_grains_energy(sim, 3, all, &e);
    assert_true(rc == GRN_OK ? isfinite(e) : rc == GRN_EUNSTABLE && e == TU_SENTINEL);
    rc = grn_sim_junction_displacement(sim, &jd);
    assert_true(rc == GRN_OK ? isfinite(jd) : rc == GRN_EUNSTABLE && jd == TU_SENTINEL);
    double t;
    assert_ok(grn_sim_time(sim, &t));
    assert_true(isfinite(t));
}

/* grn_probe_grain_energies after a blow-up: finite values or GRN_EUNSTABLE
 * with the caller's array untouched. */
static void assert_grain_energies_finite_or_untouched(const grn_sim *sim)
{
    double e[TU_N];
    for (size_t g = 0; g < TU_N; g++)
        e[g] = TU_SENTINEL;
    int rc = grn_probe_grain_energies(sim, e);
    for (size_t g = 0; g < TU_N; g++) {
        if (!isfinite(e[g]) || (rc != GRN_OK && e[g] != TU_SENTINEL))
            print_error("grn_probe_grain_energies returned %s and wrote energies[%zu] = %g\n",
                        grn_status_name(rc), g, e[g]);
        if (rc == GRN_OK)
            assert_true(isfinite(e[g]));
        else
            assert_true(rc == GRN_EUNSTABLE && e[g] == TU_SENTINEL);
    }
}

static grn_sim *unstable_paper_sim(grn_network **net, size_t *ch)
{
    *net = tu_paper_chain(GRN_PAPER_HERTZ_K, ch);
    grn_sim *sim = tu_sim(*net, UNSTABLE_DT, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, *ch, 1.0));
    return sim;
}

static void test_unstable_run_is_stopped_and_named(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net;
    grn_sim *sim = unstable_paper_sim(&net, &ch);
    const grn_sim_options defaults = GRN_SIM_OPTIONS_INIT;
    assert_status(grn_sim_step(sim, 1000000), GRN_EUNSTABLE);
    /* a state that is already non-finite is caught at the next full check */
    const unsigned long long steps = tu_steps(sim);
    assert_true(steps >= 1 && steps <= defaults.check_interval);
    const char *msg = grn_sim_last_error(sim);
    print_message("    unstable run: \"%s\"\n", msg);
    assert_int_equal(step_in_message(msg), steps);
    assert_no_nonfinite_output(sim);

    /* no more stepping until reset */
    assert_status(grn_sim_step(sim, 1), GRN_EUNSTABLE);
    assert_status(grn_sim_advance_to(sim, 1.0), GRN_EUNSTABLE);
    assert_int_equal(tu_steps(sim), steps);
    assert_no_nonfinite_output(sim);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_unstable_run_leaves_grain_energies_finite_or_untouched(void **state)
{
    fixture *f = *state;
    size_t ch;
    f->sim = unstable_paper_sim(&f->net, &ch);
    assert_status(grn_sim_step(f->sim, 1000000), GRN_EUNSTABLE);
    assert_grain_energies_finite_or_untouched(f->sim);
}

static void test_unstable_simulation_refuses_new_state_until_reset(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net;
    grn_sim *sim = unstable_paper_sim(&net, &ch);
    assert_status(grn_sim_step(sim, 1000000), GRN_EUNSTABLE);
    const double v[2] = {-1.0, 0.0};
    assert_status(grn_sim_set_velocity(sim, TU_N - 1, v), GRN_ESTATE);
    assert_status(grn_sim_strike_chain(sim, ch, 1.0), GRN_ESTATE);

    /* reset clears the failure; with a sane dt the paper's run works */
    assert_ok(grn_sim_reset(sim));
    assert_string_equal(grn_sim_last_error(sim), "");
    assert_ok(grn_sim_set_dt(sim, 1e-9));
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    double vp;
    assert_ok(grn_sim_advance_to_peak(sim, tu_chain_grain(net, ch, 30), 1e-4, NULL, &vp));
    assert_near(vp, 0.682, 1e-3);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_unstable_run_with_trace_keeps_only_finite_samples(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net;
    grn_sim *sim = unstable_paper_sim(&net, &ch);
    size_t all[TU_N];
    for (size_t g = 0; g < TU_N; g++)
        all[g] = g;
    grn_probe *probe;
    assert_ok(grn_probe_trace_create(&probe, sim, TU_N, all, 1));
    assert_status(grn_sim_step(sim, 1000000), GRN_EUNSTABLE);
    size_t ns;
    const double *t, *v, *u;
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_ok(grn_probe_trace_data(probe, &t, &v, &u));
    assert_true(ns >= 1);
    for (size_t k = 0; k < ns * TU_N * 2; k++)
        assert_true(isfinite(v[k]) && isfinite(u[k]));
    for (size_t s = 0; s < ns; s++)
        assert_true(isfinite(t[s]));
    grn_sim_destroy(sim); /* with the probe attached */
    grn_network_destroy(net);
}

/*
 * sim.h: the energy bound is checked at every 16th state check, i.e. every
 * 16 check_interval steps, and at the end of every stepping call. Verlet's
 * energy error at dt = 1e-9 exceeds 1e-10 from the first step on (it is
 * ~2e-9 after one step, see test_solitary.c for its size), so a bound of
 * 1e-10 must stop the run at the first energy check, after
 * 16 check_interval steps.
 */
static void test_energy_bound_is_enforced_every_16_checks(void **state)
{
    fixture *f = *state;
    size_t ch;
    f->net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.max_energy_error = 1e-10;
    o.check_interval = 16;
    assert_ok(grn_sim_create(&f->sim, f->net, &o));
    grn_sim *sim = f->sim;
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_status(grn_sim_step(sim, 100000), GRN_EUNSTABLE);
    if (tu_steps(sim) > 16u * o.check_interval)
        print_error("stopped after %llu steps: %s\n", tu_steps(sim), grn_sim_last_error(sim));
    assert_true(tu_steps(sim) <= 16u * o.check_interval);
}

/* ... and at the end of a stepping call, however short. */
static void test_energy_bound_is_enforced_at_the_end_of_a_call(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.max_energy_error = 1e-10;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_status(grn_sim_step(sim, 3), GRN_EUNSTABLE);
    assert_int_equal(step_in_message(grn_sim_last_error(sim)), 3);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ... and the bound is a threshold on the documented relative error
 * |E - E0| / E0 (grn_probe_energy_error()): at the end of a call of 3 steps
 * (before any periodic check) a bound just below the error a twin run
 * reaches stops the run, one just above does not. "Just" is 1e-4 of the
 * error, far above the rounding of the two energy sums (a few eps E against
 * an error of ~1e-9 E). */
static void test_energy_bound_is_the_relative_error(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    grn_sim *twin = NULL;
    assert_ok(grn_sim_create(&twin, net, NULL));
    assert_ok(grn_sim_strike_chain(twin, ch, 1.0));
    assert_ok(grn_sim_step(twin, 3));
    double err;
    assert_ok(grn_probe_energy_error(twin, &err));
    grn_sim_destroy(twin);
    assert_true(err > 1e-12);
    const double factor[2] = {1.0 - 1e-4, 1.0 + 1e-4};
    const int want[2] = {GRN_EUNSTABLE, GRN_OK};
    for (int k = 0; k < 2; k++) {
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.max_energy_error = factor[k] * err;
        grn_sim *sim = NULL;
        assert_ok(grn_sim_create(&sim, net, &o));
        assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
        assert_status(grn_sim_step(sim, 3), want[k]);
        grn_sim_destroy(sim);
    }
    grn_network_destroy(net);
}

/* ---- energy probes ---------------------------------------------------------------------- */

/* The paper chain with three disjoint regions covering it, cut at chain
 * grains 20/21 and 35/36, struck and run to the grain-30 peak so that the
 * wave's compressed contacts straddle the 35/36 cut. */
static grn_sim *wave_with_regions(grn_network **net_out, size_t regions[3])
{
    size_t ch;
    grn_network *net = tu_paper_chain(GRN_PAPER_HERTZ_K, &ch);
    const size_t cuts[4] = {1, 21, 36, TU_N + 1};
    const char *names[3] = {"far", "middle", "near"};
    for (int r = 0; r < 3; r++) {
        size_t list[TU_N], n = 0;
        for (size_t k = cuts[r]; k < cuts[r + 1]; k++)
            list[n++] = tu_chain_grain(net, ch, k);
        assert_ok(grn_network_add_region(net, names[r], n, list, &regions[r]));
    }
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_advance_to_peak(sim, tu_chain_grain(net, ch, 30), 1e-4, NULL, NULL));
    *net_out = net;
    return sim;
}

/* Sums of <= 50 kinetic terms and 49 contact halves: each addition rounds
 * by at most eps of the running total, so 128 eps E bounds the difference. */
static void test_region_energies_add_up_to_the_total(void **state)
{
    (void)state;
    grn_network *net;
    size_t regions[3];
    grn_sim *sim = wave_with_regions(&net, regions);
    const double total = tu_energy(sim);
    double sum = 0.0, e[3];
    for (int r = 0; r < 3; r++) {
        assert_ok(grn_probe_region_energy(sim, regions[r], &e[r]));
        assert_true(e[r] >= 0.0);
        sum += e[r];
    }
    double ep;
    assert_ok(grn_probe_energy(sim, NULL, &ep));
    assert_true(ep > 1e-3 * total); /* contacts are compressed at this moment */
    assert_near(sum, total, 128.0 * DBL_EPSILON * total);
    /* the wave is near grain 30, in "middle", and straddles into "near" */
    assert_true(e[1] > e[0] && e[1] > 0.5 * total);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_grain_energies_sum_to_the_total(void **state)
{
    (void)state;
    grn_network *net;
    size_t regions[3];
    grn_sim *sim = wave_with_regions(&net, regions);
    double e[TU_N], sum = 0.0;
    assert_ok(grn_probe_grain_energies(sim, e));
    for (size_t g = 0; g < TU_N; g++) {
        double v = tu_vx(sim, g);
        /* at least its own kinetic energy, to rounding */
        assert_true(e[g] >= 0.5 * TU_MASS * v * v * (1.0 - 4.0 * DBL_EPSILON));
        sum += e[g];
    }
    const double total = tu_energy(sim);
    assert_near(sum, total, 128.0 * DBL_EPSILON * total);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/*
 * The split of probe.h: each contact's energy goes half to each of its two
 * grains. Three grains at rest positions d, 2d, 3d, pressed by overlaps
 * z01 = 1 um and z12 = 0.5 um (u = z01, 0, -z12 along +x; the axial overlap
 * is u_i - u_j, as the rest overlap of touching grains is exactly 0,
 * network.h), with velocities whose squares are exact. The middle grain must
 * get half of each contact, the end grains half of their one contact, the
 * contact energies computed here from the Hertz law U = (2/5) k z^{5/2}.
 * The library's U and pow() differ by a few roundings of U, the sums add
 * two more: 16 eps relative.
 */
static void test_grain_energies_split_each_contact_in_half(void **state)
{
    fixture *f = *state;
    size_t ch;
    f->net = small_chain(3, &ch);
    f->sim = tu_sim(f->net, 1e-9, GRN_MODEL_AXIAL);
    const double z01 = 1e-6, z12 = 0.5e-6;
    const double u[3] = {z01, 0.0, -z12}, v[3] = {0.5, -0.25, 0.125};
    for (size_t g = 0; g < 3; g++) {
        const double ug[2] = {u[g], 0.0}, vg[2] = {v[g], 0.0};
        assert_ok(grn_sim_set_displacement(f->sim, g, ug));
        assert_ok(grn_sim_set_velocity(f->sim, g, vg));
    }
    double U[2];
    for (size_t c = 0; c < 2; c++) {
        size_t i, j;
        grn_force_law law;
        assert_ok(grn_network_contact(f->net, c, &i, &j, &law));
        assert_true(i == c && j == c + 1); /* contact c joins grains c and c + 1 */
        assert_true(law.type == grn_force_hertz);
        U[c] = 0.4 * law.params[0] * pow(c == 0 ? z01 : z12, 2.5);
    }
    double e[3], ek[3], sum = 0.0;
    assert_ok(grn_probe_grain_energies(f->sim, e));
    for (size_t g = 0; g < 3; g++) {
        ek[g] = 0.5 * TU_MASS * v[g] * v[g];
        sum += e[g];
    }
    assert_rel(e[0], ek[0] + 0.5 * U[0], 16.0 * DBL_EPSILON);
    assert_rel(e[1], ek[1] + 0.5 * U[0] + 0.5 * U[1], 16.0 * DBL_EPSILON);
    assert_rel(e[2], ek[2] + 0.5 * U[1], 16.0 * DBL_EPSILON);
    double ep;
    assert_ok(grn_probe_energy(f->sim, NULL, &ep));
    assert_rel(ep, U[0] + U[1], 16.0 * DBL_EPSILON);
    assert_rel(sum, tu_energy(f->sim), 16.0 * DBL_EPSILON);
}

static void test_grains_energy_of_a_listed_set_equals_its_region(void **state)
{
    (void)state;
    grn_network *net;
    size_t regions[3];
    grn_sim *sim = wave_with_regions(&net, regions);
    size_t n;
    const size_t *list;
    double by_region, by_list;
    assert_ok(grn_network_region(net, regions[1], NULL, &n, &list));
    assert_ok(grn_probe_region_energy(sim, regions[1], &by_region));
    assert_ok(grn_probe_grains_energy(sim, n, list, &by_list));
    assert_true(by_region == by_list); /* same grains in the same order */
    double none = TU_SENTINEL;
    assert_ok(grn_probe_grains_energy(sim, 0, NULL, &none));
    assert_true(none == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_energy_probes_reject_bad_input(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    const size_t one = 0;
    assert_ok(grn_network_add_region(net, "one", 1, &one, NULL));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    double e = TU_SENTINEL, ek = TU_SENTINEL;
    double energies[SMALL_N];
    const size_t outside[2] = {0, SMALL_N};
    assert_status(grn_probe_energy(NULL, &ek, NULL), GRN_EINVAL);
    assert_status(grn_probe_grain_energies(NULL, energies), GRN_EINVAL);
    assert_status(grn_probe_grain_energies(sim, NULL), GRN_EINVAL);
    assert_status(grn_probe_region_energy(sim, 1, &e), GRN_ERANGE);
    assert_status(grn_probe_region_energy(NULL, 0, &e), GRN_EINVAL);
    assert_status(grn_probe_region_energy(sim, 0, NULL), GRN_EINVAL);
    assert_status(grn_probe_grains_energy(sim, 2, outside, &e), GRN_ERANGE);
    assert_status(grn_probe_grains_energy(sim, 1, NULL, &e), GRN_EINVAL);
    assert_status(grn_probe_grains_energy(NULL, 1, &one, &e), GRN_EINVAL);
    assert_status(grn_probe_grains_energy(sim, 1, &one, NULL), GRN_EINVAL);
    assert_status(grn_probe_energy_error(NULL, &e), GRN_EINVAL);
    assert_status(grn_probe_energy_error(sim, NULL), GRN_EINVAL);
    assert_true(e == TU_SENTINEL && ek == TU_SENTINEL);
    assert_ok(grn_probe_energy(sim, NULL, NULL));
    assert_ok(grn_probe_region_energy(sim, 0, &e));
    assert_true(e == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* probe.h: "Energy of an ad-hoc set of grains (each listed once)"; a grain
 * listed twice would be counted twice, so it is invalid input, as it is for
 * grn_network_add_region(). */
static void test_grains_energy_rejects_a_repeated_grain(void **state)
{
    fixture *f = *state;
    size_t regions[3];
    f->sim = wave_with_regions(&f->net, regions);
    const size_t twice[2] = {29, 29};
    double e = TU_SENTINEL;
    assert_status(grn_probe_grains_energy(f->sim, 2, twice, &e), GRN_EINVAL);
    assert_true(e == TU_SENTINEL);
}

static void test_energy_error_is_zero_before_the_first_step(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    double err = TU_SENTINEL;
    assert_ok(grn_probe_energy_error(sim, &err));
    assert_true(err == 0.0);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_probe_energy_error(sim, &err));
    assert_true(err == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* ---- trace probes ------------------------------------------------------------------------ */

static void test_trace_records_at_its_stride(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    const double dt = 1e-9;
    grn_sim *sim = tu_sim(net, dt, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    const size_t grains[2] = {SMALL_N - 1, SMALL_N - 2};
    const size_t stride = 7;
    grn_probe *probe = NULL;
    assert_ok(grn_probe_trace_create(&probe, sim, 2, grains, stride));
    size_t ns, ng;
    const double *t, *v, *u;
    assert_ok(grn_probe_trace_size(probe, &ns, &ng));
    assert_int_equal(ns, 1); /* the current state at once */
    assert_int_equal(ng, 2);
    /* after every stride steps the newest sample is the current state */
    for (int block = 1; block <= 14; block++) {
        assert_ok(grn_sim_step(sim, stride));
        assert_ok(grn_probe_trace_size(probe, &ns, NULL));
        assert_int_equal(ns, (size_t)block + 1);
        assert_ok(grn_probe_trace_data(probe, &t, &v, &u));
        for (size_t k = 0; k < 2; k++) {
            double vg[2], ug[2];
            assert_ok(grn_sim_velocity(sim, grains[k], vg));
            assert_ok(grn_sim_displacement(sim, grains[k], ug));
            assert_memory_equal(v + (ns - 1) * 4 + 2 * k, vg, sizeof vg);
            assert_memory_equal(u + (ns - 1) * 4 + 2 * k, ug, sizeof ug);
        }
    }
    /* 98 steps: samples at steps 0, 7, ..., 98; two more steps add none */
    assert_ok(grn_sim_step(sim, 2));
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_int_equal(ns, 15);
    assert_ok(grn_probe_trace_data(probe, &t, NULL, NULL));
    for (size_t s = 0; s < ns; s++)
        assert_near(t[s], (double)(s * stride) * dt, 2.0 * DBL_EPSILON * (double)(s * stride) * dt);
    grn_sim_destroy(sim); /* destroys the attached probe */
    grn_network_destroy(net);
}

static void test_trace_created_later_starts_from_the_current_state(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    assert_ok(grn_sim_step(sim, 10));
    const size_t g = SMALL_N - 1;
    grn_probe *probe = NULL;
    assert_ok(grn_probe_trace_create(&probe, sim, 1, &g, 5));
    assert_ok(grn_sim_step(sim, 5));
    size_t ns;
    const double *t, *v;
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_int_equal(ns, 2);
    assert_ok(grn_probe_trace_data(probe, &t, &v, NULL));
    assert_near(t[0], 10e-9, 2.0 * DBL_EPSILON * 10e-9);
    assert_near(t[1], 15e-9, 2.0 * DBL_EPSILON * 15e-9);
    assert_true(v[2] == tu_vx(sim, g));
    grn_probe_destroy(probe);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_trace_clear_forgets_samples_and_keeps_recording(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const size_t g = 0;
    grn_probe *probe = NULL;
    assert_ok(grn_probe_trace_create(&probe, sim, 1, &g, 1));
    assert_ok(grn_sim_step(sim, 20));
    size_t ns;
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_int_equal(ns, 21);
    assert_ok(grn_probe_trace_clear(probe));
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_int_equal(ns, 0);
    assert_ok(grn_sim_step(sim, 3));
    assert_ok(grn_probe_trace_size(probe, &ns, NULL));
    assert_int_equal(ns, 3);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_trace_rejects_bad_input(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const size_t ok[2] = {0, 1}, outside[2] = {0, SMALL_N};
    grn_probe *probe = (grn_probe *)&probe;
    assert_status(grn_probe_trace_create(NULL, sim, 2, ok, 1), GRN_EINVAL);
    assert_status(grn_probe_trace_create(&probe, NULL, 2, ok, 1), GRN_EINVAL);
    assert_null(probe);
    assert_status(grn_probe_trace_create(&probe, sim, 0, ok, 1), GRN_EINVAL);
    assert_status(grn_probe_trace_create(&probe, sim, 2, NULL, 1), GRN_EINVAL);
    assert_status(grn_probe_trace_create(&probe, sim, 2, ok, 0), GRN_EINVAL);
    assert_status(grn_probe_trace_create(&probe, sim, 2, outside, 1), GRN_ERANGE);
    assert_null(probe);
    size_t ns = 77;
    const double *t = NULL;
    assert_status(grn_probe_trace_size(NULL, &ns, NULL), GRN_EINVAL);
    assert_status(grn_probe_trace_data(NULL, &t, NULL, NULL), GRN_EINVAL);
    assert_status(grn_probe_trace_clear(NULL), GRN_EINVAL);
    assert_int_equal(ns, 77);
    assert_null(t);
    grn_probe_destroy(NULL);
    /* the simulation is unaffected and a valid probe still attaches */
    assert_ok(grn_sim_step(sim, 5));
    assert_ok(grn_probe_trace_create(&probe, sim, 2, ok, 1));
    assert_ok(grn_probe_trace_size(probe, NULL, NULL));
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Probes destroyed one by one or with their simulation; a destroyed probe
 * no longer records (memory checkers see any leak or stale use). */
static void test_probes_are_destroyed_with_or_before_their_simulation(void **state)
{
    (void)state;
    size_t ch;
    grn_network *net = small_chain(SMALL_N, &ch);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, ch, 1.0));
    const size_t g[3] = {0, 2, 4};
    grn_probe *a, *b, *c;
    assert_ok(grn_probe_trace_create(&a, sim, 3, g, 1));
    assert_ok(grn_probe_trace_create(&b, sim, 1, g + 1, 2));
    assert_ok(grn_probe_trace_create(&c, sim, 2, g, 3));
    assert_ok(grn_sim_step(sim, 200)); /* grows the buffers past their first size */
    grn_probe_destroy(b);
    assert_ok(grn_sim_step(sim, 50));
    size_t ns;
    assert_ok(grn_probe_trace_size(a, &ns, NULL));
    assert_int_equal(ns, 251);
    assert_ok(grn_probe_trace_size(c, &ns, NULL));
    assert_int_equal(ns, 1 + 250 / 3);
    grn_sim_destroy(sim); /* a and c still attached */
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_create_rejects_null_and_empty_network),
        cmocka_unit_test(test_create_with_null_options_uses_the_defaults),
        cmocka_unit_test(test_planar_model_has_two_dofs_per_grain),
        cmocka_unit_test(test_create_rejects_bad_options),
        cmocka_unit_test(test_create_rejects_repeated_contact_pair),
        cmocka_unit_test(test_create_rejects_contact_between_coincident_grains),
        cmocka_unit_test(test_simulation_keeps_its_own_copy_of_the_network),
        cmocka_unit_test(test_barely_touching_chain_far_from_origin_stays_at_rest),
        fixture_test(test_grain_and_chain_getters_report_the_network),
        fixture_test(test_observers_stride_stop_error_restart_destroy),
        fixture_test(test_observer_reads_an_up_to_date_state),
        cmocka_unit_test(test_getters_reject_null),
        cmocka_unit_test(test_is_junction_rejects_bad_grain),
        cmocka_unit_test(test_set_dt_rejects_bad_steps_and_keeps_dt),
        cmocka_unit_test(test_set_velocity_rejects_bad_input_and_keeps_state),
        cmocka_unit_test(test_set_velocity_accepts_roundoff_off_axis),
        cmocka_unit_test(test_planar_model_accepts_any_direction),
        cmocka_unit_test(test_set_displacement_rejects_bad_input_and_keeps_state),
        cmocka_unit_test(test_state_getters_reject_bad_input_and_leave_outputs),
        cmocka_unit_test(test_failed_getters_leave_the_last_message),
        cmocka_unit_test(test_strike_chain_sets_the_striker_and_rejects_bad_input),
        cmocka_unit_test(test_step_counts_steps_and_time),
        cmocka_unit_test(test_advance_to_lands_exactly_on_t_end),
        fixture_test(test_advance_to_lands_exactly_on_t_end_a_hair_ahead),
        cmocka_unit_test(test_advance_to_rejects_past_or_nonfinite_time),
        cmocka_unit_test(test_advance_to_peak_rejects_bad_input),
        cmocka_unit_test(test_advance_to_peak_reports_no_event_before_limit),
        cmocka_unit_test(test_reset_restores_rest_and_reproduces_a_run),
        cmocka_unit_test(test_unstable_run_is_stopped_and_named),
        fixture_test(test_unstable_run_leaves_grain_energies_finite_or_untouched),
        cmocka_unit_test(test_unstable_simulation_refuses_new_state_until_reset),
        cmocka_unit_test(test_unstable_run_with_trace_keeps_only_finite_samples),
        fixture_test(test_energy_bound_is_enforced_every_16_checks),
        cmocka_unit_test(test_energy_bound_is_enforced_at_the_end_of_a_call),
        cmocka_unit_test(test_energy_bound_is_the_relative_error),
        cmocka_unit_test(test_region_energies_add_up_to_the_total),
        cmocka_unit_test(test_grain_energies_sum_to_the_total),
        fixture_test(test_grain_energies_split_each_contact_in_half),
        cmocka_unit_test(test_grains_energy_of_a_listed_set_equals_its_region),
        cmocka_unit_test(test_energy_probes_reject_bad_input),
        fixture_test(test_grains_energy_rejects_a_repeated_grain),
        cmocka_unit_test(test_energy_error_is_zero_before_the_first_step),
        cmocka_unit_test(test_trace_records_at_its_stride),
        cmocka_unit_test(test_trace_created_later_starts_from_the_current_state),
        cmocka_unit_test(test_trace_clear_forgets_samples_and_keeps_recording),
        cmocka_unit_test(test_trace_rejects_bad_input),
        cmocka_unit_test(test_probes_are_destroyed_with_or_before_their_simulation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
