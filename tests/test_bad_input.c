/*
 * Invalid input for every public function. Each module has a table of
 * cases; a case makes one call with one bad argument on a fresh fixture and
 * returns its status. The runner checks, for every case:
 * - the status is the documented one;
 * - the object the call was made on keeps a non-empty last-error message
 *   (network, simulation, integrator, or the message buffer of
 *   grn_scene_measure()), where the call has such an object;
 * - nothing observable changed: network counts, simulation time, step,
 *   velocities, displacements and energy, trace samples, integrator states
 *   and every output variable the case could have written to;
 * - valid calls on the same objects still succeed afterwards.
 * Functions that cannot fail get one case each with their edge value
 * (unknown status, NULL, an unknown enumerator) and the documented result.
 *
 * Functions that take a const object (the count, property and lookup
 * getters of networks, chains and simulations, the energy functions of
 * probe.h, grn_integrator_get_tolerance()) record no message (status.h), so
 * their cases do not check for one (ERR_NONE); calls on non-const objects
 * do check it. test_sim_api checks that a const getter's failure leaves the
 * last message as it was.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "granular/bands.h"
#include "granular/chain.h"
#include "granular/eigen.h"
#include "granular/equilibrium.h"
#include "granular/force.h"
#include "granular/integrator.h"
#include "granular/junction.h"
#include "granular/linchain.h"
#include "granular/material.h"
#include "granular/network.h"
#include "granular/probe.h"
#include "granular/quasiparticle.h"
#include "granular/restitution.h"
#include "granular/scene.h"
#include "granular/sim.h"
#include "granular/spectrum.h"
#include "granular/solitary.h"
#include "granular/status.h"
#include "granular/stepsize.h"
#include "granular/sweep.h"
#include "granular/transmission.h"
#include "granular/version.h"
#include "granular/yjunction.h"

/* The paper's grains. */
#define MASS 0.517e-3   /* kg */
#define DIAM 5.0e-3     /* m */
#define CHAIN_N 6       /* grains of the fixture's chain */
#define Y_N 42          /* grains of each chain of the fixture's Y */
/* A grain index valid in the Y (1 + 3 * 42 grains), not in the 6-grain chain. */
#define BIG_INDEX 100
#define HALF_PI 1.5707963267948966 /* the double nearest pi/2 */

/* Returned by a case whose call returned the right status but whose
 * documented side result (a string, a NULL handle) was wrong. */
#define CASE_WRONG_RESULT 1000

/* A value no failing getter may write. */
#define SENTINEL (-12345.0)

/* Which object of the fixture keeps the message of a case's failure. */
enum err_source {
    ERR_NONE, /* no object (pure function, NULL handle, probe) */
    ERR_NET,  /* fx->net */
    ERR_YNET, /* fx->ynet */
    ERR_SIM,  /* fx->sim */
    ERR_YSIM, /* fx->ysim */
    ERR_IT,   /* fx->it (velocity Verlet) */
    ERR_ITA,  /* fx->ita (dopri5) */
    ERR_MSG   /* fx->message (grn_scene_measure()) */
};

/* Every variable a case may hand a function as an output. Filled with a
 * byte pattern before the case; a failing call must leave it as it is. */
typedef struct outputs {
    double d[6];
    size_t z[4];
    int i;
    grn_model model;
    grn_yjunction_scene scene;
    grn_scene_model smodel;
    const grn_integrator_type *itype;
    const grn_force_law_type *ftype;
    const char *str;
    const size_t *zp;
    const double *dp[3];
    grn_force_law law;
    grn_integrator_stats stats;
    grn_yjunction_roles roles;
    grn_quasiparticle_result qres;
    grn_yjunction_layout layout;
    grn_junction_layout jlayout;
    grn_cascade_layout clayout;
    grn_quasiparticle_partition qpart;
    grn_scene_result result;
    grn_transmission_result tresult;
    grn_stepsize_model ssmodel;
    grn_ledger ledger;
    int status[2];
    double arr[2][16]; /* arrays of eigen.h, bands.h, spectrum.h, linchain.h */
} outputs;

typedef struct fixture {
    grn_network *net; /* one 6-grain chain, region "chain" */
    size_t chain;
    grn_sim *sim;     /* of net, struck and stepped */
    grn_probe *probe; /* trace of grains 0 and 5 of sim */
    grn_network *ynet; /* one Y, n_main = n_branch = 42, alpha 45 */
    grn_yjunction_options yopts;
    grn_yjunction_layout ylayout;
    grn_sim *ysim;    /* of ynet, "+" struck and stepped */
    grn_scene_options sopts; /* small protocol: dt 2e-8, settle 12 tau, drift 2 tau */
    grn_integrator *it;  /* velocity Verlet on q'' = -q, reset and stepped */
    grn_integrator *ita; /* dopri5 on q'' = -q, reset */
    grn_system sys;
    double t, q[1], v[1], dt;
    double ta, qa[1], va[1], dta;
    grn_integrator_type verlet_copy; /* a user's type: not a built-in address */
    outputs out;
    char message[256];
} fixture;

typedef int (*case_fn)(fixture *fx);

typedef struct bad_case {
    const char *name;
    case_fn run;
    int expected;
    enum err_source err;
} bad_case;

/* ------------------------------------------------------------------------ */
/* Helpers of the cases                                                     */

static int oscillator(void *ctx, double t, const double *q, const double *v, double *a)
{
    (void)ctx;
    (void)t;
    (void)v;
    a[0] = -q[0];
    return GRN_OK;
}

static int failing_accel(void *ctx, double t, const double *q, const double *v, double *a)
{
    (void)ctx;
    (void)t;
    (void)q;
    (void)v;
    (void)a;
    return GRN_EDOMAIN;
}

static int user_validate(const double *params)
{
    return isfinite(params[0]) && params[0] > 0.0 ? GRN_OK : GRN_EINVAL;
}

/* A one-sided linear spring of the user's own. */
static void user_eval(const double *params, size_t n, const double *z, double *force,
                      double *energy, double *stiffness)
{
    for (size_t i = 0; i < n; ++i) {
        const double zi = z[i] > 0.0 ? z[i] : 0.0;
        if (force)
            force[i] = params[0] * zi;
        if (energy)
            energy[i] = 0.5 * params[0] * zi * zi;
        if (stiffness)
            stiffness[i] = z[i] > 0.0 ? params[0] : 0.0;
    }
}

static const grn_force_law_type user_law_type = {GRN_FORCE_LAW_TYPE_ABI, "user_linear", 1u,
                                                 user_validate, user_eval, NULL};
/* The same vtable with an ABI version the library does not know. */
static const grn_force_law_type future_law_type = {GRN_FORCE_LAW_TYPE_ABI + 1u, "future",
                                                   1u, user_validate, user_eval, NULL};
static const grn_force_law_type ancient_law_type = {0u, "ancient", 1u, user_validate,
                                                    user_eval, NULL};

static grn_force_law user_law(void)
{
    const grn_force_law law = {&user_law_type, {1.0e6, 0.0, 0.0, 0.0}};
    return law;
}

static grn_force_law future_law(void)
{
    const grn_force_law law = {&future_law_type, {1.0e6, 0.0, 0.0, 0.0}};
    return law;
}

static grn_force_law hertz_law(double k)
{
    const grn_force_law law = {grn_force_hertz, {k, 0.0, 0.0, 0.0}};
    return law;
}

static grn_force_law power_law(double k, double p)
{
    const grn_force_law law = {grn_force_power, {k, p, 0.0, 0.0}};
    return law;
}

/* An integrator vtable of the given ABI version (otherwise velocity Verlet). */
static grn_integrator_type verlet_with_abi(unsigned abi)
{
    grn_integrator_type t = *grn_integrator_verlet;
    t.abi_version = abi;
    return t;
}

static int expect(int condition)
{
    return condition ? GRN_OK : CASE_WRONG_RESULT;
}

static int same_string(const char *got, const char *want)
{
    return got != NULL && strcmp(got, want) == 0;
}

/* A valid chain for grn_chain_add() on the fixture's network: 3 grains,
 * away from the fixture's chain. */
static grn_chain_spec spare_chain(void)
{
    grn_chain_spec s = GRN_CHAIN_SPEC_INIT;
    s.n = 3;
    s.origin[1] = 1.0;
    return s;
}

static grn_yjunction_options small_y(void)
{
    grn_yjunction_options o = GRN_YJUNCTION_OPTIONS_INIT;
    o.alpha_deg = 45.0;
    o.n_main = Y_N;
    o.n_branch = Y_N;
    return o;
}

static grn_scene_options small_scene(void)
{
    grn_scene_options o = GRN_SCENE_OPTIONS_INIT;
    o.dt = 2e-8;
    o.settle_tau = 12.0;
    o.drift_tau = 2.0;
    return o;
}

static grn_sim_options sim_options(void)
{
    const grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    return o;
}

/* grn_sim_create() of the fixture's network with options o. */
static int create_sim_with(fixture *fx, grn_sim_options o)
{
    grn_sim *sim = NULL;
    const int rc = grn_sim_create(&sim, fx->net, &o);
    grn_sim_destroy(sim);
    return rc;
}

/* A 6-grain chain, struck hard with a step far above the stable one, until
 * the simulation reports GRN_EUNSTABLE. */
static int make_unstable(grn_network **net, grn_sim **sim)
{
    *net = NULL;
    *sim = NULL;
    grn_chain_spec s = GRN_CHAIN_SPEC_INIT;
    s.n = CHAIN_N;
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = 1e-5;
    o.check_interval = 1u;
    if (grn_network_create(net) != GRN_OK || grn_chain_add(*net, &s, NULL) != GRN_OK ||
        grn_sim_create(sim, *net, &o) != GRN_OK || grn_sim_strike_chain(*sim, 0, 10.0) != GRN_OK)
        return 0;
    return grn_sim_step(*sim, 10000) == GRN_EUNSTABLE;
}

/* Call f on an unstable simulation; CASE_WRONG_RESULT if it could not be
 * made unstable or the failure left no message. */
static int on_unstable_sim(int (*f)(grn_sim *sim))
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    int rc = CASE_WRONG_RESULT;
    if (make_unstable(&net, &sim)) {
        rc = f(sim);
        if (rc != GRN_OK && grn_sim_last_error(sim)[0] == '\0')
            rc = CASE_WRONG_RESULT;
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* Call f on a fresh simulation of a network that f_net fills; the network
 * must have been built without error. */
static int create_sim_of(int (*fill)(grn_network *net))
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    if (grn_network_create(&net) != GRN_OK || fill(net) != GRN_OK) {
        grn_network_destroy(net);
        return CASE_WRONG_RESULT;
    }
    const int rc = grn_sim_create(&sim, net, NULL);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* A case body: one call. fx is there for the calls that need it. */
#define DEFINE_CASE(module, id, name, expected, err, ...)                      \
    static int case_##module##_##id(fixture *fx)                               \
    {                                                                          \
        (void)fx;                                                              \
        __VA_ARGS__                                                            \
    }
#define TABLE_ROW(module, id, name, expected, err, ...)                        \
    {name, case_##module##_##id, expected, err},

/* ------------------------------------------------------------------------ */
/* Fixture, snapshot and runner                                             */

static void fill_outputs(outputs *o)
{
    memset(o, 0xA5, sizeof *o);
    o->layout.struct_size = sizeof o->layout;
    o->jlayout.struct_size = sizeof o->jlayout;
    o->clayout.struct_size = sizeof o->clayout;
    o->qpart.struct_size = sizeof o->qpart;
    o->result.struct_size = sizeof o->result;
    o->tresult.struct_size = sizeof o->tresult;
    o->ssmodel.struct_size = sizeof o->ssmodel;
}

static int observer_does_nothing(void *ctx, const grn_sim *sim)
{
    (void)ctx;
    (void)sim;
    return GRN_OK;
}

/* An observer spec with the given stride. */
static grn_observer observer_spec(size_t stride)
{
    grn_observer o = GRN_OBSERVER_INIT;
    o.step = observer_does_nothing;
    o.stride = stride;
    return o;
}

static void fixture_build(fixture *fx)
{
    memset(fx, 0, sizeof *fx);
    assert_int_equal(grn_network_create(&fx->net), GRN_OK);
    grn_chain_spec s = GRN_CHAIN_SPEC_INIT;
    s.n = CHAIN_N;
    s.region = "chain";
    assert_int_equal(grn_chain_add(fx->net, &s, &fx->chain), GRN_OK);
    assert_int_equal(grn_sim_create(&fx->sim, fx->net, NULL), GRN_OK);
    assert_int_equal(grn_sim_strike_chain(fx->sim, fx->chain, 1.0), GRN_OK);
    assert_int_equal(grn_sim_step(fx->sim, 500), GRN_OK);
    const size_t traced[2] = {0, CHAIN_N - 1};
    assert_int_equal(grn_probe_trace_create(&fx->probe, fx->sim, 2, traced, 1), GRN_OK);

    fx->yopts = small_y();
    const grn_yjunction_layout li = GRN_YJUNCTION_LAYOUT_INIT;
    fx->ylayout = li;
    assert_int_equal(grn_yjunction_build(&fx->ynet, &fx->yopts, &fx->ylayout), GRN_OK);
    fx->sopts = small_scene();
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = fx->sopts.dt;
    assert_int_equal(grn_sim_create(&fx->ysim, fx->ynet, &so), GRN_OK);
    assert_int_equal(grn_yjunction_strike(fx->ysim, &fx->ylayout, GRN_YJUNCTION_PLUS, 1.0),
                     GRN_OK);
    assert_int_equal(grn_sim_step(fx->ysim, 20), GRN_OK);

    fx->sys.n = 1;
    fx->sys.accel = oscillator;
    fx->q[0] = 1.0;
    fx->dt = 0.01;
    assert_int_equal(grn_integrator_create(&fx->it, grn_integrator_verlet, 1), GRN_OK);
    assert_int_equal(grn_integrator_reset(fx->it, &fx->sys, fx->t, fx->q, fx->v), GRN_OK);
    assert_int_equal(grn_integrator_step(fx->it, &fx->sys, &fx->t, fx->q, fx->v, &fx->dt),
                     GRN_OK);
    fx->qa[0] = 1.0;
    fx->dta = 0.01;
    assert_int_equal(grn_integrator_create(&fx->ita, grn_integrator_dopri5, 1), GRN_OK);
    assert_int_equal(grn_integrator_reset(fx->ita, &fx->sys, fx->ta, fx->qa, fx->va), GRN_OK);
    fx->verlet_copy = *grn_integrator_verlet;

    fill_outputs(&fx->out);
    assert_string_equal(grn_network_last_error(fx->net), "");
    assert_string_equal(grn_network_last_error(fx->ynet), "");
    assert_string_equal(grn_sim_last_error(fx->sim), "");
    assert_string_equal(grn_sim_last_error(fx->ysim), "");
    assert_string_equal(grn_integrator_last_error(fx->it), "");
    assert_string_equal(grn_integrator_last_error(fx->ita), "");
}

static void fixture_free(fixture *fx)
{
    grn_probe_destroy(fx->probe);
    grn_sim_destroy(fx->sim);
    grn_sim_destroy(fx->ysim);
    grn_network_destroy(fx->net);
    grn_network_destroy(fx->ynet);
    grn_integrator_destroy(fx->it);
    grn_integrator_destroy(fx->ita);
}

/* What a failed call must leave as it was. Zero-filled before use, so that
 * memcmp() compares only values. */
typedef struct snapshot {
    size_t counts[8]; /* grains, contacts, regions, chains of net and ynet */
    double sim[16];   /* time, dt, energy, velocities and displacements */
    double ysim[4];
    unsigned long long steps[2];
    size_t samples[2];
    double integ[8];
    grn_integrator_stats istats[2];
    grn_yjunction_layout ylayout;
    grn_scene_options sopts;
    grn_yjunction_options yopts;
    outputs out;
} snapshot;

static void count_network(const grn_network *net, size_t *c)
{
    assert_int_equal(grn_network_grain_count(net, &c[0]), GRN_OK);
    assert_int_equal(grn_network_contact_count(net, &c[1]), GRN_OK);
    assert_int_equal(grn_network_region_count(net, &c[2]), GRN_OK);
    assert_int_equal(grn_network_chain_count(net, &c[3]), GRN_OK);
}

static void sample_sim(const grn_sim *sim, double *x, unsigned long long *steps, int grains)
{
    grn_integrator_stats st;
    double ek = 0.0, ep = 0.0;
    assert_int_equal(grn_sim_time(sim, &x[0]), GRN_OK);
    assert_int_equal(grn_sim_dt(sim, &x[1]), GRN_OK);
    assert_int_equal(grn_probe_energy(sim, &ek, &ep), GRN_OK);
    x[2] = ek;
    x[3] = ep;
    assert_int_equal(grn_sim_stats(sim, &st), GRN_OK);
    *steps = st.steps;
    if (!grains)
        return;
    const size_t g[3] = {0, 2, CHAIN_N - 1};
    for (int k = 0; k < 3; ++k) {
        assert_int_equal(grn_sim_velocity(sim, g[k], &x[4 + 4 * k]), GRN_OK);
        assert_int_equal(grn_sim_displacement(sim, g[k], &x[6 + 4 * k]), GRN_OK);
    }
}

static void take_snapshot(const fixture *fx, snapshot *s)
{
    memset(s, 0, sizeof *s);
    count_network(fx->net, &s->counts[0]);
    count_network(fx->ynet, &s->counts[4]);
    sample_sim(fx->sim, s->sim, &s->steps[0], 1);
    sample_sim(fx->ysim, s->ysim, &s->steps[1], 0);
    assert_int_equal(grn_probe_trace_size(fx->probe, &s->samples[0], &s->samples[1]), GRN_OK);
    const double integ[8] = {fx->t, fx->q[0], fx->v[0], fx->dt,
                             fx->ta, fx->qa[0], fx->va[0], fx->dta};
    memcpy(s->integ, integ, sizeof integ);
    assert_int_equal(grn_integrator_stats_get(fx->it, &s->istats[0]), GRN_OK);
    assert_int_equal(grn_integrator_stats_get(fx->ita, &s->istats[1]), GRN_OK);
    s->ylayout = fx->ylayout;
    s->sopts = fx->sopts;
    s->yopts = fx->yopts;
    s->out = fx->out;
}

/* Names the parts of two snapshots that differ; returns how many. */
static int report_changes(const char *name, const snapshot *a, const snapshot *b)
{
    int n = 0;
#define CHANGED_(field, what)                                                  \
    if (memcmp(&a->field, &b->field, sizeof a->field) != 0) {                  \
        print_error("%s: %s changed\n", name, what);                           \
        ++n;                                                                   \
    }
    CHANGED_(counts, "network counts")
    CHANGED_(sim, "simulation state (time, dt, energy, velocities, displacements)")
    CHANGED_(ysim, "Y simulation state")
    CHANGED_(steps, "step counts")
    CHANGED_(samples, "trace size")
    CHANGED_(integ, "integrator state")
    CHANGED_(istats, "integrator counters")
    CHANGED_(ylayout, "fixture Y layout")
    CHANGED_(sopts, "fixture scene options")
    CHANGED_(yopts, "fixture Y options")
    CHANGED_(out, "an output variable")
#undef CHANGED_
    return n;
}

static const char *error_message(const fixture *fx, enum err_source src)
{
    switch (src) {
    case ERR_NET: return grn_network_last_error(fx->net);
    case ERR_YNET: return grn_network_last_error(fx->ynet);
    case ERR_SIM: return grn_sim_last_error(fx->sim);
    case ERR_YSIM: return grn_sim_last_error(fx->ysim);
    case ERR_IT: return grn_integrator_last_error(fx->it);
    case ERR_ITA: return grn_integrator_last_error(fx->ita);
    case ERR_MSG: return fx->message;
    case ERR_NONE: break;
    }
    return NULL;
}

/* Valid calls on every object of the fixture; returns how many failed. */
static int check_still_valid(fixture *fx, const char *name)
{
    int n = 0;
    const double pos[2] = {0.0, -1.0};
    const double axis[2] = {1.0, 0.0};
    size_t grains_before = 0, grains_after = 0;
    assert_int_equal(grn_network_grain_count(fx->net, &grains_before), GRN_OK);
#define VALID_(call)                                                           \
    do {                                                                       \
        const int rc_ = (call);                                                \
        if (rc_ != GRN_OK) {                                                   \
            print_error("%s: afterwards %s returned %s\n", name, #call,        \
                        grn_status_name(rc_));                                 \
            ++n;                                                               \
        }                                                                      \
    } while (0)
    VALID_(grn_sim_step(fx->sim, 10));
    VALID_(grn_sim_step(fx->ysim, 10));
    VALID_(grn_network_add_grain(fx->net, MASS, 0.5 * DIAM, pos, axis, NULL));
    VALID_(grn_integrator_step(fx->it, &fx->sys, &fx->t, fx->q, fx->v, &fx->dt));
    VALID_(grn_integrator_step(fx->ita, &fx->sys, &fx->ta, fx->qa, fx->va, &fx->dta));
    VALID_(grn_probe_trace_clear(fx->probe));
#undef VALID_
    assert_int_equal(grn_network_grain_count(fx->net, &grains_after), GRN_OK);
    if (grains_after != grains_before + 1) {
        print_error("%s: afterwards a valid grain was not added\n", name);
        ++n;
    }
    return n;
}

/* Run every case of a table on its own fixture; valid, if not NULL, is a
 * valid call of the module that must still succeed after each case. */
static void run_table(const bad_case *cases, size_t n_cases, int (*valid)(fixture *fx))
{
    int failures = 0;
    for (size_t c = 0; c < n_cases; ++c) {
        const bad_case *bc = &cases[c];
        fixture fx;
        snapshot before, after;
        fixture_build(&fx);
        take_snapshot(&fx, &before);
        const int rc = bc->run(&fx);
        int bad = 0;
        if (rc != bc->expected) {
            print_error("%s: returned %s (%d), documented %s\n", bc->name,
                        grn_status_name(rc), rc, grn_status_name(bc->expected));
            ++bad;
        }
        const char *msg = error_message(&fx, bc->err);
        if (bc->err != ERR_NONE && (msg == NULL || msg[0] == '\0')) {
            print_error("%s: no last-error message\n", bc->name);
            ++bad;
        }
        take_snapshot(&fx, &after);
        bad += report_changes(bc->name, &before, &after);
        bad += check_still_valid(&fx, bc->name);
        if (valid) {
            const int vrc = valid(&fx);
            if (vrc != GRN_OK) {
                print_error("%s: afterwards the module's valid call returned %s\n",
                            bc->name, grn_status_name(vrc));
                ++bad;
            }
        }
        fixture_free(&fx);
        failures += bad != 0;
    }
    if (failures)
        print_error("%d of %zu cases failed\n", failures, n_cases);
    assert_int_equal(failures, 0);
}

/* One cmocka test per module: its case list X-macro, its valid call. */
#define MODULE_TEST(module, valid)                                             \
    module##_CASES(DEFINE_CASE, module)                                                \
    static const bad_case module##_table[] = {module##_CASES(TABLE_ROW, module)};      \
    static void test_##module(void **state)                                    \
    {                                                                          \
        (void)state;                                                           \
        run_table(module##_table, sizeof module##_table / sizeof module##_table[0], valid); \
    }

/* ------------------------------------------------------------------------ */
/* status.h, version.h                                                      */

#define STATUS_CASES(X, M)                                                        \
    X(M, strerror_unknown, "grn_strerror: unknown status 12345 gives \"unknown status\"", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_strerror(12345), "unknown status"));)                          \
    X(M, strerror_positive, "grn_strerror: 1 (not a status) gives \"unknown status\"", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_strerror(1), "unknown status"));)                              \
    X(M, strerror_int_min, "grn_strerror: INT_MIN gives \"unknown status\"", GRN_OK, ERR_NONE,         \
      return expect(same_string(grn_strerror(INT_MIN), "unknown status"));)                        \
    X(M, status_name_unknown, "grn_status_name: unknown status -11 gives \"GRN_UNKNOWN\"", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_status_name(-11), "GRN_UNKNOWN"));)                            \
    X(M, status_name_int_max, "grn_status_name: INT_MAX gives \"GRN_UNKNOWN\"", GRN_OK, ERR_NONE,      \
      return expect(same_string(grn_status_name(INT_MAX), "GRN_UNKNOWN"));)                        \
    X(M, version, "grn_version: the linked library is GRN_VERSION_NUMBER", GRN_OK, ERR_NONE,          \
      return expect(grn_version() == GRN_VERSION_NUMBER);)                                         \
    X(M, version_string, "grn_version_string: the linked library is GRN_VERSION_STRING", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_version_string(), GRN_VERSION_STRING));)                       \
    X(M, abi_version, "grn_abi_version: the linked library is GRN_ABI_VERSION", GRN_OK, ERR_NONE,      \
      return expect(grn_abi_version() == GRN_ABI_VERSION);)

MODULE_TEST(STATUS, NULL)

/* ------------------------------------------------------------------------ */
/* force.h                                                                  */

static int eval_law(fixture *fx, grn_force_law law)
{
    const double z[2] = {1e-6, 2e-6};
    return grn_force_law_eval(&law, 2, z, &fx->out.d[0], &fx->out.d[2], &fx->out.d[4]);
}

static int validate_law(grn_force_law law)
{
    return grn_force_law_validate(&law);
}

static int valid_force(fixture *fx)
{
    grn_force_law law;
    const double z = 1e-6;
    double f = 0.0;
    int rc = grn_force_law_hertz(GRN_PAPER_HERTZ_K, &law);
    if (rc == GRN_OK)
        rc = grn_force_law_eval(&law, 1, &z, &f, NULL, NULL);
    (void)fx;
    return rc == GRN_OK ? expect(f > 0.0) : rc;
}

