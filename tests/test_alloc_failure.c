/*
 * Allocation failure: every allocation the library makes in the main
 * scenarios (a chain with a probe, a Y measured, a sweep, the eigensolvers,
 * bands, FFT, linear chains and static equilibrium) is made to fail in
 * turn, and each time the scenario must end with
 * GRN_ENOMEM (never a crash, never another code), leave no allocation behind
 * and no half-built object (constructors give NULL).
 *
 * The program is linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,
 * --wrap=free (tests/CMakeLists.txt), so the static library's calls reach
 * the counters below; nothing in the library is compiled differently. The
 * counters are armed only while a scenario runs, so cmocka's own memory is
 * not counted.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "granular/granular.h"

void *__real_malloc(size_t size);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t size);
void __real_free(void *p);
void *__wrap_malloc(size_t size);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t size);
void __wrap_free(void *p);

/* Test-only bookkeeping (this program is single-threaded). */
static struct {
    int armed;
    unsigned long calls;   /* allocations attempted while armed */
    unsigned long fail_at; /* 1-based index of the allocation to fail; 0: none */
    long live;             /* successful allocations not yet freed */
} book;

static int should_fail(void)
{
    if (!book.armed)
        return 0;
    book.calls++;
    return book.fail_at != 0 && book.calls == book.fail_at;
}

void *__wrap_malloc(size_t size)
{
    if (should_fail())
        return NULL;
    void *p = __real_malloc(size);
    book.live += book.armed && p;
    return p;
}

void *__wrap_calloc(size_t n, size_t size)
{
    if (should_fail())
        return NULL;
    void *p = __real_calloc(n, size);
    book.live += book.armed && p;
    return p;
}

void *__wrap_realloc(void *old, size_t size)
{
    if (should_fail())
        return NULL;
    void *p = __real_realloc(old, size);
    book.live += book.armed && p && !old;
    return p;
}

void __wrap_free(void *p)
{
    book.live -= book.armed && p;
    __real_free(p);
}

typedef int (*scenario_fn)(void);

/* Run a scenario with allocation `fail_at` failing (0: none). */
static int run_armed(scenario_fn scenario, unsigned long fail_at, unsigned long *calls)
{
    memset(&book, 0, sizeof book);
    book.fail_at = fail_at;
    book.armed = 1;
    int rc = scenario();
    book.armed = 0;
    *calls = book.calls;
    return rc;
}

/* Walk every allocation of a scenario. */
static void walk(scenario_fn scenario, const char *name)
{
    unsigned long total;
    assert_int_equal(run_armed(scenario, 0, &total), GRN_OK);
    assert_int_equal(book.live, 0);
    assert_true(total > 0);
    for (unsigned long n = 1; n <= total; n++) {
        unsigned long calls;
        int rc = run_armed(scenario, n, &calls);
        if (rc != GRN_ENOMEM)
            fail_msg("%s: allocation %lu of %lu failed, the scenario returned %s", name, n,
                     total, grn_status_name(rc));
        if (book.live != 0)
            fail_msg("%s: allocation %lu failed: %ld allocations leaked", name, n, book.live);
    }
    print_message("%s: %lu allocation sites walked\n", name, total);
}

/* Every constructor must give NULL when it fails: checked inside each
 * scenario, which returns GRN_EINVAL (not GRN_ENOMEM) if one does not. */
#define EXPECT_NULL_ON_FAILURE(rc, ptr)                                        \
    do {                                                                       \
        if ((rc) != GRN_OK && (ptr) != NULL)                                   \
            return GRN_EINVAL;                                                 \
    } while (0)

