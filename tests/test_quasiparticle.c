/*
 * Quasi-particle theory (paper Eqs. 2-5, docs/theory.md).
 *
 * Expected values are worked out by hand below. The formulas are a handful
 * of arithmetic operations on cos(alpha), so results carry a few ulp of
 * rounding: 1e-12 absolute (1e-14 relative for tiny values) cannot be met
 * by a wrong formula and leaves room for any libm's cos().
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "granular/granular.h"

#define TOL 1e-12
#define PI 3.14159265358979323846
#define HALF_PI 1.57079632679489661923

#define assert_near(got, want, tol)                                            \
    do {                                                                       \
        const double got_ = (got), want_ = (want);                             \
        if (!(fabs(got_ - want_) <= (tol))) {                                  \
            print_error("%s = %.17g, expected %.17g (tol %g)\n", #got, got_,   \
                        want_, (double)(tol));                                 \
            fail();                                                            \
        }                                                                      \
    } while (0)

/* Relative comparison for values far from 1. */
#define assert_rel(got, want, rel) assert_near(got, want, (rel) * fabs(want))

/* A value no function may write on failure. */
#define SENTINEL (-12345.0)

static double rad(double degrees)
{
    double r = SENTINEL;
    assert_int_equal(grn_quasiparticle_deg_to_rad(degrees, &r), GRN_OK);
    return r;
}

static grn_quasiparticle_result eval_ok(double alpha,
                                        const grn_quasiparticle_params *p)
{
    grn_quasiparticle_result r;
    assert_int_equal(grn_quasiparticle_evaluate(alpha, p, &r), GRN_OK);
    return r;
}

static grn_quasiparticle_params params(unsigned n, double mu)
{
    grn_quasiparticle_params p = GRN_QUASIPARTICLE_PARAMS_INIT;
    p.n_branches = n;
    p.mass_ratio = mu;
    return p;
}

static void assert_result(const grn_quasiparticle_result *r, double beta_plus,
                          double beta_minus, double gt_plus, double gt_minus,
                          double ratio, double eta)
{
    assert_near(r->beta_plus, beta_plus, TOL);
    assert_near(r->beta_minus, beta_minus, TOL);
    assert_near(r->gamma_t_plus, gt_plus, TOL);
    assert_near(r->gamma_t_minus, gt_minus, TOL);
    assert_near(r->gamma_r_plus, 1.0 - gt_plus, TOL);
    assert_near(r->gamma_r_minus, 1.0 - gt_minus, TOL);
    assert_near(r->ratio, ratio, TOL);
    assert_near(r->eta, eta, TOL);
}

static void test_deg_to_rad(void **state)
{
    (void)state;
    assert_near(rad(180.0), PI, 4e-16);
    assert_near(rad(60.0), PI / 3.0, 4e-16);
    assert_near(rad(-90.0), -HALF_PI, 4e-16);
    assert_true(rad(0.0) == 0.0);

    double r = SENTINEL;
    assert_int_equal(grn_quasiparticle_deg_to_rad(NAN, &r), GRN_EINVAL);
    assert_int_equal(grn_quasiparticle_deg_to_rad(INFINITY, &r), GRN_EINVAL);
    assert_int_equal(grn_quasiparticle_deg_to_rad(-INFINITY, &r), GRN_EINVAL);
    assert_true(r == SENTINEL);
    assert_int_equal(grn_quasiparticle_deg_to_rad(30.0, NULL), GRN_EINVAL);
}

/*
 * alpha = 30 deg, n = 2, mu = 1: cos^2 = 3/4.
 *   beta+ = 2 * 3/4 = 3/2 >= 1            -> gamma_T+ = 1, gamma_R+ = 0
 *   beta- = 2/3 < 1                       -> gamma_T- = 4 (2/3) / (5/3)^2
 *                                              = (8/3) (9/25) = 24/25
 *   gamma_R- = ((1/3) / (5/3))^2 = 1/25
 *   ratio = 24/25, eta = (24/25 - 1) / (24/25 + 1) = (-1/25) / (49/25) = -1/49
 */