#define FORCE_CASES(X, M)                                                         \
    X(M, hertz_k_nan, "grn_force_law_hertz: k NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(NAN, &fx->out.law);) \
    X(M, hertz_k_inf, "grn_force_law_hertz: k +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(INFINITY, &fx->out.law);) \
    X(M, hertz_k_minf, "grn_force_law_hertz: k -inf", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(-INFINITY, &fx->out.law);) \
    X(M, hertz_k_zero, "grn_force_law_hertz: k 0", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(0.0, &fx->out.law);) \
    X(M, hertz_k_neg, "grn_force_law_hertz: k -1", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(-1.0, &fx->out.law);) \
    X(M, hertz_out_null, "grn_force_law_hertz: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_hertz(1.0, NULL);) \
    X(M, power_k_nan, "grn_force_law_power: k NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_power(NAN, 1.5, &fx->out.law);) \
    X(M, power_k_inf, "grn_force_law_power: k +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_power(INFINITY, 1.5, &fx->out.law);) \
    X(M, power_k_zero, "grn_force_law_power: k 0", GRN_EINVAL, ERR_NONE, return grn_force_law_power(0.0, 1.5, &fx->out.law);) \
    X(M, power_k_neg, "grn_force_law_power: k -1", GRN_EINVAL, ERR_NONE, return grn_force_law_power(-1.0, 1.5, &fx->out.law);) \
    X(M, power_p_nan, "grn_force_law_power: p NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, NAN, &fx->out.law);) \
    X(M, power_p_inf, "grn_force_law_power: p +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, INFINITY, &fx->out.law);) \
    X(M, power_p_minf, "grn_force_law_power: p -inf", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, -INFINITY, &fx->out.law);) \
    X(M, power_p_half, "grn_force_law_power: p 0.5 (< 1)", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, 0.5, &fx->out.law);) \
    X(M, power_p_below_one, "grn_force_law_power: p = 1 - 2^-52", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, 1.0 - DBL_EPSILON, &fx->out.law);) \
    X(M, power_p_zero, "grn_force_law_power: p 0", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, 0.0, &fx->out.law);) \
    X(M, power_p_neg, "grn_force_law_power: p -1", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, -1.0, &fx->out.law);) \
    X(M, power_out_null, "grn_force_law_power: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_power(1.0, 1.5, NULL);) \
    X(M, linear_k_nan, "grn_force_law_linear: k NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(NAN, &fx->out.law);) \
    X(M, linear_k_inf, "grn_force_law_linear: k +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(INFINITY, &fx->out.law);) \
    X(M, linear_k_minf, "grn_force_law_linear: k -inf", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(-INFINITY, &fx->out.law);) \
    X(M, linear_k_zero, "grn_force_law_linear: k 0", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(0.0, &fx->out.law);) \
    X(M, linear_k_neg, "grn_force_law_linear: k -1", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(-1.0, &fx->out.law);) \
    X(M, linear_out_null, "grn_force_law_linear: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_linear(1.0, NULL);) \
    X(M, tsuji_k_nan, "grn_force_law_tsuji: k NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(NAN, 0.1, 1e-4, &fx->out.law);) \
    X(M, tsuji_k_zero, "grn_force_law_tsuji: k 0", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(0.0, 0.1, 1e-4, &fx->out.law);) \
    X(M, tsuji_alpha_neg, "grn_force_law_tsuji: alpha -0.1", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, -0.1, 1e-4, &fx->out.law);) \
    X(M, tsuji_alpha_nan, "grn_force_law_tsuji: alpha NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, NAN, 1e-4, &fx->out.law);) \
    X(M, tsuji_alpha_inf, "grn_force_law_tsuji: alpha +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, INFINITY, 1e-4, &fx->out.law);) \
    X(M, tsuji_meff_zero, "grn_force_law_tsuji: m_eff 0", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, 0.1, 0.0, &fx->out.law);) \
    X(M, tsuji_meff_inf, "grn_force_law_tsuji: m_eff +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, 0.1, INFINITY, &fx->out.law);) \
    X(M, tsuji_eta_overflow, "grn_force_law_tsuji: alpha sqrt(m_eff k) overflows", GRN_EDOMAIN, ERR_NONE, \
      return grn_force_law_tsuji(1e300, 1e300, 1e300, &fx->out.law);) \
    X(M, tsuji_out_null, "grn_force_law_tsuji: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji(1e9, 0.1, 1e-4, NULL);) \
    X(M, tsuji_e_zero, "grn_force_law_tsuji_restitution: e 0", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, 0.0, 1e-4, &fx->out.law);) \
    X(M, tsuji_e_big, "grn_force_law_tsuji_restitution: e 1.5", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, 1.5, 1e-4, &fx->out.law);) \
    X(M, tsuji_e_nan, "grn_force_law_tsuji_restitution: e NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, NAN, 1e-4, &fx->out.law);) \
    X(M, tsuji_e_k_neg, "grn_force_law_tsuji_restitution: k -1", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(-1.0, 0.5, 1e-4, &fx->out.law);) \
    X(M, tsuji_e_meff_nan, "grn_force_law_tsuji_restitution: m_eff NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, 0.5, NAN, &fx->out.law);) \
    X(M, tsuji_e_out_null, "grn_force_law_tsuji_restitution: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, 0.5, 1e-4, NULL);) \
    X(M, tsuji_e_tiny, "grn_force_law_tsuji_restitution: e 1e-13 (beyond the solver)", GRN_EDOMAIN, ERR_NONE, return grn_force_law_tsuji_restitution(1e9, 1e-13, 1e-4, &fx->out.law);) \
    X(M, kk_k_neg, "grn_force_law_kuwabara_kono: k -1", GRN_EINVAL, ERR_NONE, return grn_force_law_kuwabara_kono(-1.0, 1e-6, &fx->out.law);) \
    X(M, kk_k_inf, "grn_force_law_kuwabara_kono: k +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_kuwabara_kono(INFINITY, 1e-6, &fx->out.law);) \
    X(M, kk_a_neg, "grn_force_law_kuwabara_kono: A -1e-6", GRN_EINVAL, ERR_NONE, return grn_force_law_kuwabara_kono(1e9, -1e-6, &fx->out.law);) \
    X(M, kk_a_nan, "grn_force_law_kuwabara_kono: A NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_kuwabara_kono(1e9, NAN, &fx->out.law);) \
    X(M, kk_out_null, "grn_force_law_kuwabara_kono: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_kuwabara_kono(1e9, 1e-6, NULL);) \
    X(M, dashpot_k_zero, "grn_force_law_dashpot: k 0", GRN_EINVAL, ERR_NONE, return grn_force_law_dashpot(0.0, 1.0, &fx->out.law);) \
    X(M, dashpot_k_nan, "grn_force_law_dashpot: k NaN", GRN_EINVAL, ERR_NONE, return grn_force_law_dashpot(NAN, 1.0, &fx->out.law);) \
    X(M, dashpot_c_neg, "grn_force_law_dashpot: c -1", GRN_EINVAL, ERR_NONE, return grn_force_law_dashpot(1e6, -1.0, &fx->out.law);) \
    X(M, dashpot_c_inf, "grn_force_law_dashpot: c +inf", GRN_EINVAL, ERR_NONE, return grn_force_law_dashpot(1e6, INFINITY, &fx->out.law);) \
    X(M, dashpot_out_null, "grn_force_law_dashpot: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_dashpot(1e6, 1.0, NULL);) \
    X(M, dissipative_null, "grn_force_law_is_dissipative: law NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_is_dissipative(NULL, &fx->out.i);) \
    X(M, dissipative_out_null, "grn_force_law_is_dissipative: out NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(1.0); return grn_force_law_is_dissipative(&law, NULL);) \
    X(M, dissipative_future, "grn_force_law_is_dissipative: vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, \
      const grn_force_law law = future_law(); return grn_force_law_is_dissipative(&law, &fx->out.i);) \
    X(M, dissipative_bad_k, "grn_force_law_is_dissipative: Hertz k NaN", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(NAN); return grn_force_law_is_dissipative(&law, &fx->out.i);) \
    X(M, eval_rate_null, "grn_force_law_eval_rate: law NULL", GRN_EINVAL, ERR_NONE, \
      const double z = 1e-6, zd = 1.0; return grn_force_law_eval_rate(NULL, 1, &z, &zd, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, eval_rate_z_null, "grn_force_law_eval_rate: z NULL with n = 1", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(1.0); const double zd = 1.0; \
      return grn_force_law_eval_rate(&law, 1, NULL, &zd, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, eval_rate_zdot_null, "grn_force_law_eval_rate: zdot NULL with n = 1", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(1.0); const double z = 1e-6; \
      return grn_force_law_eval_rate(&law, 1, &z, NULL, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, eval_rate_future, "grn_force_law_eval_rate: vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, \
      const grn_force_law law = future_law(); const double z = 1e-6, zd = 1.0; \
      return grn_force_law_eval_rate(&law, 1, &z, &zd, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, eval_rate_bad_c, "grn_force_law_eval_rate: dashpot c NaN", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = {grn_force_dashpot, {1.0, NAN, 0.0, 0.0}}; const double z = 1e-6, zd = 1.0; \
      return grn_force_law_eval_rate(&law, 1, &z, &zd, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, mat_validate_null, "grn_material_validate: NULL", GRN_EINVAL, ERR_NONE, return grn_material_validate(NULL);) \
    X(M, mat_validate_e_neg, "grn_material_validate: E -1", GRN_EINVAL, ERR_NONE, \
      const grn_material m = {-1.0, 0.3, 7800.0}; return grn_material_validate(&m);) \
    X(M, mat_validate_nu_half, "grn_material_validate: nu 0.5", GRN_EINVAL, ERR_NONE, \
      const grn_material m = {1e9, 0.5, 7800.0}; return grn_material_validate(&m);) \
    X(M, mat_validate_nu_nan, "grn_material_validate: nu NaN", GRN_EINVAL, ERR_NONE, \
      const grn_material m = {1e9, NAN, 7800.0}; return grn_material_validate(&m);) \
    X(M, mat_validate_rho_zero, "grn_material_validate: density 0", GRN_EINVAL, ERR_NONE, \
      const grn_material m = {1e9, 0.3, 0.0}; return grn_material_validate(&m);) \
    X(M, mat_validate_rho_inf, "grn_material_validate: density +inf", GRN_EINVAL, ERR_NONE, \
      const grn_material m = {1e9, 0.3, INFINITY}; return grn_material_validate(&m);) \
    X(M, mat_mass_null, "grn_material_sphere_mass: material NULL", GRN_EINVAL, ERR_NONE, \
      return grn_material_sphere_mass(NULL, DIAM, &fx->out.d[0]);) \
    X(M, mat_mass_out_null, "grn_material_sphere_mass: mass NULL", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_sphere_mass(&m, DIAM, NULL);) \
    X(M, mat_mass_d_zero, "grn_material_sphere_mass: diameter 0", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_sphere_mass(&m, 0.0, &fx->out.d[0]);) \
    X(M, mat_mass_d_nan, "grn_material_sphere_mass: diameter NaN", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_sphere_mass(&m, NAN, &fx->out.d[0]);) \
    X(M, mat_mass_overflow, "grn_material_sphere_mass: diameter 1e200 (mass overflows)", GRN_EDOMAIN, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_sphere_mass(&m, 1e200, &fx->out.d[0]);) \
    X(M, mat_k_null, "grn_material_hertz_k: mi NULL", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_hertz_k(NULL, 1e-3, &m, 1e-3, &fx->out.d[0]);) \
    X(M, mat_k_out_null, "grn_material_hertz_k: k NULL", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_hertz_k(&m, 1e-3, &m, 1e-3, NULL);) \
    X(M, mat_k_ri_inf, "grn_material_hertz_k: ri +inf", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_hertz_k(&m, INFINITY, &m, 1e-3, &fx->out.d[0]);) \
    X(M, mat_k_rj_zero, "grn_material_hertz_k: rj 0", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_hertz_k(&m, 1e-3, &m, 0.0, &fx->out.d[0]);) \
    X(M, mat_k_rj_nan, "grn_material_hertz_k: rj NaN", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_material_hertz_k(&m, 1e-3, &m, NAN, &fx->out.d[0]);) \
    X(M, mat_k_bad_mj, "grn_material_hertz_k: mj nu 0.7", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; const grn_material b = {1e9, 0.7, 1e3}; \
      return grn_material_hertz_k(&m, 1e-3, &b, 1e-3, &fx->out.d[0]);) \
    X(M, mat_k_overflow, "grn_material_hertz_k: E 1e308, radius 1e300 (k overflows)", GRN_EDOMAIN, ERR_NONE, \
      const grn_material m = {1e308, 0.0, 1e3}; return grn_material_hertz_k(&m, 1e300, &m, 1e300, &fx->out.d[0]);) \
    X(M, validate_null, "grn_force_law_validate: law NULL", GRN_EINVAL, ERR_NONE, return grn_force_law_validate(NULL);) \
    X(M, validate_type_null, "grn_force_law_validate: type NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = {NULL, {1.0, 0.0, 0.0, 0.0}}; return validate_law(law);) \
    X(M, validate_future_abi, "grn_force_law_validate: vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, return validate_law(future_law());) \
    X(M, validate_abi_zero, "grn_force_law_validate: vtable abi_version 0", GRN_EVERSION, ERR_NONE, \
      const grn_force_law law = {&ancient_law_type, {1.0, 0.0, 0.0, 0.0}}; return validate_law(law);) \
    X(M, validate_hertz_nan, "grn_force_law_validate: Hertz k NaN", GRN_EINVAL, ERR_NONE, return validate_law(hertz_law(NAN));) \
    X(M, validate_hertz_inf, "grn_force_law_validate: Hertz k +inf", GRN_EINVAL, ERR_NONE, return validate_law(hertz_law(INFINITY));) \
    X(M, validate_hertz_neg, "grn_force_law_validate: Hertz k -1", GRN_EINVAL, ERR_NONE, return validate_law(hertz_law(-1.0));) \
    X(M, validate_power_p, "grn_force_law_validate: power p 0.5", GRN_EINVAL, ERR_NONE, return validate_law(power_law(1.0, 0.5));) \
    X(M, validate_power_p_nan, "grn_force_law_validate: power p NaN", GRN_EINVAL, ERR_NONE, return validate_law(power_law(1.0, NAN));) \
    X(M, validate_user_bad, "grn_force_law_validate: user law whose validate rejects k -1", GRN_EINVAL, ERR_NONE, \
      grn_force_law law = user_law(); law.params[0] = -1.0; return validate_law(law);) \
    X(M, eval_null, "grn_force_law_eval: law NULL", GRN_EINVAL, ERR_NONE, \
      const double z = 1e-6; return grn_force_law_eval(NULL, 1, &z, &fx->out.d[0], NULL, NULL);) \
    X(M, eval_type_null, "grn_force_law_eval: type NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = {NULL, {1.0, 0.0, 0.0, 0.0}}; return eval_law(fx, law);) \
    X(M, eval_future_abi, "grn_force_law_eval: vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, return eval_law(fx, future_law());) \
    X(M, eval_z_null, "grn_force_law_eval: z NULL with n = 1", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(1.0); return grn_force_law_eval(&law, 1, NULL, &fx->out.d[0], NULL, NULL);) \
    X(M, eval_k_neg, "grn_force_law_eval: Hertz k -1", GRN_EINVAL, ERR_NONE, return eval_law(fx, hertz_law(-1.0));) \
    X(M, eval_k_nan, "grn_force_law_eval: Hertz k NaN", GRN_EINVAL, ERR_NONE, return eval_law(fx, hertz_law(NAN));) \
    X(M, eval_power_p, "grn_force_law_eval: power p 0", GRN_EINVAL, ERR_NONE, return eval_law(fx, power_law(1.0, 0.0));) \
    X(M, find_null, "grn_force_find: name NULL", GRN_EINVAL, ERR_NONE, return grn_force_find(NULL, &fx->out.ftype);) \
    X(M, find_out_null, "grn_force_find: out NULL", GRN_EINVAL, ERR_NONE, return grn_force_find("hertz", NULL);) \
    X(M, find_unknown, "grn_force_find: unknown name \"nope\"", GRN_ENOTFOUND, ERR_NONE, return grn_force_find("nope", &fx->out.ftype);) \
    X(M, find_empty, "grn_force_find: empty name", GRN_ENOTFOUND, ERR_NONE, return grn_force_find("", &fx->out.ftype);) \
    X(M, find_prefix, "grn_force_find: prefix \"hert\"", GRN_ENOTFOUND, ERR_NONE, return grn_force_find("hert", &fx->out.ftype);) \
    X(M, find_longer, "grn_force_find: \"hertz2\"", GRN_ENOTFOUND, ERR_NONE, return grn_force_find("hertz2", &fx->out.ftype);) \
    X(M, hertz_k_e_nan, "grn_force_hertz_k: E NaN", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(NAN, 0.3, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_e_inf, "grn_force_hertz_k: E +inf", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(INFINITY, 0.3, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_e_minf, "grn_force_hertz_k: E -inf", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(-INFINITY, 0.3, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_e_zero, "grn_force_hertz_k: E 0", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(0.0, 0.3, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_e_neg, "grn_force_hertz_k: E -1", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(-1.0, 0.3, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_nan, "grn_force_hertz_k: nu NaN", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, NAN, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_inf, "grn_force_hertz_k: nu +inf", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, INFINITY, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_minf, "grn_force_hertz_k: nu -inf", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, -INFINITY, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_half, "grn_force_hertz_k: nu 0.5", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.5, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_big, "grn_force_hertz_k: nu 0.7", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.7, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_minus_one, "grn_force_hertz_k: nu -1", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, -1.0, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_nu_small, "grn_force_hertz_k: nu -1.5", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, -1.5, DIAM, &fx->out.d[0]);) \
    X(M, hertz_k_d_nan, "grn_force_hertz_k: diameter NaN", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.3, NAN, &fx->out.d[0]);) \
    X(M, hertz_k_d_inf, "grn_force_hertz_k: diameter +inf", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.3, INFINITY, &fx->out.d[0]);) \
    X(M, hertz_k_d_zero, "grn_force_hertz_k: diameter 0", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.3, 0.0, &fx->out.d[0]);) \
    X(M, hertz_k_d_neg, "grn_force_hertz_k: diameter -1", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.3, -1.0, &fx->out.d[0]);) \
    X(M, hertz_k_out_null, "grn_force_hertz_k: k NULL", GRN_EINVAL, ERR_NONE, return grn_force_hertz_k(193e9, 0.3, DIAM, NULL);)

MODULE_TEST(FORCE, valid_force)

/* ------------------------------------------------------------------------ */
/* network.h                                                                */

static int add_grain(fixture *fx, double mass, double radius, double px, double py,
                     const double *axis)
{
    const double pos[2] = {px, py};
    return grn_network_add_grain(fx->net, mass, radius, pos, axis, &fx->out.z[0]);
}

static int add_grain_axis(fixture *fx, double ax, double ay)
{
    const double axis[2] = {ax, ay};
    return add_grain(fx, MASS, 0.5 * DIAM, 0.0, -1.0, axis);
}

static int add_contact_law(fixture *fx, grn_force_law law)
{
    return grn_network_add_contact(fx->net, 0, 2, &law, &fx->out.z[0]);
}

static int add_region(fixture *fx, const char *name, size_t n, const size_t *grains)
{
    return grn_network_add_region(fx->net, name, n, grains, &fx->out.z[0]);
}

static const char name_64[] = "abcdefghijklmnopqrstuvwxyzabcdefghijklmnopqrstuvwxyzabcdefghijkl";

static int valid_network(fixture *fx)
{
    const size_t grains[2] = {0, 1};
    const grn_force_law law = hertz_law(GRN_PAPER_HERTZ_K);
    int rc = grn_network_add_region(fx->net, "valid", 2, grains, NULL);
    return rc == GRN_OK ? grn_network_add_contact(fx->net, 0, 2, &law, NULL) : rc;
}

static int make_network(fixture *fx)
{
    grn_network *net = NULL;
    (void)fx;
    const int rc = grn_network_create(&net);
    grn_network_destroy(net);
    return rc;
}

#define NETWORK_CASES(X, M)                                                       \
    X(M, create_null, "grn_network_create: out NULL", GRN_EINVAL, ERR_NONE, return grn_network_create(NULL);) \
    X(M, destroy_null, "grn_network_destroy: NULL is a no-op", GRN_OK, ERR_NONE, grn_network_destroy(NULL); return make_network(fx);) \
    X(M, last_error_fresh, "grn_network_last_error: \"\" on a network without a failed call", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_network_last_error(fx->net), ""));) \
    X(M, add_grain_null, "grn_network_add_grain: net NULL", GRN_EINVAL, ERR_NONE, \
      const double pos[2] = {0.0, -1.0}; return grn_network_add_grain(NULL, MASS, 0.5 * DIAM, pos, NULL, &fx->out.z[0]);) \
    X(M, add_grain_mass_nan, "grn_network_add_grain: mass NaN", GRN_EINVAL, ERR_NET, return add_grain(fx, NAN, 0.5 * DIAM, 0.0, -1.0, NULL);) \
    X(M, add_grain_mass_inf, "grn_network_add_grain: mass +inf", GRN_EINVAL, ERR_NET, return add_grain(fx, INFINITY, 0.5 * DIAM, 0.0, -1.0, NULL);) \
    X(M, add_grain_mass_minf, "grn_network_add_grain: mass -inf", GRN_EINVAL, ERR_NET, return add_grain(fx, -INFINITY, 0.5 * DIAM, 0.0, -1.0, NULL);) \
    X(M, add_grain_mass_zero, "grn_network_add_grain: mass 0", GRN_EINVAL, ERR_NET, return add_grain(fx, 0.0, 0.5 * DIAM, 0.0, -1.0, NULL);) \
    X(M, add_grain_mass_neg, "grn_network_add_grain: mass -1", GRN_EINVAL, ERR_NET, return add_grain(fx, -1.0, 0.5 * DIAM, 0.0, -1.0, NULL);) \
    X(M, add_grain_radius_nan, "grn_network_add_grain: radius NaN", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, NAN, 0.0, -1.0, NULL);) \
    X(M, add_grain_radius_inf, "grn_network_add_grain: radius +inf", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, INFINITY, 0.0, -1.0, NULL);) \
    X(M, add_grain_radius_minf, "grn_network_add_grain: radius -inf", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, -INFINITY, 0.0, -1.0, NULL);) \
    X(M, add_grain_radius_zero, "grn_network_add_grain: radius 0", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, 0.0, 0.0, -1.0, NULL);) \
    X(M, add_grain_radius_neg, "grn_network_add_grain: radius -1", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, -1.0, 0.0, -1.0, NULL);) \
    X(M, add_grain_pos_null, "grn_network_add_grain: position NULL", GRN_EINVAL, ERR_NET, \
      return grn_network_add_grain(fx->net, MASS, 0.5 * DIAM, NULL, NULL, &fx->out.z[0]);) \
    X(M, add_grain_pos_nan, "grn_network_add_grain: position x NaN", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, 0.5 * DIAM, NAN, -1.0, NULL);) \
    X(M, add_grain_pos_inf, "grn_network_add_grain: position y +inf", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, 0.5 * DIAM, 0.0, INFINITY, NULL);) \
    X(M, add_grain_pos_minf, "grn_network_add_grain: position x -inf", GRN_EINVAL, ERR_NET, return add_grain(fx, MASS, 0.5 * DIAM, -INFINITY, -1.0, NULL);) \
    X(M, add_grain_axis_zero, "grn_network_add_grain: axis (0, 0)", GRN_EINVAL, ERR_NET, return add_grain_axis(fx, 0.0, 0.0);) \
    X(M, add_grain_axis_nan, "grn_network_add_grain: axis x NaN", GRN_EINVAL, ERR_NET, return add_grain_axis(fx, NAN, 0.0);) \
    X(M, add_grain_axis_inf, "grn_network_add_grain: axis y +inf", GRN_EINVAL, ERR_NET, return add_grain_axis(fx, 0.0, INFINITY);) \
    X(M, add_grain_axis_minf, "grn_network_add_grain: axis x -inf", GRN_EINVAL, ERR_NET, return add_grain_axis(fx, -INFINITY, 1.0);) \
    X(M, add_contact_null, "grn_network_add_contact: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(1.0); return grn_network_add_contact(NULL, 0, 2, &law, &fx->out.z[0]);) \
    X(M, add_contact_self, "grn_network_add_contact: i == j", GRN_EINVAL, ERR_NET, \
      const grn_force_law law = hertz_law(1.0); return grn_network_add_contact(fx->net, 2, 2, &law, &fx->out.z[0]);) \
    X(M, add_contact_i_range, "grn_network_add_contact: i = 6 (grain count)", GRN_ERANGE, ERR_NET, \
      const grn_force_law law = hertz_law(1.0); return grn_network_add_contact(fx->net, CHAIN_N, 0, &law, &fx->out.z[0]);) \
    X(M, add_contact_j_big, "grn_network_add_contact: j = 100 (a grain of the Y)", GRN_ERANGE, ERR_NET, \
      const grn_force_law law = hertz_law(1.0); return grn_network_add_contact(fx->net, 0, BIG_INDEX, &law, &fx->out.z[0]);) \
    X(M, add_contact_none, "grn_network_add_contact: j GRN_NONE", GRN_ERANGE, ERR_NET, \
      const grn_force_law law = hertz_law(1.0); return grn_network_add_contact(fx->net, 0, GRN_NONE, &law, &fx->out.z[0]);) \
    X(M, add_contact_law_null, "grn_network_add_contact: law NULL", GRN_EINVAL, ERR_NET, \
      return grn_network_add_contact(fx->net, 0, 2, NULL, &fx->out.z[0]);) \
    X(M, add_contact_type_null, "grn_network_add_contact: law type NULL", GRN_EINVAL, ERR_NET, \
      const grn_force_law law = {NULL, {1.0, 0.0, 0.0, 0.0}}; return add_contact_law(fx, law);) \
    X(M, add_contact_future, "grn_network_add_contact: law vtable abi_version ABI + 1", GRN_EVERSION, ERR_NET, return add_contact_law(fx, future_law());) \
    X(M, add_contact_k_neg, "grn_network_add_contact: Hertz k -1", GRN_EINVAL, ERR_NET, return add_contact_law(fx, hertz_law(-1.0));) \
    X(M, add_contact_k_nan, "grn_network_add_contact: Hertz k NaN", GRN_EINVAL, ERR_NET, return add_contact_law(fx, hertz_law(NAN));) \
    X(M, add_region_null, "grn_network_add_region: net NULL", GRN_EINVAL, ERR_NONE, \
      const size_t g[1] = {0}; return grn_network_add_region(NULL, "r", 1, g, &fx->out.z[0]);) \
    X(M, add_region_name_null, "grn_network_add_region: name NULL", GRN_EINVAL, ERR_NET, \
      const size_t g[1] = {0}; return add_region(fx, NULL, 1, g);) \
    X(M, add_region_name_empty, "grn_network_add_region: name \"\"", GRN_EINVAL, ERR_NET, \
      const size_t g[1] = {0}; return add_region(fx, "", 1, g);) \
    X(M, add_region_name_long, "grn_network_add_region: name of 64 bytes", GRN_EINVAL, ERR_NET, \
      const size_t g[1] = {0}; return add_region(fx, name_64, 1, g);) \
    X(M, add_region_duplicate, "grn_network_add_region: name \"chain\" in use", GRN_EINVAL, ERR_NET, \
      const size_t g[1] = {0}; return add_region(fx, "chain", 1, g);) \
    X(M, add_region_grains_null, "grn_network_add_region: grains NULL, n 2", GRN_EINVAL, ERR_NET, \
      return add_region(fx, "r", 2, NULL);) \
    X(M, add_region_repeated, "grn_network_add_region: grain 1 listed twice", GRN_EINVAL, ERR_NET, \
      const size_t g[3] = {1, 2, 1}; return add_region(fx, "r", 3, g);) \
    X(M, add_region_range, "grn_network_add_region: grain 6", GRN_ERANGE, ERR_NET, \
      const size_t g[2] = {0, CHAIN_N}; return add_region(fx, "r", 2, g);) \
    X(M, add_region_big, "grn_network_add_region: grain 100 (a grain of the Y)", GRN_ERANGE, ERR_NET, \
      const size_t g[1] = {BIG_INDEX}; return add_region(fx, "r", 1, g);) \
    X(M, grain_count_null, "grn_network_grain_count: net NULL", GRN_EINVAL, ERR_NONE, return grn_network_grain_count(NULL, &fx->out.z[0]);) \
    X(M, grain_count_out_null, "grn_network_grain_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_network_grain_count(fx->net, NULL);) \
    X(M, contact_count_null, "grn_network_contact_count: net NULL", GRN_EINVAL, ERR_NONE, return grn_network_contact_count(NULL, &fx->out.z[0]);) \
    X(M, contact_count_out_null, "grn_network_contact_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_network_contact_count(fx->net, NULL);) \
    X(M, region_count_null, "grn_network_region_count: net NULL", GRN_EINVAL, ERR_NONE, return grn_network_region_count(NULL, &fx->out.z[0]);) \
    X(M, region_count_out_null, "grn_network_region_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_network_region_count(fx->net, NULL);) \
    X(M, chain_count_null, "grn_network_chain_count: net NULL", GRN_EINVAL, ERR_NONE, return grn_network_chain_count(NULL, &fx->out.z[0]);) \
    X(M, chain_count_out_null, "grn_network_chain_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_network_chain_count(fx->net, NULL);) \
    X(M, mark_null, "grn_network_mark_take: net NULL", GRN_EINVAL, ERR_NONE, \
      grn_network_mark m; return grn_network_mark_take(NULL, &m);) \
    X(M, mark_out_null, "grn_network_mark_take: mark NULL", GRN_EINVAL, ERR_NONE, return grn_network_mark_take(fx->net, NULL);) \
    X(M, rollback_null, "grn_network_rollback: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_network_mark m = {0, 0, 0, 0}; return grn_network_rollback(NULL, &m);) \
    X(M, rollback_mark_null, "grn_network_rollback: mark NULL", GRN_EINVAL, ERR_NET, return grn_network_rollback(fx->net, NULL);) \
    X(M, rollback_too_large, "grn_network_rollback: a mark with more grains than the network", GRN_EINVAL, ERR_NET, \
      const grn_network_mark m = {CHAIN_N + 1, 0, 0, 0}; return grn_network_rollback(fx->net, &m);) \
    X(M, set_error_net_null, "grn_network_set_error: net NULL returns the status", GRN_EINVAL, ERR_NONE, \
      return grn_network_set_error(NULL, GRN_EINVAL, "x");) \
    X(M, set_error_fmt_null, "grn_network_set_error: fmt NULL records nothing", GRN_EDOMAIN, ERR_NONE, \
      return grn_network_set_error(fx->net, GRN_EDOMAIN, NULL);) \
    X(M, sim_set_error_null, "grn_sim_set_error: sim NULL returns the status", GRN_EINVAL, ERR_NONE, \
      return grn_sim_set_error(NULL, GRN_EINVAL, "x");) \
    X(M, set_material_null, "grn_network_set_material: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_network_set_material(NULL, 0, &m);) \
    X(M, set_material_range, "grn_network_set_material: g = 6", GRN_ERANGE, ERR_NET, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; return grn_network_set_material(fx->net, CHAIN_N, &m);) \
    X(M, set_material_mat_null, "grn_network_set_material: material NULL", GRN_EINVAL, ERR_NET, \
      return grn_network_set_material(fx->net, 0, NULL);) \
    X(M, set_material_bad, "grn_network_set_material: density NaN", GRN_EINVAL, ERR_NET, \
      const grn_material m = {1e9, 0.3, NAN}; return grn_network_set_material(fx->net, 0, &m);) \
    X(M, material_null, "grn_network_material: net NULL", GRN_EINVAL, ERR_NONE, \
      grn_material m; return grn_network_material(NULL, 0, &m);) \
    X(M, material_out_null, "grn_network_material: material NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_material(fx->net, 0, NULL);) \
    X(M, material_range, "grn_network_material: g = 6", GRN_ERANGE, ERR_NONE, \
      grn_material m; return grn_network_material(fx->net, CHAIN_N, &m);) \
    X(M, material_none, "grn_network_material: a grain without a material", GRN_ENOTFOUND, ERR_NONE, \
      grn_material m; return grn_network_material(fx->net, 0, &m);) \
    X(M, hertz_law_null, "grn_network_hertz_law: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_hertz_law(NULL, 0, 1, &fx->out.law);) \
    X(M, hertz_law_out_null, "grn_network_hertz_law: law NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_hertz_law(fx->net, 0, 1, NULL);) \
    X(M, hertz_law_range, "grn_network_hertz_law: j = 6", GRN_ERANGE, ERR_NONE, \
      return grn_network_hertz_law(fx->net, 0, CHAIN_N, &fx->out.law);) \
    X(M, hertz_law_none, "grn_network_hertz_law: grains without materials", GRN_ENOTFOUND, ERR_NONE, \
      return grn_network_hertz_law(fx->net, 0, 1, &fx->out.law);) \
    X(M, add_wall_null, "grn_network_add_wall: net NULL", GRN_EINVAL, ERR_NONE, \
      const double p[2] = {0, 0}, n[2] = {1, 0}; return grn_network_add_wall(NULL, p, n, &fx->out.z[0]);) \
    X(M, add_wall_point_null, "grn_network_add_wall: point NULL", GRN_EINVAL, ERR_NET, \
      const double n[2] = {1, 0}; return grn_network_add_wall(fx->net, NULL, n, &fx->out.z[0]);) \
    X(M, add_wall_point_nan, "grn_network_add_wall: point x NaN", GRN_EINVAL, ERR_NET, \
      const double p[2] = {NAN, 0}, n[2] = {1, 0}; return grn_network_add_wall(fx->net, p, n, &fx->out.z[0]);) \
    X(M, add_wall_normal_null, "grn_network_add_wall: normal NULL", GRN_EINVAL, ERR_NET, \
      const double p[2] = {0, 0}; return grn_network_add_wall(fx->net, p, NULL, &fx->out.z[0]);) \
    X(M, add_wall_normal_zero, "grn_network_add_wall: normal (0, 0)", GRN_EINVAL, ERR_NET, \
      const double p[2] = {0, 0}, n[2] = {0, 0}; return grn_network_add_wall(fx->net, p, n, &fx->out.z[0]);) \
    X(M, add_wall_normal_inf, "grn_network_add_wall: normal y +inf", GRN_EINVAL, ERR_NET, \
      const double p[2] = {0, 0}, n[2] = {0, INFINITY}; return grn_network_add_wall(fx->net, p, n, &fx->out.z[0]);) \
    X(M, fix_null, "grn_network_fix_grain: net NULL", GRN_EINVAL, ERR_NONE, return grn_network_fix_grain(NULL, 0);) \
    X(M, fix_range, "grn_network_fix_grain: g = 6", GRN_ERANGE, ERR_NET, return grn_network_fix_grain(fx->net, CHAIN_N);) \
    X(M, kind_null, "grn_network_grain_kind: net NULL", GRN_EINVAL, ERR_NONE, \
      grn_grain_kind k; return grn_network_grain_kind(NULL, 0, &k);) \
    X(M, kind_out_null, "grn_network_grain_kind: kind NULL", GRN_EINVAL, ERR_NONE, return grn_network_grain_kind(fx->net, 0, NULL);) \
    X(M, kind_range, "grn_network_grain_kind: g = 6", GRN_ERANGE, ERR_NONE, \
      grn_grain_kind k; return grn_network_grain_kind(fx->net, CHAIN_N, &k);) \
    X(M, grain_null, "grn_network_grain: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_grain(NULL, 0, &fx->out.d[0], &fx->out.d[1], &fx->out.d[2], &fx->out.d[4]);) \
    X(M, grain_range, "grn_network_grain: g = 6", GRN_ERANGE, ERR_NONE, \
      return grn_network_grain(fx->net, CHAIN_N, &fx->out.d[0], &fx->out.d[1], &fx->out.d[2], &fx->out.d[4]);) \
    X(M, grain_big, "grn_network_grain: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_network_grain(fx->net, BIG_INDEX, &fx->out.d[0], &fx->out.d[1], &fx->out.d[2], &fx->out.d[4]);) \
    X(M, grain_none, "grn_network_grain: g = GRN_NONE", GRN_ERANGE, ERR_NONE, \
      return grn_network_grain(fx->net, GRN_NONE, &fx->out.d[0], NULL, NULL, NULL);) \
    X(M, contact_null, "grn_network_contact: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_contact(NULL, 0, &fx->out.z[0], &fx->out.z[1], &fx->out.law);) \
    X(M, contact_range, "grn_network_contact: c = 5 (contact count)", GRN_ERANGE, ERR_NONE, \
      return grn_network_contact(fx->net, CHAIN_N - 1, &fx->out.z[0], &fx->out.z[1], &fx->out.law);) \
    X(M, contact_big, "grn_network_contact: c = 100 (a contact of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_network_contact(fx->net, BIG_INDEX, &fx->out.z[0], &fx->out.z[1], &fx->out.law);) \
    X(M, find_region_null, "grn_network_find_region: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_find_region(NULL, "chain", &fx->out.z[0]);) \
    X(M, find_region_name_null, "grn_network_find_region: name NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_find_region(fx->net, NULL, &fx->out.z[0]);) \
    X(M, find_region_out_null, "grn_network_find_region: index NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_find_region(fx->net, "chain", NULL);) \
    X(M, find_region_unknown, "grn_network_find_region: unknown name \"nope\"", GRN_ENOTFOUND, ERR_NONE, \
      return grn_network_find_region(fx->net, "nope", &fx->out.z[0]);) \
    X(M, find_region_other, "grn_network_find_region: \"MC\" (a region of the Y)", GRN_ENOTFOUND, ERR_NONE, \
      return grn_network_find_region(fx->net, "MC", &fx->out.z[0]);) \
    X(M, find_region_empty, "grn_network_find_region: name \"\"", GRN_ENOTFOUND, ERR_NONE, \
      return grn_network_find_region(fx->net, "", &fx->out.z[0]);) \
    X(M, region_null, "grn_network_region: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_network_region(NULL, 0, &fx->out.str, &fx->out.z[0], &fx->out.zp);) \
    X(M, region_range, "grn_network_region: r = 1 (region count)", GRN_ERANGE, ERR_NONE, \
      return grn_network_region(fx->net, 1, &fx->out.str, &fx->out.z[0], &fx->out.zp);) \
    X(M, region_big, "grn_network_region: r = 3 (a region of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_network_region(fx->net, 3, &fx->out.str, &fx->out.z[0], &fx->out.zp);)

MODULE_TEST(NETWORK, valid_network)

/* ------------------------------------------------------------------------ */
/* chain.h                                                                  */

static int add_chain(fixture *fx, grn_chain_spec s)
{
    return grn_chain_add(fx->net, &s, &fx->out.z[0]);
}

static int valid_chain(fixture *fx)
{
    const grn_chain_spec s = spare_chain();
    size_t grain = 0;
    int rc = grn_chain_add(fx->net, &s, NULL);
    return rc == GRN_OK ? grn_chain_grain(fx->net, 1, 3, &grain) : rc;
}

/* spare_chain() with one field changed. */
#define CHAIN_WITH(stmt) grn_chain_spec s = spare_chain(); stmt; return add_chain(fx, s);

#define CHAIN_CASES(X, M)                                                         \
    X(M, add_null, "grn_chain_add: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_chain_spec s = spare_chain(); return grn_chain_add(NULL, &s, &fx->out.z[0]);) \
    X(M, add_spec_null, "grn_chain_add: spec NULL", GRN_EINVAL, ERR_NET, return grn_chain_add(fx->net, NULL, &fx->out.z[0]);) \
    X(M, add_size_zero, "grn_chain_add: struct_size 0", GRN_EVERSION, ERR_NET, CHAIN_WITH(s.struct_size = 0)) \
    X(M, add_size_big, "grn_chain_add: struct_size + 8", GRN_EVERSION, ERR_NET, CHAIN_WITH(s.struct_size += 8)) \
    X(M, add_material_with_mass, "grn_chain_add: a material and mass 0.517 g", GRN_EINVAL, ERR_NET, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; CHAIN_WITH(s.material = &m)) \
    X(M, add_material_bad, "grn_chain_add: material E 0", GRN_EINVAL, ERR_NET, \
      const grn_material m = {0.0, 0.3, 7800.0}; CHAIN_WITH(s.material = &m; s.mass = 0.0)) \
    X(M, add_material_mass_overflow, "grn_chain_add: material, diameter 1e200 (mass overflows)", GRN_EDOMAIN, ERR_NET, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; CHAIN_WITH(s.material = &m; s.mass = 0.0; s.diameter = 1e200)) \
    X(M, add_n_zero, "grn_chain_add: n 0", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.n = 0)) \
    X(M, add_mass_nan, "grn_chain_add: mass NaN", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.mass = NAN)) \
    X(M, add_mass_inf, "grn_chain_add: mass +inf", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.mass = INFINITY)) \
    X(M, add_mass_zero, "grn_chain_add: mass 0", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.mass = 0.0)) \
    X(M, add_mass_neg, "grn_chain_add: mass -1", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.mass = -1.0)) \
    X(M, add_diam_nan, "grn_chain_add: diameter NaN", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.diameter = NAN)) \
    X(M, add_diam_inf, "grn_chain_add: diameter +inf", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.diameter = INFINITY)) \
    X(M, add_diam_minf, "grn_chain_add: diameter -inf", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.diameter = -INFINITY)) \
    X(M, add_diam_zero, "grn_chain_add: diameter 0", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.diameter = 0.0)) \
    X(M, add_diam_neg, "grn_chain_add: diameter -1", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.diameter = -1.0)) \
    X(M, add_origin_nan, "grn_chain_add: origin x NaN", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.origin[0] = NAN)) \
    X(M, add_origin_inf, "grn_chain_add: origin y +inf", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.origin[1] = INFINITY)) \
    X(M, add_axis_zero, "grn_chain_add: axis (0, 0)", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.axis[0] = 0.0)) \
    X(M, add_axis_nan, "grn_chain_add: axis y NaN", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.axis[1] = NAN)) \
    X(M, add_axis_inf, "grn_chain_add: axis x +inf", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.axis[0] = INFINITY)) \
    /* chain.h: a law type of another ABI version is GRN_EVERSION */ \
    X(M, add_law_future, "grn_chain_add: law vtable abi_version ABI + 1", GRN_EVERSION, ERR_NET, CHAIN_WITH(s.law = future_law())) \
    X(M, add_law_k_neg, "grn_chain_add: law type NULL with k -1", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.law.params[0] = -1.0)) \
    X(M, add_law_k_nan, "grn_chain_add: law type NULL with k NaN", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.law.params[0] = NAN)) \
    X(M, add_law_power_p, "grn_chain_add: power law p 0.5", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.law = power_law(1.0, 0.5))) \
    X(M, add_attach_range, "grn_chain_add: attach_to 6", GRN_ERANGE, ERR_NET, CHAIN_WITH(s.attach_to = CHAIN_N)) \
    X(M, add_attach_big, "grn_chain_add: attach_to 100 (a grain of the Y)", GRN_ERANGE, ERR_NET, CHAIN_WITH(s.attach_to = BIG_INDEX)) \
    X(M, add_region_empty, "grn_chain_add: region \"\"", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.region = "")) \
    X(M, add_region_long, "grn_chain_add: region name of 64 bytes", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.region = name_64)) \
    X(M, add_region_dup, "grn_chain_add: region \"chain\" in use", GRN_EINVAL, ERR_NET, CHAIN_WITH(s.region = "chain")) \
    X(M, grain_null, "grn_chain_grain: net NULL", GRN_EINVAL, ERR_NONE, return grn_chain_grain(NULL, 0, 1, &fx->out.z[0]);) \
    X(M, grain_out_null, "grn_chain_grain: grain NULL", GRN_EINVAL, ERR_NONE, return grn_chain_grain(fx->net, 0, 1, NULL);) \
    X(M, grain_chain_range, "grn_chain_grain: chain 1 (chain count)", GRN_ERANGE, ERR_NONE, return grn_chain_grain(fx->net, 1, 1, &fx->out.z[0]);) \
    X(M, grain_chain_big, "grn_chain_grain: chain 2 (a chain of the Y)", GRN_ERANGE, ERR_NONE, return grn_chain_grain(fx->net, 2, 1, &fx->out.z[0]);) \
    X(M, grain_k_zero, "grn_chain_grain: k 0", GRN_ERANGE, ERR_NONE, return grn_chain_grain(fx->net, 0, 0, &fx->out.z[0]);) \
    X(M, grain_k_range, "grn_chain_grain: k 7 (n + 1)", GRN_ERANGE, ERR_NONE, return grn_chain_grain(fx->net, 0, CHAIN_N + 1, &fx->out.z[0]);) \
    X(M, grain_k_big, "grn_chain_grain: k 42 (a chain grain of the Y)", GRN_ERANGE, ERR_NONE, return grn_chain_grain(fx->net, 0, Y_N, &fx->out.z[0]);) \
    X(M, layout_null, "grn_chain_layout: net NULL", GRN_EINVAL, ERR_NONE, return grn_chain_layout(NULL, 0, &fx->out.z[0], &fx->out.d[0]);) \
    X(M, layout_range, "grn_chain_layout: chain 1", GRN_ERANGE, ERR_NONE, return grn_chain_layout(fx->net, 1, &fx->out.z[0], &fx->out.d[0]);) \
    X(M, layout_none, "grn_chain_layout: chain GRN_NONE", GRN_ERANGE, ERR_NONE, return grn_chain_layout(fx->net, GRN_NONE, &fx->out.z[0], &fx->out.d[0]);)