/* A chain, a simulation with a trace probe, a strike, steps, energies. */
static int chain_scenario(void)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    grn_probe *probe = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 45;
    spec.region = "chain";
    size_t grains[3] = {10, 20, 30}, region;
    double e, energies[45];
    int rc = grn_network_create(&net);
    EXPECT_NULL_ON_FAILURE(rc, net);
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    if (rc == GRN_OK) {
        rc = grn_sim_create(&sim, net, NULL);
        EXPECT_NULL_ON_FAILURE(rc, sim);
    }
    if (rc == GRN_OK)
        rc = grn_sim_strike_chain(sim, 0, 1.0);
    if (rc == GRN_OK) {
        rc = grn_probe_trace_create(&probe, sim, 3, grains, 1);
        EXPECT_NULL_ON_FAILURE(rc, probe);
    }
    if (rc == GRN_OK)
        rc = grn_sim_step(sim, 2000); /* the trace grows several times */
    if (rc == GRN_OK)
        rc = grn_network_find_region(net, "chain", &region);
    if (rc == GRN_OK)
        rc = grn_probe_region_energy(sim, region, &e);
    if (rc == GRN_OK)
        rc = grn_probe_grain_energies(sim, energies);
    if (rc == GRN_OK)
        rc = grn_probe_grains_energy(sim, 3, grains, &e);
    if (rc == GRN_OK)
        rc = grn_probe_energy(sim, &e, NULL);
    if (rc == GRN_OK) {
        /* an event search: its scratch, the region energy it reads */
        grn_event ev[2] = {GRN_EVENT_INIT, GRN_EVENT_INIT};
        ev[0].kind = GRN_EVENT_SPEED_MAX;
        ev[0].index = 5;
        ev[1].kind = GRN_EVENT_REGION_ENERGY;
        ev[1].index = region;
        ev[1].level = 2.0 * e;
        ev[1].direction = 1;
        grn_event_hit hit;
        double t, dt;
        grn_sim_time(sim, &t);
        grn_sim_dt(sim, &dt);
        rc = grn_sim_advance_to_event(sim, 2, ev, t + 5.0 * dt, &hit);
        rc = rc == GRN_ENOEVENT ? GRN_OK : rc;
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* A Y built and run through the whole measurement protocol (a short Y and
 * a coarse step keep the walk quick; the allocations are the same). */
static int y_scenario(void)
{
    grn_network *net = NULL;
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 60.0;
    yo.n_main = yo.n_branch = 42;
    grn_yjunction_layout layout = GRN_YJUNCTION_LAYOUT_INIT;
    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    so.dt = 2e-8;
    so.settle_tau = 12.0;
    so.drift_tau = 2.0;
    grn_scene_result result = GRN_SCENE_RESULT_INIT;
    int rc = grn_yjunction_build(&net, &yo, &layout);
    EXPECT_NULL_ON_FAILURE(rc, net);
    if (rc == GRN_OK)
        rc = grn_scene_measure(net, &layout, &so, &result, NULL, 0);
    grn_network_destroy(net);
    return rc;
}

/* The transmission measurement on a short Y at a coarse step (its
 * energies, history and junction contacts are allocated per run). */
static int transmission_scenario(void)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 60.0;
    yo.n_main = yo.n_branch = 42;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = 2e-8;
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    grn_transmission_result r = GRN_TRANSMISSION_RESULT_INIT;
    int rc = grn_yjunction_build(&net, &yo, &y);
    EXPECT_NULL_ON_FAILURE(rc, net);
    if (rc == GRN_OK) {
        rc = grn_sim_create(&sim, net, &so);
        EXPECT_NULL_ON_FAILURE(rc, sim);
    }
    o.n_incident = 1;
    o.incident[0] = y.chain[GRN_YJUNCTION_MC];
    o.n_ports = 2;
    o.port[0] = y.region[GRN_YJUNCTION_TBC];
    o.port[1] = y.region[GRN_YJUNCTION_BBC];
    o.junction_region = y.junction_region;
    o.window_tau = 2.0;
    o.fixed_tau = 12.0;
    if (rc == GRN_OK)
        rc = grn_transmission_measure(sim, net, &o, &r);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* A device: a chain of a material against a driven wall with damped
 * contacts, a load, the ledger and the wall's force. */
static int device_scenario(void)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    const grn_material steel = GRN_MATERIAL_PAPER_STEEL;
    const double o[2] = {0.0, 0.0}, n[2] = {1.0, 0.0}, F[2] = {-1.0, 0.0}, g[2] = {-9.81, 0.0};
    size_t wall = 0;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 30;
    spec.mass = 0.0;
    spec.material = &steel;
    spec.origin[0] = -2.5e-3;
    grn_drive d = GRN_DRIVE_INIT;
    d.amplitude = 1e-7;
    d.omega = 1e5;
    grn_ledger l;
    double force[2];
    int rc = grn_network_create(&net);
    EXPECT_NULL_ON_FAILURE(rc, net);
    if (rc == GRN_OK)
        rc = grn_network_add_wall(net, o, n, &wall);
    if (rc == GRN_OK)
        rc = grn_network_set_material(net, wall, &steel);
    if (rc == GRN_OK)
        rc = grn_force_law_tsuji_restitution(5e9, 0.8, 0.5 * 0.517e-3, &spec.law);
    spec.attach_to = wall;
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    if (rc == GRN_OK) {
        rc = grn_sim_create(&sim, net, NULL);
        EXPECT_NULL_ON_FAILURE(rc, sim);
    }
    if (rc == GRN_OK)
        rc = grn_sim_drive(sim, wall, &d);
    if (rc == GRN_OK)
        rc = grn_sim_set_force(sim, wall + 30, F);
    if (rc == GRN_OK)
        rc = grn_sim_set_body_force(sim, g);
    if (rc == GRN_OK)
        rc = grn_sim_strike_chain(sim, 0, 1.0);
    if (rc == GRN_OK)
        rc = grn_sim_step(sim, 500);
    if (rc == GRN_OK)
        rc = grn_sim_ledger(sim, &l);
    if (rc == GRN_OK)
        rc = grn_sim_body_force(sim, wall, force);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* A star into a network that holds a chain already, then a cascade with
 * chains of their own masses (grains given their material one by one,
 * contacts from grn_network_hertz_law()): a failure anywhere must leave the
 * network as it was (rollback), checked here; GRN_EINVAL if it was not. */
static int junction_scenario(void)
{
    grn_network *net = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 3;
    spec.origin[1] = 1.0;
    grn_junction_options jo = GRN_JUNCTION_OPTIONS_INIT;
    jo.angle_deg[0] = 40.0;
    jo.angle_deg[1] = -70.0;
    for (int c = 0; c < 3; c++)
        jo.chain[c].n = 20;
    grn_junction_layout jl = GRN_JUNCTION_LAYOUT_INIT;
    grn_cascade_options co = GRN_CASCADE_OPTIONS_INIT;
    for (int s = 0; s < 2; s++)
        for (int c = 0; c < 3; c++) {
            co.junction[s].chain[c].n = 12;
            co.junction[s].chain[c].mass = 0.6e-3;
        }
    co.junction[0].origin[0] = -1.0;
    grn_cascade_layout cl = GRN_CASCADE_LAYOUT_INIT;
    size_t before[2], after[2];
    int rc = grn_network_create(&net);
    EXPECT_NULL_ON_FAILURE(rc, net);
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    for (int step = 0; step < 2 && rc == GRN_OK; step++) {
        grn_network_grain_count(net, &before[0]);
        grn_network_region_count(net, &before[1]);
        rc = step == 0 ? grn_junction_add(net, &jo, &jl) : grn_cascade_add(net, &co, &cl);
        grn_network_grain_count(net, &after[0]);
        grn_network_region_count(net, &after[1]);
        if (rc != GRN_OK && (after[0] != before[0] || after[1] != before[1]))
            rc = GRN_EINVAL;
    }
    grn_network_destroy(net);
    return rc;
}

/* A two-point sweep on the calling thread (the counters above are not
 * thread-safe; threads share the same allocation sites). */
static int sweep_scenario(void)
{
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.n_main = yo.n_branch = 42;
    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    so.dt = 2e-8;
    so.settle_tau = 12.0;
    so.drift_tau = 2.0;
    const grn_sweep_point pts[2] = {{45.0, GRN_YJUNCTION_PLUS}, {60.0, GRN_YJUNCTION_MINUS}};
    grn_scene_result r[2] = {GRN_SCENE_RESULT_INIT, GRN_SCENE_RESULT_INIT};
    int codes[2];
    return grn_sweep_run(&yo, &so, 2, pts, NULL, r, codes);
}

/* Outputs of the linear-algebra calls must be untouched when they fail:
 * checked inside the scenario, which returns GRN_EINVAL if one was. */
#define SENTINEL (-12345.0)

static void fill_sentinel(double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        x[i] = SENTINEL;
}

static int untouched(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (x[i] != SENTINEL)
            return 0;
    return 1;
}

#define EXPECT_UNTOUCHED(rc, x, n)                                             \
    do {                                                                       \
        if ((rc) != GRN_OK && !untouched(x, n))                                \
            return GRN_EINVAL;                                                 \
    } while (0)

/* Eigensolvers, bands, an FFT of a length that is not a power of two, and a
 * linear chain's modes and response. */
static int linear_scenario(void)
{
    const double a[16] = {2, -1, 0, 0.5, -1, 2, -1, 0, 0, -1, 2, -1, 0.5, 0, -1, 1};
    const double d[4] = {2, 2, 2, 1}, e[3] = {-1, -1, -1}, m[4] = {1, 2, 1, 3};
    double lambda[4], vec[16];
    fill_sentinel(lambda, 4);
    fill_sentinel(vec, 16);
    int rc = grn_eigen_dense(4, a, m, lambda, vec);
    EXPECT_UNTOUCHED(rc, lambda, 4);
    EXPECT_UNTOUCHED(rc, vec, 16);
    if (rc == GRN_OK) {
        fill_sentinel(lambda, 4);
        fill_sentinel(vec, 16);
        rc = grn_eigen_tridiagonal(4, d, e, m, lambda, vec);
        EXPECT_UNTOUCHED(rc, lambda, 4);
        EXPECT_UNTOUCHED(rc, vec, 16);
    }
    if (rc == GRN_OK) {
        fill_sentinel(vec, 16);
        rc = grn_eigen_tridiagonal_vectors(4, d, e, m, 4, lambda, vec);
        EXPECT_UNTOUCHED(rc, vec, 16);
    }
    double w[3], lo[3], hi[3];
    const double cell_m[3] = {1.0, 0.5, 2.0}, cell_k[3] = {1.0, 2.0, 1.5};
    if (rc == GRN_OK) {
        fill_sentinel(w, 3);
        rc = grn_bands_dispersion(3, cell_m, cell_k, 1.0, w);
        EXPECT_UNTOUCHED(rc, w, 3);
    }
    if (rc == GRN_OK) {
        fill_sentinel(lo, 3);
        fill_sentinel(hi, 3);
        rc = grn_bands_edges(3, cell_m, cell_k, lo, hi);
        EXPECT_UNTOUCHED(rc, lo, 3);
        EXPECT_UNTOUCHED(rc, hi, 3);
    }
    double re[12], im[12];
    if (rc == GRN_OK) {
        fill_sentinel(re, 12);
        fill_sentinel(im, 12);
        rc = grn_spectrum_fft(12, re, im, GRN_SPECTRUM_FORWARD); /* Bluestein */
        EXPECT_UNTOUCHED(rc, re, 12);
        EXPECT_UNTOUCHED(rc, im, 12);
    }
    grn_linchain c = GRN_LINCHAIN_INIT;
    c.n = 4;
    c.mass = m;
    c.stiffness = d; /* any positive springs */
    c.wall_stiffness[0] = 1.0;
    if (rc == GRN_OK) {
        fill_sentinel(w, 3);
        fill_sentinel(vec, 16);
        rc = grn_linchain_modes(&c, 1, 3, w, vec);
        EXPECT_UNTOUCHED(rc, w, 3);
        EXPECT_UNTOUCHED(rc, vec, 12);
    }
    if (rc == GRN_OK) {
        fill_sentinel(re, 4);
        fill_sentinel(im, 4);
        rc = grn_linchain_response(&c, 0.7, GRN_LINCHAIN_DISPLACEMENT, 0, 1.0, re, im);
        EXPECT_UNTOUCHED(rc, re, 4);
        EXPECT_UNTOUCHED(rc, im, 4);
    }
    double nl[2] = {-12345.0, -12345.0};
    const double overlap[5] = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6};
    if (rc == GRN_OK) {
        rc = grn_linchain_nonlinear_error(&c, 0.7, GRN_LINCHAIN_DISPLACEMENT, 0, 1e-9, overlap, &nl[0],
                                          &nl[1]);
        if (rc != GRN_OK && !(nl[0] == -12345.0 && nl[1] == -12345.0))
            return GRN_EINVAL;
    }
    return rc;
}