static void test_paper_30_degrees(void **state)
{
    (void)state;
    grn_quasiparticle_result r = eval_ok(rad(30.0), NULL);
    assert_result(&r, 1.5, 2.0 / 3.0, 1.0, 24.0 / 25.0, 24.0 / 25.0, -1.0 / 49.0);
    assert_near(r.gamma_r_minus, 1.0 / 25.0, TOL);
}

/*
 * alpha = 45 deg: cos^2 = 1/2, beta+ = beta- = 1, gamma_T = 1 both ways,
 * gamma_R = 0, ratio 1, eta 0 (rounding may put beta a few ulp on either
 * side of 1; gamma_T is continuous there, so the values stay exact to TOL).
 */
static void test_paper_45_degrees(void **state)
{
    (void)state;
    grn_quasiparticle_result r = eval_ok(rad(45.0), NULL);
    assert_result(&r, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0);
}

/*
 * alpha = 60 deg: cos^2 = 1/4.
 *   beta+ = 1/2 < 1   -> gamma_T+ = 4 (1/2) / (3/2)^2 = 2 / (9/4) = 8/9,
 *                        gamma_R+ = ((1/2) / (3/2))^2 = 1/9
 *   beta- = 2 >= 1    -> gamma_T- = 1
 *   ratio = 1 / (8/9) = 9/8, eta = (1 - 8/9) / (1 + 8/9) = (1/9) / (17/9) = 1/17
 */
static void test_paper_60_degrees(void **state)
{
    (void)state;
    grn_quasiparticle_result r = eval_ok(rad(60.0), NULL);
    assert_result(&r, 0.5, 2.0, 8.0 / 9.0, 1.0, 9.0 / 8.0, 1.0 / 17.0);
    assert_near(r.gamma_r_plus, 1.0 / 9.0, TOL);
}

/* beta+ = 2 cos^2(alpha) directly: 2 at 0, 3/2 at 30, 1 at 45, 1/2 at 60 deg. */
static void test_mass_factor_paper(void **state)
{
    (void)state;
    const double deg[] = {0.0, 30.0, 45.0, 60.0};
    const double want[] = {2.0, 1.5, 1.0, 0.5};
    for (size_t i = 0; i < sizeof deg / sizeof deg[0]; i++) {
        double beta = SENTINEL;
        assert_int_equal(grn_quasiparticle_mass_factor(rad(deg[i]), 2, 1.0, &beta), GRN_OK);
        assert_near(beta, want[i], TOL);
    }
}

/*
 * n branches, mu = 1:
 *   n = 1, alpha = 0: one collinear branch of the same grains is a uniform
 *     chain, beta = 1, everything passes both ways.
 *   n = 3, alpha = 60 deg: beta+ = 3/4, gamma_T+ = 3 / (7/4)^2 = 48/49;
 *     beta- = 4/3, gamma_T- = 1; ratio 49/48; eta = (1/49) / (97/49) = 1/97.
 *   n = 4, alpha = 60 deg: beta+ = 4/4 = 1, symmetric.
 */
static void test_n_branches(void **state)
{
    (void)state;
    grn_quasiparticle_params p = params(1, 1.0);
    grn_quasiparticle_result r = eval_ok(0.0, &p);
    assert_result(&r, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0);

    p = params(3, 1.0);
    r = eval_ok(rad(60.0), &p);
    assert_result(&r, 0.75, 4.0 / 3.0, 48.0 / 49.0, 1.0, 49.0 / 48.0, 1.0 / 97.0);

    p = params(4, 1.0);
    r = eval_ok(rad(60.0), &p);
    assert_result(&r, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0);
}