MODULE_TEST(CHAIN, valid_chain)

/* ------------------------------------------------------------------------ */
/* integrator.h                                                             */

static int create_integrator(const grn_integrator_type *type, size_t n)
{
    grn_integrator *it = NULL;
    const int rc = grn_integrator_create(&it, type, n);
    grn_integrator_destroy(it);
    return rc;
}

static int create_with_abi(unsigned abi)
{
    const grn_integrator_type t = verlet_with_abi(abi);
    return create_integrator(&t, 1);
}

static int reset_it(fixture *fx, grn_system sys, double t, double q)
{
    double qq[1] = {q};
    double vv[1] = {0.0};
    return grn_integrator_reset(fx->it, &sys, t, qq, vv);
}

/* One step of fx->it on sys with step dt; a rejected step must leave dt. */
static int step_it(fixture *fx, grn_system sys, double dt)
{
    double d = dt;
    const int rc = grn_integrator_step(fx->it, &sys, &fx->t, fx->q, fx->v, &d);
    return memcmp(&d, &dt, sizeof d) == 0 ? rc : CASE_WRONG_RESULT;
}

/* Step an integrator that was never reset. */
static int step_without_reset(fixture *fx)
{
    grn_integrator *it = NULL;
    double t = 0.0, q[1] = {1.0}, v[1] = {0.0}, dt = 0.01;
    int rc = grn_integrator_create(&it, grn_integrator_verlet, 1);
    if (rc == GRN_OK) {
        rc = grn_integrator_step(it, &fx->sys, &t, q, v, &dt);
        if (rc != GRN_OK && (grn_integrator_last_error(it)[0] == '\0' || t != 0.0 || q[0] != 1.0))
            rc = CASE_WRONG_RESULT;
    }
    grn_integrator_destroy(it);
    return rc;
}

/* A step whose callback fails returns the callback's status. */
static int step_failing_callback(fixture *fx)
{
    grn_integrator *it = NULL;
    grn_system sys = fx->sys;
    double t = 0.0, q[1] = {1.0}, v[1] = {0.0}, dt = 0.01;
    int rc = grn_integrator_create(&it, grn_integrator_rk4, 1);
    if (rc == GRN_OK)
        rc = grn_integrator_reset(it, &sys, t, q, v);
    if (rc == GRN_OK) {
        sys.accel = failing_accel;
        rc = grn_integrator_step(it, &sys, &t, q, v, &dt);
    }
    grn_integrator_destroy(it);
    return rc;
}

/* After a failed step, the next step reports GRN_ESTATE until a reset. */
static int step_after_failure(fixture *fx)
{
    grn_integrator *it = NULL;
    grn_system sys = fx->sys;
    double t = 0.0, q[1] = {1.0}, v[1] = {0.0}, dt = 0.01;
    int rc = grn_integrator_create(&it, grn_integrator_rk4, 1);
    if (rc == GRN_OK)
        rc = grn_integrator_reset(it, &sys, t, q, v);
    if (rc == GRN_OK) {
        sys.accel = failing_accel;
        rc = grn_integrator_step(it, &sys, &t, q, v, &dt) == GRN_EDOMAIN ? GRN_OK
                                                                        : CASE_WRONG_RESULT;
    }
    if (rc == GRN_OK) {
        sys.accel = oscillator;
        rc = grn_integrator_step(it, &sys, &t, q, v, &dt);
    }
    grn_integrator_destroy(it);
    return rc;
}

static int valid_integrator(fixture *fx)
{
    double rtol = 0.0, atol = 0.0;
    int rc = grn_integrator_set_tolerance(fx->ita, 1e-8, 1e-10);
    if (rc == GRN_OK)
        rc = grn_integrator_get_tolerance(fx->ita, &rtol, &atol);
    return rc == GRN_OK ? expect(rtol == 1e-8 && atol == 1e-10) : rc;
}

#define SYS_WITH(stmt) grn_system sys = fx->sys; stmt;

#define INTEGRATOR_CASES(X, M)                                                    \
    X(M, find_null, "grn_integrator_find: name NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_find(NULL, &fx->out.itype);) \
    X(M, find_out_null, "grn_integrator_find: type NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_find("verlet", NULL);) \
    X(M, find_unknown, "grn_integrator_find: unknown name \"nope\"", GRN_ENOTFOUND, ERR_NONE, return grn_integrator_find("nope", &fx->out.itype);) \
    X(M, find_empty, "grn_integrator_find: name \"\"", GRN_ENOTFOUND, ERR_NONE, return grn_integrator_find("", &fx->out.itype);) \
    X(M, find_prefix, "grn_integrator_find: prefix \"verl\"", GRN_ENOTFOUND, ERR_NONE, return grn_integrator_find("verl", &fx->out.itype);) \
    X(M, type_count, "grn_integrator_type_count: at least the 7 built-in types", GRN_OK, ERR_NONE, \
      return expect(grn_integrator_type_count() >= 7);) \
    X(M, type_at_count, "grn_integrator_type_at: i = grn_integrator_type_count()", GRN_ERANGE, ERR_NONE, \
      return grn_integrator_type_at(grn_integrator_type_count(), &fx->out.itype);) \
    X(M, type_at_max, "grn_integrator_type_at: i = SIZE_MAX", GRN_ERANGE, ERR_NONE, return grn_integrator_type_at(SIZE_MAX, &fx->out.itype);) \
    X(M, type_at_out_null, "grn_integrator_type_at: type NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_type_at(0, NULL);) \
    X(M, create_out_null, "grn_integrator_create: out NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_create(NULL, grn_integrator_verlet, 1);) \
    X(M, create_type_null, "grn_integrator_create: type NULL", GRN_EINVAL, ERR_NONE, return create_integrator(NULL, 1);) \
    X(M, create_n_zero, "grn_integrator_create: n 0", GRN_EINVAL, ERR_NONE, return create_integrator(grn_integrator_verlet, 0);) \
    X(M, create_abi_future, "grn_integrator_create: vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, \
      return create_with_abi(GRN_INTEGRATOR_TYPE_ABI + 1u);) \
    X(M, create_abi_zero, "grn_integrator_create: vtable abi_version 0", GRN_EVERSION, ERR_NONE, return create_with_abi(0u);) \
    X(M, destroy_null, "grn_integrator_destroy: NULL is a no-op", GRN_OK, ERR_NONE, \
      grn_integrator_destroy(NULL); return create_integrator(grn_integrator_verlet, 1);) \
    X(M, get_type, "grn_integrator_get_type: the type it was created with", GRN_OK, ERR_NONE, \
      return expect(grn_integrator_get_type(fx->ita) == grn_integrator_dopri5);) \
    X(M, last_error_fresh, "grn_integrator_last_error: \"\" without a failed call", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_integrator_last_error(fx->it), ""));) \
    X(M, reset_null, "grn_integrator_reset: it NULL", GRN_EINVAL, ERR_NONE, \
      return grn_integrator_reset(NULL, &fx->sys, 0.0, fx->q, fx->v);) \
    X(M, reset_sys_null, "grn_integrator_reset: sys NULL", GRN_EINVAL, ERR_IT, \
      const double q[1] = {1.0}, v[1] = {0.0}; return grn_integrator_reset(fx->it, NULL, 0.0, q, v);) \
    X(M, reset_q_null, "grn_integrator_reset: q NULL", GRN_EINVAL, ERR_IT, \
      const double v[1] = {0.0}; return grn_integrator_reset(fx->it, &fx->sys, 0.0, NULL, v);) \
    X(M, reset_v_null, "grn_integrator_reset: v NULL", GRN_EINVAL, ERR_IT, \
      const double q[1] = {1.0}; return grn_integrator_reset(fx->it, &fx->sys, 0.0, q, NULL);) \
    X(M, reset_t_nan, "grn_integrator_reset: t NaN", GRN_EINVAL, ERR_IT, return reset_it(fx, fx->sys, NAN, 1.0);) \
    X(M, reset_t_inf, "grn_integrator_reset: t +inf", GRN_EINVAL, ERR_IT, return reset_it(fx, fx->sys, INFINITY, 1.0);) \
    X(M, reset_n_mismatch, "grn_integrator_reset: sys->n 2 for an integrator of n 1", GRN_EINVAL, ERR_IT, \
      SYS_WITH(sys.n = 2) return reset_it(fx, sys, 0.0, 1.0);) \
    X(M, reset_n_zero, "grn_integrator_reset: sys->n 0", GRN_EINVAL, ERR_IT, SYS_WITH(sys.n = 0) return reset_it(fx, sys, 0.0, 1.0);) \
    X(M, reset_accel_null, "grn_integrator_reset: sys->accel NULL", GRN_EINVAL, ERR_IT, \
      SYS_WITH(sys.accel = NULL) return reset_it(fx, sys, 0.0, 1.0);) \
    /* integrator.h: reset rejects NULL ranges (n_ranges > 0) with GRN_EINVAL */ \
    X(M, reset_ranges_null, "grn_integrator_reset: n_ranges 1, ranges NULL", GRN_EINVAL, ERR_IT, \
      SYS_WITH(sys.n_ranges = 1) return reset_it(fx, sys, 0.0, 1.0);) \
    /* integrator.h: reset rejects a range beyond n with GRN_EINVAL */ \
    X(M, reset_ranges_out, "grn_integrator_reset: range [0, 2) beyond n 1", GRN_EINVAL, ERR_IT, \
      static const size_t r[2] = {0, 2}; SYS_WITH(sys.n_ranges = 1; sys.ranges = r) return reset_it(fx, sys, 0.0, 1.0);) \
      X(M, step_null, "grn_integrator_step: it NULL", GRN_EINVAL, ERR_NONE, \
      return grn_integrator_step(NULL, &fx->sys, &fx->t, fx->q, fx->v, &fx->dt);) \
    X(M, step_sys_null, "grn_integrator_step: sys NULL", GRN_EINVAL, ERR_IT, \
      return grn_integrator_step(fx->it, NULL, &fx->t, fx->q, fx->v, &fx->dt);) \
    X(M, step_t_null, "grn_integrator_step: t NULL", GRN_EINVAL, ERR_IT, \
      return grn_integrator_step(fx->it, &fx->sys, NULL, fx->q, fx->v, &fx->dt);) \
    X(M, step_q_null, "grn_integrator_step: q NULL", GRN_EINVAL, ERR_IT, \
      return grn_integrator_step(fx->it, &fx->sys, &fx->t, NULL, fx->v, &fx->dt);) \
    X(M, step_v_null, "grn_integrator_step: v NULL", GRN_EINVAL, ERR_IT, \
      return grn_integrator_step(fx->it, &fx->sys, &fx->t, fx->q, NULL, &fx->dt);) \
    X(M, step_dt_null, "grn_integrator_step: dt NULL", GRN_EINVAL, ERR_IT, \
      return grn_integrator_step(fx->it, &fx->sys, &fx->t, fx->q, fx->v, NULL);) \
    X(M, step_dt_nan, "grn_integrator_step: *dt NaN", GRN_EINVAL, ERR_IT, return step_it(fx, fx->sys, NAN);) \
    X(M, step_dt_inf, "grn_integrator_step: *dt +inf", GRN_EINVAL, ERR_IT, return step_it(fx, fx->sys, INFINITY);) \
    X(M, step_dt_zero, "grn_integrator_step: *dt 0", GRN_EINVAL, ERR_IT, return step_it(fx, fx->sys, 0.0);) \
    X(M, step_dt_neg, "grn_integrator_step: *dt -0.01", GRN_EINVAL, ERR_IT, return step_it(fx, fx->sys, -0.01);) \
    X(M, step_n_mismatch, "grn_integrator_step: sys->n 2 for an integrator of n 1", GRN_EINVAL, ERR_IT, \
      SYS_WITH(sys.n = 2) return step_it(fx, sys, 0.01);) \
    X(M, step_accel_null, "grn_integrator_step: sys->accel NULL", GRN_EINVAL, ERR_IT, \
      SYS_WITH(sys.accel = NULL) return step_it(fx, sys, 0.01);) \
    X(M, step_no_reset, "grn_integrator_step: never reset", GRN_ESTATE, ERR_NONE, return step_without_reset(fx);) \
    X(M, step_callback, "grn_integrator_step: the callback returns GRN_EDOMAIN", GRN_EDOMAIN, ERR_NONE, \
      return step_failing_callback(fx);) \
    X(M, step_after_failure, "grn_integrator_step: after a failed step, without reset", GRN_ESTATE, ERR_NONE, \
      return step_after_failure(fx);) \
    X(M, stats_null, "grn_integrator_stats_get: it NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_stats_get(NULL, &fx->out.stats);) \
    X(M, stats_out_null, "grn_integrator_stats_get: stats NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_stats_get(fx->it, NULL);) \
    X(M, set_tol_null, "grn_integrator_set_tolerance: it NULL", GRN_EINVAL, ERR_NONE, return grn_integrator_set_tolerance(NULL, 1e-8, 1e-10);) \
    X(M, set_tol_rtol_nan, "grn_integrator_set_tolerance: rtol NaN", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, NAN, 1e-10);) \
    X(M, set_tol_rtol_inf, "grn_integrator_set_tolerance: rtol +inf", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, INFINITY, 1e-10);) \
    X(M, set_tol_rtol_neg, "grn_integrator_set_tolerance: rtol -1e-8", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, -1e-8, 1e-10);) \
    X(M, set_tol_atol_nan, "grn_integrator_set_tolerance: atol NaN", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, 1e-8, NAN);) \
    X(M, set_tol_atol_minf, "grn_integrator_set_tolerance: atol -inf", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, 1e-8, -INFINITY);) \
    X(M, set_tol_atol_neg, "grn_integrator_set_tolerance: atol -1e-10", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, 1e-8, -1e-10);) \
    X(M, set_tol_both_zero, "grn_integrator_set_tolerance: rtol and atol 0", GRN_EINVAL, ERR_ITA, return grn_integrator_set_tolerance(fx->ita, 0.0, 0.0);) \
    X(M, set_tol_fixed, "grn_integrator_set_tolerance: a fixed-step type (Verlet)", GRN_EUNSUPPORTED, ERR_IT, \
      return grn_integrator_set_tolerance(fx->it, 1e-8, 1e-10);) \
    X(M, get_tol_null, "grn_integrator_get_tolerance: it NULL", GRN_EINVAL, ERR_NONE, \
      return grn_integrator_get_tolerance(NULL, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, get_tol_fixed, "grn_integrator_get_tolerance: a fixed-step type (Verlet)", GRN_EUNSUPPORTED, ERR_NONE, \
      return grn_integrator_get_tolerance(fx->it, &fx->out.d[0], &fx->out.d[1]);)

MODULE_TEST(INTEGRATOR, valid_integrator)

/* ------------------------------------------------------------------------ */
/* sim.h                                                                    */

static int set_velocity(fixture *fx, size_t g, double vx, double vy)
{
    const double v[2] = {vx, vy};
    return grn_sim_set_velocity(fx->sim, g, v);
}

static int set_displacement(fixture *fx, size_t g, double ux, double uy)
{
    const double u[2] = {ux, uy};
    return grn_sim_set_displacement(fx->sim, g, u);
}

static int unstable_set_velocity(grn_sim *sim)
{
    const double v[2] = {0.0, 0.0};
    return grn_sim_set_velocity(sim, 0, v);
}

static int unstable_set_displacement(grn_sim *sim)
{
    const double u[2] = {0.0, 0.0};
    return grn_sim_set_displacement(sim, 0, u);
}

static int unstable_strike(grn_sim *sim)
{
    return grn_sim_strike_chain(sim, 0, 1.0);
}

static int unstable_velocity(grn_sim *sim)
{
    double v[2] = {SENTINEL, SENTINEL};
    const int rc = grn_sim_velocity(sim, 5, v);
    return v[0] == SENTINEL && v[1] == SENTINEL ? rc : CASE_WRONG_RESULT;
}

static int unstable_energy(grn_sim *sim)
{
    double ek = SENTINEL;
    const int rc = grn_probe_energy(sim, &ek, NULL);
    return ek == SENTINEL ? rc : CASE_WRONG_RESULT;
}

/* Two grains, the pair (0, 1) joined twice. */
static int fill_repeated_pair(grn_network *net)
{
    const double a[2] = {0.0, 0.0}, b[2] = {DIAM, 0.0};
    const grn_force_law law = hertz_law(GRN_PAPER_HERTZ_K);
    int rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, a, NULL, NULL);
    if (rc == GRN_OK)
        rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, b, NULL, NULL);
    if (rc == GRN_OK)
        rc = grn_network_add_contact(net, 0, 1, &law, NULL);
    return rc == GRN_OK ? grn_network_add_contact(net, 1, 0, &law, NULL) : rc;
}

/* Two grains at the same place joined by a contact. */
static int fill_same_place(grn_network *net)
{
    const double a[2] = {0.0, 0.0};
    const grn_force_law law = hertz_law(GRN_PAPER_HERTZ_K);
    int rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, a, NULL, NULL);
    if (rc == GRN_OK)
        rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, a, NULL, NULL);
    return rc == GRN_OK ? grn_network_add_contact(net, 0, 1, &law, NULL) : rc;
}

static int fill_nothing(grn_network *net)
{
    (void)net;
    return GRN_OK;
}

/* grn_sim_drive() on a wall of a scene of its own with drive d; the
 * simulation must keep a message for the refusal. */
