/*
 * Static equilibrium (equilibrium.h): a loaded chain's overlaps against
 * (F0/k)^(2/3), a column under gravity against (j m g / k)^(2/3), a grain
 * in a V of walls in the planar model, the residual at round-off, a
 * simulation started from the equilibrium staying at rest with its ledger
 * counted from there, and the refusals: a grain whose load nothing holds,
 * a mechanism, the unstable planar straight chain, bad options.
 *
 * Tolerances: at the solution the net force on a dof is a sum of at most
 * three terms of size F (load and two contacts) each rounded, so the
 * residual is within a few eps F; the solver stops at tolerance 1e-13 or
 * at a round-off stall, so the test bounds it by 16 eps F, i.e. far below
 * the tolerance only if Newton reached round-off. An overlap z from a
 * force balanced to dF has dz / z = (2/3) dF / F; an overlap read as the
 * difference of two displacements of size N z carries N eps z more.
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "test_util.h" /* assert_below(), assert_rel() */

#include "granular/equilibrium.h"
#include "granular/force.h"
#include "granular/network.h"
#include "granular/sim.h"

#define EPS DBL_EPSILON
#define MASS 0.517e-3    /* kg */
#define RADIUS 2.5e-3    /* m */
#define HERTZ_K 5.0e9    /* N/m^1.5, the SI constant of the paper's grains */
#define F0 10.0          /* N */

/* Grain 0 fixed, grains 1..n free along x, touching; every contact Hertz
 * (or the law given). */
static grn_network *fixed_free_chain(size_t n, const grn_force_law *law)
{
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double axis[2] = {1.0, 0.0};
    for (size_t i = 0; i <= n; i++) {
        const double x[2] = {2.0 * RADIUS * (double)i, 0.0};
        assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x, axis, NULL), GRN_OK);
    }
    assert_int_equal(grn_network_fix_grain(net, 0), GRN_OK);
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    for (size_t i = 0; i < n; i++)
        assert_int_equal(grn_network_add_contact(net, i, i + 1, law ? law : &hertz, NULL), GRN_OK);
    return net;
}

/* The static force F on the last grain, toward grain 0. */
static double *end_load(size_t n, double F)
{
    double *f = calloc(2 * (n + 1), sizeof *f);
    assert_non_null(f);
    f[2 * n] = -F;
    return f;
}

static void check_loaded_chain(size_t n, const grn_force_law *law)
{
    grn_network *net = fixed_free_chain(n, law);
    double *f = end_load(n, F0), *u = calloc(2 * (n + 1), sizeof *u);
    assert_non_null(u);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    grn_equilibrium_report rep;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_OK);
    assert_string_equal(rep.message, "");
    /* overlaps are differences of displacements up to n z0: each carries
     * 2 n eps z0, a force error of (3/2) 2 n eps F0 (twice that as margin) */
    assert_below(rep.residual, (16.0 + 6.0 * (double)n) * EPS * F0);
    assert_rel(rep.force_scale, F0, 1e-12);
    const double z0 = pow(F0 / HERTZ_K, 2.0 / 3.0);
    assert_true(u[0] == 0.0 && u[1] == 0.0); /* the fixed grain */
    for (size_t i = 0; i < n; i++) {
        assert_true(u[2 * (i + 1) + 1] == 0.0); /* along the axis */
        const double z = u[2 * i] - u[2 * (i + 1)];
        assert_rel(z, z0, (8.0 + 4.0 * (double)n) * EPS);
    }
    free(f);
    free(u);
    grn_network_destroy(net);
}

static void test_loaded_chain_overlaps(void **state)
{
    (void)state;
    check_loaded_chain(1, NULL);
    check_loaded_chain(20, NULL);
    check_loaded_chain(400, NULL);
}

/* A damped law's elastic part is what holds the chain at rest. */
static void test_damped_law_elastic_part(void **state)
{
    (void)state;
    grn_force_law tsuji;
    assert_int_equal(grn_force_law_tsuji(HERTZ_K, 0.3, MASS, &tsuji), GRN_OK);
    check_loaded_chain(10, &tsuji);
}

/* n grains stacked on a floor along y under gravity: the contact below
 * grain j (counting from the top, j = 1..n) carries j m g. */