/*
 * Mass ratio mu:
 *   n = 1, mu = 4, alpha = 0: a heavy chain on a light one (beta+ = 4):
 *     gamma_T+ = 1; beta- = 1/4, gamma_T- = 1 / (5/4)^2 = 16/25,
 *     gamma_R- = (3/5)^2 = 9/25; ratio 16/25, eta = (-9/25)/(41/25) = -9/41.
 *   n = 2, mu = 2, alpha = 60 deg: beta+ = 2 * 2 / 4 = 1.
 *   n = 2, mu = 1/2, alpha = 45 deg: beta+ = 2 (1/2)(1/2) = 1/2, as at 60 deg above.
 */
static void test_mass_ratio(void **state)
{
    (void)state;
    grn_quasiparticle_params p = params(1, 4.0);
    grn_quasiparticle_result r = eval_ok(0.0, &p);
    assert_result(&r, 4.0, 0.25, 1.0, 16.0 / 25.0, 16.0 / 25.0, -9.0 / 41.0);

    p = params(2, 2.0);
    r = eval_ok(rad(60.0), &p);
    assert_result(&r, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0);

    p = params(2, 0.5);
    r = eval_ok(rad(45.0), &p);
    assert_result(&r, 0.5, 2.0, 8.0 / 9.0, 1.0, 9.0 / 8.0, 1.0 / 17.0);
}

/* Only the product n mu enters: (2, 1/2) and (4, 1/4) act as (1, 1). */
static void test_only_n_mu_product_matters(void **state)
{
    (void)state;
    for (double deg = 0.0; deg < 90.0; deg += 7.5) {
        double b11 = SENTINEL, b2 = SENTINEL, b4 = SENTINEL;
        assert_int_equal(grn_quasiparticle_mass_factor(rad(deg), 1, 1.0, &b11), GRN_OK);
        assert_int_equal(grn_quasiparticle_mass_factor(rad(deg), 2, 0.5, &b2), GRN_OK);
        assert_int_equal(grn_quasiparticle_mass_factor(rad(deg), 4, 0.25, &b4), GRN_OK);
        assert_rel(b2, b11, 4 * DBL_EPSILON);
        assert_rel(b4, b11, 4 * DBL_EPSILON);
    }
}

/*
 * gamma_T, gamma_R by hand: beta = 1/4: 1 / (5/4)^2 = 16/25, R = (3/5)^2 = 9/25;
 * beta = 1/9: (4/9) / (10/9)^2 = 36/100, R = (8/10)^2 = 64/100;
 * beta >= 1 (1, 3, 1e300): T = 1, R = 0; tiny beta: T = 4 beta (1 - 2 beta + ...).
 */
static void test_gamma_values(void **state)
{
    (void)state;
    const double beta[] = {0.25, 1.0 / 9.0, 1.0, 3.0, 1e300};
    const double t[] = {16.0 / 25.0, 0.36, 1.0, 1.0, 1.0};
    for (size_t i = 0; i < sizeof beta / sizeof beta[0]; i++) {
        double gt = SENTINEL, gr = SENTINEL;
        assert_int_equal(grn_quasiparticle_gamma_t(beta[i], &gt), GRN_OK);
        assert_int_equal(grn_quasiparticle_gamma_r(beta[i], &gr), GRN_OK);
        assert_near(gt, t[i], TOL);
        assert_near(gr, 1.0 - t[i], TOL);
    }
    double gt = SENTINEL;
    assert_int_equal(grn_quasiparticle_gamma_t(1e-200, &gt), GRN_OK);
    assert_rel(gt, 4e-200, 1e-14);
    assert_int_equal(grn_quasiparticle_gamma_t(DBL_MIN, &gt), GRN_OK);
    assert_rel(gt, 4.0 * DBL_MIN, 1e-14);
}

/*
 * Continuity at beta = 1: with beta = 1 - h (h a power of two, so 1 - beta
 * is exact), 1 - gamma_T = ((1 - beta)/(1 + beta))^2 = (h / (2 - h))^2 <= h^2,
 * and gamma_R gives that small number to full relative precision.
 */