static int drive_wall(grn_drive d)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    const double o[2] = {0.0, 0.0}, n[2] = {1.0, 0.0}, p[2] = {0.5 * DIAM, 0.0};
    size_t wall, g;
    grn_force_law law = {grn_force_hertz, {1e9, 0.0, 0.0, 0.0}};
    int rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = grn_network_add_wall(net, o, n, &wall);
    if (rc == GRN_OK)
        rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, p, n, &g);
    if (rc == GRN_OK)
        rc = grn_network_add_contact(net, wall, g, &law, NULL);
    if (rc == GRN_OK)
        rc = grn_sim_create(&sim, net, NULL);
    if (rc == GRN_OK) {
        rc = grn_sim_drive(sim, wall, &d);
        if (rc != GRN_OK && grn_sim_last_error(sim)[0] == '\0')
            rc = CASE_WRONG_RESULT;
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

#define DRIVE_WITH(stmt) grn_drive d = GRN_DRIVE_INIT; stmt; return drive_wall(d);

static int valid_sim(fixture *fx)
{
    double t = 0.0;
    int rc = grn_sim_time(fx->sim, &t);
    if (rc == GRN_OK)
        rc = grn_sim_advance_to(fx->sim, t + 1e-8);
    return rc;
}

#define SIMOPT_WITH(stmt) grn_sim_options o = sim_options(); stmt; return create_sim_with(fx, o);

#define SIM_CASES(X, M)                                                           \
    X(M, create_out_null, "grn_sim_create: out NULL", GRN_EINVAL, ERR_NONE, return grn_sim_create(NULL, fx->net, NULL);) \
    X(M, create_net_null, "grn_sim_create: net NULL", GRN_EINVAL, ERR_NONE, \
      grn_sim *sim = NULL; const int rc = grn_sim_create(&sim, NULL, NULL); grn_sim_destroy(sim); return rc;) \
    X(M, create_empty, "grn_sim_create: empty network", GRN_EINVAL, ERR_NONE, return create_sim_of(fill_nothing);) \
    X(M, create_repeated, "grn_sim_create: the pair (0, 1) joined twice", GRN_EINVAL, ERR_NONE, return create_sim_of(fill_repeated_pair);) \
    X(M, create_same_place, "grn_sim_create: contact between grains at the same place", GRN_EINVAL, ERR_NONE, \
      return create_sim_of(fill_same_place);) \
    X(M, create_size_zero, "grn_sim_create: opts struct_size 0", GRN_EVERSION, ERR_NONE, SIMOPT_WITH(o.struct_size = 0)) \
    X(M, create_size_big, "grn_sim_create: opts struct_size + 8", GRN_EVERSION, ERR_NONE, SIMOPT_WITH(o.struct_size += 8)) \
    X(M, create_abi_future, "grn_sim_create: integrator vtable abi_version ABI + 1", GRN_EVERSION, ERR_NONE, \
      const grn_integrator_type t = verlet_with_abi(GRN_INTEGRATOR_TYPE_ABI + 1u); SIMOPT_WITH(o.integrator = &t)) \
    X(M, create_abi_zero, "grn_sim_create: integrator vtable abi_version 0", GRN_EVERSION, ERR_NONE, \
      const grn_integrator_type t = verlet_with_abi(0u); SIMOPT_WITH(o.integrator = &t)) \
    X(M, create_model, "grn_sim_create: model 7", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.model = (grn_model)7)) \
    X(M, create_dt_nan, "grn_sim_create: dt NaN", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.dt = NAN)) \
    X(M, create_dt_inf, "grn_sim_create: dt +inf", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.dt = INFINITY)) \
    X(M, create_dt_zero, "grn_sim_create: dt 0", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.dt = 0.0)) \
    X(M, create_dt_neg, "grn_sim_create: dt -1e-9", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.dt = -1e-9)) \
    X(M, create_maxerr_nan, "grn_sim_create: max_energy_error NaN", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.max_energy_error = NAN)) \
    X(M, create_maxerr_zero, "grn_sim_create: max_energy_error 0", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.max_energy_error = 0.0)) \
    X(M, create_maxerr_neg, "grn_sim_create: max_energy_error -1", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.max_energy_error = -1.0)) \
    X(M, create_maxerr_minf, "grn_sim_create: max_energy_error -inf", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.max_energy_error = -INFINITY)) \
    X(M, create_rtol_nan, "grn_sim_create: rtol NaN (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.rtol = NAN)) \
    X(M, create_rtol_inf, "grn_sim_create: rtol +inf (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.rtol = INFINITY)) \
    X(M, create_rtol_neg, "grn_sim_create: rtol -1e-9 (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.rtol = -1e-9)) \
    X(M, create_atol_nan, "grn_sim_create: atol NaN (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.atol = NAN)) \
    X(M, create_atol_minf, "grn_sim_create: atol -inf (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.atol = -INFINITY)) \
    X(M, create_atol_neg, "grn_sim_create: atol -1e-12 (dopri5)", GRN_EINVAL, ERR_NONE, \
      SIMOPT_WITH(o.integrator = grn_integrator_dopri5; o.atol = -1e-12)) \
    X(M, create_check_zero, "grn_sim_create: check_interval 0", GRN_EINVAL, ERR_NONE, SIMOPT_WITH(o.check_interval = 0u)) \
    X(M, destroy_null, "grn_sim_destroy: NULL is a no-op", GRN_OK, ERR_NONE, grn_sim_destroy(NULL); double dt = 0.0; return grn_sim_dt(fx->sim, &dt);) \
    X(M, last_error_fresh, "grn_sim_last_error: \"\" without a failed call", GRN_OK, ERR_NONE, \
      return expect(same_string(grn_sim_last_error(fx->sim), ""));) \
    X(M, model_null, "grn_sim_model: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_model(NULL, &fx->out.model);) \
    X(M, model_out_null, "grn_sim_model: model NULL", GRN_EINVAL, ERR_NONE, return grn_sim_model(fx->sim, NULL);) \
    X(M, grain_count_null, "grn_sim_grain_count: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_grain_count(NULL, &fx->out.z[0]);) \
    X(M, grain_count_out_null, "grn_sim_grain_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_sim_grain_count(fx->sim, NULL);) \
    X(M, dof_count_null, "grn_sim_dof_count: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_dof_count(NULL, &fx->out.z[0]);) \
    X(M, dof_count_out_null, "grn_sim_dof_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_sim_dof_count(fx->sim, NULL);) \
    X(M, time_null, "grn_sim_time: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_time(NULL, &fx->out.d[0]);) \
    X(M, time_out_null, "grn_sim_time: t NULL", GRN_EINVAL, ERR_NONE, return grn_sim_time(fx->sim, NULL);) \
    X(M, dt_null, "grn_sim_dt: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_dt(NULL, &fx->out.d[0]);) \
    X(M, dt_out_null, "grn_sim_dt: dt NULL", GRN_EINVAL, ERR_NONE, return grn_sim_dt(fx->sim, NULL);) \
    X(M, set_dt_null, "grn_sim_set_dt: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_set_dt(NULL, 1e-9);) \
    X(M, set_dt_nan, "grn_sim_set_dt: dt NaN", GRN_EINVAL, ERR_SIM, return grn_sim_set_dt(fx->sim, NAN);) \
    X(M, set_dt_inf, "grn_sim_set_dt: dt +inf", GRN_EINVAL, ERR_SIM, return grn_sim_set_dt(fx->sim, INFINITY);) \
    X(M, set_dt_minf, "grn_sim_set_dt: dt -inf", GRN_EINVAL, ERR_SIM, return grn_sim_set_dt(fx->sim, -INFINITY);) \
    X(M, set_dt_zero, "grn_sim_set_dt: dt 0", GRN_EINVAL, ERR_SIM, return grn_sim_set_dt(fx->sim, 0.0);) \
    X(M, set_dt_neg, "grn_sim_set_dt: dt -1e-9", GRN_EINVAL, ERR_SIM, return grn_sim_set_dt(fx->sim, -1e-9);) \
    X(M, integrator_null, "grn_sim_integrator: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_integrator(NULL, &fx->out.itype);) \
    X(M, integrator_out_null, "grn_sim_integrator: type NULL", GRN_EINVAL, ERR_NONE, return grn_sim_integrator(fx->sim, NULL);) \
    X(M, stats_null, "grn_sim_stats: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_stats(NULL, &fx->out.stats);) \
    X(M, stats_out_null, "grn_sim_stats: stats NULL", GRN_EINVAL, ERR_NONE, return grn_sim_stats(fx->sim, NULL);) \
    X(M, add_observer_null, "grn_sim_add_observer: sim NULL", GRN_EINVAL, ERR_NONE, \
      const grn_observer o = observer_spec(1); return grn_sim_add_observer(NULL, &o, NULL);) \
    X(M, add_observer_spec_null, "grn_sim_add_observer: observer NULL", GRN_EINVAL, ERR_SIM, \
      return grn_sim_add_observer(fx->sim, NULL, NULL);) \
    X(M, add_observer_no_step, "grn_sim_add_observer: no step callback", GRN_EINVAL, ERR_SIM, \
      grn_observer o = observer_spec(1); o.step = NULL; return grn_sim_add_observer(fx->sim, &o, NULL);) \
    X(M, add_observer_stride0, "grn_sim_add_observer: stride 0", GRN_EINVAL, ERR_SIM, \
      const grn_observer o = observer_spec(0); return grn_sim_add_observer(fx->sim, &o, NULL);) \
    X(M, add_observer_size, "grn_sim_add_observer: struct_size of a newer library", GRN_EVERSION, ERR_SIM, \
      grn_observer o = observer_spec(1); o.struct_size += 8; return grn_sim_add_observer(fx->sim, &o, NULL);) \
    X(M, remove_observer_null, "grn_sim_remove_observer: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_remove_observer(NULL, 0);) \
    X(M, remove_observer_none, "grn_sim_remove_observer: no observer 12345", GRN_ERANGE, ERR_SIM, \
      return grn_sim_remove_observer(fx->sim, 12345);) \
    X(M, contact_overlap_null, "grn_sim_contact_overlap: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_contact_overlap(NULL, 0, &fx->out.d[0]);) \
    X(M, contact_overlap_out_null, "grn_sim_contact_overlap: z NULL", GRN_EINVAL, ERR_NONE, return grn_sim_contact_overlap(fx->sim, 0, NULL);) \
    X(M, contact_overlap_range, "grn_sim_contact_overlap: contact 5 of 5", GRN_ERANGE, ERR_NONE, \
      return grn_sim_contact_overlap(fx->sim, CHAIN_N - 1, &fx->out.d[0]);) \
    X(M, state_view_null, "grn_sim_state_view: sim NULL", GRN_EINVAL, ERR_NONE, \
      grn_state_view v; return grn_sim_state_view(NULL, &v);) \
    X(M, state_view_out_null, "grn_sim_state_view: view NULL", GRN_EINVAL, ERR_NONE, return grn_sim_state_view(fx->sim, NULL);) \
    X(M, grain_null, "grn_sim_grain: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_grain(NULL, 0, NULL, NULL, NULL);) \
    X(M, grain_range, "grn_sim_grain: g = 6", GRN_ERANGE, ERR_NONE, return grn_sim_grain(fx->sim, CHAIN_N, NULL, NULL, NULL);) \
    X(M, chain_count_null, "grn_sim_chain_count: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_chain_count(NULL, &fx->out.z[0]);) \
    X(M, chain_count_out_null, "grn_sim_chain_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_sim_chain_count(fx->sim, NULL);) \
    X(M, chain_null, "grn_sim_chain: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_chain(NULL, 0, NULL, NULL, NULL);) \
    X(M, chain_range, "grn_sim_chain: chain 5", GRN_ERANGE, ERR_NONE, return grn_sim_chain(fx->sim, 5, NULL, NULL, NULL);) \
    X(M, contact_count_null, "grn_sim_contact_count: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_contact_count(NULL, &fx->out.z[0]);) \
    X(M, contact_count_out_null, "grn_sim_contact_count: count NULL", GRN_EINVAL, ERR_NONE, return grn_sim_contact_count(fx->sim, NULL);) \
    X(M, contact_null, "grn_sim_contact: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_contact(NULL, 0, NULL, NULL, NULL);) \
    X(M, contact_range, "grn_sim_contact: contact 5", GRN_ERANGE, ERR_NONE, return grn_sim_contact(fx->sim, 5, NULL, NULL, NULL);) \
    X(M, is_junction_null, "grn_sim_is_junction: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_is_junction(NULL, 0, &fx->out.i);) \
    X(M, is_junction_range, "grn_sim_is_junction: g = 6", GRN_ERANGE, ERR_NONE, return grn_sim_is_junction(fx->sim, CHAIN_N, &fx->out.i);) \
    X(M, is_junction_big, "grn_sim_is_junction: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_sim_is_junction(fx->sim, BIG_INDEX, &fx->out.i);) \
    X(M, is_junction_out_null, "grn_sim_is_junction: is_junction NULL", GRN_EINVAL, ERR_NONE, return grn_sim_is_junction(fx->sim, 0, NULL);) \
    X(M, reset_null, "grn_sim_reset: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_reset(NULL);) \
    X(M, set_velocity_null, "grn_sim_set_velocity: sim NULL", GRN_EINVAL, ERR_NONE, \
      const double v[2] = {0.0, 0.0}; return grn_sim_set_velocity(NULL, 0, v);) \
    X(M, set_velocity_v_null, "grn_sim_set_velocity: v NULL", GRN_EINVAL, ERR_SIM, return grn_sim_set_velocity(fx->sim, 0, NULL);) \
    X(M, set_velocity_range, "grn_sim_set_velocity: g = 6", GRN_ERANGE, ERR_SIM, return set_velocity(fx, CHAIN_N, 0.0, 0.0);) \
    X(M, set_velocity_big, "grn_sim_set_velocity: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_SIM, return set_velocity(fx, BIG_INDEX, 0.0, 0.0);) \
    X(M, set_velocity_nan, "grn_sim_set_velocity: v x NaN", GRN_EINVAL, ERR_SIM, return set_velocity(fx, 2, NAN, 0.0);) \
    X(M, set_velocity_inf, "grn_sim_set_velocity: v x +inf", GRN_EINVAL, ERR_SIM, return set_velocity(fx, 2, INFINITY, 0.0);) \
    X(M, set_velocity_minf, "grn_sim_set_velocity: v y -inf", GRN_EINVAL, ERR_SIM, return set_velocity(fx, 2, 0.0, -INFINITY);) \
    X(M, set_velocity_off_axis, "grn_sim_set_velocity: (0, 1) across the chain's axis", GRN_EINVAL, ERR_SIM, \
      return set_velocity(fx, 2, 0.0, 1.0);) \
    X(M, set_velocity_unstable, "grn_sim_set_velocity: unstable simulation", GRN_ESTATE, ERR_NONE, \
      return on_unstable_sim(unstable_set_velocity);) \
    X(M, set_disp_null, "grn_sim_set_displacement: sim NULL", GRN_EINVAL, ERR_NONE, \
      const double u[2] = {0.0, 0.0}; return grn_sim_set_displacement(NULL, 0, u);) \
    X(M, set_disp_u_null, "grn_sim_set_displacement: u NULL", GRN_EINVAL, ERR_SIM, return grn_sim_set_displacement(fx->sim, 0, NULL);) \
    X(M, set_disp_range, "grn_sim_set_displacement: g = 6", GRN_ERANGE, ERR_SIM, return set_displacement(fx, CHAIN_N, 0.0, 0.0);) \
    X(M, set_disp_big, "grn_sim_set_displacement: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_SIM, \
      return set_displacement(fx, BIG_INDEX, 0.0, 0.0);) \
    X(M, set_disp_nan, "grn_sim_set_displacement: u x NaN", GRN_EINVAL, ERR_SIM, return set_displacement(fx, 2, NAN, 0.0);) \
    X(M, set_disp_inf, "grn_sim_set_displacement: u x +inf", GRN_EINVAL, ERR_SIM, return set_displacement(fx, 2, INFINITY, 0.0);) \
    X(M, set_disp_minf, "grn_sim_set_displacement: u y -inf", GRN_EINVAL, ERR_SIM, return set_displacement(fx, 2, 0.0, -INFINITY);) \
    X(M, set_disp_off_axis, "grn_sim_set_displacement: (0, 1e-6) across the chain's axis", GRN_EINVAL, ERR_SIM, \
      return set_displacement(fx, 2, 0.0, 1e-6);) \
    X(M, set_disp_unstable, "grn_sim_set_displacement: unstable simulation", GRN_ESTATE, ERR_NONE, \
      return on_unstable_sim(unstable_set_displacement);) \
    X(M, velocity_null, "grn_sim_velocity: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_velocity(NULL, 0, &fx->out.d[0]);) \
    X(M, velocity_out_null, "grn_sim_velocity: v NULL", GRN_EINVAL, ERR_NONE, return grn_sim_velocity(fx->sim, 0, NULL);) \
    X(M, velocity_range, "grn_sim_velocity: g = 6", GRN_ERANGE, ERR_NONE, return grn_sim_velocity(fx->sim, CHAIN_N, &fx->out.d[0]);) \
    X(M, velocity_big, "grn_sim_velocity: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_sim_velocity(fx->sim, BIG_INDEX, &fx->out.d[0]);) \
    X(M, velocity_unstable, "grn_sim_velocity: unstable simulation", GRN_EUNSTABLE, ERR_NONE, return on_unstable_sim(unstable_velocity);) \
    X(M, disp_null, "grn_sim_displacement: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_displacement(NULL, 0, &fx->out.d[0]);) \
    X(M, disp_out_null, "grn_sim_displacement: u NULL", GRN_EINVAL, ERR_NONE, return grn_sim_displacement(fx->sim, 0, NULL);) \
    X(M, disp_range, "grn_sim_displacement: g = 6", GRN_ERANGE, ERR_NONE, return grn_sim_displacement(fx->sim, CHAIN_N, &fx->out.d[0]);) \
    X(M, disp_big, "grn_sim_displacement: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_sim_displacement(fx->sim, BIG_INDEX, &fx->out.d[0]);) \
    X(M, strike_null, "grn_sim_strike_chain: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_strike_chain(NULL, 0, 1.0);) \
    X(M, strike_range, "grn_sim_strike_chain: chain 1", GRN_ERANGE, ERR_SIM, return grn_sim_strike_chain(fx->sim, 1, 1.0);) \
    X(M, strike_big, "grn_sim_strike_chain: chain 2 (a chain of the Y)", GRN_ERANGE, ERR_SIM, return grn_sim_strike_chain(fx->sim, 2, 1.0);) \
    X(M, strike_nan, "grn_sim_strike_chain: vimp NaN", GRN_EINVAL, ERR_SIM, return grn_sim_strike_chain(fx->sim, 0, NAN);) \
    X(M, strike_inf, "grn_sim_strike_chain: vimp +inf", GRN_EINVAL, ERR_SIM, return grn_sim_strike_chain(fx->sim, 0, INFINITY);) \
    X(M, strike_zero, "grn_sim_strike_chain: vimp 0", GRN_EINVAL, ERR_SIM, return grn_sim_strike_chain(fx->sim, 0, 0.0);) \
    X(M, strike_neg, "grn_sim_strike_chain: vimp -1", GRN_EINVAL, ERR_SIM, return grn_sim_strike_chain(fx->sim, 0, -1.0);) \
    X(M, strike_unstable, "grn_sim_strike_chain: unstable simulation", GRN_ESTATE, ERR_NONE, return on_unstable_sim(unstable_strike);) \
    X(M, step_null, "grn_sim_step: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_step(NULL, 10);) \
    X(M, advance_null, "grn_sim_advance_to: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_advance_to(NULL, 1e-6);) \
    X(M, advance_nan, "grn_sim_advance_to: t_end NaN", GRN_EINVAL, ERR_SIM, return grn_sim_advance_to(fx->sim, NAN);) \
    X(M, advance_inf, "grn_sim_advance_to: t_end +inf", GRN_EINVAL, ERR_SIM, return grn_sim_advance_to(fx->sim, INFINITY);) \
    X(M, advance_past, "grn_sim_advance_to: t_end before the current time", GRN_EINVAL, ERR_SIM, return grn_sim_advance_to(fx->sim, 1e-10);) \
    X(M, advance_neg, "grn_sim_advance_to: t_end -1", GRN_EINVAL, ERR_SIM, return grn_sim_advance_to(fx->sim, -1.0);) \
    X(M, event_null, "grn_sim_advance_to_event: sim NULL", GRN_EINVAL, ERR_NONE, \
      const grn_event ev = GRN_EVENT_INIT; grn_event_hit hit; return grn_sim_advance_to_event(NULL, 1, &ev, 1.0, &hit);) \
    X(M, event_none, "grn_sim_advance_to_event: no events", GRN_EINVAL, ERR_SIM, \
      grn_event_hit hit; return grn_sim_advance_to_event(fx->sim, 0, NULL, 1.0, &hit);) \
    X(M, event_hit_null, "grn_sim_advance_to_event: hit NULL", GRN_EINVAL, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_SPEED_MAX; return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, NULL);) \
    X(M, event_size, "grn_sim_advance_to_event: struct_size of a newer library", GRN_EVERSION, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.struct_size += 8; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_kind, "grn_sim_advance_to_event: kind 99", GRN_EINVAL, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = (grn_event_kind)99; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_user_no_fn, "grn_sim_advance_to_event: user event without its function", GRN_EINVAL, ERR_SIM, \
      const grn_event ev = GRN_EVENT_INIT; grn_event_hit hit; return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_grain_range, "grn_sim_advance_to_event: speed maximum of grain 6", GRN_ERANGE, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_SPEED_MAX; ev.index = CHAIN_N; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_contact_range, "grn_sim_advance_to_event: contact 5 of 5 closing", GRN_ERANGE, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_CONTACT_CLOSES; ev.index = CHAIN_N - 1; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_region_range, "grn_sim_advance_to_event: region 1 of 1", GRN_ERANGE, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_REGION_ENERGY; ev.index = 1; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_level_nan, "grn_sim_advance_to_event: level NaN", GRN_EINVAL, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_REGION_ENERGY; ev.level = NAN; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_direction, "grn_sim_advance_to_event: direction 2", GRN_EINVAL, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_REGION_ENERGY; ev.direction = 2; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1.0, &hit);) \
    X(M, event_past, "grn_sim_advance_to_event: t_limit before the current time", GRN_EINVAL, ERR_SIM, \
      grn_event ev = GRN_EVENT_INIT; ev.kind = GRN_EVENT_SPEED_MAX; grn_event_hit hit; \
      return grn_sim_advance_to_event(fx->sim, 1, &ev, 1e-10, &hit);) \
    X(M, peak_null, "grn_sim_advance_to_peak: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_sim_advance_to_peak(NULL, 0, 1e-3, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, peak_range, "grn_sim_advance_to_peak: g = 6", GRN_ERANGE, ERR_SIM, \
      return grn_sim_advance_to_peak(fx->sim, CHAIN_N, 1e-3, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, peak_big, "grn_sim_advance_to_peak: g = 100 (a grain of the Y)", GRN_ERANGE, ERR_SIM, \
      return grn_sim_advance_to_peak(fx->sim, BIG_INDEX, 1e-3, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, peak_nan, "grn_sim_advance_to_peak: t_limit NaN", GRN_EINVAL, ERR_SIM, \
      return grn_sim_advance_to_peak(fx->sim, 0, NAN, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, peak_past, "grn_sim_advance_to_peak: t_limit before the current time", GRN_EINVAL, ERR_SIM, \
      return grn_sim_advance_to_peak(fx->sim, 0, 1e-10, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, peak_minf, "grn_sim_advance_to_peak: t_limit -inf", GRN_EINVAL, ERR_SIM, \
      return grn_sim_advance_to_peak(fx->sim, 0, -INFINITY, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, awake_null, "grn_sim_awake_count: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_awake_count(NULL, &fx->out.z[0]);) \
    X(M, awake_out_null, "grn_sim_awake_count: awake_dofs NULL", GRN_EINVAL, ERR_NONE, return grn_sim_awake_count(fx->sim, NULL);) \
    X(M, jdisp_null, "grn_sim_junction_displacement: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_sim_junction_displacement(NULL, &fx->out.d[0]);) \
    X(M, jdisp_out_null, "grn_sim_junction_displacement: max_over_d NULL", GRN_EINVAL, ERR_NONE, \
      return grn_sim_junction_displacement(fx->sim, NULL);) \
    X(M, ledger_null, "grn_sim_ledger: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_ledger(NULL, &fx->out.ledger);) \
    X(M, ledger_out_null, "grn_sim_ledger: out NULL", GRN_EINVAL, ERR_SIM, return grn_sim_ledger(fx->sim, NULL);) \
    X(M, body_force_null, "grn_sim_body_force: sim NULL", GRN_EINVAL, ERR_NONE, return grn_sim_body_force(NULL, 0, &fx->out.d[0]);) \
    X(M, body_force_out_null, "grn_sim_body_force: force NULL", GRN_EINVAL, ERR_SIM, return grn_sim_body_force(fx->sim, 0, NULL);) \
    X(M, body_force_range, "grn_sim_body_force: g = 6", GRN_ERANGE, ERR_SIM, return grn_sim_body_force(fx->sim, CHAIN_N, &fx->out.d[0]);) \
    X(M, set_force_null, "grn_sim_set_force: sim NULL", GRN_EINVAL, ERR_NONE, \
      const double F[2] = {1.0, 0.0}; return grn_sim_set_force(NULL, 0, F);) \
    X(M, set_force_f_null, "grn_sim_set_force: force NULL", GRN_EINVAL, ERR_SIM, return grn_sim_set_force(fx->sim, 0, NULL);) \
    X(M, set_force_nan, "grn_sim_set_force: force x NaN", GRN_EINVAL, ERR_SIM, \
      const double F[2] = {NAN, 0.0}; return grn_sim_set_force(fx->sim, 0, F);) \
    X(M, set_force_inf, "grn_sim_set_force: force y +inf", GRN_EINVAL, ERR_SIM, \
      const double F[2] = {0.0, INFINITY}; return grn_sim_set_force(fx->sim, 0, F);) \
    X(M, set_force_range, "grn_sim_set_force: g = 6", GRN_ERANGE, ERR_SIM, \
      const double F[2] = {1.0, 0.0}; return grn_sim_set_force(fx->sim, CHAIN_N, F);) \
    X(M, body_accel_null, "grn_sim_set_body_force: sim NULL", GRN_EINVAL, ERR_NONE, \
      const double g[2] = {0.0, -9.81}; return grn_sim_set_body_force(NULL, g);) \
    X(M, body_accel_a_null, "grn_sim_set_body_force: accel NULL", GRN_EINVAL, ERR_SIM, return grn_sim_set_body_force(fx->sim, NULL);) \
    X(M, body_accel_nan, "grn_sim_set_body_force: accel y NaN", GRN_EINVAL, ERR_SIM, \
      const double g[2] = {0.0, NAN}; return grn_sim_set_body_force(fx->sim, g);) \
    X(M, drive_null, "grn_sim_drive: sim NULL", GRN_EINVAL, ERR_NONE, \
      const grn_drive d = GRN_DRIVE_INIT; return grn_sim_drive(NULL, 0, &d);) \
    X(M, drive_range, "grn_sim_drive: body = 6", GRN_ERANGE, ERR_SIM, \
      const grn_drive d = GRN_DRIVE_INIT; return grn_sim_drive(fx->sim, CHAIN_N, &d);) \
    X(M, drive_free_grain, "grn_sim_drive: a free grain", GRN_EINVAL, ERR_SIM, \
      const grn_drive d = GRN_DRIVE_INIT; return grn_sim_drive(fx->sim, 0, &d);) \
    X(M, drive_size, "grn_sim_drive: struct_size 0", GRN_EVERSION, ERR_NONE, DRIVE_WITH(d.struct_size = 0)) \
    X(M, drive_kind, "grn_sim_drive: kind 7", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.kind = (grn_drive_kind)7)) \
    X(M, drive_amp_nan, "grn_sim_drive: harmonic amplitude NaN", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.amplitude = NAN)) \
    X(M, drive_omega_neg, "grn_sim_drive: harmonic omega -1", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.omega = -1.0)) \
    X(M, drive_ramp_neg, "grn_sim_drive: harmonic ramp -1 s", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.ramp = -1.0)) \
    X(M, drive_ramp_nan, "grn_sim_drive: harmonic ramp NaN", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.ramp = NAN)) \
    X(M, drive_size_between, "grn_sim_drive: struct_size between the two versions", GRN_EVERSION, ERR_NONE, \
      DRIVE_WITH(d.struct_size = offsetof(grn_drive, ramp) + 1)) \
    X(M, drive_phase_inf, "grn_sim_drive: harmonic phase +inf", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.phase = INFINITY)) \
    X(M, drive_duration_zero, "grn_sim_drive: half-sine duration 0", GRN_EINVAL, ERR_NONE, \
      DRIVE_WITH(d.kind = GRN_DRIVE_HALF_SINE; d.duration = 0.0)) \
    X(M, drive_start_nan, "grn_sim_drive: half-sine start NaN", GRN_EINVAL, ERR_NONE, \
      DRIVE_WITH(d.kind = GRN_DRIVE_HALF_SINE; d.start = NAN)) \
    X(M, drive_motion_null, "grn_sim_drive: callback without a motion function", GRN_EINVAL, ERR_NONE, \
      DRIVE_WITH(d.kind = GRN_DRIVE_CALLBACK)) \
    X(M, drive_dir_nan, "grn_sim_drive: direction x NaN", GRN_EINVAL, ERR_NONE, DRIVE_WITH(d.direction[0] = NAN)) \
    X(M, drive_dir_off_axis, "grn_sim_drive: direction (0, 1) across the wall's axis (axial model)", GRN_EINVAL, ERR_NONE, \
      DRIVE_WITH(d.direction[1] = 1.0))

MODULE_TEST(SIM, valid_sim)

/* ------------------------------------------------------------------------ */
/* probe.h                                                                  */

static int trace_create(fixture *fx, size_t n, const size_t *grains, size_t stride)
{
    grn_probe *p = NULL;
    const int rc = grn_probe_trace_create(&p, fx->sim, n, grains, stride);
    grn_probe_destroy(p);
    return rc;
}

static int gaps_create(fixture *fx, size_t n, const size_t *contacts)
{
    grn_probe *p = NULL;
    const int rc = grn_probe_gaps_create(&p, fx->sim, n, contacts);
    grn_probe_destroy(p);
    return rc;
}

static int valid_probe(fixture *fx)
{
    size_t n = 0;
    double e[CHAIN_N + 1];
    int rc = grn_probe_grain_energies(fx->sim, e);
    if (rc == GRN_OK)
        rc = grn_sim_step(fx->sim, 1);
    if (rc == GRN_OK)
        rc = grn_probe_trace_size(fx->probe, &n, NULL);
    return rc == GRN_OK ? expect(n >= 1) : rc;
}

#define PROBE_CASES(X, M)                                                         \
    X(M, energy_null, "grn_probe_energy: sim NULL", GRN_EINVAL, ERR_NONE, return grn_probe_energy(NULL, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, energy_unstable, "grn_probe_energy: unstable simulation", GRN_EUNSTABLE, ERR_NONE, return on_unstable_sim(unstable_energy);) \
    X(M, grain_energies_null, "grn_probe_grain_energies: sim NULL", GRN_EINVAL, ERR_NONE, return grn_probe_grain_energies(NULL, fx->out.d);) \
    X(M, grain_energies_out_null, "grn_probe_grain_energies: energies NULL", GRN_EINVAL, ERR_NONE, return grn_probe_grain_energies(fx->sim, NULL);) \
    X(M, region_ledger_null, "grn_probe_region_ledger: sim NULL", GRN_EINVAL, ERR_NONE, return grn_probe_region_ledger(NULL, 0, &fx->out.ledger);) \
    X(M, region_ledger_out_null, "grn_probe_region_ledger: out NULL", GRN_EINVAL, ERR_NONE, return grn_probe_region_ledger(fx->sim, 0, NULL);) \
    X(M, region_ledger_range, "grn_probe_region_ledger: region 1", GRN_ERANGE, ERR_NONE, return grn_probe_region_ledger(fx->sim, 1, &fx->out.ledger);) \
    X(M, region_energy_null, "grn_probe_region_energy: sim NULL", GRN_EINVAL, ERR_NONE, return grn_probe_region_energy(NULL, 0, &fx->out.d[0]);) \
    X(M, region_energy_range, "grn_probe_region_energy: region 1", GRN_ERANGE, ERR_NONE, return grn_probe_region_energy(fx->sim, 1, &fx->out.d[0]);) \
    X(M, region_energy_big, "grn_probe_region_energy: region 3 (a region of the Y)", GRN_ERANGE, ERR_NONE, \
      return grn_probe_region_energy(fx->sim, 3, &fx->out.d[0]);) \
    X(M, region_energy_out_null, "grn_probe_region_energy: energy NULL", GRN_EINVAL, ERR_NONE, return grn_probe_region_energy(fx->sim, 0, NULL);) \
    X(M, grains_energy_null, "grn_probe_grains_energy: sim NULL", GRN_EINVAL, ERR_NONE, \
      const size_t g[1] = {0}; return grn_probe_grains_energy(NULL, 1, g, &fx->out.d[0]);) \
    X(M, grains_energy_grains_null, "grn_probe_grains_energy: grains NULL, n 2", GRN_EINVAL, ERR_NONE, \
      return grn_probe_grains_energy(fx->sim, 2, NULL, &fx->out.d[0]);) \
    X(M, grains_energy_twice, "grn_probe_grains_energy: grain 3 listed twice", GRN_EINVAL, ERR_NONE, \
      const size_t g[3] = {3, 1, 3}; return grn_probe_grains_energy(fx->sim, 3, g, &fx->out.d[0]);) \
    X(M, grains_energy_range, "grn_probe_grains_energy: grain 6", GRN_ERANGE, ERR_NONE, \
      const size_t g[2] = {0, CHAIN_N}; return grn_probe_grains_energy(fx->sim, 2, g, &fx->out.d[0]);) \
    X(M, grains_energy_big, "grn_probe_grains_energy: grain 100 (a grain of the Y)", GRN_ERANGE, ERR_NONE, \
      const size_t g[1] = {BIG_INDEX}; return grn_probe_grains_energy(fx->sim, 1, g, &fx->out.d[0]);) \
    X(M, grains_energy_out_null, "grn_probe_grains_energy: energy NULL", GRN_EINVAL, ERR_NONE, \
      const size_t g[1] = {0}; return grn_probe_grains_energy(fx->sim, 1, g, NULL);) \
    X(M, energy_error_null, "grn_probe_energy_error: sim NULL", GRN_EINVAL, ERR_NONE, return grn_probe_energy_error(NULL, &fx->out.d[0]);) \
    X(M, energy_error_out_null, "grn_probe_energy_error: error NULL", GRN_EINVAL, ERR_NONE, return grn_probe_energy_error(fx->sim, NULL);) \
    /* trace_create cases with ERR_SIM: grn_probe_trace_create() leaves a message */ \
    /* in grn_sim_last_error() for an invalid argument */ \
    X(M, trace_out_null, "grn_probe_trace_create: out NULL", GRN_EINVAL, ERR_SIM, \
      const size_t g[1] = {0}; return grn_probe_trace_create(NULL, fx->sim, 1, g, 1);) \
    X(M, trace_sim_null, "grn_probe_trace_create: sim NULL", GRN_EINVAL, ERR_NONE, \
      grn_probe *p = NULL; const size_t g[1] = {0}; const int rc = grn_probe_trace_create(&p, NULL, 1, g, 1); \
      grn_probe_destroy(p); return rc;) \
    X(M, trace_grains_null, "grn_probe_trace_create: grains NULL, n 1", GRN_EINVAL, ERR_SIM, return trace_create(fx, 1, NULL, 1);) \
    X(M, trace_n_zero, "grn_probe_trace_create: n 0", GRN_EINVAL, ERR_SIM, const size_t g[1] = {0}; return trace_create(fx, 0, g, 1);) \
    X(M, trace_range, "grn_probe_trace_create: grain 6", GRN_ERANGE, ERR_SIM, \
      const size_t g[2] = {0, CHAIN_N}; return trace_create(fx, 2, g, 1);) \
    X(M, trace_big, "grn_probe_trace_create: grain 100 (a grain of the Y)", GRN_ERANGE, ERR_SIM, \
      const size_t g[1] = {BIG_INDEX}; return trace_create(fx, 1, g, 1);) \
    X(M, trace_stride_zero, "grn_probe_trace_create: stride 0", GRN_EINVAL, ERR_SIM, \
      const size_t g[1] = {0}; return trace_create(fx, 1, g, 0);) \
    X(M, destroy_null, "grn_probe_destroy: NULL is a no-op", GRN_OK, ERR_NONE, grn_probe_destroy(NULL); double dt = 0.0; return grn_sim_dt(fx->sim, &dt);) \
    X(M, trace_size_null, "grn_probe_trace_size: probe NULL", GRN_EINVAL, ERR_NONE, \
      return grn_probe_trace_size(NULL, &fx->out.z[0], &fx->out.z[1]);) \
    X(M, trace_data_null, "grn_probe_trace_data: probe NULL", GRN_EINVAL, ERR_NONE, \
      return grn_probe_trace_data(NULL, &fx->out.dp[0], &fx->out.dp[1], &fx->out.dp[2]);) \
    /* gaps_create cases with ERR_SIM: grn_probe_gaps_create() leaves a message */ \
    /* in grn_sim_last_error() for an invalid argument */ \
    X(M, gaps_out_null, "grn_probe_gaps_create: out NULL", GRN_EINVAL, ERR_SIM, \
      const size_t c[1] = {0}; return grn_probe_gaps_create(NULL, fx->sim, 1, c);) \
    X(M, gaps_sim_null, "grn_probe_gaps_create: sim NULL", GRN_EINVAL, ERR_NONE, \
      grn_probe *p = NULL; const size_t c[1] = {0}; const int rc = grn_probe_gaps_create(&p, NULL, 1, c); \
      grn_probe_destroy(p); return rc;) \
    X(M, gaps_contacts_null, "grn_probe_gaps_create: contacts NULL, n 1", GRN_EINVAL, ERR_SIM, return gaps_create(fx, 1, NULL);) \
    X(M, gaps_n_zero, "grn_probe_gaps_create: n 0", GRN_EINVAL, ERR_SIM, const size_t c[1] = {0}; return gaps_create(fx, 0, c);) \
    X(M, gaps_twice, "grn_probe_gaps_create: contact 1 listed twice", GRN_EINVAL, ERR_SIM, \
      const size_t c[3] = {1, 2, 1}; return gaps_create(fx, 3, c);) \
    X(M, gaps_range, "grn_probe_gaps_create: contact 5 (contact count)", GRN_ERANGE, ERR_SIM, \
      const size_t c[2] = {0, CHAIN_N - 1}; return gaps_create(fx, 2, c);) \
    X(M, gaps_big, "grn_probe_gaps_create: contact 100 (a contact of the Y)", GRN_ERANGE, ERR_SIM, \
      const size_t c[1] = {BIG_INDEX}; return gaps_create(fx, 1, c);) \
    X(M, gap_events_null, "grn_probe_gap_events: probe NULL", GRN_EINVAL, ERR_NONE, \
      return grn_probe_gap_events(NULL, &fx->out.z[0], &fx->out.dp[0], &fx->out.zp, NULL);) \
    X(M, gap_events_trace, "grn_probe_gap_events: a trace probe", GRN_EINVAL, ERR_NONE, \
      return grn_probe_gap_events(fx->probe, &fx->out.z[0], &fx->out.dp[0], &fx->out.zp, NULL);) \
    X(M, trace_clear_null, "grn_probe_trace_clear: probe NULL", GRN_EINVAL, ERR_NONE, return grn_probe_trace_clear(NULL);)

MODULE_TEST(PROBE, valid_probe)

/* ------------------------------------------------------------------------ */
/* quasiparticle.h                                                          */

static int evaluate_with(fixture *fx, double alpha, grn_quasiparticle_params p)
{
    return grn_quasiparticle_evaluate(alpha, &p, &fx->out.qres);
}

static grn_quasiparticle_params qp_params(void)
{
    const grn_quasiparticle_params p = GRN_QUASIPARTICLE_PARAMS_INIT;
    return p;
}

static int valid_quasiparticle(fixture *fx)
{
    grn_quasiparticle_result r;
    double a = 0.0;
    (void)fx;
    int rc = grn_quasiparticle_deg_to_rad(60.0, &a);
    if (rc == GRN_OK)
        rc = grn_quasiparticle_evaluate(a, NULL, &r);
    return rc == GRN_OK ? expect(fabs(r.beta_plus - 0.5) <= 4.0 * DBL_EPSILON) : rc;
}

static int star_with(fixture *fx, grn_quasiparticle_star s, grn_quasiparticle_launch launch,
                     unsigned branch)
{
    return grn_quasiparticle_star_partition(&s, launch, branch, &fx->out.qpart);
}

#define QP_STAR_WITH(stmt) grn_quasiparticle_star s = GRN_QUASIPARTICLE_STAR_INIT; s.angle_deg[1] = -70.0; stmt;
#define QP_PARAMS_WITH(stmt) grn_quasiparticle_params p = qp_params(); stmt;
#define QP_CASES(X, M)                                                         \
    X(M, deg_nan, "grn_quasiparticle_deg_to_rad: degrees NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_deg_to_rad(NAN, &fx->out.d[0]);) \
    X(M, deg_inf, "grn_quasiparticle_deg_to_rad: degrees +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_deg_to_rad(INFINITY, &fx->out.d[0]);) \
    X(M, deg_minf, "grn_quasiparticle_deg_to_rad: degrees -inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_deg_to_rad(-INFINITY, &fx->out.d[0]);) \
    X(M, deg_out_null, "grn_quasiparticle_deg_to_rad: radians NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_deg_to_rad(30.0, NULL);) \
    X(M, mf_alpha_nan, "grn_quasiparticle_mass_factor: alpha NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(NAN, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_alpha_inf, "grn_quasiparticle_mass_factor: alpha +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(INFINITY, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_alpha_minf, "grn_quasiparticle_mass_factor: alpha -inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(-INFINITY, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_alpha_neg, "grn_quasiparticle_mass_factor: alpha -0.1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_mass_factor(-0.1, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_alpha_half_pi, "grn_quasiparticle_mass_factor: alpha = double nearest pi/2", GRN_EDOMAIN, ERR_NONE, \
      return grn_quasiparticle_mass_factor(HALF_PI, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_alpha_two, "grn_quasiparticle_mass_factor: alpha 2", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_mass_factor(2.0, 2, 1.0, &fx->out.d[0]);) \
    X(M, mf_n_zero, "grn_quasiparticle_mass_factor: n_branches 0", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 0, 1.0, &fx->out.d[0]);) \
    X(M, mf_mu_nan, "grn_quasiparticle_mass_factor: mass_ratio NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 2, NAN, &fx->out.d[0]);) \
    X(M, mf_mu_inf, "grn_quasiparticle_mass_factor: mass_ratio +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 2, INFINITY, &fx->out.d[0]);) \
    X(M, mf_mu_zero, "grn_quasiparticle_mass_factor: mass_ratio 0", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 2, 0.0, &fx->out.d[0]);) \
    X(M, mf_mu_neg, "grn_quasiparticle_mass_factor: mass_ratio -1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 2, -1.0, &fx->out.d[0]);) \
    X(M, mf_tiny, "grn_quasiparticle_mass_factor: beta+ below DBL_MIN (mass_ratio 1e-306, alpha 1.5)", GRN_EDOMAIN, ERR_NONE, \
      return grn_quasiparticle_mass_factor(1.5, 1, 1e-306, &fx->out.d[0]);) \
    X(M, mf_huge, "grn_quasiparticle_mass_factor: beta+ above 1/DBL_MIN (mass_ratio 1e308, n 4)", GRN_EDOMAIN, ERR_NONE, \
      return grn_quasiparticle_mass_factor(0.0, 4, 1e308, &fx->out.d[0]);) \
    X(M, mf_out_null, "grn_quasiparticle_mass_factor: beta_plus NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_mass_factor(0.5, 2, 1.0, NULL);) \
    X(M, ct_nan, "grn_quasiparticle_collision_transfer: beta NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_collision_transfer(NAN, &fx->out.d[0]);) \
    X(M, ct_inf, "grn_quasiparticle_collision_transfer: beta +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_collision_transfer(INFINITY, &fx->out.d[0]);) \
    X(M, ct_minf, "grn_quasiparticle_collision_transfer: beta -inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_collision_transfer(-INFINITY, &fx->out.d[0]);) \
    X(M, ct_zero, "grn_quasiparticle_collision_transfer: beta 0", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_collision_transfer(0.0, &fx->out.d[0]);) \
    X(M, ct_neg, "grn_quasiparticle_collision_transfer: beta -1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_collision_transfer(-1.0, &fx->out.d[0]);) \
    X(M, ct_out_null, "grn_quasiparticle_collision_transfer: fraction NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_collision_transfer(0.5, NULL);) \
    X(M, gt_nan, "grn_quasiparticle_gamma_t: beta NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_t(NAN, &fx->out.d[0]);) \
    X(M, gt_inf, "grn_quasiparticle_gamma_t: beta +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_t(INFINITY, &fx->out.d[0]);) \
    X(M, gt_minf, "grn_quasiparticle_gamma_t: beta -inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_t(-INFINITY, &fx->out.d[0]);) \
    X(M, gt_zero, "grn_quasiparticle_gamma_t: beta 0", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_gamma_t(0.0, &fx->out.d[0]);) \
    X(M, gt_neg, "grn_quasiparticle_gamma_t: beta -1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_gamma_t(-1.0, &fx->out.d[0]);) \
    X(M, gt_out_null, "grn_quasiparticle_gamma_t: gamma_t NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_t(0.5, NULL);) \
    X(M, gr_nan, "grn_quasiparticle_gamma_r: beta NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_r(NAN, &fx->out.d[0]);) \
    X(M, gr_inf, "grn_quasiparticle_gamma_r: beta +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_r(INFINITY, &fx->out.d[0]);) \
    X(M, gr_minf, "grn_quasiparticle_gamma_r: beta -inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_r(-INFINITY, &fx->out.d[0]);) \
    X(M, gr_zero, "grn_quasiparticle_gamma_r: beta 0", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_gamma_r(0.0, &fx->out.d[0]);) \
    X(M, gr_neg, "grn_quasiparticle_gamma_r: beta -1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_gamma_r(-1.0, &fx->out.d[0]);) \
    X(M, gr_out_null, "grn_quasiparticle_gamma_r: gamma_r NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_gamma_r(0.5, NULL);) \
    X(M, ev_alpha_nan, "grn_quasiparticle_evaluate: alpha NaN", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_evaluate(NAN, NULL, &fx->out.qres);) \
    X(M, ev_alpha_inf, "grn_quasiparticle_evaluate: alpha +inf", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_evaluate(INFINITY, NULL, &fx->out.qres);) \
    X(M, ev_alpha_neg, "grn_quasiparticle_evaluate: alpha -1", GRN_EDOMAIN, ERR_NONE, return grn_quasiparticle_evaluate(-1.0, NULL, &fx->out.qres);) \
    X(M, ev_alpha_half_pi, "grn_quasiparticle_evaluate: alpha = double nearest pi/2", GRN_EDOMAIN, ERR_NONE, \
      return grn_quasiparticle_evaluate(HALF_PI, NULL, &fx->out.qres);) \
    X(M, ev_size_zero, "grn_quasiparticle_evaluate: params struct_size 0", GRN_EVERSION, ERR_NONE, \
      QP_PARAMS_WITH(p.struct_size = 0) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_size_big, "grn_quasiparticle_evaluate: params struct_size + 8", GRN_EVERSION, ERR_NONE, \
      QP_PARAMS_WITH(p.struct_size += 8) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_n_zero, "grn_quasiparticle_evaluate: n_branches 0", GRN_EDOMAIN, ERR_NONE, \
      QP_PARAMS_WITH(p.n_branches = 0) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_mu_nan, "grn_quasiparticle_evaluate: mass_ratio NaN", GRN_EINVAL, ERR_NONE, \
      QP_PARAMS_WITH(p.mass_ratio = NAN) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_mu_inf, "grn_quasiparticle_evaluate: mass_ratio +inf", GRN_EINVAL, ERR_NONE, \
      QP_PARAMS_WITH(p.mass_ratio = INFINITY) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_mu_neg, "grn_quasiparticle_evaluate: mass_ratio -1", GRN_EDOMAIN, ERR_NONE, \
      QP_PARAMS_WITH(p.mass_ratio = -1.0) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_mu_zero, "grn_quasiparticle_evaluate: mass_ratio 0", GRN_EDOMAIN, ERR_NONE, \
      QP_PARAMS_WITH(p.mass_ratio = 0.0) return evaluate_with(fx, 0.5, p);) \
    X(M, ev_out_null, "grn_quasiparticle_evaluate: out NULL", GRN_EINVAL, ERR_NONE, return grn_quasiparticle_evaluate(0.5, NULL, NULL);) \
    X(M, star_null, "grn_quasiparticle_star_partition: star NULL", GRN_EINVAL, ERR_NONE, \
      return grn_quasiparticle_star_partition(NULL, GRN_QUASIPARTICLE_PLUS, 0, &fx->out.qpart);) \
    X(M, star_out_null, "grn_quasiparticle_star_partition: out NULL", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH((void)0) return grn_quasiparticle_star_partition(&s, GRN_QUASIPARTICLE_PLUS, 0, NULL);) \
    X(M, star_size, "grn_quasiparticle_star_partition: star struct_size 0", GRN_EVERSION, ERR_NONE, \
      QP_STAR_WITH(s.struct_size = 0) return star_with(fx, s, GRN_QUASIPARTICLE_PLUS, 0);) \
    X(M, star_out_size, "grn_quasiparticle_star_partition: out struct_size 0", GRN_EVERSION, ERR_NONE, \
      QP_STAR_WITH(fx->out.qpart.struct_size = 0) const int rc = star_with(fx, s, GRN_QUASIPARTICLE_PLUS, 0); \
      fx->out.qpart.struct_size = sizeof fx->out.qpart; return rc;) \
    X(M, star_n_zero, "grn_quasiparticle_star_partition: n_branches 0", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH(s.n_branches = 0) return star_with(fx, s, GRN_QUASIPARTICLE_PLUS, 0);) \
    X(M, star_n_nine, "grn_quasiparticle_star_partition: n_branches 9", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH(s.n_branches = GRN_QUASIPARTICLE_MAX_BRANCHES + 1) return star_with(fx, s, GRN_QUASIPARTICLE_PLUS, 0);) \
    X(M, star_angle_nan, "grn_quasiparticle_star_partition: angle NaN", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH(s.angle_deg[1] = NAN) return star_with(fx, s, GRN_QUASIPARTICLE_MINUS, 0);) \
    X(M, star_angle_180, "grn_quasiparticle_star_partition: angle 180", GRN_EDOMAIN, ERR_NONE, \
      QP_STAR_WITH(s.angle_deg[0] = 180.0) return star_with(fx, s, GRN_QUASIPARTICLE_MINUS, 0);) \
    X(M, star_mass_zero, "grn_quasiparticle_star_partition: MC mass 0", GRN_EDOMAIN, ERR_NONE, \
      QP_STAR_WITH(s.mass[0] = 0.0) return star_with(fx, s, GRN_QUASIPARTICLE_MINUS, 0);) \
    X(M, star_mass_inf, "grn_quasiparticle_star_partition: branch mass +inf", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH(s.mass[2] = INFINITY) return star_with(fx, s, GRN_QUASIPARTICLE_MINUS, 0);) \
    X(M, star_launch, "grn_quasiparticle_star_partition: launch 3", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH((void)0) return star_with(fx, s, (grn_quasiparticle_launch)3, 0);) \
    X(M, star_branch_zero, "grn_quasiparticle_star_partition: branch launch of branch 0", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH((void)0) return star_with(fx, s, GRN_QUASIPARTICLE_BRANCH, 0);) \
    X(M, star_branch_three, "grn_quasiparticle_star_partition: branch 3 of 2", GRN_EINVAL, ERR_NONE, \
      QP_STAR_WITH((void)0) return star_with(fx, s, GRN_QUASIPARTICLE_BRANCH, 3);) \
    X(M, star_one_side, "grn_quasiparticle_star_partition: branches {30, 60}, nothing balances", GRN_EDOMAIN, ERR_NONE, \
      QP_STAR_WITH(s.angle_deg[1] = 30.0) return star_with(fx, s, GRN_QUASIPARTICLE_MINUS, 0);) \
    X(M, star_tilted_single, "grn_quasiparticle_star_partition: one branch at 30 deg", GRN_EDOMAIN, ERR_NONE, \
      QP_STAR_WITH(s.n_branches = 1; s.angle_deg[0] = 30.0) return star_with(fx, s, GRN_QUASIPARTICLE_PLUS, 0);)

MODULE_TEST(QP, valid_quasiparticle)

/* ------------------------------------------------------------------------ */
/* restitution.h                                                            */

#define RK 5.0e9      /* Hertz constant of two paper grains, N/m^{3/2} */
#define RM 0.2585e-3  /* their reduced mass, kg */

static int valid_restitution(fixture *fx)
{
    double e = 0.0, alpha = 0.0, t = 0.0, z = 0.0;
    (void)fx;
    int rc = grn_restitution_tsuji_alpha(0.5, &alpha);
    if (rc == GRN_OK)
        rc = grn_restitution_tsuji(alpha, &e);
    if (rc == GRN_OK)
        rc = grn_restitution_hertz(RK, RM, 1.0, &t, &z);
    return rc == GRN_OK ? expect(fabs(e - 0.5) <= 1e-12 && t > 0.0 && z > 0.0) : rc;
}

#define RESTITUTION_CASES(X, M)                                                \
    X(M, ts_nan, "grn_restitution_tsuji: alpha NaN", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji(NAN, &fx->out.d[0]);) \
    X(M, ts_inf, "grn_restitution_tsuji: alpha +inf", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji(INFINITY, &fx->out.d[0]);) \
    X(M, ts_neg, "grn_restitution_tsuji: alpha -1e-300", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji(-1e-300, &fx->out.d[0]);) \
    X(M, ts_huge, "grn_restitution_tsuji: alpha 1e20 (beyond the solver)", GRN_EDOMAIN, ERR_NONE, return grn_restitution_tsuji(1e20, &fx->out.d[0]);) \
    X(M, ts_null, "grn_restitution_tsuji: e NULL", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji(0.5, NULL);) \
    X(M, ta_nan, "grn_restitution_tsuji_alpha: e NaN", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji_alpha(NAN, &fx->out.d[0]);) \
    X(M, ta_inf, "grn_restitution_tsuji_alpha: e +inf", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji_alpha(INFINITY, &fx->out.d[0]);) \
    X(M, ta_zero, "grn_restitution_tsuji_alpha: e 0", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji_alpha(0.0, &fx->out.d[0]);) \
    X(M, ta_neg, "grn_restitution_tsuji_alpha: e -0.5", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji_alpha(-0.5, &fx->out.d[0]);) \
    X(M, ta_above, "grn_restitution_tsuji_alpha: e 1 + DBL_EPSILON", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_alpha(1.0 + DBL_EPSILON, &fx->out.d[0]);) \
    X(M, ta_tiny, "grn_restitution_tsuji_alpha: e 1e-13 (alpha beyond GRN_RESTITUTION_TSUJI_ALPHA_MAX)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_tsuji_alpha(1e-13, &fx->out.d[0]);) \
    X(M, ta_null, "grn_restitution_tsuji_alpha: alpha NULL", GRN_EINVAL, ERR_NONE, return grn_restitution_tsuji_alpha(0.5, NULL);) \
    X(M, tc_k_nan, "grn_restitution_tsuji_contact_time: k NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(NAN, RM, 0.5, 1.0, &fx->out.d[0]);) \
    X(M, tc_k_zero, "grn_restitution_tsuji_contact_time: k 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(0.0, RM, 0.5, 1.0, &fx->out.d[0]);) \
    X(M, tc_m_inf, "grn_restitution_tsuji_contact_time: m_eff +inf", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, INFINITY, 0.5, 1.0, &fx->out.d[0]);) \
    X(M, tc_m_neg, "grn_restitution_tsuji_contact_time: m_eff -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, -1.0, 0.5, 1.0, &fx->out.d[0]);) \
    X(M, tc_alpha_nan, "grn_restitution_tsuji_contact_time: alpha NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, RM, NAN, 1.0, &fx->out.d[0]);) \
    X(M, tc_alpha_neg, "grn_restitution_tsuji_contact_time: alpha -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, RM, -1.0, 1.0, &fx->out.d[0]);) \
    X(M, tc_v_zero, "grn_restitution_tsuji_contact_time: v 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, RM, 0.5, 0.0, &fx->out.d[0]);) \
    X(M, tc_v_inf, "grn_restitution_tsuji_contact_time: v +inf", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, RM, 0.5, INFINITY, &fx->out.d[0]);) \
    X(M, tc_overflow, "grn_restitution_tsuji_contact_time: m_eff 1e300, k 1e-300 (time overflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(1e-300, 1e300, 0.5, 1e-300, &fx->out.d[0]);) \
    X(M, tc_null, "grn_restitution_tsuji_contact_time: contact_time NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_tsuji_contact_time(RK, RM, 0.5, 1.0, NULL);) \
    X(M, kk_k_nan, "grn_restitution_kuwabara_kono: k NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(NAN, RM, 1e-6, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_k_neg, "grn_restitution_kuwabara_kono: k -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(-1.0, RM, 1e-6, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_m_zero, "grn_restitution_kuwabara_kono: m_eff 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, 0.0, 1e-6, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_A_nan, "grn_restitution_kuwabara_kono: A NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, NAN, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_A_neg, "grn_restitution_kuwabara_kono: A -1e-6", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, -1e-6, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_A_inf, "grn_restitution_kuwabara_kono: A +inf", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, INFINITY, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_v_neg, "grn_restitution_kuwabara_kono: v -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, 1e-6, -1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_beta_huge, "grn_restitution_kuwabara_kono: A 1e300 (beta overflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, 1e300, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, kk_e_null, "grn_restitution_kuwabara_kono: e NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, 1e-6, 1.0, NULL, &fx->out.d[1]);) \
    X(M, kk_t_null, "grn_restitution_kuwabara_kono: contact_time NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_kuwabara_kono(RK, RM, 1e-6, 1.0, &fx->out.d[0], NULL);) \
    X(M, lin_k_nan, "grn_restitution_linear: k NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(NAN, 1.0, RM, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_k_zero, "grn_restitution_linear: k 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(0.0, 1.0, RM, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_c_neg, "grn_restitution_linear: c -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, -1.0, RM, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_c_inf, "grn_restitution_linear: c +inf", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, INFINITY, RM, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_m_nan, "grn_restitution_linear: m_eff NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, 1.0, NAN, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_m_neg, "grn_restitution_linear: m_eff -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, 1.0, -1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_e_under, "grn_restitution_linear: c 1e200 (e underflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_linear(1.0, 1e200, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_w_over, "grn_restitution_linear: k DBL_MAX, m_eff 5e-324 (omega_0 overflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_linear(DBL_MAX, 0.0, 5e-324, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, lin_e_null, "grn_restitution_linear: e NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, 1.0, RM, NULL, &fx->out.d[1]);) \
    X(M, lin_t_null, "grn_restitution_linear: contact_time NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_linear(1e6, 1.0, RM, &fx->out.d[0], NULL);) \
    X(M, hz_k_nan, "grn_restitution_hertz: k NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(NAN, RM, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_k_neg, "grn_restitution_hertz: k -1", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(-1.0, RM, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_m_inf, "grn_restitution_hertz: m_eff +inf", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, INFINITY, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_m_zero, "grn_restitution_hertz: m_eff 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, 0.0, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_v_nan, "grn_restitution_hertz: v NaN", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, RM, NAN, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_v_zero, "grn_restitution_hertz: v 0", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, RM, 0.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_overflow, "grn_restitution_hertz: m_eff 1e300, k 1e-300, v 1e300 (overlap overflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_restitution_hertz(1e-300, 1e300, 1e300, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, hz_t_null, "grn_restitution_hertz: contact_time NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, RM, 1.0, NULL, &fx->out.d[1]);) \
    X(M, hz_z_null, "grn_restitution_hertz: max_overlap NULL", GRN_EINVAL, ERR_NONE, \
      return grn_restitution_hertz(RK, RM, 1.0, &fx->out.d[0], NULL);)

MODULE_TEST(RESTITUTION, valid_restitution)

/* ------------------------------------------------------------------------ */
/* yjunction.h                                                              */

/* grn_yjunction_add() of small_y() with one change, into the fixture's
 * 6-grain network, layout into fx->out.layout. */
static int y_add(fixture *fx, grn_yjunction_options o)
{
    return grn_yjunction_add(fx->net, &o, &fx->out.layout);
}

/* grn_yjunction_build(): on failure *out must be NULL. */
static int y_build(fixture *fx, const grn_yjunction_options *o)
{
    grn_network *net = (grn_network *)&fx->out; /* any non-NULL value */
    const int rc = grn_yjunction_build(&net, o, &fx->out.layout);
    if (rc == GRN_OK) {
        grn_network_destroy(net);
        return rc;
    }
    return net == NULL ? rc : CASE_WRONG_RESULT;
}

static int y_build_with(fixture *fx, grn_yjunction_options o)
{
    return y_build(fx, &o);
}

static int y_strike(fixture *fx, grn_yjunction_scene scene, double vimp)
{
    return grn_yjunction_strike(fx->ysim, &fx->ylayout, scene, vimp);
}

static int valid_yjunction(fixture *fx)
{
    grn_yjunction_layout l = GRN_YJUNCTION_LAYOUT_INIT;
    const grn_yjunction_options o = small_y();
    size_t g = 0;
    const double far_away[2] = {0.0, 10.0};
    grn_network *net = NULL;
    int rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = grn_network_add_grain(net, MASS, 0.5 * DIAM, far_away, NULL, NULL);
    if (rc == GRN_OK)
        rc = grn_yjunction_add(net, &o, &l);
    if (rc == GRN_OK)
        rc = grn_yjunction_grain(&l, GRN_YJUNCTION_BBC, Y_N, &g);
    grn_network_destroy(net);
    (void)fx;
    return rc == GRN_OK ? expect(g == 3 * Y_N + 1) : rc;
}

#define Y_WITH(stmt) grn_yjunction_options o = small_y(); stmt;
#define YJUNCTION_CASES(X, M)                                                  \
    X(M, add_net_null, "grn_yjunction_add: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_yjunction_options o = small_y(); return grn_yjunction_add(NULL, &o, &fx->out.layout);) \
    X(M, add_layout_null, "grn_yjunction_add: layout NULL", GRN_EINVAL, ERR_NET, \
      const grn_yjunction_options o = small_y(); return grn_yjunction_add(fx->net, &o, NULL);) \
    X(M, add_opts_size, "grn_yjunction_add: opts struct_size 0", GRN_EVERSION, ERR_NET, Y_WITH(o.struct_size = 0) return y_add(fx, o);) \
    X(M, add_opts_size_big, "grn_yjunction_add: opts struct_size + 8", GRN_EVERSION, ERR_NET, Y_WITH(o.struct_size += 8) return y_add(fx, o);) \
    X(M, add_layout_size, "grn_yjunction_add: layout struct_size 0", GRN_EVERSION, ERR_NET, \
      const grn_yjunction_options o = small_y(); fx->out.layout.struct_size = 0; \
      const int rc = grn_yjunction_add(fx->net, &o, &fx->out.layout); fx->out.layout.struct_size = sizeof fx->out.layout; return rc;) \
    X(M, add_alpha_nan, "grn_yjunction_add: alpha_deg NaN", GRN_EINVAL, ERR_NET, Y_WITH(o.alpha_deg = NAN) return y_add(fx, o);) \
    X(M, add_alpha_inf, "grn_yjunction_add: alpha_deg +inf", GRN_EINVAL, ERR_NET, Y_WITH(o.alpha_deg = INFINITY) return y_add(fx, o);) \
    X(M, add_alpha_minf, "grn_yjunction_add: alpha_deg -inf", GRN_EINVAL, ERR_NET, Y_WITH(o.alpha_deg = -INFINITY) return y_add(fx, o);) \
    X(M, add_alpha_20, "grn_yjunction_add: alpha_deg 20", GRN_EDOMAIN, ERR_NET, Y_WITH(o.alpha_deg = 20.0) return y_add(fx, o);) \
    X(M, add_alpha_below_30, "grn_yjunction_add: alpha_deg just below 30", GRN_EDOMAIN, ERR_NET, \
      Y_WITH(o.alpha_deg = nextafter(GRN_YJUNCTION_ALPHA_MIN_DEG, 0.0)) return y_add(fx, o);) \
    X(M, add_alpha_90, "grn_yjunction_add: alpha_deg 90", GRN_EDOMAIN, ERR_NET, Y_WITH(o.alpha_deg = 90.0) return y_add(fx, o);) \
    X(M, add_alpha_120, "grn_yjunction_add: alpha_deg 120", GRN_EDOMAIN, ERR_NET, Y_WITH(o.alpha_deg = 120.0) return y_add(fx, o);) \
    X(M, add_alpha_neg, "grn_yjunction_add: alpha_deg -45", GRN_EDOMAIN, ERR_NET, Y_WITH(o.alpha_deg = -45.0) return y_add(fx, o);) \
    X(M, add_n_main_zero, "grn_yjunction_add: n_main 0", GRN_EINVAL, ERR_NET, Y_WITH(o.n_main = 0) return y_add(fx, o);) \
    X(M, add_n_branch_zero, "grn_yjunction_add: n_branch 0", GRN_EINVAL, ERR_NET, Y_WITH(o.n_branch = 0) return y_add(fx, o);) \
    X(M, add_mass_nan, "grn_yjunction_add: mass NaN", GRN_EINVAL, ERR_NET, Y_WITH(o.mass = NAN) return y_add(fx, o);) \
    X(M, add_mass_inf, "grn_yjunction_add: mass +inf", GRN_EINVAL, ERR_NET, Y_WITH(o.mass = INFINITY) return y_add(fx, o);) \
    X(M, add_mass_zero, "grn_yjunction_add: mass 0", GRN_EINVAL, ERR_NET, Y_WITH(o.mass = 0.0) return y_add(fx, o);) \
    X(M, add_mass_neg, "grn_yjunction_add: mass -1", GRN_EINVAL, ERR_NET, Y_WITH(o.mass = -1.0) return y_add(fx, o);) \
    X(M, add_bmass_nan, "grn_yjunction_add: branch_mass NaN", GRN_EINVAL, ERR_NET, Y_WITH(o.branch_mass = NAN) return y_add(fx, o);) \
    X(M, add_bmass_zero, "grn_yjunction_add: branch_mass 0", GRN_EINVAL, ERR_NET, Y_WITH(o.branch_mass = 0.0) return y_add(fx, o);) \
    X(M, add_bmass_minf, "grn_yjunction_add: branch_mass -inf", GRN_EINVAL, ERR_NET, Y_WITH(o.branch_mass = -INFINITY) return y_add(fx, o);) \
    X(M, add_diam_nan, "grn_yjunction_add: diameter NaN", GRN_EINVAL, ERR_NET, Y_WITH(o.diameter = NAN) return y_add(fx, o);) \
    X(M, add_diam_inf, "grn_yjunction_add: diameter +inf", GRN_EINVAL, ERR_NET, Y_WITH(o.diameter = INFINITY) return y_add(fx, o);) \
    X(M, add_diam_zero, "grn_yjunction_add: diameter 0", GRN_EINVAL, ERR_NET, Y_WITH(o.diameter = 0.0) return y_add(fx, o);) \
    X(M, add_diam_neg, "grn_yjunction_add: diameter -1", GRN_EINVAL, ERR_NET, Y_WITH(o.diameter = -1.0) return y_add(fx, o);) \
    X(M, add_material_mass, "grn_yjunction_add: a material and masses 0.517 g", GRN_EINVAL, ERR_NET, \
      const grn_material m = GRN_MATERIAL_PAPER_STEEL; Y_WITH(o.material = &m) return y_add(fx, o);) \
    X(M, add_material_bad, "grn_yjunction_add: material nu 0.5", GRN_EINVAL, ERR_NET, \
      const grn_material m = {193e9, 0.5, 7800.0}; Y_WITH(o.material = &m; o.mass = o.branch_mass = 0.0) return y_add(fx, o);) \
    X(M, add_law_future, "grn_yjunction_add: law vtable abi_version ABI + 1", GRN_EVERSION, ERR_NET, Y_WITH(o.law = future_law()) return y_add(fx, o);) \
    X(M, add_law_k_neg, "grn_yjunction_add: law type NULL with k -1", GRN_EINVAL, ERR_NET, Y_WITH(o.law.params[0] = -1.0) return y_add(fx, o);) \
    X(M, add_law_k_nan, "grn_yjunction_add: law type NULL with k NaN", GRN_EINVAL, ERR_NET, Y_WITH(o.law.params[0] = NAN) return y_add(fx, o);) \
    X(M, add_region_in_use, "grn_yjunction_add: region \"MC\" in use (a second Y)", GRN_EINVAL, ERR_YNET, \
      const grn_yjunction_options o = small_y(); return grn_yjunction_add(fx->ynet, &o, &fx->out.layout);) \
    X(M, build_out_null, "grn_yjunction_build: out NULL", GRN_EINVAL, ERR_NONE, \
      const grn_yjunction_options o = small_y(); return grn_yjunction_build(NULL, &o, &fx->out.layout);) \
    X(M, build_layout_null, "grn_yjunction_build: layout NULL (*out NULL)", GRN_EINVAL, ERR_NONE, \
      grn_network *net = (grn_network *)&fx->out; const grn_yjunction_options o = small_y(); \
      const int rc = grn_yjunction_build(&net, &o, NULL); if (rc == GRN_OK) grn_network_destroy(net); \
      return net == NULL || rc == GRN_OK ? rc : CASE_WRONG_RESULT;) \
    X(M, build_size, "grn_yjunction_build: opts struct_size 0 (*out NULL)", GRN_EVERSION, ERR_NONE, \
      Y_WITH(o.struct_size = 0) return y_build_with(fx, o);) \
    X(M, build_alpha_20, "grn_yjunction_build: alpha_deg 20 (*out NULL)", GRN_EDOMAIN, ERR_NONE, \
      Y_WITH(o.alpha_deg = 20.0) return y_build_with(fx, o);) \
    X(M, build_alpha_90, "grn_yjunction_build: alpha_deg 90 (*out NULL)", GRN_EDOMAIN, ERR_NONE, \
      Y_WITH(o.alpha_deg = 90.0) return y_build_with(fx, o);) \
    X(M, build_alpha_nan, "grn_yjunction_build: alpha_deg NaN (*out NULL)", GRN_EINVAL, ERR_NONE, \
      Y_WITH(o.alpha_deg = NAN) return y_build_with(fx, o);) \
    X(M, build_n_main_zero, "grn_yjunction_build: n_main 0 (*out NULL)", GRN_EINVAL, ERR_NONE, \
      Y_WITH(o.n_main = 0) return y_build_with(fx, o);) \
    X(M, build_law_future, "grn_yjunction_build: law vtable abi_version ABI + 1 (*out NULL)", GRN_EVERSION, ERR_NONE, \
      Y_WITH(o.law = future_law()) return y_build_with(fx, o);) \
    X(M, grain_layout_null, "grn_yjunction_grain: layout NULL", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_grain(NULL, GRN_YJUNCTION_MC, 1, &fx->out.z[0]);) \
    X(M, grain_chain_3, "grn_yjunction_grain: chain 3", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_grain(&fx->ylayout, (grn_yjunction_chain)3, 1, &fx->out.z[0]);) \
    X(M, grain_chain_neg, "grn_yjunction_grain: chain -1", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_grain(&fx->ylayout, (grn_yjunction_chain)-1, 1, &fx->out.z[0]);) \
    X(M, grain_i_range, "grn_yjunction_grain: i = 43 (n + 1)", GRN_ERANGE, ERR_NONE, \
      return grn_yjunction_grain(&fx->ylayout, GRN_YJUNCTION_TBC, Y_N + 1, &fx->out.z[0]);) \
    X(M, grain_i_max, "grn_yjunction_grain: i = SIZE_MAX", GRN_ERANGE, ERR_NONE, \
      return grn_yjunction_grain(&fx->ylayout, GRN_YJUNCTION_MC, SIZE_MAX, &fx->out.z[0]);) \
    X(M, grain_out_null, "grn_yjunction_grain: grain NULL", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_grain(&fx->ylayout, GRN_YJUNCTION_MC, 1, NULL);) \
    X(M, chain_name_unknown, "grn_yjunction_chain_name: chain 3 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_yjunction_chain_name((grn_yjunction_chain)3) == NULL);) \
    X(M, chain_name_neg, "grn_yjunction_chain_name: chain -1 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_yjunction_chain_name((grn_yjunction_chain)-1) == NULL);) \
    X(M, scene_name_unknown, "grn_yjunction_scene_name: scene 3 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_yjunction_scene_name((grn_yjunction_scene)GRN_YJUNCTION_SCENES) == NULL);) \
    X(M, scene_name_neg, "grn_yjunction_scene_name: scene -1 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_yjunction_scene_name((grn_yjunction_scene)-1) == NULL);) \
    X(M, scene_find_null, "grn_yjunction_scene_find: name NULL", GRN_EINVAL, ERR_NONE, return grn_yjunction_scene_find(NULL, &fx->out.scene);) \
    X(M, scene_find_out_null, "grn_yjunction_scene_find: scene NULL", GRN_EINVAL, ERR_NONE, return grn_yjunction_scene_find("plus", NULL);) \
    X(M, scene_find_unknown, "grn_yjunction_scene_find: unknown name \"nope\"", GRN_ENOTFOUND, ERR_NONE, \
      return grn_yjunction_scene_find("nope", &fx->out.scene);) \
    X(M, scene_find_empty, "grn_yjunction_scene_find: name \"\"", GRN_ENOTFOUND, ERR_NONE, return grn_yjunction_scene_find("", &fx->out.scene);) \
    X(M, scene_find_plusplus, "grn_yjunction_scene_find: \"++\"", GRN_ENOTFOUND, ERR_NONE, return grn_yjunction_scene_find("++", &fx->out.scene);) \
    X(M, scene_find_chain, "grn_yjunction_scene_find: a chain name \"MC\"", GRN_ENOTFOUND, ERR_NONE, \
      return grn_yjunction_scene_find("MC", &fx->out.scene);) \
    X(M, roles_unknown, "grn_yjunction_scene_roles: scene 3", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_scene_roles((grn_yjunction_scene)GRN_YJUNCTION_SCENES, &fx->out.roles);) \
    X(M, roles_neg, "grn_yjunction_scene_roles: scene -1", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_scene_roles((grn_yjunction_scene)-1, &fx->out.roles);) \
    X(M, roles_out_null, "grn_yjunction_scene_roles: roles NULL", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_scene_roles(GRN_YJUNCTION_PLUS, NULL);) \
    X(M, strike_sim_null, "grn_yjunction_strike: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_yjunction_strike(NULL, &fx->ylayout, GRN_YJUNCTION_PLUS, 1.0);) \
    /* layout NULL, scene 3: grn_yjunction_strike() leaves a message in */ \
    /* grn_sim_last_error() */ \
    X(M, strike_layout_null, "grn_yjunction_strike: layout NULL", GRN_EINVAL, ERR_YSIM, \
      return grn_yjunction_strike(fx->ysim, NULL, GRN_YJUNCTION_PLUS, 1.0);) \
    X(M, strike_scene, "grn_yjunction_strike: scene 3", GRN_EINVAL, ERR_YSIM, return y_strike(fx, (grn_yjunction_scene)3, 1.0);) \
    X(M, strike_vimp_nan, "grn_yjunction_strike: vimp NaN", GRN_EINVAL, ERR_YSIM, return y_strike(fx, GRN_YJUNCTION_MINUS, NAN);) \
    X(M, strike_vimp_inf, "grn_yjunction_strike: vimp +inf", GRN_EINVAL, ERR_YSIM, return y_strike(fx, GRN_YJUNCTION_MINUS, INFINITY);) \
    X(M, strike_vimp_zero, "grn_yjunction_strike: vimp 0", GRN_EINVAL, ERR_YSIM, return y_strike(fx, GRN_YJUNCTION_MINUS, 0.0);) \
    X(M, strike_vimp_neg, "grn_yjunction_strike: vimp -1", GRN_EINVAL, ERR_YSIM, return y_strike(fx, GRN_YJUNCTION_MINUS, -1.0);) \
    X(M, strike_other_sim, "grn_yjunction_strike: a simulation of the 6-grain chain", GRN_ERANGE, ERR_SIM, \
      return grn_yjunction_strike(fx->sim, &fx->ylayout, GRN_YJUNCTION_SINGLE, 1.0);)

MODULE_TEST(YJUNCTION, valid_yjunction)

/* ------------------------------------------------------------------------ */
/* junction.h                                                               */

/* A small asymmetric Y away from the fixture's chain (which lies on +x). */
static grn_junction_options small_star(void)
{
    grn_junction_options o = GRN_JUNCTION_OPTIONS_INIT;
    o.angle_deg[0] = 40.0;
    o.angle_deg[1] = -70.0;
    for (int c = 0; c < 3; c++)
        o.chain[c].n = 8;
    o.origin[1] = 1.0;
    return o;
}

static int j_add(fixture *fx, grn_junction_options o)
{
    return grn_junction_add(fx->net, &o, &fx->out.jlayout);
}

static grn_cascade_options small_cascade(void)
{
    grn_cascade_options o = GRN_CASCADE_OPTIONS_INIT;
    for (int s = 0; s < 2; s++)
        for (int c = 0; c < 3; c++)
            o.junction[s].chain[c].n = 6;
    o.junction[0].origin[1] = -1.0;
    return o;
}

static int c_add(fixture *fx, grn_cascade_options o)
{
    return grn_cascade_add(fx->net, &o, &fx->out.clayout);
}

static int valid_junction(fixture *fx)
{
    grn_network *net = NULL;
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    grn_cascade_layout c = GRN_CASCADE_LAYOUT_INIT;
    const grn_junction_options o = small_star();
    const grn_cascade_options co = small_cascade();
    int rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = grn_junction_add(net, &o, &l);
    if (rc == GRN_OK)
        rc = grn_cascade_add(net, &co, &c);
    grn_network_destroy(net);
    (void)fx;
    return rc == GRN_OK ? expect(l.n_chains == 3 && c.n_junctions == 2) : rc;
}

#define J_WITH(stmt) grn_junction_options o = small_star(); stmt;
#define C_WITH(stmt) grn_cascade_options o = small_cascade(); stmt;
#define JUNCTION_CASES(X, M)                                                   \
    X(M, add_net_null, "grn_junction_add: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_junction_options o = small_star(); return grn_junction_add(NULL, &o, &fx->out.jlayout);) \
    X(M, add_layout_null, "grn_junction_add: layout NULL", GRN_EINVAL, ERR_NET, \
      const grn_junction_options o = small_star(); return grn_junction_add(fx->net, &o, NULL);) \
    X(M, add_opts_size, "grn_junction_add: opts struct_size 0", GRN_EVERSION, ERR_NET, J_WITH(o.struct_size = 0) return j_add(fx, o);) \
    X(M, add_layout_size, "grn_junction_add: layout struct_size 0", GRN_EVERSION, ERR_NET, \
      const grn_junction_options o = small_star(); fx->out.jlayout.struct_size = 0; \
      const int rc = grn_junction_add(fx->net, &o, &fx->out.jlayout); fx->out.jlayout.struct_size = sizeof fx->out.jlayout; return rc;) \
    X(M, add_branches_zero, "grn_junction_add: n_branches 0", GRN_EINVAL, ERR_NET, J_WITH(o.n_branches = 0) return j_add(fx, o);) \
    X(M, add_branches_nine, "grn_junction_add: n_branches 9", GRN_EINVAL, ERR_NET, J_WITH(o.n_branches = 9) return j_add(fx, o);) \
    X(M, add_angle_nan, "grn_junction_add: angle NaN", GRN_EINVAL, ERR_NET, J_WITH(o.angle_deg[1] = NAN) return j_add(fx, o);) \
    X(M, add_angle_180, "grn_junction_add: angle 180 (on the main chain)", GRN_EDOMAIN, ERR_NET, J_WITH(o.angle_deg[0] = 180.0) return j_add(fx, o);) \
    X(M, add_angle_m200, "grn_junction_add: angle -200", GRN_EDOMAIN, ERR_NET, J_WITH(o.angle_deg[0] = -200.0) return j_add(fx, o);) \
    X(M, add_direction_inf, "grn_junction_add: direction +inf", GRN_EINVAL, ERR_NET, J_WITH(o.direction_deg = INFINITY) return j_add(fx, o);) \
    X(M, add_origin_nan, "grn_junction_add: origin NaN", GRN_EINVAL, ERR_NET, J_WITH(o.origin[0] = NAN) return j_add(fx, o);) \
    X(M, add_n_zero, "grn_junction_add: branch 2 with 0 grains", GRN_EINVAL, ERR_NET, J_WITH(o.chain[2].n = 0) return j_add(fx, o);) \
    X(M, add_mass_neg, "grn_junction_add: MC mass -1", GRN_EINVAL, ERR_NET, J_WITH(o.chain[0].mass = -1.0) return j_add(fx, o);) \
    X(M, add_mass_nan, "grn_junction_add: branch mass NaN", GRN_EINVAL, ERR_NET, J_WITH(o.chain[1].mass = NAN) return j_add(fx, o);) \
    X(M, add_diam_zero, "grn_junction_add: diameter 0", GRN_EINVAL, ERR_NET, J_WITH(o.chain[1].diameter = 0.0) return j_add(fx, o);) \
    X(M, add_diam_inf, "grn_junction_add: diameter +inf", GRN_EINVAL, ERR_NET, J_WITH(o.chain[0].diameter = INFINITY) return j_add(fx, o);) \
    X(M, add_material_bad, "grn_junction_add: material nu 0.5", GRN_EINVAL, ERR_NET, \
      const grn_material m = {193e9, 0.5, 7800.0}; J_WITH(o.chain[2].material = &m) return j_add(fx, o);) \
    X(M, add_material_tiny, "grn_junction_add: a density whose grain mass underflows", GRN_EDOMAIN, ERR_NET, \
      const grn_material m = {193e9, 0.3, 1e-320}; J_WITH(o.chain[1].material = &m) return j_add(fx, o);) \
    X(M, add_law_future, "grn_junction_add: law vtable abi_version ABI + 1", GRN_EVERSION, ERR_NET, J_WITH(o.chain[1].law = future_law()) return j_add(fx, o);) \
    X(M, add_overlap, "grn_junction_add: branches at 20 and -20 overlap", GRN_EDOMAIN, ERR_NET, \
      J_WITH(o.angle_deg[0] = 20.0; o.angle_deg[1] = -20.0) return j_add(fx, o);) \
    X(M, add_overlap_mc, "grn_junction_add: a branch at 170 deg overlaps the MC", GRN_EDOMAIN, ERR_NET, \
      J_WITH(o.angle_deg[0] = 170.0) return j_add(fx, o);) \
    X(M, add_same_angle, "grn_junction_add: two branches at 40", GRN_EDOMAIN, ERR_NET, J_WITH(o.angle_deg[1] = 40.0) return j_add(fx, o);) \
    X(M, add_prefix_long, "grn_junction_add: a prefix of 70 bytes", GRN_EINVAL, ERR_NET, \
      J_WITH(o.prefix = "0123456789012345678901234567890123456789012345678901234567890123456789") return j_add(fx, o);) \
    X(M, add_region_in_use, "grn_junction_add: a second star with the same region names", GRN_EINVAL, ERR_NET, \
      const grn_junction_options o = small_star(); grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT; \
      grn_network *net = NULL; int rc = grn_network_create(&net); if (rc == GRN_OK) rc = grn_junction_add(net, &o, &l); \
      if (rc == GRN_OK) rc = grn_junction_add(net, &o, &fx->out.jlayout); \
      grn_network_set_error(fx->net, rc, "%s", grn_network_last_error(net)); grn_network_destroy(net); return rc;) \
    X(M, cascade_net_null, "grn_cascade_add: net NULL", GRN_EINVAL, ERR_NONE, \
      const grn_cascade_options o = small_cascade(); return grn_cascade_add(NULL, &o, &fx->out.clayout);) \
    X(M, cascade_layout_null, "grn_cascade_add: layout NULL", GRN_EINVAL, ERR_NET, \
      const grn_cascade_options o = small_cascade(); return grn_cascade_add(fx->net, &o, NULL);) \
    X(M, cascade_size, "grn_cascade_add: opts struct_size 0", GRN_EVERSION, ERR_NET, C_WITH(o.struct_size = 0) return c_add(fx, o);) \
    X(M, cascade_stage_size, "grn_cascade_add: junction 2 struct_size 0", GRN_EVERSION, ERR_NET, \
      C_WITH(o.junction[1].struct_size = 0) return c_add(fx, o);) \
    X(M, cascade_layout_size, "grn_cascade_add: layout struct_size 0", GRN_EVERSION, ERR_NET, \
      const grn_cascade_options o = small_cascade(); fx->out.clayout.struct_size = 0; \
      const int rc = grn_cascade_add(fx->net, &o, &fx->out.clayout); fx->out.clayout.struct_size = sizeof fx->out.clayout; return rc;) \
    X(M, cascade_zero, "grn_cascade_add: 0 junctions", GRN_EINVAL, ERR_NET, C_WITH(o.n_junctions = 0) return c_add(fx, o);) \
    X(M, cascade_nine, "grn_cascade_add: 9 junctions", GRN_EINVAL, ERR_NET, C_WITH(o.n_junctions = 9) return c_add(fx, o);) \
    X(M, cascade_link_zero, "grn_cascade_add: link 0", GRN_EINVAL, ERR_NET, C_WITH(o.link[0] = 0) return c_add(fx, o);) \
    X(M, cascade_link_three, "grn_cascade_add: link 3 of 2 branches", GRN_EINVAL, ERR_NET, C_WITH(o.link[0] = 3) return c_add(fx, o);) \
    X(M, cascade_angle, "grn_cascade_add: junction 2 angle NaN", GRN_EINVAL, ERR_NET, C_WITH(o.junction[1].angle_deg[0] = NAN) return c_add(fx, o);) \
    X(M, cascade_cross, "grn_cascade_add: junction 2's branch back across junction 1's", GRN_EDOMAIN, ERR_NET, \
      C_WITH(o.junction[1].angle_deg[1] = -150.0; o.junction[1].angle_deg[0] = 30.0) return c_add(fx, o);)

MODULE_TEST(JUNCTION, valid_junction)

/* ------------------------------------------------------------------------ */
/* scene.h                                                                  */

static int measure_with(fixture *fx, grn_scene_options o)
{
    return grn_scene_measure(fx->ynet, &fx->ylayout, &o, &fx->out.result, fx->message,
                             sizeof fx->message);
}

static int measure_sim_with(fixture *fx, grn_scene_options o)
{
    return grn_scene_measure_sim(fx->ysim, &fx->ylayout, &o, &fx->out.result);
}

static int measure_layout(fixture *fx, grn_yjunction_layout l)
{
    return grn_scene_measure(fx->ynet, &l, &fx->sopts, &fx->out.result, fx->message,
                             sizeof fx->message);
}

static int tau_of_layout(fixture *fx, grn_yjunction_layout l, double vimp)
{
    return grn_scene_tau(&l, vimp, &fx->out.d[0]);
}

/* A measurement of the fixture's Y with the small protocol must succeed. */
static int valid_scene(fixture *fx)
{
    grn_scene_result r = GRN_SCENE_RESULT_INIT;
    char msg[256] = "";
    const int rc = grn_scene_measure(fx->ynet, &fx->ylayout, &fx->sopts, &r, msg, sizeof msg);
    if (rc != GRN_OK)
        return rc;
    /* gamma_T + gamma_R + gamma_J - 1 is the energy drift between t0 and
     * t_end over E^I; both energies are within energy_error of the striker's. */
    const double drift = fabs(r.gamma_t + r.gamma_r + r.gamma_j - 1.0);
    return expect(msg[0] == '\0' && r.e_incident > 0.0 &&
                  drift <= 2.0 * r.energy_error * r.e_striker / r.e_incident);
}

#define SCENE_WITH(stmt) grn_scene_options o = fx->sopts; stmt;
#define LAYOUT_WITH(stmt) grn_yjunction_layout l = fx->ylayout; stmt;
#define SCENE_CASES(X, M)                                                      \
    X(M, model_name_unknown, "grn_scene_model_name: model 3 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_scene_model_name((grn_scene_model)3) == NULL);) \
    X(M, model_name_neg, "grn_scene_model_name: model -1 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_scene_model_name((grn_scene_model)-1) == NULL);) \
    X(M, model_find_null, "grn_scene_model_find: name NULL", GRN_EINVAL, ERR_NONE, return grn_scene_model_find(NULL, &fx->out.smodel);) \
    X(M, model_find_out_null, "grn_scene_model_find: model NULL", GRN_EINVAL, ERR_NONE, return grn_scene_model_find("auto", NULL);) \
    X(M, model_find_unknown, "grn_scene_model_find: unknown name \"nope\"", GRN_ENOTFOUND, ERR_NONE, \
      return grn_scene_model_find("nope", &fx->out.smodel);) \
    X(M, model_find_empty, "grn_scene_model_find: name \"\"", GRN_ENOTFOUND, ERR_NONE, return grn_scene_model_find("", &fx->out.smodel);) \
    X(M, tau_layout_null, "grn_scene_tau: layout NULL", GRN_EINVAL, ERR_NONE, return grn_scene_tau(NULL, 1.0, &fx->out.d[0]);) \
    X(M, tau_out_null, "grn_scene_tau: tau NULL", GRN_EINVAL, ERR_NONE, return grn_scene_tau(&fx->ylayout, 1.0, NULL);) \
    X(M, tau_vimp_nan, "grn_scene_tau: vimp NaN", GRN_EINVAL, ERR_NONE, return grn_scene_tau(&fx->ylayout, NAN, &fx->out.d[0]);) \
    X(M, tau_vimp_inf, "grn_scene_tau: vimp +inf", GRN_EINVAL, ERR_NONE, return grn_scene_tau(&fx->ylayout, INFINITY, &fx->out.d[0]);) \
    X(M, tau_vimp_zero, "grn_scene_tau: vimp 0", GRN_EINVAL, ERR_NONE, return grn_scene_tau(&fx->ylayout, 0.0, &fx->out.d[0]);) \
    X(M, tau_vimp_neg, "grn_scene_tau: vimp -1", GRN_EINVAL, ERR_NONE, return grn_scene_tau(&fx->ylayout, -1.0, &fx->out.d[0]);) \
    X(M, tau_mass_zero, "grn_scene_tau: layout with MC mass 0", GRN_EINVAL, ERR_NONE, \
      LAYOUT_WITH(l.mass[GRN_YJUNCTION_MC] = 0.0) return tau_of_layout(fx, l, 1.0);) \
    X(M, tau_law_bad, "grn_scene_tau: layout with Hertz k -1", GRN_EINVAL, ERR_NONE, \
      LAYOUT_WITH(l.law = hertz_law(-1.0)) return tau_of_layout(fx, l, 1.0);) \
    X(M, tau_law_null, "grn_scene_tau: layout with law type NULL", GRN_EINVAL, ERR_NONE, \
      LAYOUT_WITH(l.law.type = NULL) return tau_of_layout(fx, l, 1.0);) \
    X(M, tau_user_law, "grn_scene_tau: a law of the user's own type", GRN_EUNSUPPORTED, ERR_NONE, \
      LAYOUT_WITH(l.law = user_law()) return tau_of_layout(fx, l, 1.0);) \
    X(M, measure_net_null, "grn_scene_measure: net NULL", GRN_EINVAL, ERR_MSG, \
      return grn_scene_measure(NULL, &fx->ylayout, &fx->sopts, &fx->out.result, fx->message, sizeof fx->message);) \
    X(M, measure_layout_null, "grn_scene_measure: layout NULL", GRN_EINVAL, ERR_MSG, \
      return grn_scene_measure(fx->ynet, NULL, &fx->sopts, &fx->out.result, fx->message, sizeof fx->message);) \
    X(M, measure_opts_null, "grn_scene_measure: opts NULL", GRN_EINVAL, ERR_MSG, \
      return grn_scene_measure(fx->ynet, &fx->ylayout, NULL, &fx->out.result, fx->message, sizeof fx->message);) \
    X(M, measure_out_null, "grn_scene_measure: out NULL", GRN_EINVAL, ERR_MSG, \
      return grn_scene_measure(fx->ynet, &fx->ylayout, &fx->sopts, NULL, fx->message, sizeof fx->message);) \
    X(M, measure_opts_size, "grn_scene_measure: opts struct_size 0", GRN_EVERSION, ERR_MSG, SCENE_WITH(o.struct_size = 0) return measure_with(fx, o);) \
    X(M, measure_opts_size_big, "grn_scene_measure: opts struct_size + 8", GRN_EVERSION, ERR_MSG, \
      SCENE_WITH(o.struct_size += 8) return measure_with(fx, o);) \
    X(M, measure_result_size, "grn_scene_measure: out struct_size 0", GRN_EVERSION, ERR_MSG, \
      fx->out.result.struct_size = 0; const int rc = measure_with(fx, fx->sopts); \
      fx->out.result.struct_size = sizeof fx->out.result; return rc;) \
    X(M, measure_layout_size, "grn_scene_measure: layout struct_size 0", GRN_EVERSION, ERR_MSG, \
      LAYOUT_WITH(l.struct_size = 0) return measure_layout(fx, l);) \
    X(M, measure_scene, "grn_scene_measure: scene 3", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.scene = (grn_yjunction_scene)3) return measure_with(fx, o);) \
    X(M, measure_model, "grn_scene_measure: model 3", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.model = (grn_scene_model)3) return measure_with(fx, o);) \
    X(M, measure_vimp_nan, "grn_scene_measure: vimp NaN", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.vimp = NAN) return measure_with(fx, o);) \
    X(M, measure_vimp_inf, "grn_scene_measure: vimp +inf", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.vimp = INFINITY) return measure_with(fx, o);) \
    X(M, measure_vimp_zero, "grn_scene_measure: vimp 0", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.vimp = 0.0) return measure_with(fx, o);) \
    X(M, measure_vimp_neg, "grn_scene_measure: vimp -1", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.vimp = -1.0) return measure_with(fx, o);) \
    X(M, measure_dt_nan, "grn_scene_measure: dt NaN", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.dt = NAN) return measure_with(fx, o);) \
    X(M, measure_dt_inf, "grn_scene_measure: dt +inf", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.dt = INFINITY) return measure_with(fx, o);) \
    X(M, measure_dt_zero, "grn_scene_measure: dt 0", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.dt = 0.0) return measure_with(fx, o);) \
    X(M, measure_dt_neg, "grn_scene_measure: dt -2e-8", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.dt = -2e-8) return measure_with(fx, o);) \
    X(M, measure_settle_nan, "grn_scene_measure: settle_tau NaN", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.settle_tau = NAN) return measure_with(fx, o);) \
    X(M, measure_settle_inf, "grn_scene_measure: settle_tau +inf", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.settle_tau = INFINITY) return measure_with(fx, o);) \
    X(M, measure_settle_zero, "grn_scene_measure: settle_tau 0", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.settle_tau = 0.0) return measure_with(fx, o);) \
    X(M, measure_settle_neg, "grn_scene_measure: settle_tau -12", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.settle_tau = -12.0) return measure_with(fx, o);) \
    X(M, measure_settle_eq_drift, "grn_scene_measure: settle_tau = drift_tau", GRN_EINVAL, ERR_MSG, \
      SCENE_WITH(o.settle_tau = o.drift_tau) return measure_with(fx, o);) \
    X(M, measure_drift_nan, "grn_scene_measure: drift_tau NaN", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.drift_tau = NAN) return measure_with(fx, o);) \
    X(M, measure_drift_zero, "grn_scene_measure: drift_tau 0", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.drift_tau = 0.0) return measure_with(fx, o);) \
    X(M, measure_drift_neg, "grn_scene_measure: drift_tau -2", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.drift_tau = -2.0) return measure_with(fx, o);) \
    X(M, measure_drift_inf, "grn_scene_measure: drift_tau +inf", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.drift_tau = INFINITY) return measure_with(fx, o);) \
    X(M, measure_auto_nan, "grn_scene_measure: auto_threshold NaN", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.auto_threshold = NAN) return measure_with(fx, o);) \
    X(M, measure_auto_zero, "grn_scene_measure: auto_threshold 0", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.auto_threshold = 0.0) return measure_with(fx, o);) \
    X(M, measure_auto_neg, "grn_scene_measure: auto_threshold -1e-3", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.auto_threshold = -1e-3) return measure_with(fx, o);) \
    X(M, measure_auto_inf, "grn_scene_measure: auto_threshold +inf", GRN_EINVAL, ERR_MSG, SCENE_WITH(o.auto_threshold = INFINITY) return measure_with(fx, o);) \
    X(M, measure_timing_zero, "grn_scene_measure: timing_grain 0", GRN_EDOMAIN, ERR_MSG, SCENE_WITH(o.timing_grain = 0) return measure_with(fx, o);) \
    X(M, measure_timing_eq_lead, "grn_scene_measure: timing_grain = lead_grains", GRN_EDOMAIN, ERR_MSG, \
      SCENE_WITH(o.timing_grain = o.lead_grains) return measure_with(fx, o);) \
    X(M, measure_lead_n, "grn_scene_measure: lead_grains = N (42)", GRN_EDOMAIN, ERR_MSG, SCENE_WITH(o.lead_grains = Y_N) return measure_with(fx, o);) \
    X(M, measure_lead_big, "grn_scene_measure: lead_grains 100 > N", GRN_EDOMAIN, ERR_MSG, SCENE_WITH(o.lead_grains = BIG_INDEX) return measure_with(fx, o);) \
    X(M, measure_abi_future, "grn_scene_measure: integrator vtable abi_version ABI + 1", GRN_EVERSION, ERR_MSG, \
      const grn_integrator_type t = verlet_with_abi(GRN_INTEGRATOR_TYPE_ABI + 1u); SCENE_WITH(o.integrator = &t) return measure_with(fx, o);) \
    X(M, measure_user_law, "grn_scene_measure: a Y whose layout has a law of the user's own type", GRN_EUNSUPPORTED, ERR_MSG, \
      LAYOUT_WITH(l.law = user_law()) return measure_layout(fx, l);) \
    X(M, msim_sim_null, "grn_scene_measure_sim: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_scene_measure_sim(NULL, &fx->ylayout, &fx->sopts, &fx->out.result);) \
    X(M, msim_layout_null, "grn_scene_measure_sim: layout NULL", GRN_EINVAL, ERR_YSIM, \
      return grn_scene_measure_sim(fx->ysim, NULL, &fx->sopts, &fx->out.result);) \
    X(M, msim_opts_null, "grn_scene_measure_sim: opts NULL", GRN_EINVAL, ERR_YSIM, \
      return grn_scene_measure_sim(fx->ysim, &fx->ylayout, NULL, &fx->out.result);) \
    X(M, msim_out_null, "grn_scene_measure_sim: out NULL", GRN_EINVAL, ERR_YSIM, \
      return grn_scene_measure_sim(fx->ysim, &fx->ylayout, &fx->sopts, NULL);) \
    X(M, msim_opts_size, "grn_scene_measure_sim: opts struct_size 0", GRN_EVERSION, ERR_YSIM, \
      SCENE_WITH(o.struct_size = 0) return measure_sim_with(fx, o);) \
    X(M, msim_result_size, "grn_scene_measure_sim: out struct_size 0", GRN_EVERSION, ERR_YSIM, \
      fx->out.result.struct_size = 0; const int rc = measure_sim_with(fx, fx->sopts); \
      fx->out.result.struct_size = sizeof fx->out.result; return rc;) \
    X(M, msim_model_mismatch, "grn_scene_measure_sim: model planar for an axial simulation", GRN_EINVAL, ERR_YSIM, \
      SCENE_WITH(o.model = GRN_SCENE_MODEL_PLANAR) return measure_sim_with(fx, o);) \
    X(M, msim_scene, "grn_scene_measure_sim: scene 3", GRN_EINVAL, ERR_YSIM, \
      SCENE_WITH(o.scene = (grn_yjunction_scene)3) return measure_sim_with(fx, o);) \
    X(M, msim_vimp_nan, "grn_scene_measure_sim: vimp NaN", GRN_EINVAL, ERR_YSIM, SCENE_WITH(o.vimp = NAN) return measure_sim_with(fx, o);) \
    X(M, msim_vimp_zero, "grn_scene_measure_sim: vimp 0", GRN_EINVAL, ERR_YSIM, SCENE_WITH(o.vimp = 0.0) return measure_sim_with(fx, o);) \
    X(M, msim_settle_inf, "grn_scene_measure_sim: settle_tau +inf", GRN_EINVAL, ERR_YSIM, \
      SCENE_WITH(o.settle_tau = INFINITY) return measure_sim_with(fx, o);) \
    X(M, msim_drift_neg, "grn_scene_measure_sim: drift_tau -2", GRN_EINVAL, ERR_YSIM, SCENE_WITH(o.drift_tau = -2.0) return measure_sim_with(fx, o);) \
    X(M, msim_auto_nan, "grn_scene_measure_sim: auto_threshold NaN", GRN_EINVAL, ERR_YSIM, \
      SCENE_WITH(o.auto_threshold = NAN) return measure_sim_with(fx, o);) \
    X(M, msim_timing_zero, "grn_scene_measure_sim: timing_grain 0", GRN_EDOMAIN, ERR_YSIM, \
      SCENE_WITH(o.timing_grain = 0) return measure_sim_with(fx, o);) \
    X(M, msim_lead_n, "grn_scene_measure_sim: lead_grains = N (42)", GRN_EDOMAIN, ERR_YSIM, \
      SCENE_WITH(o.lead_grains = Y_N) return measure_sim_with(fx, o);)

MODULE_TEST(SCENE, valid_scene)

/* ------------------------------------------------------------------------ */
/* transmission.h                                                           */

/* The fixture's Y, "-": the MC incident, TBC and BBC the ports, grain 0 the
 * junction; a short fixed window at the fixture's coarse step. */
static grn_transmission_options y_transmission(const fixture *fx)
{
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    o.n_incident = 1;
    o.incident[0] = fx->ylayout.chain[GRN_YJUNCTION_MC];
    o.n_ports = 2;
    o.port[0] = fx->ylayout.region[GRN_YJUNCTION_TBC];
    o.port[1] = fx->ylayout.region[GRN_YJUNCTION_BBC];
    o.junction_region = fx->ylayout.junction_region;
    o.window_tau = 2.0;
    o.cap_tau = 12.0;
    o.fixed_tau = 12.0;
    return o;
}

static int transmission_with(fixture *fx, grn_transmission_options o)
{
    return grn_transmission_measure(fx->ysim, fx->ynet, &o, &fx->out.tresult);
}

static int unused_launch(void *ctx, grn_sim *sim)
{
    (void)ctx;
    (void)sim;
    return GRN_OK;
}

/* A measurement on the fixture's Y must succeed, its shares adding up to 1
 * within the energy error (E0 / E^I < 1.1 for the 42-grain chain). */
static int valid_transmission(fixture *fx)
{
    grn_transmission_result r = GRN_TRANSMISSION_RESULT_INIT;
    const grn_transmission_options o = y_transmission(fx);
    const int rc = grn_transmission_measure(fx->ysim, fx->ynet, &o, &r);
    if (rc != GRN_OK)
        return rc;
    const double sum = r.gamma_t + r.gamma_r + r.gamma_j;
    return expect(r.e_incident > 0.0 && fabs(sum - 1.0) <= 2.2 * r.energy_error + 1e-12);
}

#define TR_WITH(stmt) grn_transmission_options o = y_transmission(fx); stmt;
#define TRANSMISSION_CASES(X, M)                                               \
    X(M, tr_sim_null, "grn_transmission_measure: sim NULL", GRN_EINVAL, ERR_NONE, \
      TR_WITH() return grn_transmission_measure(NULL, fx->ynet, &o, &fx->out.tresult);) \
    X(M, tr_net_null, "grn_transmission_measure: net NULL", GRN_EINVAL, ERR_YSIM, \
      TR_WITH() return grn_transmission_measure(fx->ysim, NULL, &o, &fx->out.tresult);) \
    X(M, tr_opts_null, "grn_transmission_measure: opts NULL", GRN_EINVAL, ERR_YSIM, \
      return grn_transmission_measure(fx->ysim, fx->ynet, NULL, &fx->out.tresult);) \
    X(M, tr_out_null, "grn_transmission_measure: out NULL", GRN_EINVAL, ERR_YSIM, \
      TR_WITH() return grn_transmission_measure(fx->ysim, fx->ynet, &o, NULL);) \
    X(M, tr_opts_size, "grn_transmission_measure: opts struct_size 0", GRN_EVERSION, ERR_YSIM, \
      TR_WITH(o.struct_size = 0) return transmission_with(fx, o);) \
    X(M, tr_out_size, "grn_transmission_measure: out struct_size 0", GRN_EVERSION, ERR_YSIM, \
      fx->out.tresult.struct_size = 0; TR_WITH() const int rc = transmission_with(fx, o); \
      fx->out.tresult.struct_size = sizeof fx->out.tresult; return rc;) \
    X(M, tr_no_incident, "grn_transmission_measure: n_incident 0", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.n_incident = 0) return transmission_with(fx, o);) \
    X(M, tr_many_incident, "grn_transmission_measure: n_incident 17", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.n_incident = GRN_TRANSMISSION_MAX_INCIDENT + 1) return transmission_with(fx, o);) \
    X(M, tr_no_ports, "grn_transmission_measure: n_ports 0", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.n_ports = 0) return transmission_with(fx, o);) \
    X(M, tr_many_ports, "grn_transmission_measure: n_ports 17", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.n_ports = GRN_TRANSMISSION_MAX_PORTS + 1) return transmission_with(fx, o);) \
    X(M, tr_incident_twice, "grn_transmission_measure: an incident chain twice", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.n_incident = 2; o.incident[1] = o.incident[0]) return transmission_with(fx, o);) \
    X(M, tr_port_twice, "grn_transmission_measure: a port twice", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.port[1] = o.port[0]) return transmission_with(fx, o);) \
    X(M, tr_launch_kind, "grn_transmission_measure: launch kind 2", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.launch = (grn_transmission_launch_kind)2) return transmission_with(fx, o);) \
    X(M, tr_launch_fn_null, "grn_transmission_measure: callback launch without launch_fn", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.launch = GRN_TRANSMISSION_LAUNCH_CALLBACK) return transmission_with(fx, o);) \
    X(M, tr_vimp_nan, "grn_transmission_measure: vimp NaN", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.vimp = NAN; o.launch = GRN_TRANSMISSION_LAUNCH_CALLBACK; o.launch_fn = unused_launch) \
      return transmission_with(fx, o);) \
    X(M, tr_vimp_zero, "grn_transmission_measure: vimp 0", GRN_EINVAL, ERR_YSIM, TR_WITH(o.vimp = 0.0) return transmission_with(fx, o);) \
    X(M, tr_tol_zero, "grn_transmission_measure: tolerance 0", GRN_EINVAL, ERR_YSIM, TR_WITH(o.tolerance = 0.0) return transmission_with(fx, o);) \
    X(M, tr_tol_inf, "grn_transmission_measure: tolerance +inf", GRN_EINVAL, ERR_YSIM, TR_WITH(o.tolerance = INFINITY) return transmission_with(fx, o);) \
    X(M, tr_window_nan, "grn_transmission_measure: window_tau NaN", GRN_EINVAL, ERR_YSIM, TR_WITH(o.window_tau = NAN) return transmission_with(fx, o);) \
    X(M, tr_cap_at_window, "grn_transmission_measure: cap_tau = window_tau", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.cap_tau = o.window_tau) return transmission_with(fx, o);) \
    X(M, tr_check_zero, "grn_transmission_measure: check_tau 0", GRN_EINVAL, ERR_YSIM, TR_WITH(o.check_tau = 0.0) return transmission_with(fx, o);) \
    X(M, tr_check_above_window, "grn_transmission_measure: check_tau above window_tau", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.check_tau = 2.0 * o.window_tau) return transmission_with(fx, o);) \
    X(M, tr_fixed_neg, "grn_transmission_measure: fixed_tau -1", GRN_EINVAL, ERR_YSIM, TR_WITH(o.fixed_tau = -1.0) return transmission_with(fx, o);) \
    X(M, tr_fixed_at_window, "grn_transmission_measure: fixed_tau = window_tau", GRN_EINVAL, ERR_YSIM, \
      TR_WITH(o.fixed_tau = o.window_tau) return transmission_with(fx, o);) \
    X(M, tr_fixed_inf, "grn_transmission_measure: fixed_tau +inf", GRN_EINVAL, ERR_YSIM, TR_WITH(o.fixed_tau = INFINITY) return transmission_with(fx, o);) \
    X(M, tr_tau_neg, "grn_transmission_measure: tau -1", GRN_EINVAL, ERR_YSIM, TR_WITH(o.tau = -1.0) return transmission_with(fx, o);) \
    X(M, tr_tau_nan, "grn_transmission_measure: tau NaN", GRN_EINVAL, ERR_YSIM, TR_WITH(o.tau = NAN) return transmission_with(fx, o);) \
    X(M, tr_chain_range, "grn_transmission_measure: incident chain 99", GRN_ERANGE, ERR_YSIM, \
      TR_WITH(o.incident[0] = 99) return transmission_with(fx, o);) \
    X(M, tr_port_range, "grn_transmission_measure: port region 99", GRN_ERANGE, ERR_YSIM, \
      TR_WITH(o.port[0] = 99) return transmission_with(fx, o);) \
    X(M, tr_junction_range, "grn_transmission_measure: junction region 99", GRN_ERANGE, ERR_YSIM, \
      TR_WITH(o.junction_region = 99) return transmission_with(fx, o);) \
    X(M, tr_timing_zero, "grn_transmission_measure: timing_grain 0", GRN_EDOMAIN, ERR_YSIM, \
      TR_WITH(o.timing_grain = 0) return transmission_with(fx, o);) \
    X(M, tr_timing_at_lead, "grn_transmission_measure: timing_grain = lead_grains", GRN_EDOMAIN, ERR_YSIM, \
      TR_WITH(o.timing_grain = o.lead_grains) return transmission_with(fx, o);) \
    X(M, tr_lead_beyond, "grn_transmission_measure: lead_grains beyond the chain", GRN_EDOMAIN, ERR_YSIM, \
      TR_WITH(o.lead_grains = Y_N + 1) return transmission_with(fx, o);) \
    X(M, tr_other_network, "grn_transmission_measure: the 6-grain chain's network", GRN_EINVAL, ERR_YSIM, \
      TR_WITH() return grn_transmission_measure(fx->ysim, fx->net, &o, &fx->out.tresult);) \
    X(M, tr_reason_zero, "grn_transmission_reason_name: 0 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_transmission_reason_name(0) == NULL);) \
    X(M, tr_reason_two_bits, "grn_transmission_reason_name: 3 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_transmission_reason_name(3) == NULL);) \
    X(M, tr_reason_beyond, "grn_transmission_reason_name: 64 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_transmission_reason_name(64) == NULL);)

MODULE_TEST(TRANSMISSION, valid_transmission)

/* ------------------------------------------------------------------------ */
/* sweep.h                                                                  */

static int sweep_one(fixture *fx, const grn_yjunction_options *y, const grn_scene_options *scene,
                     const grn_sweep_options *opts, double alpha)
{
    const grn_sweep_point p = {alpha, GRN_YJUNCTION_PLUS};
    return grn_sweep_run(y, scene, 1, &p, opts, &fx->out.result, NULL);
}

static int sweep_with(fixture *fx, grn_sweep_options o)
{
    return sweep_one(fx, &fx->yopts, &fx->sopts, &o, 45.0);
}

static grn_sweep_options sweep_options(void)
{
    const grn_sweep_options o = GRN_SWEEP_OPTIONS_INIT;
    return o;
}

/* A point that fails leaves its result untouched, and the status array says why. */
static int sweep_bad_point(fixture *fx, double alpha)
{
    int status[1] = {GRN_OK};
    const grn_sweep_point p = {alpha, GRN_YJUNCTION_PLUS};
    const int rc = grn_sweep_run(&fx->yopts, &fx->sopts, 1, &p, NULL, &fx->out.result, status);
    return status[0] == rc ? rc : CASE_WRONG_RESULT;
}

#define SWEEP_WITH(stmt) grn_sweep_options o = sweep_options(); stmt;
#define SWEEP_CASES(X, M)                                                      \
    X(M, run_points_null, "grn_sweep_run: points NULL", GRN_EINVAL, ERR_NONE, \
      return grn_sweep_run(&fx->yopts, &fx->sopts, 1, NULL, NULL, &fx->out.result, NULL);) \
    X(M, run_n_zero, "grn_sweep_run: n 0", GRN_EINVAL, ERR_NONE, \
      const grn_sweep_point p = {45.0, GRN_YJUNCTION_PLUS}; \
      return grn_sweep_run(&fx->yopts, &fx->sopts, 0, &p, NULL, &fx->out.result, NULL);) \
    X(M, run_results_null, "grn_sweep_run: results NULL", GRN_EINVAL, ERR_NONE, \
      const grn_sweep_point p = {45.0, GRN_YJUNCTION_PLUS}; \
      return grn_sweep_run(&fx->yopts, &fx->sopts, 1, &p, NULL, NULL, NULL);) \
    X(M, run_threads_zero, "grn_sweep_run: threads 0", GRN_EINVAL, ERR_NONE, SWEEP_WITH(o.threads = 0u) return sweep_with(fx, o);) \
    X(M, run_threads_big, "grn_sweep_run: threads GRN_SWEEP_MAX_THREADS + 1", GRN_EINVAL, ERR_NONE, \
      SWEEP_WITH(o.threads = GRN_SWEEP_MAX_THREADS + 1u) return sweep_with(fx, o);) \
    X(M, run_opts_size, "grn_sweep_run: opts struct_size 0", GRN_EVERSION, ERR_NONE, SWEEP_WITH(o.struct_size = 0) return sweep_with(fx, o);) \
    X(M, run_y_size, "grn_sweep_run: y struct_size 0", GRN_EVERSION, ERR_NONE, \
      grn_yjunction_options y = fx->yopts; y.struct_size = 0; return sweep_one(fx, &y, &fx->sopts, NULL, 45.0);) \
    X(M, run_scene_size, "grn_sweep_run: scene struct_size 0", GRN_EVERSION, ERR_NONE, \
      grn_scene_options s = fx->sopts; s.struct_size = 0; return sweep_one(fx, &fx->yopts, &s, NULL, 45.0);) \
    X(M, run_result_size, "grn_sweep_run: results[0] struct_size 0", GRN_EVERSION, ERR_NONE, \
      fx->out.result.struct_size = 0; const int rc = sweep_one(fx, &fx->yopts, &fx->sopts, NULL, 45.0); \
      fx->out.result.struct_size = sizeof fx->out.result; return rc;) \
    X(M, run_alpha_20, "grn_sweep_run: point alpha 20 (status[0] the same)", GRN_EDOMAIN, ERR_NONE, return sweep_bad_point(fx, 20.0);) \
    X(M, run_alpha_90, "grn_sweep_run: point alpha 90 (status[0] the same)", GRN_EDOMAIN, ERR_NONE, return sweep_bad_point(fx, 90.0);) \
    X(M, run_alpha_nan, "grn_sweep_run: point alpha NaN (status[0] the same)", GRN_EINVAL, ERR_NONE, return sweep_bad_point(fx, NAN);) \
    X(M, run_scene_bad, "grn_sweep_run: scene options with timing_grain 0", GRN_EDOMAIN, ERR_NONE, \
      grn_scene_options s = fx->sopts; s.timing_grain = 0; return sweep_one(fx, &fx->yopts, &s, NULL, 45.0);)

MODULE_TEST(SWEEP, NULL)

/* ------------------------------------------------------------------------ */
/* stepsize.h                                                               */

static int model_get(fixture *fx, const grn_integrator_type *type, grn_stepsize_measure m)
{
    return grn_stepsize_model_get(type, m, &fx->out.ssmodel);
}

static int advise(fixture *fx, double tau, double target)
{
    return grn_stepsize_advise(grn_integrator_verlet, GRN_STEPSIZE_TRANSMISSION, tau, target,
                               &fx->out.d[0]);
}

static int ss_tau(fixture *fx, grn_force_law law, double mass, double vimp)
{
    return grn_stepsize_tau(&law, mass, vimp, &fx->out.d[0]);
}

static int valid_stepsize(fixture *fx)
{
    double tau = 0.0, dt = 0.0;
    const grn_force_law law = hertz_law(GRN_PAPER_HERTZ_K);
    (void)fx;
    int rc = grn_stepsize_tau(&law, MASS, 1.0, &tau);
    if (rc == GRN_OK)
        rc = grn_stepsize_advise(grn_integrator_verlet, GRN_STEPSIZE_ENERGY, tau, 1e-3, &dt);
    return rc == GRN_OK ? expect(dt > 0.0 && dt < tau) : rc;
}

#define STEPSIZE_CASES(X, M)                                                   \
    X(M, model_type_null, "grn_stepsize_model_get: type NULL", GRN_EINVAL, ERR_NONE, return model_get(fx, NULL, GRN_STEPSIZE_AMPLITUDE);) \
    X(M, model_measure, "grn_stepsize_model_get: measure 4", GRN_EINVAL, ERR_NONE, \
      return model_get(fx, grn_integrator_verlet, (grn_stepsize_measure)GRN_STEPSIZE_MEASURES);) \
    X(M, model_measure_neg, "grn_stepsize_model_get: measure -1", GRN_EINVAL, ERR_NONE, \
      return model_get(fx, grn_integrator_verlet, (grn_stepsize_measure)-1);) \
    X(M, model_out_null, "grn_stepsize_model_get: model NULL", GRN_EINVAL, ERR_NONE, \
      return grn_stepsize_model_get(grn_integrator_verlet, GRN_STEPSIZE_AMPLITUDE, NULL);) \
    X(M, model_size, "grn_stepsize_model_get: model struct_size 0", GRN_EVERSION, ERR_NONE, \
      fx->out.ssmodel.struct_size = 0; const int rc = model_get(fx, grn_integrator_verlet, GRN_STEPSIZE_AMPLITUDE); \
      fx->out.ssmodel.struct_size = sizeof fx->out.ssmodel; return rc;) \
    X(M, model_adaptive, "grn_stepsize_model_get: dopri5 (adaptive)", GRN_EUNSUPPORTED, ERR_NONE, \
      return model_get(fx, grn_integrator_dopri5, GRN_STEPSIZE_AMPLITUDE);) \
    X(M, model_user, "grn_stepsize_model_get: a copy of Verlet's vtable (not built in)", GRN_EUNSUPPORTED, ERR_NONE, \
      return model_get(fx, &fx->verlet_copy, GRN_STEPSIZE_AMPLITUDE);) \
    X(M, advise_type_null, "grn_stepsize_advise: type NULL", GRN_EINVAL, ERR_NONE, \
      return grn_stepsize_advise(NULL, GRN_STEPSIZE_ENERGY, 1e-6, 1e-3, &fx->out.d[0]);) \
    X(M, advise_measure, "grn_stepsize_advise: measure 4", GRN_EINVAL, ERR_NONE, \
      return grn_stepsize_advise(grn_integrator_verlet, (grn_stepsize_measure)4, 1e-6, 1e-3, &fx->out.d[0]);) \
    X(M, advise_tau_nan, "grn_stepsize_advise: tau NaN", GRN_EINVAL, ERR_NONE, return advise(fx, NAN, 1e-3);) \
    X(M, advise_tau_inf, "grn_stepsize_advise: tau +inf", GRN_EINVAL, ERR_NONE, return advise(fx, INFINITY, 1e-3);) \
    X(M, advise_tau_zero, "grn_stepsize_advise: tau 0", GRN_EINVAL, ERR_NONE, return advise(fx, 0.0, 1e-3);) \
    X(M, advise_tau_neg, "grn_stepsize_advise: tau -1e-6", GRN_EINVAL, ERR_NONE, return advise(fx, -1e-6, 1e-3);) \
    X(M, advise_target_nan, "grn_stepsize_advise: target NaN", GRN_EINVAL, ERR_NONE, return advise(fx, 1e-6, NAN);) \
    X(M, advise_target_inf, "grn_stepsize_advise: target +inf", GRN_EINVAL, ERR_NONE, return advise(fx, 1e-6, INFINITY);) \
    X(M, advise_target_zero, "grn_stepsize_advise: target 0", GRN_EINVAL, ERR_NONE, return advise(fx, 1e-6, 0.0);) \
    X(M, advise_target_neg, "grn_stepsize_advise: target -1e-3", GRN_EINVAL, ERR_NONE, return advise(fx, 1e-6, -1e-3);) \
    X(M, advise_target_tiny, "grn_stepsize_advise: target 1e-300 below error_min", GRN_EDOMAIN, ERR_NONE, return advise(fx, 1e-6, 1e-300);) \
    X(M, advise_out_null, "grn_stepsize_advise: dt NULL", GRN_EINVAL, ERR_NONE, \
      return grn_stepsize_advise(grn_integrator_verlet, GRN_STEPSIZE_ENERGY, 1e-6, 1e-3, NULL);) \
    X(M, advise_adaptive, "grn_stepsize_advise: dopri5 (adaptive)", GRN_EUNSUPPORTED, ERR_NONE, \
      return grn_stepsize_advise(grn_integrator_dopri5, GRN_STEPSIZE_ENERGY, 1e-6, 1e-3, &fx->out.d[0]);) \
    X(M, advise_user, "grn_stepsize_advise: a copy of Verlet's vtable", GRN_EUNSUPPORTED, ERR_NONE, \
      return grn_stepsize_advise(&fx->verlet_copy, GRN_STEPSIZE_ENERGY, 1e-6, 1e-3, &fx->out.d[0]);) \
    X(M, stable_type_null, "grn_stepsize_stable_limit: type NULL", GRN_EINVAL, ERR_NONE, return grn_stepsize_stable_limit(NULL, &fx->out.d[0]);) \
    X(M, stable_out_null, "grn_stepsize_stable_limit: dt_tau NULL", GRN_EINVAL, ERR_NONE, \
      return grn_stepsize_stable_limit(grn_integrator_verlet, NULL);) \
    X(M, stable_user, "grn_stepsize_stable_limit: a copy of Verlet's vtable", GRN_EUNSUPPORTED, ERR_NONE, \
      return grn_stepsize_stable_limit(&fx->verlet_copy, &fx->out.d[0]);) \
    X(M, tau_law_null, "grn_stepsize_tau: law NULL", GRN_EINVAL, ERR_NONE, return grn_stepsize_tau(NULL, MASS, 1.0, &fx->out.d[0]);) \
    X(M, tau_law_type_null, "grn_stepsize_tau: law type NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = {NULL, {1.0, 0.0, 0.0, 0.0}}; return ss_tau(fx, law, MASS, 1.0);) \
    X(M, tau_law_bad, "grn_stepsize_tau: Hertz k -1", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(-1.0), MASS, 1.0);) \
    X(M, tau_law_future, "grn_stepsize_tau: law vtable abi_version ABI + 1 (an invalid law)", GRN_EINVAL, ERR_NONE, \
      return ss_tau(fx, future_law(), MASS, 1.0);) \
    X(M, tau_mass_nan, "grn_stepsize_tau: mass NaN", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), NAN, 1.0);) \
    X(M, tau_mass_inf, "grn_stepsize_tau: mass +inf", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), INFINITY, 1.0);) \
    X(M, tau_mass_zero, "grn_stepsize_tau: mass 0", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), 0.0, 1.0);) \
    X(M, tau_mass_neg, "grn_stepsize_tau: mass -1", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), -1.0, 1.0);) \
    X(M, tau_vimp_nan, "grn_stepsize_tau: vimp NaN", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), MASS, NAN);) \
    X(M, tau_vimp_inf, "grn_stepsize_tau: vimp +inf", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), MASS, INFINITY);) \
    X(M, tau_vimp_zero, "grn_stepsize_tau: vimp 0", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), MASS, 0.0);) \
    X(M, tau_vimp_neg, "grn_stepsize_tau: vimp -1", GRN_EINVAL, ERR_NONE, return ss_tau(fx, hertz_law(GRN_PAPER_HERTZ_K), MASS, -1.0);) \
    X(M, tau_out_null, "grn_stepsize_tau: tau NULL", GRN_EINVAL, ERR_NONE, \
      const grn_force_law law = hertz_law(GRN_PAPER_HERTZ_K); return grn_stepsize_tau(&law, MASS, 1.0, NULL);) \
    X(M, tau_user_law, "grn_stepsize_tau: a law of the user's own type", GRN_EUNSUPPORTED, ERR_NONE, return ss_tau(fx, user_law(), MASS, 1.0);) \
    X(M, measure_name_unknown, "grn_stepsize_measure_name: measure 4 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_stepsize_measure_name((grn_stepsize_measure)GRN_STEPSIZE_MEASURES) == NULL);) \
    X(M, measure_name_neg, "grn_stepsize_measure_name: measure -1 gives NULL", GRN_OK, ERR_NONE, \
      return expect(grn_stepsize_measure_name((grn_stepsize_measure)-1) == NULL);)

MODULE_TEST(STEPSIZE, valid_stepsize)

/* ------------------------------------------------------------------------ */
/* eigen.h                                                                  */

static const double eig_d[3] = {2.0, 2.0, 1.0}, eig_e[2] = {-1.0, -1.0};
static const double eig_a[9] = {2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 1.0};

static int eig_tri(fixture *fx, size_t n, const double *d, const double *e, const double *m)
{
    return grn_eigen_tridiagonal(n, d, e, m, fx->out.arr[0], fx->out.arr[1]);
}

static int eig_vec(fixture *fx, const double *m, size_t count, const double *values)
{
    return grn_eigen_tridiagonal_vectors(3, eig_d, eig_e, m, count, values, fx->out.arr[1]);
}

static int eig_dense(fixture *fx, size_t n, const double *a, const double *m)
{
    return grn_eigen_dense(n, a, m, fx->out.arr[0], fx->out.arr[1]);
}

static int valid_eigen(fixture *fx)
{
    double l[3], v[9];
    (void)fx;
    int rc = grn_eigen_tridiagonal(3, eig_d, eig_e, NULL, l, v);
    if (rc == GRN_OK)
        rc = grn_eigen_dense(3, eig_a, NULL, l, v);
    return rc == GRN_OK ? grn_eigen_tridiagonal_vectors(3, eig_d, eig_e, NULL, 3, l, v) : rc;
}

static const double eig_nan[3] = {2.0, NAN, 1.0}, eig_inf[2] = {-1.0, INFINITY};
static const double eig_m_zero[3] = {1.0, 0.0, 1.0}, eig_m_neg[3] = {1.0, 1.0, -1.0};
static const double eig_m_nan[3] = {1.0, NAN, 1.0}, eig_m_tiny[3] = {1e-300, 1e-300, 1e-300};
static const double eig_huge_d[2] = {DBL_MAX, DBL_MAX}, eig_huge_e[1] = {DBL_MAX};
static const double eig_desc[3] = {3.0, 1.0, 2.0}, eig_vnan[3] = {0.1, NAN, 3.0};
static const double eig_asym[9] = {2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.000001, 1.0};
static const double eig_a_nan[9] = {2.0, -1.0, 0.0, -1.0, NAN, -1.0, 0.0, -1.0, 1.0};
static const double eig_ok_values[3] = {0.2, 1.5, 3.2};

#define EIGEN_CASES(X, M)                                                      \
    X(M, tri_n0, "grn_eigen_tridiagonal: n 0", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 0, eig_d, eig_e, NULL);) \
    X(M, tri_d_null, "grn_eigen_tridiagonal: diag NULL", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 3, NULL, eig_e, NULL);) \
    X(M, tri_e_null, "grn_eigen_tridiagonal: offdiag NULL with n 3", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 3, eig_d, NULL, NULL);) \
    X(M, tri_values_null, "grn_eigen_tridiagonal: values NULL", GRN_EINVAL, ERR_NONE, \
      return grn_eigen_tridiagonal(3, eig_d, eig_e, NULL, NULL, fx->out.arr[1]);) \
    X(M, tri_d_nan, "grn_eigen_tridiagonal: a diagonal entry NaN", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 3, eig_nan, eig_e, NULL);) \
    X(M, tri_e_inf, "grn_eigen_tridiagonal: an off-diagonal entry +inf", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 3, eig_d, eig_inf, NULL);) \
    X(M, tri_m_zero, "grn_eigen_tridiagonal: a mass 0", GRN_EDOMAIN, ERR_NONE, return eig_tri(fx, 3, eig_d, eig_e, eig_m_zero);) \
    X(M, tri_m_neg, "grn_eigen_tridiagonal: a mass -1", GRN_EDOMAIN, ERR_NONE, return eig_tri(fx, 3, eig_d, eig_e, eig_m_neg);) \
    X(M, tri_m_nan, "grn_eigen_tridiagonal: a mass NaN", GRN_EINVAL, ERR_NONE, return eig_tri(fx, 3, eig_d, eig_e, eig_m_nan);) \
    X(M, tri_scaled_overflow, "grn_eigen_tridiagonal: K / m overflows (masses 1e-300, K ~ DBL_MAX)", GRN_EDOMAIN, ERR_NONE, \
      return eig_tri(fx, 2, eig_huge_d, eig_huge_e, eig_m_tiny);) \
    X(M, tri_value_overflow, "grn_eigen_tridiagonal: an eigenvalue 2 DBL_MAX", GRN_EDOMAIN, ERR_NONE, \
      return eig_tri(fx, 2, eig_huge_d, eig_huge_e, NULL);) \
    X(M, vec_count0, "grn_eigen_tridiagonal_vectors: count 0", GRN_EINVAL, ERR_NONE, return eig_vec(fx, NULL, 0, eig_ok_values);) \
    X(M, vec_values_null, "grn_eigen_tridiagonal_vectors: values NULL", GRN_EINVAL, ERR_NONE, return eig_vec(fx, NULL, 3, NULL);) \
    X(M, vec_vectors_null, "grn_eigen_tridiagonal_vectors: vectors NULL", GRN_EINVAL, ERR_NONE, \
      return grn_eigen_tridiagonal_vectors(3, eig_d, eig_e, NULL, 3, eig_ok_values, NULL);) \
    X(M, vec_descending, "grn_eigen_tridiagonal_vectors: values not ascending", GRN_EINVAL, ERR_NONE, return eig_vec(fx, NULL, 3, eig_desc);) \
    X(M, vec_value_nan, "grn_eigen_tridiagonal_vectors: a value NaN", GRN_EINVAL, ERR_NONE, return eig_vec(fx, NULL, 3, eig_vnan);) \
    X(M, vec_mass_zero, "grn_eigen_tridiagonal_vectors: a mass 0", GRN_EDOMAIN, ERR_NONE, return eig_vec(fx, eig_m_zero, 3, eig_ok_values);) \
    X(M, vec_n0, "grn_eigen_tridiagonal_vectors: n 0", GRN_EINVAL, ERR_NONE, \
      return grn_eigen_tridiagonal_vectors(0, eig_d, eig_e, NULL, 1, eig_ok_values, fx->out.arr[1]);) \
    X(M, vec_diag_nan, "grn_eigen_tridiagonal_vectors: a diagonal entry NaN", GRN_EINVAL, ERR_NONE, \
      return grn_eigen_tridiagonal_vectors(3, eig_nan, eig_e, NULL, 3, eig_ok_values, fx->out.arr[1]);) \
    X(M, dense_n0, "grn_eigen_dense: n 0", GRN_EINVAL, ERR_NONE, return eig_dense(fx, 0, eig_a, NULL);) \
    X(M, dense_null, "grn_eigen_dense: matrix NULL", GRN_EINVAL, ERR_NONE, return eig_dense(fx, 3, NULL, NULL);) \
    X(M, dense_values_null, "grn_eigen_dense: values NULL", GRN_EINVAL, ERR_NONE, \
      return grn_eigen_dense(3, eig_a, NULL, NULL, fx->out.arr[1]);) \
    X(M, dense_nan, "grn_eigen_dense: an entry NaN", GRN_EINVAL, ERR_NONE, return eig_dense(fx, 3, eig_a_nan, NULL);) \
    X(M, dense_asymmetric, "grn_eigen_dense: a[2][1] != a[1][2]", GRN_EDOMAIN, ERR_NONE, return eig_dense(fx, 3, eig_asym, NULL);) \
    X(M, dense_mass_neg, "grn_eigen_dense: a mass -1", GRN_EDOMAIN, ERR_NONE, return eig_dense(fx, 3, eig_a, eig_m_neg);) \
    X(M, dense_mass_nan, "grn_eigen_dense: a mass NaN", GRN_EINVAL, ERR_NONE, return eig_dense(fx, 3, eig_a, eig_m_nan);) \
    X(M, dense_huge_n, "grn_eigen_dense: n * n doubles overflow size_t", GRN_ENOMEM, ERR_NONE, \
      return eig_dense(fx, SIZE_MAX / 4, eig_a, NULL);)

