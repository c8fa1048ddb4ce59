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

/* The linearisation of the loaded chain built as a network has the
 * closed-form frequencies of the fixed-free chain of springs K2:
 * 2 sqrt(K2/m) sin((2j - 1) pi / (2 (2N + 1))). The dense solver's omega^2
 * err by C n eps ||A||, ||A|| <= 4 K2 / m; K2 itself carries half the
 * overlaps' (8 + 4N) eps. */
static void test_chain_modes_closed_form(void **state)
{
    (void)state;
    enum { n = 50 };
    grn_network *net = fixed_free_chain(n, NULL);
    double *f = end_load(n, F0), *u = calloc(2 * (n + 1), sizeof *u);
    double *omega = calloc(n, sizeof *omega), *shapes = calloc(n * n, sizeof *shapes);
    assert_non_null(u);
    assert_non_null(omega);
    assert_non_null(shapes);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = f;
    assert_int_equal(grn_equilibrium_solve(net, &o, u, NULL), GRN_OK);
    size_t count = 0, grain[n];
    double dir[2 * n];
    assert_int_equal(grn_equilibrium_dofs(net, &o, &count, grain, dir), GRN_OK);
    assert_int_equal(count, n);
    assert_int_equal(grain[0], 1);
    assert_true(dir[0] == 1.0 && dir[1] == 0.0);
    assert_int_equal(grn_equilibrium_modes(net, &o, u, omega, shapes), GRN_OK);
    const double k2 = 1.5 * pow(HERTZ_K, 2.0 / 3.0) * cbrt(F0), wc = 2.0 * sqrt(k2 / MASS);
    double worst = 0.0;
    for (size_t j = 1; j <= n; j++) {
        const double w = wc * sin((2.0 * (double)j - 1.0) * 3.14159265358979323846 /
                                  (2.0 * (2.0 * (double)n + 1.0)));
        const double tol = 8.0 * (double)n * EPS * wc * wc / (2.0 * w * w) + (8.0 + 4.0 * n) * EPS;
        assert_rel(omega[j - 1], w, tol);
        worst = fmax(worst, fabs(omega[j - 1] - w) / w);
    }
    assert_below(worst, 1e-10);
    print_message("chain of %d grains as a network: largest relative difference %.2e\n", n, worst);
    free(f);
    free(u);
    free(omega);
    free(shapes);
    grn_network_destroy(net);
}

/* The planar stiffness matrix, geometric term included, against central
 * differences of the simulation's own contact forces (grn_sim_body_force())
 * at a displaced state of a compressed cluster: three free grains without
 * axes pressed between a fixed grain and two walls by their layout. With
 * step h the difference errs by h^2 times the third derivative of the
 * force over 6, about (h / z)^2 K, and by eps F / h from rounding;
 * h = 1e-4 z gives about 1e-8 K. */