static void test_gamma_continuous_at_one(void **state)
{
    (void)state;
    double g1 = SENTINEL;
    assert_int_equal(grn_quasiparticle_gamma_t(1.0, &g1), GRN_OK);
    assert_true(g1 == 1.0);
    for (int e = 1; e <= 40; e += 3) {
        const double h = ldexp(1.0, -e);
        double gt = SENTINEL, gr = SENTINEL;
        assert_int_equal(grn_quasiparticle_gamma_t(1.0 - h, &gt), GRN_OK);
        assert_int_equal(grn_quasiparticle_gamma_r(1.0 - h, &gr), GRN_OK);
        assert_true(gt <= 1.0);
        assert_near(gt, 1.0, h * h + DBL_EPSILON);
        const double q = h / (2.0 - h);
        assert_rel(gr, q * q, 8 * DBL_EPSILON);
    }
    double below = SENTINEL;
    assert_int_equal(grn_quasiparticle_gamma_t(nextafter(1.0, 0.0), &below), GRN_OK);
    assert_near(below, 1.0, 2 * DBL_EPSILON);
}

/*
 * The transfer of one elastic collision from first principles: m1 at speed
 * v hits m2 at rest; v1' = (m1 - m2) v / (m1 + m2), v2' = 2 m1 v / (m1 + m2)
 * (the solution of momentum and energy conservation), T = m2 v2'^2 /
 * (m1 v^2), and what m1 keeps, (v1' / v)^2, is 1 - T. For m1 < m2 that kept
 * share is what Eq. 5 reflects: gamma_R(m1 / m2).
 */
static void test_collision_from_conservation_laws(void **state)
{
    (void)state;
    const double m1[] = {1.0, 1.0, 3.0, 0.2, 7.0};
    const double m2[] = {1.0, 4.0, 1.0, 5.0, 0.01};
    const double v = 1.7;
    for (size_t i = 0; i < sizeof m1 / sizeof m1[0]; i++) {
        const double s = m1[i] + m2[i];
        const double v1 = (m1[i] - m2[i]) * v / s, v2 = 2.0 * m1[i] * v / s;
        const double e0 = 0.5 * m1[i] * v * v, kept = (v1 / v) * (v1 / v);
        double t = SENTINEL;
        assert_int_equal(grn_quasiparticle_collision_transfer(m1[i] / m2[i], &t), GRN_OK);
        assert_near(t, 0.5 * m2[i] * v2 * v2 / e0, TOL);
        assert_near(1.0 - t, kept, TOL);
        if (m1[i] < m2[i]) {
            double gr = SENTINEL;
            assert_int_equal(grn_quasiparticle_gamma_r(m1[i] / m2[i], &gr), GRN_OK);
            assert_near(gr, kept, TOL);
        }
    }
}

/*
 * Pair symmetry: one collision transfers the same share for beta and
 * 1/beta. Eq. 5 keeps it only below 1: gamma_T(beta) = T(1/beta) for
 * beta < 1, while gamma_T(1/beta) = 1.
 */
static void test_pair_symmetry(void **state)
{
    (void)state;
    const double beta[] = {1e-6, 1e-3, 0.1, 0.25, 0.5, 0.9, 0.999};
    for (size_t i = 0; i < sizeof beta / sizeof beta[0]; i++) {
        double t = SENTINEL, t_inv = SENTINEL, gt = SENTINEL, gt_inv = SENTINEL;
        assert_int_equal(grn_quasiparticle_collision_transfer(beta[i], &t), GRN_OK);
        assert_int_equal(grn_quasiparticle_collision_transfer(1.0 / beta[i], &t_inv), GRN_OK);
        assert_int_equal(grn_quasiparticle_gamma_t(beta[i], &gt), GRN_OK);
        assert_int_equal(grn_quasiparticle_gamma_t(1.0 / beta[i], &gt_inv), GRN_OK);
        assert_rel(t_inv, t, 8 * DBL_EPSILON);
        assert_rel(gt, t_inv, 8 * DBL_EPSILON);
        assert_true(gt_inv == 1.0);
    }
}