static void test_column_under_gravity(void **state)
{
    (void)state;
    const size_t n = 12;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double floor_point[2] = {0.0, 0.0}, up[2] = {0.0, 1.0};
    size_t floor_index;
    assert_int_equal(grn_network_add_wall(net, floor_point, up, &floor_index), GRN_OK);
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    for (size_t i = 0; i < n; i++) {
        const double x[2] = {0.0, RADIUS * (1.0 + 2.0 * (double)i)};
        size_t g;
        assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x, up, &g), GRN_OK);
        assert_int_equal(grn_network_add_contact(net, g - 1, g, &hertz, NULL), GRN_OK);
    }
    double *u = calloc(2 * (n + 1), sizeof *u);
    assert_non_null(u);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.body_accel[1] = -9.81;
    grn_equilibrium_report rep;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_OK);
    const double W = MASS * 9.81;
    assert_below(rep.residual, 16.0 * EPS * n * W);
    for (size_t i = 0; i < n; i++) {
        const double below = i == 0 ? 0.0 : u[2 * i + 1];
        const double z = below - u[2 * (i + 1) + 1];
        const double j = (double)(n - i);
        assert_rel(z, pow(j * W / HERTZ_K, 2.0 / 3.0), (8.0 + 4.0 * (double)n) * EPS);
    }
    free(u);
    grn_network_destroy(net);
}

/* A grain with no axis in a V of two walls at +-45 degrees under gravity,
 * planar model: each wall pushes m g / sqrt(2), and the grain sinks
 * straight down by sqrt(2) (F/k)^(2/3). */
static void test_grain_in_a_v(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double s = sqrt(0.5);
    const double x[2] = {0.0, RADIUS / s}; /* touching both walls through the origin */
    const double origin[2] = {0.0, 0.0}, n_left[2] = {s, s}, n_right[2] = {-s, s};
    size_t g, wl, wr;
    assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x, NULL, &g), GRN_OK);
    assert_int_equal(grn_network_add_wall(net, origin, n_left, &wl), GRN_OK);
    assert_int_equal(grn_network_add_wall(net, origin, n_right, &wr), GRN_OK);
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    assert_int_equal(grn_network_add_contact(net, g, wl, &hertz, NULL), GRN_OK);
    assert_int_equal(grn_network_add_contact(net, wr, g, &hertz, NULL), GRN_OK);
    double u[6];
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.model = GRN_MODEL_PLANAR;
    o.body_accel[1] = -9.81;
    grn_equilibrium_report rep;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_OK);
    const double F = MASS * 9.81 * s, z = pow(F / HERTZ_K, 2.0 / 3.0);
    assert_below(rep.residual, 16.0 * EPS * MASS * 9.81);
    assert_below(fabs(u[0]), 16.0 * EPS * z);
    assert_rel(u[1], -z / s, 16.0 * EPS);
    grn_network_destroy(net);
}

/* Started from its equilibrium, the loaded chain stays at rest: speeds at
 * the level of the force residual times the time over m, and the ledger's
 * E_0 is the elastic energy N (2/5) k z0^(5/2) of the static overlaps,
 * the loads' work counted from there (0 at rest). */
static void test_simulation_starts_at_rest(void **state)
{
    (void)state;
    const size_t n = 30;
    grn_network *net = fixed_free_chain(n, NULL);
    double *f = end_load(n, F0), *u = calloc(2 * (n + 1), sizeof *u);
    assert_non_null(u);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, NULL), GRN_OK);
    grn_sim *sim = NULL;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = 1e-7;
    assert_int_equal(grn_sim_create(&sim, net, &so), GRN_OK);
    assert_int_equal(grn_equilibrium_start(sim, net, &o, u), GRN_OK);
    const unsigned long long steps = 2000;
    assert_int_equal(grn_sim_step(sim, steps), GRN_OK);
    const double z0 = pow(F0 / HERTZ_K, 2.0 / 3.0), t = so.dt * (double)steps;
    /* the sim's own overlaps round differently from the solver's: forces
     * differ by about (3/2) (F0 / z0) eps N z0 per contact */
    const double dF = 1.5 * F0 * 4.0 * (double)n * EPS;
    for (size_t i = 1; i <= n; i++) {
        double v[2], x[2];
        assert_int_equal(grn_sim_velocity(sim, i, v), GRN_OK);
        assert_int_equal(grn_sim_displacement(sim, i, x), GRN_OK);
        assert_below(fabs(v[0]), dF * t / MASS);
        assert_below(fabs(x[0] - u[2 * i]), dF * t * t / MASS + 4.0 * (double)n * EPS * z0);
    }
    grn_ledger l;
    assert_int_equal(grn_sim_ledger(sim, &l), GRN_OK);
    const double e0 = (double)n * 0.4 * HERTZ_K * pow(z0, 2.5);
    assert_rel(l.initial, e0, 16.0 * (double)n * EPS);
    assert_rel(l.elastic, e0, 16.0 * (double)n * EPS);
    assert_below(fabs(l.work), 1e-12 * e0);
    assert_below(l.kinetic, 1e-12 * e0);
    grn_sim_destroy(sim);
    free(f);
    free(u);
    grn_network_destroy(net);
}

/* Loads nothing can hold: a loose grain pushed, a chain pulled away from
 * its fixed grain (contacts do not pull). */