MODULE_TEST(EIGEN, valid_eigen)

/* ------------------------------------------------------------------------ */
/* bands.h                                                                  */

static const double band_m[2] = {1.0, 2.0}, band_k[2] = {3.0, 3.0};
static const double band_m_zero[2] = {1.0, 0.0}, band_k_neg[2] = {3.0, -1.0};
static const double band_m_nan[2] = {NAN, 1.0}, band_k_inf[2] = {INFINITY, 1.0};
static const double band_k_zero[2] = {0.0, 3.0};

static int band_disp(fixture *fx, size_t p, const double *m, const double *k, double q)
{
    return grn_bands_dispersion(p, m, k, q, fx->out.arr[0]);
}

static int band_edges(fixture *fx, size_t p, const double *m, const double *k)
{
    return grn_bands_edges(p, m, k, fx->out.arr[0], fx->out.arr[1]);
}

static int valid_bands(fixture *fx)
{
    double w[2], lo[2], hi[2];
    (void)fx;
    const int rc = grn_bands_dispersion(2, band_m, band_k, 1.0, w);
    return rc == GRN_OK ? grn_bands_edges(2, band_m, band_k, lo, hi) : rc;
}

#define BANDS_CASES(X, M)                                                      \
    X(M, disp_p0, "grn_bands_dispersion: p 0", GRN_EINVAL, ERR_NONE, return band_disp(fx, 0, band_m, band_k, 1.0);) \
    X(M, disp_mass_null, "grn_bands_dispersion: mass NULL", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, NULL, band_k, 1.0);) \
    X(M, disp_k_null, "grn_bands_dispersion: stiffness NULL", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, band_m, NULL, 1.0);) \
    X(M, disp_out_null, "grn_bands_dispersion: omega NULL", GRN_EINVAL, ERR_NONE, \
      return grn_bands_dispersion(2, band_m, band_k, 1.0, NULL);) \
    X(M, disp_q_nan, "grn_bands_dispersion: q NaN", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, band_m, band_k, NAN);) \
    X(M, disp_q_inf, "grn_bands_dispersion: q +inf", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, band_m, band_k, INFINITY);) \
    X(M, disp_mass_zero, "grn_bands_dispersion: a mass 0", GRN_EDOMAIN, ERR_NONE, return band_disp(fx, 2, band_m_zero, band_k, 1.0);) \
    X(M, disp_mass_nan, "grn_bands_dispersion: a mass NaN", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, band_m_nan, band_k, 1.0);) \
    X(M, disp_k_neg, "grn_bands_dispersion: a spring -1", GRN_EDOMAIN, ERR_NONE, return band_disp(fx, 2, band_m, band_k_neg, 1.0);) \
    X(M, disp_k_zero, "grn_bands_dispersion: a spring 0", GRN_EDOMAIN, ERR_NONE, return band_disp(fx, 2, band_m, band_k_zero, 1.0);) \
    X(M, disp_k_inf, "grn_bands_dispersion: a spring +inf", GRN_EINVAL, ERR_NONE, return band_disp(fx, 2, band_m, band_k_inf, 1.0);) \
    X(M, edges_p0, "grn_bands_edges: p 0", GRN_EINVAL, ERR_NONE, return band_edges(fx, 0, band_m, band_k);) \
    X(M, edges_lower_null, "grn_bands_edges: lower NULL", GRN_EINVAL, ERR_NONE, \
      return grn_bands_edges(2, band_m, band_k, NULL, fx->out.arr[1]);) \
    X(M, edges_upper_null, "grn_bands_edges: upper NULL", GRN_EINVAL, ERR_NONE, \
      return grn_bands_edges(2, band_m, band_k, fx->out.arr[0], NULL);) \
    X(M, edges_mass_zero, "grn_bands_edges: a mass 0", GRN_EDOMAIN, ERR_NONE, return band_edges(fx, 2, band_m_zero, band_k);) \
    X(M, edges_k_nan, "grn_bands_edges: a spring +inf", GRN_EINVAL, ERR_NONE, return band_edges(fx, 2, band_m, band_k_inf);)