/* eta in closed form: sign(1 - b) (1 - b)^2 / (1 + 6 b + b^2), b = beta+. */
static double eta_closed_form(double b)
{
    const double g = (1.0 - b) * (1.0 - b) / (1.0 + 6.0 * b + b * b);
    return b >= 1.0 ? -g : g;
}

/*
 * Identities at every angle: beta+ beta- = 1; one direction passes
 * everything and the other T(beta+); gamma_T + gamma_R = 1; ratio and eta
 * as defined; eta in closed form (from (1 + b)^2 - 4 b = (1 - b)^2).
 */
static void test_result_identities(void **state)
{
    (void)state;
    const grn_quasiparticle_params junctions[] = {params(2, 1.0), params(1, 1.0),
                                                  params(3, 1.0), params(2, 3.5)};
    for (size_t j = 0; j < sizeof junctions / sizeof junctions[0]; j++)
        for (double deg = 0.0; deg < 90.0; deg += 5.0) {
            grn_quasiparticle_result r = eval_ok(rad(deg), &junctions[j]);
            double t = SENTINEL;
            assert_int_equal(grn_quasiparticle_collision_transfer(r.beta_plus, &t), GRN_OK);
            assert_near(r.beta_plus * r.beta_minus, 1.0, 4 * DBL_EPSILON);
            assert_near(fmax(r.gamma_t_plus, r.gamma_t_minus), 1.0, 0.0);
            assert_near(fmin(r.gamma_t_plus, r.gamma_t_minus), t, TOL);
            assert_near(r.gamma_t_plus + r.gamma_r_plus, 1.0, 4 * DBL_EPSILON);
            assert_near(r.gamma_t_minus + r.gamma_r_minus, 1.0, 4 * DBL_EPSILON);
            assert_near(r.ratio, r.gamma_t_minus / r.gamma_t_plus, TOL);
            assert_near(r.eta, eta_closed_form(r.beta_plus), TOL);
        }
}

/*
 * eta rises with alpha (beta+ falls, and eta is decreasing in beta+) and
 * changes sign where beta+ = 1: cos^2(alpha*) = 1 / (n mu), i.e. 45 deg for
 * the paper's junction and acos(1/sqrt(3)) = 54.74 deg for three branches.
 */
static void test_eta_monotone_and_crossover(void **state)
{
    (void)state;
    const grn_quasiparticle_params p2 = params(2, 1.0), p3 = params(3, 1.0);
    double prev = -1.0;
    for (double deg = 0.0; deg < 89.9; deg += 0.5) {
        grn_quasiparticle_result r = eval_ok(rad(deg), &p2);
        assert_true(r.eta > prev);
        prev = r.eta;
    }
    assert_true(eval_ok(rad(44.9), &p2).eta < 0.0);
    assert_true(eval_ok(rad(45.1), &p2).eta > 0.0);
    const double cross3 = acos(1.0 / sqrt(3.0));
    assert_true(eval_ok(cross3 - 1e-3, &p3).eta < 0.0);
    assert_true(eval_ok(cross3 + 1e-3, &p3).eta > 0.0);
}

/* The largest accepted angle, the double just below pi/2: finite, eta -> 1. */
static void test_largest_angle(void **state)
{
    (void)state;
    const double alpha = nextafter(HALF_PI, 0.0);
    grn_quasiparticle_result r = eval_ok(alpha, NULL);
    assert_true(r.beta_plus > 0.0 && r.beta_plus < 1e-30);
    assert_true(isfinite(r.beta_minus) && isfinite(r.ratio));
    assert_rel(r.gamma_t_plus, 4.0 * r.beta_plus, 1e-14);
    assert_true(r.gamma_t_minus == 1.0);
    assert_near(r.eta, 1.0, 1e-29);
}