static void test_no_equilibrium(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double x[2] = {0.0, 0.0};
    assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x, NULL, NULL), GRN_OK);
    const double f[2] = {0.0, 1.0};
    double u[2] = {TU_SENTINEL, TU_SENTINEL};
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    grn_equilibrium_report rep;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EDOMAIN);
    assert_int_equal(rep.grain, 0);
    assert_non_null(strstr(rep.message, "grain 0 escapes"));
    assert_true(u[0] == TU_SENTINEL && u[1] == TU_SENTINEL);
    grn_network_destroy(net);

    const size_t n = 5;
    net = fixed_free_chain(n, NULL);
    double *pull = end_load(n, -F0), *uc = calloc(2 * (n + 1), sizeof *uc);
    assert_non_null(uc);
    o.force = pull;
    assert_int_equal(grn_equilibrium_solve(net, &o, uc, &rep), GRN_EDOMAIN);
    assert_int_equal(rep.grain, n);
    free(pull);
    free(uc);
    grn_network_destroy(net);
}

/* Balanced but not unique or not stable: an unloaded chain of touching
 * Hertz grains (no contact has stiffness), a loaded chain in the planar
 * model (compressed contacts push a grain sideways). */
static void test_mechanism_and_unstable(void **state)
{
    (void)state;
    const size_t n = 4;
    grn_network *net = fixed_free_chain(n, NULL);
    double u[2 * 5];
    grn_equilibrium_report rep;
    assert_int_equal(grn_equilibrium_solve(net, NULL, u, &rep), GRN_EUNSTABLE);
    assert_true(rep.grain >= 1 && rep.grain <= n);
    assert_true(rep.residual == 0.0);
    double *f = end_load(n, F0);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_OK); /* axial: stable */
    o.model = GRN_MODEL_PLANAR;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EUNSTABLE);
    assert_below(rep.residual, 16.0 * EPS * F0);
    assert_non_null(strstr(rep.message, "unstable"));
    free(f);
    grn_network_destroy(net);
}

static void test_refusals(void **state)
{
    (void)state;
    grn_network *net = fixed_free_chain(2, NULL);
    double u[6];
    double f[6] = {1.0, 0.0, 0.0, 0.0, -F0, 0.0};
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    grn_equilibrium_report rep;
    o.force = f; /* a load on the fixed grain 0 */
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EINVAL);
    assert_int_equal(rep.grain, 0);
    f[0] = 0.0;
    f[3] = NAN;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EINVAL);
    f[3] = 0.0;
    o.tolerance = 0.0;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EINVAL);
    o.tolerance = 2e-15;
    o.max_iterations = 0;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EINVAL);
    o.max_iterations = 2; /* from touching, two steps are not enough */
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_ENOEVENT);
    assert_int_equal(rep.iterations, 2);
    o.max_iterations = 500;
    o.model = (grn_model)7;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EINVAL);
    o.model = GRN_MODEL_AXIAL;
    o.struct_size = 8;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_EVERSION);
    o.struct_size = sizeof o;
    assert_int_equal(grn_equilibrium_solve(NULL, &o, u, &rep), GRN_EINVAL);
    assert_int_equal(grn_equilibrium_solve(net, &o, NULL, NULL), GRN_EINVAL);
    grn_network *empty = NULL;
    assert_int_equal(grn_network_create(&empty), GRN_OK);
    assert_int_equal(grn_equilibrium_solve(empty, &o, u, &rep), GRN_EINVAL);

    /* start: a simulation of another network or model */
    assert_int_equal(grn_equilibrium_solve(net, &o, u, &rep), GRN_OK);
    grn_sim *sim = NULL;
    assert_int_equal(grn_sim_create(&sim, net, NULL), GRN_OK);
    assert_int_equal(grn_equilibrium_start(NULL, net, &o, u), GRN_EINVAL);
    assert_int_equal(grn_equilibrium_start(sim, net, &o, NULL), GRN_EINVAL);
    o.model = GRN_MODEL_PLANAR;
    assert_int_equal(grn_equilibrium_start(sim, net, &o, u), GRN_EINVAL);
    assert_non_null(strstr(grn_sim_last_error(sim), "do not match"));
    o.model = GRN_MODEL_AXIAL;
    grn_network *other = fixed_free_chain(3, NULL);
    assert_int_equal(grn_equilibrium_start(sim, other, &o, u), GRN_EINVAL);
    u[3] = 1e-6; /* off the axis */
    assert_int_equal(grn_equilibrium_start(sim, net, &o, u), GRN_EINVAL);
    grn_sim_destroy(sim);
    grn_network_destroy(other);
    grn_network_destroy(empty);
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_loaded_chain_overlaps),
        cmocka_unit_test(test_damped_law_elastic_part),
        cmocka_unit_test(test_column_under_gravity),
        cmocka_unit_test(test_grain_in_a_v),
        cmocka_unit_test(test_simulation_starts_at_rest),
        cmocka_unit_test(test_no_equilibrium),
        cmocka_unit_test(test_mechanism_and_unstable),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
