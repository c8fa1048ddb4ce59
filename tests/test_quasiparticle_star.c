/*
 * The quasi-particle theory of stars and asymmetric Ys
 * (grn_quasiparticle_star_partition()): it reduces to the symmetric
 * formulas of grn_quasiparticle_evaluate(); a one-branch star at 0 degrees
 * is a straight chain (full transmission for equal grains, the heavy-light
 * chain's T(mu) otherwise); mirror images give the same numbers; the
 * partition conserves energy; hand-derived cases; refusals.
 *
 * Tolerances: the star's formulas and the symmetric ones evaluate the same
 * expressions in a different order (a 2x2 inverse against cos^2), a few
 * rounding errors of O(1) quantities: 1e-12 is three orders above that and
 * far below any modelling difference. Mirror images negate sin exactly, so
 * every product is the same: they must agree bit for bit.
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "granular/granular.h"

#define TOL 1e-12
#define PI 3.14159265358979323846

#define assert_near(got, want, tol)                                            \
    do {                                                                       \
        const double got_ = (got), want_ = (want);                             \
        if (!(fabs(got_ - want_) <= (tol))) {                                  \
            print_error("%s = %.17g, expected %.17g (tol %g)\n", #got, got_,   \
                        want_, (double)(tol));                                 \
            fail();                                                            \
        }                                                                      \
    } while (0)

static grn_quasiparticle_star star_of(unsigned n, const double *angles, const double *masses)
{
    grn_quasiparticle_star s = GRN_QUASIPARTICLE_STAR_INIT;
    s.n_branches = n;
    for (unsigned k = 0; k < n; k++)
        s.angle_deg[k] = angles[k];
    if (masses)
        for (unsigned c = 0; c <= n; c++)
            s.mass[c] = masses[c];
    return s;
}

static grn_quasiparticle_partition partition(const grn_quasiparticle_star *s,
                                             grn_quasiparticle_launch launch, unsigned branch)
{
    grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT;
    assert_int_equal(grn_quasiparticle_star_partition(s, launch, branch, &p), GRN_OK);
    return p;
}

static int status(const grn_quasiparticle_star *s, grn_quasiparticle_launch launch,
                  unsigned branch)
{
    grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT;
    return grn_quasiparticle_star_partition(s, launch, branch, &p);
}

/* ---- reduction to the symmetric theory ----------------------------------------------- */

static void test_symmetric_y_reduces(void **state)
{
    (void)state;
    const double mus[] = {0.3, 1.0, 2.5};
    for (int m = 0; m < 3; m++)
        for (int deg = 0; deg < 90; deg++) {
            const double angles[] = {deg, -deg}, masses[] = {1.0, mus[m], mus[m]};
            const grn_quasiparticle_star s = star_of(2, angles, masses);
            grn_quasiparticle_params params = GRN_QUASIPARTICLE_PARAMS_INIT;
            params.mass_ratio = mus[m];
            grn_quasiparticle_result r;
            assert_int_equal(grn_quasiparticle_evaluate(deg * (PI / 180.0), &params, &r), GRN_OK);
            const grn_quasiparticle_partition plus = partition(&s, GRN_QUASIPARTICLE_PLUS, 0);
            const grn_quasiparticle_partition minus = partition(&s, GRN_QUASIPARTICLE_MINUS, 0);
            assert_near(plus.beta, r.beta_plus, TOL * r.beta_plus);
            assert_near(minus.beta, r.beta_minus, TOL * r.beta_minus);
            assert_near(plus.gamma_t, r.gamma_t_plus, TOL);
            assert_near(plus.gamma_r, r.gamma_r_plus, TOL);
            assert_near(minus.gamma_t, r.gamma_t_minus, TOL);
            assert_near(minus.gamma_r, r.gamma_r_minus, TOL);
            assert_near(plus.participating, 1.0, TOL);
            /* the two branches share alike */
            assert_near(minus.gamma[1], minus.gamma[2], TOL);
            assert_near(plus.gamma[1], plus.gamma[2], TOL);
            assert_int_equal(plus.inactive, 0);
        }
}