/* The paper's junction by default: NULL and the INIT macro agree. */
static void test_params_init(void **state)
{
    (void)state;
    const grn_quasiparticle_params p = GRN_QUASIPARTICLE_PARAMS_INIT;
    assert_int_equal(p.struct_size, sizeof(grn_quasiparticle_params));
    assert_int_equal(p.n_branches, 2);
    assert_true(p.mass_ratio == 1.0);
    const grn_quasiparticle_result a = eval_ok(rad(40.0), NULL);
    const grn_quasiparticle_result b = eval_ok(rad(40.0), &p);
    assert_memory_equal(&a, &b, sizeof a);
}

static void expect_mass_factor_fails(double alpha, unsigned n, double mu, int code)
{
    double beta = SENTINEL;
    assert_int_equal(grn_quasiparticle_mass_factor(alpha, n, mu, &beta), code);
    assert_true(beta == SENTINEL);
}

static void test_mass_factor_rejects(void **state)
{
    (void)state;
    assert_int_equal(grn_quasiparticle_mass_factor(0.5, 2, 1.0, NULL), GRN_EINVAL);
    expect_mass_factor_fails(NAN, 2, 1.0, GRN_EINVAL);
    expect_mass_factor_fails(INFINITY, 2, 1.0, GRN_EINVAL);
    expect_mass_factor_fails(-INFINITY, 2, 1.0, GRN_EINVAL);
    expect_mass_factor_fails(0.5, 2, NAN, GRN_EINVAL);
    expect_mass_factor_fails(0.5, 2, INFINITY, GRN_EINVAL);
    expect_mass_factor_fails(0.5, 2, -INFINITY, GRN_EINVAL);
    /* outside 0 <= alpha < pi/2 */
    expect_mass_factor_fails(-1e-300, 2, 1.0, GRN_EDOMAIN);
    expect_mass_factor_fails(-0.5, 2, 1.0, GRN_EDOMAIN);
    expect_mass_factor_fails(HALF_PI, 2, 1.0, GRN_EDOMAIN);
    expect_mass_factor_fails(2.0, 2, 1.0, GRN_EDOMAIN);
    expect_mass_factor_fails(PI, 2, 1.0, GRN_EDOMAIN);
    /* no branch, massless or negative branch grains */
    expect_mass_factor_fails(0.5, 0, 1.0, GRN_EDOMAIN);
    expect_mass_factor_fails(0.5, 2, 0.0, GRN_EDOMAIN);
    expect_mass_factor_fails(0.5, 2, -0.0, GRN_EDOMAIN);
    expect_mass_factor_fails(0.5, 2, -1.0, GRN_EDOMAIN);
    /* beta+ or beta- = 1/beta+ not a normal double */
    expect_mass_factor_fails(0.0, 2, 1e308, GRN_EDOMAIN);
    expect_mass_factor_fails(0.0, 1, 1e-310, GRN_EDOMAIN);
    expect_mass_factor_fails(0.0, 1, 1e308, GRN_EDOMAIN);
    expect_mass_factor_fails(nextafter(HALF_PI, 0.0), 1, 1e-280, GRN_EDOMAIN);
    /* -0.0 is a valid zero angle */
    double beta = SENTINEL;
    assert_int_equal(grn_quasiparticle_mass_factor(-0.0, 2, 1.0, &beta), GRN_OK);
    assert_true(beta == 2.0);
}

typedef int (*beta_fn)(double, double *);