/* A loaded chain's equilibrium, and a simulation started from it. */
static int equilibrium_scenario(void)
{
    enum { N = 6 };
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    int rc = grn_network_create(&net);
    EXPECT_NULL_ON_FAILURE(rc, net);
    const double axis[2] = {1.0, 0.0};
    grn_force_law hertz;
    if (rc == GRN_OK)
        rc = grn_force_law_hertz(5e9, &hertz);
    for (size_t i = 0; rc == GRN_OK && i < N; i++) {
        const double x[2] = {5e-3 * (double)i, 0.0};
        rc = grn_network_add_grain(net, 0.517e-3, 2.5e-3, x, axis, NULL);
        if (rc == GRN_OK && i > 0)
            rc = grn_network_add_contact(net, i - 1, i, &hertz, NULL);
    }
    if (rc == GRN_OK)
        rc = grn_network_fix_grain(net, 0);
    double f[2 * N] = {0.0}, u[2 * N];
    f[2 * (N - 1)] = -10.0;
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    if (rc == GRN_OK) {
        fill_sentinel(u, 2 * N);
        rc = grn_equilibrium_solve(net, &o, u, NULL);
        EXPECT_UNTOUCHED(rc, u, 2 * N);
    }
    if (rc == GRN_OK) {
        rc = grn_sim_create(&sim, net, NULL);
        EXPECT_NULL_ON_FAILURE(rc, sim);
    }
    if (rc == GRN_OK)
        rc = grn_equilibrium_start(sim, net, &o, u);
    if (rc == GRN_OK)
        rc = grn_sim_step(sim, 10);
    size_t n_dof = 0;
    double K[(N - 1) * (N - 1)], omega[N - 1], shapes[(N - 1) * (N - 1)];
    if (rc == GRN_OK)
        rc = grn_equilibrium_dofs(net, &o, &n_dof, NULL, NULL);
    if (rc == GRN_OK) {
        fill_sentinel(K, (N - 1) * (N - 1));
        rc = grn_equilibrium_stiffness(net, &o, u, K);
        EXPECT_UNTOUCHED(rc, K, (N - 1) * (N - 1));
    }
    if (rc == GRN_OK) {
        fill_sentinel(omega, N - 1);
        rc = grn_equilibrium_modes(net, &o, u, omega, shapes);
        EXPECT_UNTOUCHED(rc, omega, N - 1);
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

/* The exact solitary wave: a profile on a power-of-two grid (in-place
 * FFTs) and on one that is not (Bluestein's workspace), placed and
 * launched on a chain. */
static int solitary_scenario(void)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    grn_solitary *w = NULL, *odd = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 30;
    int rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    if (rc == GRN_OK)
        rc = grn_sim_create(&sim, net, NULL);
    if (rc == GRN_OK) {
        rc = grn_solitary_create(&w, NULL);
        EXPECT_NULL_ON_FAILURE(rc, w);
    }
    if (rc == GRN_OK)
        rc = grn_solitary_place(w, sim, 0, 15.0, GRN_SOLITARY_TOWARD_LAST, 1.0);
    if (rc == GRN_OK)
        rc = grn_solitary_launch(sim, 0, 14.5, GRN_SOLITARY_TOWARD_FIRST, 0.5);
    if (rc == GRN_OK) {
        grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;
        o.half_width = 12u; /* 384 points */
        rc = grn_solitary_create(&odd, &o);
        EXPECT_NULL_ON_FAILURE(rc, odd);
    }
    grn_solitary_destroy(odd);
    grn_solitary_destroy(w);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc;
}

static void test_equilibrium_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(equilibrium_scenario, "equilibrium");
}

static void test_solitary_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(solitary_scenario, "solitary");
}

static void test_chain_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(chain_scenario, "chain");
}

static void test_y_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(y_scenario, "y");
    walk(transmission_scenario, "transmission");
}

static void test_device_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(device_scenario, "device");
}

static void test_junction_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(junction_scenario, "junction");
}

static void test_sweep_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(sweep_scenario, "sweep");
}

static void test_linear_allocations_fail_cleanly(void **state)
{
    (void)state;
    walk(linear_scenario, "linear algebra");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chain_allocations_fail_cleanly),
        cmocka_unit_test(test_y_allocations_fail_cleanly),
        cmocka_unit_test(test_junction_allocations_fail_cleanly),
        cmocka_unit_test(test_sweep_allocations_fail_cleanly),
        cmocka_unit_test(test_device_allocations_fail_cleanly),
        cmocka_unit_test(test_linear_allocations_fail_cleanly),
        cmocka_unit_test(test_equilibrium_allocations_fail_cleanly),
        cmocka_unit_test(test_solitary_allocations_fail_cleanly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