static void test_planar_stiffness_finite_differences(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double z = 2e-6, d = 2.0 * RADIUS - z;
    const double pos[4][2] = {{0.0, 0.0}, {d, 0.0}, {0.5 * d, 0.8660254037844386 * d},
                              {1.5 * d, 0.8660254037844386 * d + 1e-7}};
    size_t g[4];
    for (int i = 0; i < 4; i++)
        assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, pos[i], NULL, &g[i]), GRN_OK);
    assert_int_equal(grn_network_fix_grain(net, g[0]), GRN_OK);
    const double floor_pt[2] = {0.0, -RADIUS + z}, up[2] = {0.0, 1.0};
    const double side_pt[2] = {1.5 * d + RADIUS - z, 0.0}, left[2] = {-1.0, 0.0};
    size_t floor_w, side_w;
    assert_int_equal(grn_network_add_wall(net, floor_pt, up, &floor_w), GRN_OK);
    assert_int_equal(grn_network_add_wall(net, side_pt, left, &side_w), GRN_OK);
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    const size_t pairs[7][2] = {{g[0], g[1]}, {g[0], g[2]}, {g[1], g[2]}, {g[1], g[3]},
                                {g[2], g[3]}, {floor_w, g[1]}, {g[3], side_w}};
    for (int c = 0; c < 7; c++)
        assert_int_equal(grn_network_add_contact(net, pairs[c][0], pairs[c][1], &hertz, NULL), GRN_OK);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.model = GRN_MODEL_PLANAR;
    size_t n = 0;
    assert_int_equal(grn_equilibrium_dofs(net, &o, &n, NULL, NULL), GRN_OK);
    assert_int_equal(n, 6);
    double u[12] = {0.0}, K[36], K_axial[36];
    /* a displaced state off equilibrium, every contact still closed */
    const double shift[6] = {0.3e-6, -0.2e-6, 0.1e-6, 0.25e-6, -0.15e-6, 0.05e-6};
    for (int k = 0; k < 6; k++)
        u[2 + k] = shift[k];
    assert_int_equal(grn_equilibrium_stiffness(net, &o, u, K), GRN_OK);
    grn_sim *sim = NULL;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = GRN_MODEL_PLANAR;
    assert_int_equal(grn_sim_create(&sim, net, &so), GRN_OK);
    const double h = 1e-4 * z;
    double kmax = 0.0;
    for (int k = 0; k < 36; k++)
        kmax = fmax(kmax, fabs(K[k]));
    for (int e = 0; e < 6; e++) {
        double F[2][6];
        for (int side = 0; side < 2; side++) {
            double ue[12];
            memcpy(ue, u, sizeof ue);
            ue[2 + e] += side ? h : -h;
            for (int gr = 1; gr <= 3; gr++)
                assert_int_equal(grn_sim_set_displacement(sim, (size_t)gr, ue + 2 * gr), GRN_OK);
            for (int gr = 1; gr <= 3; gr++)
                assert_int_equal(grn_sim_body_force(sim, (size_t)gr, F[side] + 2 * (gr - 1)), GRN_OK);
        }
        for (int dd = 0; dd < 6; dd++) {
            const double fd = -(F[1][dd] - F[0][dd]) / (2.0 * h); /* K = -dF/du */
            assert_near(K[dd * 6 + e], fd, 1e-6 * kmax);
            assert_true(K[dd * 6 + e] == K[e * 6 + dd]);
        }
    }
    /* the geometric term is resolved: without it (the axial model's matrix
     * of these free grains, rest normals) the entries differ by far more */
    o.model = GRN_MODEL_AXIAL;
    assert_int_equal(grn_equilibrium_stiffness(net, &o, u, K_axial), GRN_OK);
    double apart = 0.0;
    for (int k = 0; k < 36; k++)
        apart = fmax(apart, fabs(K[k] - K_axial[k]));
    assert_true(apart > 1e-4 * kmax);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* The modes of a grain in a V of walls under gravity (planar): both wall
 * contacts carry m g / sqrt 2 along normals at right angles, so
 * K = k_c I and both frequencies are sqrt(k_c / m); residuals and
 * M-orthonormality at round-off. */
static void test_network_modes_residuals(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double s = sqrt(0.5);
    const double x1[2] = {0.0, RADIUS / s};
    const double origin[2] = {0.0, 0.0}, nl[2] = {s, s}, nr[2] = {-s, s};
    size_t g, wl, wr;
    assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x1, NULL, &g), GRN_OK);
    assert_int_equal(grn_network_add_wall(net, origin, nl, &wl), GRN_OK);
    assert_int_equal(grn_network_add_wall(net, origin, nr, &wr), GRN_OK);
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    assert_int_equal(grn_network_add_contact(net, g, wl, &hertz, NULL), GRN_OK);
    assert_int_equal(grn_network_add_contact(net, g, wr, &hertz, NULL), GRN_OK);
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.model = GRN_MODEL_PLANAR;
    o.body_accel[1] = -9.81;
    double u[6], omega[2], shapes[4], K[4];
    assert_int_equal(grn_equilibrium_solve(net, &o, u, NULL), GRN_OK);
    assert_int_equal(grn_equilibrium_modes(net, &o, u, omega, shapes), GRN_OK);
    assert_int_equal(grn_equilibrium_stiffness(net, &o, u, K), GRN_OK);
    const double F = MASS * 9.81 * s, kc = 1.5 * HERTZ_K * sqrt(pow(F / HERTZ_K, 2.0 / 3.0));
    assert_rel(omega[0], sqrt(kc / MASS), 64.0 * EPS);
    assert_rel(omega[1], sqrt(kc / MASS), 64.0 * EPS);
    for (int j = 0; j < 2; j++) {
        for (int i = 0; i < 2; i++) {
            const double r = K[i * 2] * shapes[j * 2] + K[i * 2 + 1] * shapes[j * 2 + 1] -
                             omega[j] * omega[j] * MASS * shapes[j * 2 + i];
            assert_below(fabs(r), 32.0 * EPS * kc / sqrt(MASS));
        }
        for (int k = 0; k < 2; k++) {
            const double dot =
                MASS * (shapes[j * 2] * shapes[k * 2] + shapes[j * 2 + 1] * shapes[k * 2 + 1]);
            assert_near(dot, j == k ? 1.0 : 0.0, 32.0 * EPS);
        }
    }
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
        cmocka_unit_test(test_chain_modes_closed_form),
        cmocka_unit_test(test_planar_stiffness_finite_differences),
        cmocka_unit_test(test_network_modes_residuals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