static void expect_beta_fn_rejects(beta_fn fn)
{
    const double bad_value[] = {NAN, INFINITY, -INFINITY};
    const double out_of_domain[] = {0.0, -0.0, -1e-300, -1.0, -DBL_MAX};
    double out = SENTINEL;
    for (size_t i = 0; i < sizeof bad_value / sizeof bad_value[0]; i++)
        assert_int_equal(fn(bad_value[i], &out), GRN_EINVAL);
    for (size_t i = 0; i < sizeof out_of_domain / sizeof out_of_domain[0]; i++)
        assert_int_equal(fn(out_of_domain[i], &out), GRN_EDOMAIN);
    assert_true(out == SENTINEL);
    assert_int_equal(fn(0.5, NULL), GRN_EINVAL);
}

static void test_beta_functions_reject(void **state)
{
    (void)state;
    expect_beta_fn_rejects(grn_quasiparticle_gamma_t);
    expect_beta_fn_rejects(grn_quasiparticle_gamma_r);
    expect_beta_fn_rejects(grn_quasiparticle_collision_transfer);
}

static void expect_evaluate_fails(double alpha, const grn_quasiparticle_params *p,
                                  int code)
{
    grn_quasiparticle_result r, before;
    memset(&r, 0xA5, sizeof r);
    before = r;
    assert_int_equal(grn_quasiparticle_evaluate(alpha, p, &r), code);
    assert_memory_equal(&r, &before, sizeof r);
}

static void test_evaluate_rejects(void **state)
{
    (void)state;
    const double ok = rad(50.0);
    grn_quasiparticle_params p = GRN_QUASIPARTICLE_PARAMS_INIT;
    assert_int_equal(grn_quasiparticle_evaluate(ok, NULL, NULL), GRN_EINVAL);
    assert_int_equal(grn_quasiparticle_evaluate(ok, &p, NULL), GRN_EINVAL);
    expect_evaluate_fails(NAN, NULL, GRN_EINVAL);
    expect_evaluate_fails(INFINITY, &p, GRN_EINVAL);
    expect_evaluate_fails(-0.1, NULL, GRN_EDOMAIN);
    expect_evaluate_fails(HALF_PI, &p, GRN_EDOMAIN);

    const size_t sizes[] = {0, sizeof p - 1, sizeof p + 8, (size_t)-1};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        p.struct_size = sizes[i];
        expect_evaluate_fails(ok, &p, GRN_EVERSION);
    }
    p = params(0, 1.0);
    expect_evaluate_fails(ok, &p, GRN_EDOMAIN);
    p = params(2, -1.0);
    expect_evaluate_fails(ok, &p, GRN_EDOMAIN);
    p = params(2, 0.0);
    expect_evaluate_fails(ok, &p, GRN_EDOMAIN);
    p = params(2, NAN);
    expect_evaluate_fails(ok, &p, GRN_EINVAL);
    p = params(2, INFINITY);
    expect_evaluate_fails(ok, &p, GRN_EINVAL);
    p = params(2, 1e308);
    expect_evaluate_fails(0.0, &p, GRN_EDOMAIN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deg_to_rad),
        cmocka_unit_test(test_paper_30_degrees),
        cmocka_unit_test(test_paper_45_degrees),
        cmocka_unit_test(test_paper_60_degrees),
        cmocka_unit_test(test_mass_factor_paper),
        cmocka_unit_test(test_n_branches),
        cmocka_unit_test(test_mass_ratio),
        cmocka_unit_test(test_only_n_mu_product_matters),
        cmocka_unit_test(test_gamma_values),
        cmocka_unit_test(test_gamma_continuous_at_one),
        cmocka_unit_test(test_collision_from_conservation_laws),
        cmocka_unit_test(test_pair_symmetry),
        cmocka_unit_test(test_result_identities),
        cmocka_unit_test(test_eta_monotone_and_crossover),
        cmocka_unit_test(test_largest_angle),
        cmocka_unit_test(test_params_init),
        cmocka_unit_test(test_mass_factor_rejects),
        cmocka_unit_test(test_beta_functions_reject),
        cmocka_unit_test(test_evaluate_rejects),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