static void test_one_branch_at_zero_is_a_straight_chain(void **state)
{
    (void)state;
    const double angles[] = {0.0};
    const grn_quasiparticle_star s = star_of(1, angles, NULL);
    for (int launch = 0; launch < 3; launch++) {
        const grn_quasiparticle_partition p =
            partition(&s, (grn_quasiparticle_launch)launch, launch == 2 ? 1u : 0u);
        assert_near(p.gamma_t, 1.0, TOL);
        assert_near(p.gamma_r, 0.0, TOL);
        assert_near(p.beta, 1.0, TOL);
    }
    /* a mass interface: the heavy-light chain of the symmetric theory with n = 1 */
    const double mus[] = {0.2, 0.9, 3.0};
    for (int m = 0; m < 3; m++) {
        const double masses[] = {1.0, mus[m]};
        const grn_quasiparticle_star t = star_of(1, angles, masses);
        grn_quasiparticle_params params = GRN_QUASIPARTICLE_PARAMS_INIT;
        params.n_branches = 1;
        params.mass_ratio = mus[m];
        grn_quasiparticle_result r;
        assert_int_equal(grn_quasiparticle_evaluate(0.0, &params, &r), GRN_OK);
        assert_near(partition(&t, GRN_QUASIPARTICLE_PLUS, 0).gamma_t, r.gamma_t_plus, TOL);
        assert_near(partition(&t, GRN_QUASIPARTICLE_MINUS, 0).gamma_t, r.gamma_t_minus, TOL);
        /* a branch launch of the only branch is "+" */
        assert_near(partition(&t, GRN_QUASIPARTICLE_BRANCH, 1).gamma_t, r.gamma_t_plus, TOL);
    }
}

/* ---- hand-derived cases --------------------------------------------------------------- */

static void test_hand_cases(void **state)
{
    (void)state;
    /* Y at 60 deg, one branch struck: three chains 120 deg apart, the body of
     * the other two has M_s = m/2 along the struck axis: beta = 2, halves */
    const double y60[] = {60.0, -60.0};
    const grn_quasiparticle_star y = star_of(2, y60, NULL);
    const grn_quasiparticle_partition b = partition(&y, GRN_QUASIPARTICLE_BRANCH, 1);
    assert_near(b.beta, 2.0, TOL);
    assert_near(b.gamma[0], 0.5, TOL);
    assert_near(b.gamma[2], 0.5, TOL);
    assert_near(b.gamma[1], 0.0, TOL);
    /* {60, 0, -60} "+": kinematic mass sum m cos^2 = 3/2 (beta 3/2), momentum
     * (sum m cos)^2 / sum m = 4/3: the colliding share is their ratio 8/9 */
    const double fan[] = {60.0, 0.0, -60.0};
    const grn_quasiparticle_star f = star_of(3, fan, NULL);
    const grn_quasiparticle_partition p = partition(&f, GRN_QUASIPARTICLE_PLUS, 0);
    assert_near(p.beta, 1.5, TOL);
    assert_near(p.participating, 8.0 / 9.0, TOL);
    assert_near(p.gamma_t, 8.0 / 9.0, TOL);
    /* its "-": beta = 2/3, T = 24/25, shared as m cos^2 / (3/2): 1/6, 2/3, 1/6 */
    const grn_quasiparticle_partition m = partition(&f, GRN_QUASIPARTICLE_MINUS, 0);
    assert_near(m.beta, 2.0 / 3.0, TOL);
    assert_near(m.gamma_t, 24.0 / 25.0, TOL);
    assert_near(m.gamma[2], 24.0 / 25.0 * 2.0 / 3.0, TOL);
    assert_near(m.gamma[1], 24.0 / 25.0 / 6.0, TOL);
    /* its middle branch struck: the side branches point back along the
     * wave's way; pushed by the body as a whole they would be pulled (the
     * first is dropped, the second then takes no impulse): the MC opposite
     * takes everything */
    const grn_quasiparticle_partition s = partition(&f, GRN_QUASIPARTICLE_BRANCH, 2);
    assert_near(s.gamma[0], 1.0, TOL);
    assert_near(s.gamma[1] + s.gamma[3], 0.0, TOL);
    assert_true(s.inactive & (1u << 1));
}


/* ---- a Y from the conservation laws alone ------------------------------------------- */

static double cross(const double a[2], const double b[2]) { return a[0] * b[1] - a[1] * b[0]; }