MODULE_TEST(BANDS, valid_bands)

/* ------------------------------------------------------------------------ */
/* spectrum.h                                                               */

/* FFT of the first n entries of the output arrays, with entry `at` of the
 * real part set to `value` during the call and restored afterwards (a
 * failing call must change nothing else). */
static int fft_with(fixture *fx, size_t n, size_t at, double value, grn_spectrum_direction dir)
{
    const double saved = fx->out.arr[0][at];
    fx->out.arr[0][at] = value;
    const int rc = grn_spectrum_fft(n, fx->out.arr[0], fx->out.arr[1], dir);
    fx->out.arr[0][at] = saved;
    return rc;
}

static const double dft_t[4] = {0.0, 0.1, 0.2, 0.3}, dft_x[4] = {1.0, 0.0, -1.0, 0.0};
static const double dft_t_flat[4] = {0.0, 0.1, 0.1, 0.3}, dft_t_back[4] = {0.0, 0.2, 0.1, 0.3};
static const double dft_t_nan[4] = {0.0, NAN, 0.2, 0.3}, dft_x_inf[4] = {1.0, INFINITY, 0.0, 0.0};
static const double dft_w[2] = {0.0, 15.7}, dft_w_neg[2] = {1.0, -1.0}, dft_w_nan[2] = {NAN, 1.0};
static const double dft_t_late[4] = {1.0, 2.0, 3.0, 4.0};
static const double dft_w_huge[2] = {1.0, DBL_MAX}, dft_x_huge[4] = {1.0, DBL_MAX / 4.0, 0.0, 0.0};

static int dft_case(fixture *fx, size_t n, const double *t, const double *x, grn_spectrum_window w,
                    size_t nw, const double *omega)
{
    return grn_spectrum_dft(n, t, x, w, nw, omega, fx->out.arr[0], fx->out.arr[1]);
}

static int valid_spectrum(fixture *fx)
{
    double re[6] = {1, 2, 3, 4, 5, 6}, im[6] = {0}, a[2], p[2];
    (void)fx;
    const int rc = grn_spectrum_fft(6, re, im, GRN_SPECTRUM_FORWARD);
    return rc == GRN_OK ? grn_spectrum_dft(4, dft_t, dft_x, GRN_SPECTRUM_HANN, 2, dft_w, a, p) : rc;
}

#define SPECTRUM_CASES(X, M)                                                   \
    X(M, fft_n0, "grn_spectrum_fft: n 0", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_fft(0, fx->out.arr[0], fx->out.arr[1], GRN_SPECTRUM_FORWARD);) \
    X(M, fft_re_null, "grn_spectrum_fft: re NULL", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_fft(8, NULL, fx->out.arr[1], GRN_SPECTRUM_FORWARD);) \
    X(M, fft_im_null, "grn_spectrum_fft: im NULL", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_fft(8, fx->out.arr[0], NULL, GRN_SPECTRUM_FORWARD);) \
    X(M, fft_same, "grn_spectrum_fft: re and im the same array", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_fft(8, fx->out.arr[0], fx->out.arr[0], GRN_SPECTRUM_FORWARD);) \
    X(M, fft_direction, "grn_spectrum_fft: direction 2", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_fft(8, fx->out.arr[0], fx->out.arr[1], (grn_spectrum_direction)2);) \
    X(M, fft_nan, "grn_spectrum_fft: a NaN value (length 8: in place, radix 2)", GRN_EINVAL, ERR_NONE, \
      return fft_with(fx, 8, 7, NAN, GRN_SPECTRUM_FORWARD);) \
    X(M, fft_inf, "grn_spectrum_fft: a +inf value (length 12: Bluestein)", GRN_EINVAL, ERR_NONE, \
      return fft_with(fx, 12, 11, INFINITY, GRN_SPECTRUM_INVERSE);) \
    X(M, fft_huge, "grn_spectrum_fft: a value DBL_MAX / 8 (a sum could overflow)", GRN_EDOMAIN, ERR_NONE, \
      return fft_with(fx, 8, 2, DBL_MAX / 8.0, GRN_SPECTRUM_FORWARD);) \
    X(M, fft_huge_bluestein, "grn_spectrum_fft: a value DBL_MAX / 100 at length 12", GRN_EDOMAIN, ERR_NONE, \
      return fft_with(fx, 12, 0, -DBL_MAX / 100.0, GRN_SPECTRUM_FORWARD);) \
    X(M, dft_n1, "grn_spectrum_dft: n 1", GRN_EINVAL, ERR_NONE, return dft_case(fx, 1, dft_t, dft_x, GRN_SPECTRUM_HANN, 2, dft_w);) \
    X(M, dft_t_null, "grn_spectrum_dft: t NULL", GRN_EINVAL, ERR_NONE, return dft_case(fx, 4, NULL, dft_x, GRN_SPECTRUM_HANN, 2, dft_w);) \
    X(M, dft_x_null, "grn_spectrum_dft: x NULL", GRN_EINVAL, ERR_NONE, return dft_case(fx, 4, dft_t, NULL, GRN_SPECTRUM_HANN, 2, dft_w);) \
    X(M, dft_w_null, "grn_spectrum_dft: omega NULL", GRN_EINVAL, ERR_NONE, return dft_case(fx, 4, dft_t, dft_x, GRN_SPECTRUM_HANN, 2, NULL);) \
    X(M, dft_nw0, "grn_spectrum_dft: n_omega 0", GRN_EINVAL, ERR_NONE, return dft_case(fx, 4, dft_t, dft_x, GRN_SPECTRUM_HANN, 0, dft_w);) \
    X(M, dft_outs_null, "grn_spectrum_dft: amplitude and phase NULL", GRN_EINVAL, ERR_NONE, \
      return grn_spectrum_dft(4, dft_t, dft_x, GRN_SPECTRUM_HANN, 2, dft_w, NULL, NULL);) \
    X(M, dft_window, "grn_spectrum_dft: window 2", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t, dft_x, (grn_spectrum_window)2, 2, dft_w);) \
    X(M, dft_t_equal, "grn_spectrum_dft: two equal times", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t_flat, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w);) \
    X(M, dft_t_back, "grn_spectrum_dft: times decreasing", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t_back, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w);) \
    X(M, dft_t_nan, "grn_spectrum_dft: a time NaN", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t_nan, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w);) \
    X(M, dft_x_inf, "grn_spectrum_dft: a value +inf", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t, dft_x_inf, GRN_SPECTRUM_RECTANGULAR, 2, dft_w);) \
    X(M, dft_omega_nan, "grn_spectrum_dft: an omega NaN", GRN_EINVAL, ERR_NONE, \
      return dft_case(fx, 4, dft_t, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w_nan);) \
    X(M, dft_omega_neg, "grn_spectrum_dft: an omega -1", GRN_EDOMAIN, ERR_NONE, \
      return dft_case(fx, 4, dft_t, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w_neg);) \
    X(M, dft_omega_t, "grn_spectrum_dft: omega DBL_MAX at t = 4 s (omega t overflows)", GRN_EDOMAIN, ERR_NONE, \
      return dft_case(fx, 4, dft_t_late, dft_x, GRN_SPECTRUM_RECTANGULAR, 2, dft_w_huge);) \
    X(M, dft_x_huge, "grn_spectrum_dft: a value DBL_MAX / 4", GRN_EDOMAIN, ERR_NONE, \
      return dft_case(fx, 4, dft_t, dft_x_huge, GRN_SPECTRUM_HANN, 2, dft_w);)