/* One collision at a massless junction of three chains, solved directly:
 * the balance J0 e0 + J1 e1 + J2 e2 = 0 has the null vector
 * (e1 x e2, e2 x e0, e0 x e1); energy fixes its magnitude. w: outward
 * velocities before; out: after. */
static void y_collision(double e[3][2], const double m[3], const double w[3], double out[3])
{
    const double nv[3] = {cross(e[1], e[2]), cross(e[2], e[0]), cross(e[0], e[1])};
    double num = 0.0, den = 0.0;
    for (int c = 0; c < 3; c++) {
        num += w[c] * nv[c];
        den += nv[c] * nv[c] / m[c];
    }
    const double lambda = -2.0 * num / den;
    for (int c = 0; c < 3; c++) {
        assert_true(lambda * nv[c] >= -1e-12); /* every contact pushes */
        out[c] = w[c] + lambda * nv[c] / m[c];
    }
}

static void test_y_from_conservation_laws(void **state)
{
    (void)state;
    /* Ys whose "+" is light (a single collision) and any "-" */
    const double ys[][5] = {{40.0, -70.0, 1.0, 1.0, 1.0},  {60.0, -60.0, 1.0, 1.0, 2.0},
                            {50.0, -80.0, 1.0, 0.7, 1.3},  {65.0, -35.0, 2.0, 1.0, 1.0},
                            {75.0, -45.0, 1.0, 0.5, 0.8}};
    for (size_t y = 0; y < sizeof ys / sizeof ys[0]; y++) {
        const double *v = ys[y];
        const double angles[] = {v[0], v[1]}, masses[] = {v[2], v[3], v[4]};
        const grn_quasiparticle_star s = star_of(2, angles, masses);
        double e[3][2] = {{-1.0, 0.0}};
        for (int k = 1; k < 3; k++) {
            e[k][0] = cos(angles[k - 1] * PI / 180.0);
            e[k][1] = sin(angles[k - 1] * PI / 180.0);
        }
        const grn_quasiparticle_partition plus = partition(&s, GRN_QUASIPARTICLE_PLUS, 0);
        assert_true(plus.beta < 1.0);
        const double w_plus[3] = {0.0, -1.0, -1.0};
        double after[3];
        y_collision(e, masses, w_plus, after);
        const double e_in = 0.5 * (masses[1] + masses[2]);
        for (int c = 0; c < 3; c++)
            assert_near(plus.gamma[c], 0.5 * masses[c] * after[c] * after[c] / e_in, TOL);
        const grn_quasiparticle_partition minus = partition(&s, GRN_QUASIPARTICLE_MINUS, 0);
        const double w_minus[3] = {-1.0, 0.0, 0.0};
        y_collision(e, masses, w_minus, after);
        const double e1 = 0.5 * masses[1] * after[1] * after[1],
                     e2 = 0.5 * masses[2] * after[2] * after[2];
        /* one collision splits in the ratio of the model's shares */
        assert_near(minus.gamma[1] / minus.gamma_t, e1 / (e1 + e2), TOL);
        if (minus.beta < 1.0) /* light: a single collision is all there is */
            assert_near(minus.gamma_t, (e1 + e2) / (0.5 * masses[0]), TOL);
        else /* heavy: the MC's particle still moves in after it, as the model's rule says */
            assert_true(after[0] < 0.0);
    }
}

/* ---- symmetry and energy -------------------------------------------------------------- */

/* A deterministic spread of stars: angles in (-180, 180), masses in [0.25, 4]. */
static grn_quasiparticle_star spread_star(unsigned seed)
{
    uint64_t x = 0x9e3779b97f4a7c15ull * (seed + 1u);
    grn_quasiparticle_star s = GRN_QUASIPARTICLE_STAR_INIT;
    s.n_branches = 1u + (unsigned)(seed % GRN_QUASIPARTICLE_MAX_BRANCHES);
    for (unsigned c = 0; c <= GRN_QUASIPARTICLE_MAX_BRANCHES; c++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        const double u = (double)(x >> 11) / 9007199254740992.0;
        if (c < GRN_QUASIPARTICLE_MAX_BRANCHES)
            s.angle_deg[c] = -179.0 + 358.0 * u;
        s.mass[c] = pow(4.0, 2.0 * u - 1.0);
    }
    return s;
}