MODULE_TEST(SPECTRUM, valid_spectrum)

/* ------------------------------------------------------------------------ */
/* linchain.h                                                               */

static const double lc_m[4] = {1e-3, 1e-3, 2e-3, 1e-3}, lc_k[3] = {1e6, 2e6, 1e6};
static const double lc_c[3] = {0.1, 0.1, 0.2}, lc_neg[3] = {1e6, -1.0, 1e6};
static const double lc_nan[5] = {1e-3, NAN, 1e-3, 1e-3, 1e-3}, lc_zero[5] = {1e-3, 0.0, 1e-3, 1e-3, 1e-3};
static const double lc_overlap[5] = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6};

static grn_linchain lc_chain(void)
{
    grn_linchain c = GRN_LINCHAIN_INIT;
    c.n = 4;
    c.mass = lc_m;
    c.stiffness = lc_k;
    c.damping = lc_c;
    c.wall_stiffness[0] = 1e6;
    return c;
}

static int lc_modes(fixture *fx, grn_linchain c, size_t first, size_t count)
{
    return grn_linchain_modes(&c, first, count, fx->out.arr[0], fx->out.arr[1]);
}

static int lc_response(fixture *fx, grn_linchain c, double omega, grn_linchain_drive d, size_t g,
                       double a)
{
    return grn_linchain_response(&c, omega, d, g, a, fx->out.arr[0], fx->out.arr[1]);
}

static int valid_linchain(fixture *fx)
{
    const grn_linchain c = lc_chain();
    double w[4], x[16], re[4], im[4], k2;
    (void)fx;
    int rc = grn_linchain_modes(&c, 0, 4, w, x);
    if (rc == GRN_OK)
        rc = grn_linchain_response(&c, 1e4, GRN_LINCHAIN_DISPLACEMENT, 0, 1e-9, re, im);
    return rc == GRN_OK ? grn_linchain_hertz_stiffness(GRN_PAPER_HERTZ_K, 10.0, &k2) : rc;
}

#define LC_WITH(field, value, call)                                            \
    grn_linchain c = lc_chain();                                               \
    c.field = value;                                                           \
    return call;

#define LINCHAIN_CASES(X, M)                                                   \
    X(M, k2_k_nan, "grn_linchain_hertz_stiffness: k NaN", GRN_EINVAL, ERR_NONE, return grn_linchain_hertz_stiffness(NAN, 10.0, &fx->out.d[0]);) \
    X(M, k2_f0_inf, "grn_linchain_hertz_stiffness: f0 +inf", GRN_EINVAL, ERR_NONE, return grn_linchain_hertz_stiffness(1e9, INFINITY, &fx->out.d[0]);) \
    X(M, k2_out_null, "grn_linchain_hertz_stiffness: k2 NULL", GRN_EINVAL, ERR_NONE, return grn_linchain_hertz_stiffness(1e9, 10.0, NULL);) \
    X(M, k2_k_zero, "grn_linchain_hertz_stiffness: k 0", GRN_EDOMAIN, ERR_NONE, return grn_linchain_hertz_stiffness(0.0, 10.0, &fx->out.d[0]);) \
    X(M, k2_k_neg, "grn_linchain_hertz_stiffness: k -1", GRN_EDOMAIN, ERR_NONE, return grn_linchain_hertz_stiffness(-1.0, 10.0, &fx->out.d[0]);) \
    X(M, k2_f0_neg, "grn_linchain_hertz_stiffness: f0 -1", GRN_EDOMAIN, ERR_NONE, return grn_linchain_hertz_stiffness(1e9, -1.0, &fx->out.d[0]);) \
    X(M, k2_overflow, "grn_linchain_hertz_stiffness: k and f0 DBL_MAX (K2 overflows)", GRN_EDOMAIN, ERR_NONE, \
      return grn_linchain_hertz_stiffness(DBL_MAX, DBL_MAX, &fx->out.d[0]);) \
    X(M, modes_null, "grn_linchain_modes: chain NULL", GRN_EINVAL, ERR_NONE, \
      return grn_linchain_modes(NULL, 0, 1, fx->out.arr[0], fx->out.arr[1]);) \
    X(M, modes_size, "grn_linchain_modes: struct_size 0", GRN_EVERSION, ERR_NONE, LC_WITH(struct_size, 0, lc_modes(fx, c, 0, 4))) \
    X(M, modes_n0, "grn_linchain_modes: n 0", GRN_EINVAL, ERR_NONE, LC_WITH(n, 0, lc_modes(fx, c, 0, 1))) \
    X(M, modes_mass_null, "grn_linchain_modes: mass NULL", GRN_EINVAL, ERR_NONE, LC_WITH(mass, NULL, lc_modes(fx, c, 0, 4))) \
    X(M, modes_k_null, "grn_linchain_modes: stiffness NULL with n 4", GRN_EINVAL, ERR_NONE, LC_WITH(stiffness, NULL, lc_modes(fx, c, 0, 4))) \
    X(M, modes_mass_nan, "grn_linchain_modes: a mass NaN", GRN_EINVAL, ERR_NONE, LC_WITH(mass, lc_nan, lc_modes(fx, c, 0, 4))) \
    X(M, modes_mass_zero, "grn_linchain_modes: a mass 0", GRN_EDOMAIN, ERR_NONE, LC_WITH(mass, lc_zero, lc_modes(fx, c, 0, 4))) \
    X(M, modes_k_neg, "grn_linchain_modes: a spring -1", GRN_EDOMAIN, ERR_NONE, LC_WITH(stiffness, lc_neg, lc_modes(fx, c, 0, 4))) \
    X(M, modes_c_neg, "grn_linchain_modes: a dashpot -1", GRN_EDOMAIN, ERR_NONE, LC_WITH(damping, lc_neg, lc_modes(fx, c, 0, 4))) \
    X(M, modes_c_nan, "grn_linchain_modes: a dashpot NaN", GRN_EINVAL, ERR_NONE, LC_WITH(damping, lc_nan, lc_modes(fx, c, 0, 4))) \
    X(M, modes_wall_nan, "grn_linchain_modes: wall stiffness NaN", GRN_EINVAL, ERR_NONE, LC_WITH(wall_stiffness[1], NAN, lc_modes(fx, c, 0, 4))) \
    X(M, modes_wall_neg, "grn_linchain_modes: wall stiffness -1", GRN_EDOMAIN, ERR_NONE, LC_WITH(wall_stiffness[0], -1.0, lc_modes(fx, c, 0, 4))) \
    X(M, modes_wall_c_neg, "grn_linchain_modes: wall damping -1", GRN_EDOMAIN, ERR_NONE, LC_WITH(wall_damping[1], -1.0, lc_modes(fx, c, 0, 4))) \
    X(M, modes_count0, "grn_linchain_modes: count 0", GRN_EINVAL, ERR_NONE, return lc_modes(fx, lc_chain(), 0, 0);) \
    X(M, modes_omega_null, "grn_linchain_modes: omega NULL", GRN_EINVAL, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_modes(&c, 0, 4, NULL, fx->out.arr[1]);) \
    X(M, modes_past_end, "grn_linchain_modes: first 2 + count 3 > n 4", GRN_ERANGE, ERR_NONE, return lc_modes(fx, lc_chain(), 2, 3);) \
    X(M, modes_first_big, "grn_linchain_modes: first SIZE_MAX", GRN_ERANGE, ERR_NONE, return lc_modes(fx, lc_chain(), SIZE_MAX, 1);) \
    X(M, resp_null, "grn_linchain_response: chain NULL", GRN_EINVAL, ERR_NONE, \
      return grn_linchain_response(NULL, 1.0, GRN_LINCHAIN_FORCE, 0, 1.0, fx->out.arr[0], fx->out.arr[1]);) \
    X(M, resp_size, "grn_linchain_response: struct_size 0", GRN_EVERSION, ERR_NONE, \
      LC_WITH(struct_size, 0, lc_response(fx, c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0))) \
    X(M, resp_mass_zero, "grn_linchain_response: a mass 0", GRN_EDOMAIN, ERR_NONE, \
      LC_WITH(mass, lc_zero, lc_response(fx, c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0))) \
    X(M, resp_re_null, "grn_linchain_response: re NULL", GRN_EINVAL, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_response(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, NULL, fx->out.arr[1]);) \
    X(M, resp_im_null, "grn_linchain_response: im NULL", GRN_EINVAL, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_response(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, fx->out.arr[0], NULL);) \
    X(M, resp_omega_nan, "grn_linchain_response: omega NaN", GRN_EINVAL, ERR_NONE, \
      return lc_response(fx, lc_chain(), NAN, GRN_LINCHAIN_FORCE, 0, 1.0);) \
    X(M, resp_omega_neg, "grn_linchain_response: omega -1", GRN_EDOMAIN, ERR_NONE, \
      return lc_response(fx, lc_chain(), -1.0, GRN_LINCHAIN_FORCE, 0, 1.0);) \
    X(M, resp_drive, "grn_linchain_response: drive 2", GRN_EINVAL, ERR_NONE, \
      return lc_response(fx, lc_chain(), 1e4, (grn_linchain_drive)2, 0, 1.0);) \
    X(M, resp_grain, "grn_linchain_response: grain 4 of 4", GRN_ERANGE, ERR_NONE, \
      return lc_response(fx, lc_chain(), 1e4, GRN_LINCHAIN_FORCE, 4, 1.0);) \
    X(M, resp_amp_inf, "grn_linchain_response: amplitude +inf", GRN_EINVAL, ERR_NONE, \
      return lc_response(fx, lc_chain(), 1e4, GRN_LINCHAIN_DISPLACEMENT, 0, INFINITY);) \
    X(M, resp_resonance, "grn_linchain_response: a one-grain undamped chain at its resonance", GRN_EDOMAIN, ERR_NONE, \
      static const double one = 1.0; grn_linchain c = GRN_LINCHAIN_INIT; c.n = 1; c.mass = &one; c.wall_stiffness[0] = 4.0; \
      return lc_response(fx, c, 2.0, GRN_LINCHAIN_FORCE, 0, 1.0);) \
    X(M, nl_null, "grn_linchain_nonlinear_error: chain NULL", GRN_EINVAL, ERR_NONE, \
      return grn_linchain_nonlinear_error(NULL, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, lc_overlap, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_overlap_null, "grn_linchain_nonlinear_error: overlap NULL", GRN_EINVAL, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_nonlinear_error(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, NULL, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_overlap_nan, "grn_linchain_nonlinear_error: an overlap NaN", GRN_EINVAL, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_nonlinear_error(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, lc_nan, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_overlap_zero, "grn_linchain_nonlinear_error: an overlap 0", GRN_EDOMAIN, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_nonlinear_error(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, lc_zero, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_size, "grn_linchain_nonlinear_error: struct_size 0", GRN_EVERSION, ERR_NONE, \
      grn_linchain c = lc_chain(); c.struct_size = 0; return grn_linchain_nonlinear_error(&c, 1e4, GRN_LINCHAIN_FORCE, 0, 1.0, lc_overlap, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_grain, "grn_linchain_nonlinear_error: grain 4 of 4", GRN_ERANGE, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_nonlinear_error(&c, 1e4, GRN_LINCHAIN_FORCE, 4, 1.0, lc_overlap, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, nl_omega_neg, "grn_linchain_nonlinear_error: omega -1", GRN_EDOMAIN, ERR_NONE, \
      const grn_linchain c = lc_chain(); return grn_linchain_nonlinear_error(&c, -1.0, GRN_LINCHAIN_FORCE, 0, 1.0, lc_overlap, &fx->out.d[0], &fx->out.d[1]);)

MODULE_TEST(LINCHAIN, valid_linchain)

/* ------------------------------------------------------------------------ */
/* equilibrium.h                                                            */

/* grn_equilibrium_solve() on the fixture's chain with options o. */
static int eq_solve(fixture *fx, grn_equilibrium_options o)
{
    grn_equilibrium_report rep;
    return grn_equilibrium_solve(fx->net, &o, fx->out.arr[0], &rep);
}

static const double eq_nan_force[16] = {0.0, NAN};
static const double eq_push[16] = {1.0, 0.0};

static int valid_equilibrium(fixture *fx)
{
    /* the chain's last grain pushed toward a wall-less first: it escapes
     * along with the rest (no equilibrium), reported as such */
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = eq_push;
    double u[16];
    const int rc = grn_equilibrium_solve(fx->net, &o, u, NULL);
    return rc == GRN_EDOMAIN ? GRN_OK : GRN_EINVAL;
}

#define EQ_WITH(field, value)                                                  \
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;                  \
    o.field = value;                                                           \
    return eq_solve(fx, o);

#define EQUILIBRIUM_CASES(X, M)                                                \
    X(M, solve_net_null, "grn_equilibrium_solve: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_solve(NULL, NULL, fx->out.arr[0], NULL);) \
    X(M, solve_u_null, "grn_equilibrium_solve: u NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_solve(fx->net, NULL, NULL, NULL);) \
    X(M, solve_size, "grn_equilibrium_solve: struct_size 0", GRN_EVERSION, ERR_NONE, EQ_WITH(struct_size, 0)) \
    X(M, solve_model, "grn_equilibrium_solve: model 7", GRN_EINVAL, ERR_NONE, EQ_WITH(model, (grn_model)7)) \
    X(M, solve_tol_zero, "grn_equilibrium_solve: tolerance 0", GRN_EINVAL, ERR_NONE, EQ_WITH(tolerance, 0.0)) \
    X(M, solve_tol_nan, "grn_equilibrium_solve: tolerance NaN", GRN_EINVAL, ERR_NONE, EQ_WITH(tolerance, NAN)) \
    X(M, solve_iter_zero, "grn_equilibrium_solve: max_iterations 0", GRN_EINVAL, ERR_NONE, EQ_WITH(max_iterations, 0u)) \
    X(M, solve_accel_inf, "grn_equilibrium_solve: body acceleration +inf", GRN_EINVAL, ERR_NONE, EQ_WITH(body_accel[1], INFINITY)) \
    X(M, solve_force_nan, "grn_equilibrium_solve: a force NaN", GRN_EINVAL, ERR_NONE, EQ_WITH(force, eq_nan_force)) \
    X(M, solve_escape, "grn_equilibrium_solve: a free chain pushed (no equilibrium)", GRN_EDOMAIN, ERR_NONE, EQ_WITH(force, eq_push)) \
    X(M, solve_mechanism, "grn_equilibrium_solve: an unloaded free chain (a mechanism)", GRN_EUNSTABLE, ERR_NONE, \
      return grn_equilibrium_solve(fx->net, NULL, fx->out.arr[0], NULL);) \
    X(M, solve_empty, "grn_equilibrium_solve: an empty network", GRN_EINVAL, ERR_NONE, \
      grn_network *empty = NULL; int rc = grn_network_create(&empty); \
      if (rc == GRN_OK) rc = grn_equilibrium_solve(empty, NULL, fx->out.arr[0], NULL); \
      grn_network_destroy(empty); return rc;) \
    X(M, start_sim_null, "grn_equilibrium_start: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_start(NULL, fx->net, NULL, fx->out.arr[0]);) \
    X(M, start_net_null, "grn_equilibrium_start: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_start(fx->sim, NULL, NULL, fx->out.arr[0]);) \
    X(M, start_u_null, "grn_equilibrium_start: u NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_start(fx->sim, fx->net, NULL, NULL);) \
    X(M, start_model, "grn_equilibrium_start: options of the planar model on an axial simulation", GRN_EINVAL, ERR_SIM, \
      grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT; o.model = GRN_MODEL_PLANAR; \
      static const double u[16]; return grn_equilibrium_start(fx->sim, fx->net, &o, u);) \
    X(M, start_other_net, "grn_equilibrium_start: the Y's network on the chain's simulation", GRN_EINVAL, ERR_SIM, \
      static const double u[2 * 1000]; return grn_equilibrium_start(fx->sim, fx->ynet, NULL, u);) \
    X(M, start_size, "grn_equilibrium_start: struct_size 0", GRN_EVERSION, ERR_SIM, \
      grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT; o.struct_size = 0; \
      static const double u[16]; return grn_equilibrium_start(fx->sim, fx->net, &o, u);) \
    X(M, dofs_count_null, "grn_equilibrium_dofs: count NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_dofs(fx->net, NULL, NULL, fx->out.z, fx->out.d);) \
    X(M, dofs_net_null, "grn_equilibrium_dofs: net NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_dofs(NULL, NULL, &fx->out.z[0], NULL, NULL);) \
    X(M, dofs_size, "grn_equilibrium_dofs: struct_size 0", GRN_EVERSION, ERR_NONE, \
      grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT; o.struct_size = 0; \
      return grn_equilibrium_dofs(fx->net, &o, &fx->out.z[0], NULL, NULL);) \
    X(M, stiff_u_null, "grn_equilibrium_stiffness: u NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_stiffness(fx->net, NULL, NULL, fx->out.arr[0]);) \
    X(M, stiff_k_null, "grn_equilibrium_stiffness: K NULL", GRN_EINVAL, ERR_NONE, \
      static const double u[16]; return grn_equilibrium_stiffness(fx->net, NULL, u, NULL);) \
    X(M, stiff_u_nan, "grn_equilibrium_stiffness: a displacement NaN", GRN_EINVAL, ERR_NONE, \
      static const double u[16] = {NAN}; static double k[64]; return grn_equilibrium_stiffness(fx->net, NULL, u, k);) \
    X(M, stiff_model, "grn_equilibrium_stiffness: model 7", GRN_EINVAL, ERR_NONE, \
      grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT; o.model = (grn_model)7; \
      static const double u[16]; static double k[64]; return grn_equilibrium_stiffness(fx->net, &o, u, k);) \
    X(M, modes_omega_null, "grn_equilibrium_modes: omega NULL", GRN_EINVAL, ERR_NONE, \
      static const double u[16]; return grn_equilibrium_modes(fx->net, NULL, u, NULL, NULL);) \
    X(M, modes_u_null, "grn_equilibrium_modes: u NULL", GRN_EINVAL, ERR_NONE, \
      return grn_equilibrium_modes(fx->net, NULL, NULL, fx->out.arr[0], NULL);) \
    X(M, modes_no_dofs, "grn_equilibrium_modes: a network of one fixed grain", GRN_EDOMAIN, ERR_NONE, \
      grn_network *one = NULL; const double x[2] = {0.0, 0.0}; int rc = grn_network_create(&one); \
      if (rc == GRN_OK) rc = grn_network_add_grain(one, 1.0, 1.0, x, NULL, NULL); \
      if (rc == GRN_OK) rc = grn_network_fix_grain(one, 0); \
      static const double u[2]; if (rc == GRN_OK) rc = grn_equilibrium_modes(one, NULL, u, fx->out.arr[0], NULL); \
      grn_network_destroy(one); return rc;)

MODULE_TEST(EQUILIBRIUM, valid_equilibrium)
/* solitary.h                                                               */

/* grn_solitary_create() with one option changed. */
#define SOL_WITH(field, value)                                                 \
    grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;                        \
    o.field = value;                                                           \
    grn_solitary *w = NULL;                                                    \
    const int rc = grn_solitary_create(&w, &o);                                \
    grn_solitary_destroy(w);                                                   \
    return rc;

/* Call f on a default (Hertz) profile. */
static int with_profile(fixture *fx, int (*f)(fixture *fx, const grn_solitary *w))
{
    grn_solitary *w = NULL;
    int rc = grn_solitary_create(&w, NULL);
    if (rc == GRN_OK)
        rc = f(fx, w);
    grn_solitary_destroy(w);
    return rc;
}

static int sol_info_size0(fixture *fx, const grn_solitary *w)
{
    (void)fx;
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    info.struct_size = 0;
    return grn_solitary_get_info(w, &info);
}
static int sol_info_null(fixture *fx, const grn_solitary *w)
{
    (void)fx;
    return grn_solitary_get_info(w, NULL);
}
static int sol_sample_nan(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_sample(w, NAN, &fx->out.d[0], &fx->out.d[1]);
}
static int sol_sample_inf(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_sample(w, -INFINITY, &fx->out.d[0], NULL);
}
static int sol_scale_mass0(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_scale(w, 0.0, 1e9, 1.0, &fx->out.d[0], &fx->out.d[1]);
}
static int sol_scale_k_nan(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_scale(w, MASS, NAN, 1.0, &fx->out.d[0], &fx->out.d[1]);
}
static int sol_scale_v_neg(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_scale(w, MASS, 1e9, -1.0, &fx->out.d[0], &fx->out.d[1]);
}
static int sol_scale_overflow(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_scale(w, 1.0, 1e-300, DBL_MAX, &fx->out.d[0], &fx->out.d[1]);
}
static int sol_speed_null(fixture *fx, const grn_solitary *w)
{
    (void)fx;
    return grn_solitary_speed(w, MASS, 1e9, 1.0, NULL);
}
static int sol_speed_v_inf(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_speed(w, MASS, 1e9, INFINITY, &fx->out.d[0]);
}
static int sol_place_chain5(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_place(w, fx->sim, 5, 3.0, GRN_SOLITARY_TOWARD_LAST, 1.0);
}
static int sol_place_center_nan(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_place(w, fx->sim, fx->chain, NAN, GRN_SOLITARY_TOWARD_LAST, 1.0);
}
static int sol_place_direction0(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_place(w, fx->sim, fx->chain, 3.0, (grn_solitary_direction)0, 1.0);
}
static int sol_place_v_zero(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_place(w, fx->sim, fx->chain, 3.0, GRN_SOLITARY_TOWARD_FIRST, 0.0);
}
static int sol_place_short(fixture *fx, const grn_solitary *w)
{
    return grn_solitary_place(w, fx->sim, fx->chain, 3.5, GRN_SOLITARY_TOWARD_LAST, 1.0);
}
static int sol_place_sim_null(fixture *fx, const grn_solitary *w)
{
    (void)fx;
    return grn_solitary_place(w, NULL, 0, 3.0, GRN_SOLITARY_TOWARD_LAST, 1.0);
}

static int valid_solitary(fixture *fx)
{
    grn_solitary *w = NULL;
    int rc = grn_solitary_create(&w, NULL);
    if (rc == GRN_OK)
        rc = grn_solitary_sample(w, 0.5, &fx->out.d[0], &fx->out.d[1]);
    grn_solitary_destroy(w);
    return rc;
}

#define SOLITARY_CASES(X, M)                                                   \
    X(M, create_out_null, "grn_solitary_create: out NULL", GRN_EINVAL, ERR_NONE, return grn_solitary_create(NULL, NULL);) \
    X(M, create_size0, "grn_solitary_create: struct_size 0", GRN_EVERSION, ERR_NONE, SOL_WITH(struct_size, 0)) \
    X(M, create_p_one, "grn_solitary_create: exponent 1 (no solitary wave)", GRN_EINVAL, ERR_NONE, SOL_WITH(exponent, 1.0)) \
    X(M, create_p_nan, "grn_solitary_create: exponent NaN", GRN_EINVAL, ERR_NONE, SOL_WITH(exponent, NAN)) \
    X(M, create_p_big, "grn_solitary_create: exponent 17", GRN_EINVAL, ERR_NONE, SOL_WITH(exponent, 17.0)) \
    X(M, create_ppg_odd, "grn_solitary_create: points_per_grain 5", GRN_EINVAL, ERR_NONE, SOL_WITH(points_per_grain, 5u)) \
    X(M, create_ppg_two, "grn_solitary_create: points_per_grain 2", GRN_EINVAL, ERR_NONE, SOL_WITH(points_per_grain, 2u)) \
    X(M, create_ppg_big, "grn_solitary_create: points_per_grain 2048", GRN_EINVAL, ERR_NONE, SOL_WITH(points_per_grain, 2048u)) \
    X(M, create_half_one, "grn_solitary_create: half_width 1", GRN_EINVAL, ERR_NONE, SOL_WITH(half_width, 1u)) \
    X(M, create_half_big, "grn_solitary_create: half_width 257", GRN_EINVAL, ERR_NONE, SOL_WITH(half_width, 257u)) \
    X(M, create_half_short, "grn_solitary_create: half_width 2 (the Hertz tails do not fit)", GRN_EDOMAIN, ERR_NONE, SOL_WITH(half_width, 2u)) \
    X(M, create_ppg_coarse, "grn_solitary_create: points_per_grain 4 (f(R) not resolved)", GRN_EDOMAIN, ERR_NONE, SOL_WITH(points_per_grain, 4u)) \
    X(M, create_tol_nan, "grn_solitary_create: tolerance NaN", GRN_EINVAL, ERR_NONE, SOL_WITH(tolerance, NAN)) \
    X(M, create_tol_small, "grn_solitary_create: tolerance 1e-16", GRN_EINVAL, ERR_NONE, SOL_WITH(tolerance, 1e-16)) \
    X(M, create_tol_big, "grn_solitary_create: tolerance 1e-5", GRN_EINVAL, ERR_NONE, SOL_WITH(tolerance, 1e-5)) \
    X(M, create_iter0, "grn_solitary_create: max_iterations 0", GRN_EINVAL, ERR_NONE, SOL_WITH(max_iterations, 0u)) \
    X(M, create_iter1, "grn_solitary_create: max_iterations 1 (not converged)", GRN_EUNSTABLE, ERR_NONE, SOL_WITH(max_iterations, 1u)) \
    X(M, destroy_null, "grn_solitary_destroy: NULL is a no-op", GRN_OK, ERR_NONE, grn_solitary_destroy(NULL); return GRN_OK;) \
    X(M, info_w_null, "grn_solitary_get_info: w NULL", GRN_EINVAL, ERR_NONE, \
      grn_solitary_info i = GRN_SOLITARY_INFO_INIT; return grn_solitary_get_info(NULL, &i);) \
    X(M, info_null, "grn_solitary_get_info: info NULL", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_info_null);) \
    X(M, info_size0, "grn_solitary_get_info: struct_size 0", GRN_EVERSION, ERR_NONE, return with_profile(fx, sol_info_size0);) \
    X(M, sample_null, "grn_solitary_sample: w NULL", GRN_EINVAL, ERR_NONE, return grn_solitary_sample(NULL, 0.0, &fx->out.d[0], NULL);) \
    X(M, sample_nan, "grn_solitary_sample: offset NaN", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_sample_nan);) \
    X(M, sample_inf, "grn_solitary_sample: offset -inf", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_sample_inf);) \
    X(M, scale_null, "grn_solitary_scale: w NULL", GRN_EINVAL, ERR_NONE, \
      return grn_solitary_scale(NULL, MASS, 1e9, 1.0, &fx->out.d[0], &fx->out.d[1]);) \
    X(M, scale_mass0, "grn_solitary_scale: mass 0", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_scale_mass0);) \
    X(M, scale_k_nan, "grn_solitary_scale: k NaN", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_scale_k_nan);) \
    X(M, scale_v_neg, "grn_solitary_scale: v_peak -1", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_scale_v_neg);) \
    X(M, scale_overflow, "grn_solitary_scale: v_peak DBL_MAX, k 1e-300 (a overflows)", GRN_EDOMAIN, ERR_NONE, \
      return with_profile(fx, sol_scale_overflow);) \
    X(M, speed_w_null, "grn_solitary_speed: w NULL", GRN_EINVAL, ERR_NONE, return grn_solitary_speed(NULL, MASS, 1e9, 1.0, &fx->out.d[0]);) \
    X(M, speed_out_null, "grn_solitary_speed: out NULL", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_speed_null);) \
    X(M, speed_v_inf, "grn_solitary_speed: v_peak +inf", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_speed_v_inf);) \
    X(M, place_sim_null, "grn_solitary_place: sim NULL", GRN_EINVAL, ERR_NONE, return with_profile(fx, sol_place_sim_null);) \
    X(M, place_w_null, "grn_solitary_place: w NULL", GRN_EINVAL, ERR_SIM, \
      return grn_solitary_place(NULL, fx->sim, fx->chain, 3.0, GRN_SOLITARY_TOWARD_LAST, 1.0);) \
    X(M, place_chain5, "grn_solitary_place: chain 5", GRN_ERANGE, ERR_SIM, return with_profile(fx, sol_place_chain5);) \
    X(M, place_center_nan, "grn_solitary_place: center NaN", GRN_EINVAL, ERR_SIM, return with_profile(fx, sol_place_center_nan);) \
    X(M, place_direction0, "grn_solitary_place: direction 0", GRN_EINVAL, ERR_SIM, return with_profile(fx, sol_place_direction0);) \
    X(M, place_v_zero, "grn_solitary_place: v_peak 0", GRN_EINVAL, ERR_SIM, return with_profile(fx, sol_place_v_zero);) \
    X(M, place_short, "grn_solitary_place: a 6-grain chain (the tails do not fit)", GRN_EDOMAIN, ERR_SIM, \
      return with_profile(fx, sol_place_short);) \
    X(M, launch_sim_null, "grn_solitary_launch: sim NULL", GRN_EINVAL, ERR_NONE, \
      return grn_solitary_launch(NULL, 0, 3.0, GRN_SOLITARY_TOWARD_LAST, 1.0);) \
    X(M, launch_chain5, "grn_solitary_launch: chain 5", GRN_ERANGE, ERR_SIM, \
      return grn_solitary_launch(fx->sim, 5, 3.0, GRN_SOLITARY_TOWARD_LAST, 1.0);) \
    X(M, launch_direction2, "grn_solitary_launch: direction 2", GRN_EINVAL, ERR_SIM, \
      return grn_solitary_launch(fx->sim, fx->chain, 3.0, (grn_solitary_direction)2, 1.0);) \
    X(M, launch_v_nan, "grn_solitary_launch: v_peak NaN", GRN_EINVAL, ERR_SIM, \
      return grn_solitary_launch(fx->sim, fx->chain, 3.0, GRN_SOLITARY_TOWARD_LAST, NAN);) \
    X(M, launch_center_inf, "grn_solitary_launch: center +inf", GRN_EINVAL, ERR_SIM, \
      return grn_solitary_launch(fx->sim, fx->chain, INFINITY, GRN_SOLITARY_TOWARD_LAST, 1.0);) \
    X(M, launch_short, "grn_solitary_launch: a 6-grain chain (the tails do not fit)", GRN_EDOMAIN, ERR_SIM, \
      return grn_solitary_launch(fx->sim, fx->chain, 3.5, GRN_SOLITARY_TOWARD_FIRST, 1.0);)

MODULE_TEST(SOLITARY, valid_solitary)

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_STATUS),     cmocka_unit_test(test_FORCE),
        cmocka_unit_test(test_NETWORK),    cmocka_unit_test(test_CHAIN),
        cmocka_unit_test(test_INTEGRATOR), cmocka_unit_test(test_SIM),
        cmocka_unit_test(test_PROBE),      cmocka_unit_test(test_QP),
        cmocka_unit_test(test_YJUNCTION),  cmocka_unit_test(test_SCENE),
        cmocka_unit_test(test_JUNCTION),
        cmocka_unit_test(test_SWEEP),      cmocka_unit_test(test_STEPSIZE),
        cmocka_unit_test(test_EIGEN),      cmocka_unit_test(test_BANDS),
        cmocka_unit_test(test_SPECTRUM),   cmocka_unit_test(test_LINCHAIN),
        cmocka_unit_test(test_EQUILIBRIUM),
        cmocka_unit_test(test_RESTITUTION),
        cmocka_unit_test(test_TRANSMISSION),
        cmocka_unit_test(test_RESTITUTION), cmocka_unit_test(test_SOLITARY),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