static void test_mirror_and_energy(void **state)
{
    (void)state;
    unsigned accepted = 0;
    for (unsigned seed = 0; seed < 400; seed++) {
        const grn_quasiparticle_star s = spread_star(seed);
        grn_quasiparticle_star m = s;
        for (unsigned k = 0; k < s.n_branches; k++)
            m.angle_deg[k] = -s.angle_deg[k];
        for (unsigned launch = 0; launch < 2 + s.n_branches; launch++) {
            const grn_quasiparticle_launch l =
                launch < 2 ? (grn_quasiparticle_launch)launch : GRN_QUASIPARTICLE_BRANCH;
            const unsigned br = launch < 2 ? 0u : launch - 1u;
            grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT,
                                        q = GRN_QUASIPARTICLE_PARTITION_INIT;
            const int rp = grn_quasiparticle_star_partition(&s, l, br, &p);
            const int rq = grn_quasiparticle_star_partition(&m, l, br, &q);
            assert_int_equal(rp, rq);
            if (rp != GRN_OK) {
                assert_int_equal(rp, GRN_EDOMAIN);
                continue;
            }
            accepted++;
            double sum = 0.0;
            for (unsigned c = 0; c < p.n_chains; c++) {
                assert_true(p.gamma[c] == q.gamma[c]);
                assert_true(p.gamma[c] >= 0.0 && p.gamma[c] <= 1.0 + TOL);
                sum += p.gamma[c];
            }
            assert_true(p.beta == q.beta && p.participating == q.participating);
            assert_near(sum, 1.0, TOL);
            assert_near(p.gamma_t + p.gamma_r, 1.0, TOL);
            assert_true(p.participating > 0.0 && p.participating <= 1.0 + TOL);
        }
    }
    assert_true(accepted > 400); /* most stars can balance most launches */
}

/* ---- refusals ------------------------------------------------------------------------- */

static void test_refusals(void **state)
{
    (void)state;
    const double same_side[] = {30.0, 60.0}, tilted[] = {30.0}, y[] = {60.0, -60.0};
    grn_quasiparticle_star s = star_of(2, same_side, NULL);
    /* every chain on one side of a line through the junction: nothing balances */
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_MINUS, 0), GRN_EDOMAIN);
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EDOMAIN);
    s = star_of(1, tilted, NULL); /* the transverse momentum has nowhere to go */
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_MINUS, 0), GRN_EDOMAIN);
    s = star_of(2, y, NULL);
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_BRANCH, 0), GRN_EINVAL);
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_BRANCH, 3), GRN_EINVAL);
    assert_int_equal(status(&s, (grn_quasiparticle_launch)3, 0), GRN_EINVAL);
    s.angle_deg[1] = 180.0;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EDOMAIN);
    s.angle_deg[1] = NAN;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EINVAL);
    s = star_of(2, y, NULL);
    s.mass[2] = 0.0;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EDOMAIN);
    s.mass[2] = INFINITY;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EINVAL);
    s = star_of(2, y, NULL);
    s.n_branches = 0;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EINVAL);
    s.n_branches = GRN_QUASIPARTICLE_MAX_BRANCHES + 1;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EINVAL);
    s = star_of(2, y, NULL);
    s.struct_size = 0;
    assert_int_equal(status(&s, GRN_QUASIPARTICLE_PLUS, 0), GRN_EVERSION);
    /* nothing written on failure */
    s = star_of(2, same_side, NULL);
    grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT;
    p.gamma_t = -7.0;
    assert_int_equal(grn_quasiparticle_star_partition(&s, GRN_QUASIPARTICLE_PLUS, 0, &p),
                     GRN_EDOMAIN);
    assert_true(p.gamma_t == -7.0);
    p.struct_size = 0;
    s = star_of(2, y, NULL);
    assert_int_equal(grn_quasiparticle_star_partition(&s, GRN_QUASIPARTICLE_PLUS, 0, &p),
                     GRN_EVERSION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_symmetric_y_reduces),
        cmocka_unit_test(test_one_branch_at_zero_is_a_straight_chain),
        cmocka_unit_test(test_hand_cases),
        cmocka_unit_test(test_y_from_conservation_laws),
        cmocka_unit_test(test_mirror_and_energy),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
