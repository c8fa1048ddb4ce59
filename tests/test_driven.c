/*
 * Driven precompressed chains: the time domain against the linear answer.
 * Grain 0 of grains 0..N is a fixed grain moved by a sin(omega t)
 * (grn_sim_drive(), the amplitude ramped in smoothly), grains 1..N are free
 * and a static force F0 pushes grain N toward grain 0; the simulation
 * starts from the static equilibrium (equilibrium.h). Each grain's steady
 * amplitude and phase at omega come from the library's DFT with the Hann
 * window over whole periods, and are compared with grn_linchain_response()
 * for the chain of springs K2.
 *
 * Tolerances: at a = 1e-4 delta0 the bar, 1e-3 of the largest
 * amplitude; the nonlinear error there is (3/32) eps^2 S ~ 1e-8 and the fit's
 * leakage from the chain's own modes, which the ramp leaves at a small
 * fraction of the response, is suppressed by the Hann window as
 * 1 / (delta omega T)^3 (delta omega T > 60 here), so the bar holds with a wide
 * margin. At larger amplitudes the measured difference must lie within a
 * factor 3 of grn_linchain_nonlinear_error()'s estimate (the estimate leaves
 * out the second harmonic's mixing back, a term of the same order).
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

#include "test_util.h" /* assert_below() */

#include "granular/equilibrium.h"
#include "granular/linchain.h"
#include "granular/spectrum.h"

#define PI 3.14159265358979323846
#define N 20
#define MASS 0.517e-3
#define RADIUS 2.5e-3
#define HERTZ_K 5.0e9
#define F0 10.0
#define SAMPLES_PER_PERIOD 16
#define RAMP_PERIODS 150.0
#define FIT_PERIODS 300

typedef struct ramp {
    double a, omega, t_ramp;
} ramp;

/* a s(t) sin(omega t), s = sin^2(pi t / (2 T_r)) up to T_r, then 1. */
static int ramped_sine(void *ctx, double t, double *u, double *v, double *acc)
{
    const ramp *r = ctx;
    double s = 1.0, ds = 0.0, dds = 0.0;
    if (t < r->t_ramp) {
        const double w = PI / (2.0 * r->t_ramp), th = w * t;
        s = sin(th) * sin(th);
        ds = w * sin(2.0 * th);
        dds = 2.0 * w * w * cos(2.0 * th);
    }
    const double sn = sin(r->omega * t), cs = cos(r->omega * t), w = r->omega;
    *u = r->a * s * sn;
    *v = r->a * (ds * sn + s * w * cs);
    *acc = r->a * (dds * sn + 2.0 * ds * w * cs - s * w * w * sn);
    return GRN_OK;
}

static grn_network *chain_network(void)
{
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    const double axis[2] = {1.0, 0.0};
    grn_force_law hertz;
    assert_int_equal(grn_force_law_hertz(HERTZ_K, &hertz), GRN_OK);
    for (size_t i = 0; i <= N; i++) {
        const double x[2] = {2.0 * RADIUS * (double)i, 0.0};
        assert_int_equal(grn_network_add_grain(net, MASS, RADIUS, x, axis, NULL), GRN_OK);
        if (i > 0)
            assert_int_equal(grn_network_add_contact(net, i - 1, i, &hertz, NULL), GRN_OK);
    }
    assert_int_equal(grn_network_fix_grain(net, 0), GRN_OK);
    return net;
}

/* The driven run's complex amplitudes (u_i = Re(U_i e^(i omega t)) for the
 * drive a cos(omega t - pi/2) = a sin(omega t)) of grains 0..N. */
static void driven_response(double omega, double a, double *re, double *im)
{
    grn_network *net = chain_network();
    double force[2 * (N + 1)] = {0.0}, u[2 * (N + 1)];
    force[2 * N] = -F0;
    grn_equilibrium_options eo = GRN_EQUILIBRIUM_OPTIONS_INIT;
    eo.force = force;
    assert_int_equal(grn_equilibrium_solve(net, &eo, u, NULL), GRN_OK);
    const double period = 2.0 * PI / omega, dt_sample = period / SAMPLES_PER_PERIOD;
    const double k2 = 1.5 * pow(HERTZ_K, 2.0 / 3.0) * cbrt(F0), omega_c = 2.0 * sqrt(k2 / MASS);
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.integrator = grn_integrator_yoshida6;
    so.dt = dt_sample / ceil(dt_sample * omega_c / 0.1);
    grn_sim *sim = NULL;
    assert_int_equal(grn_sim_create(&sim, net, &so), GRN_OK);
    assert_int_equal(grn_equilibrium_start(sim, net, &eo, u), GRN_OK);
    ramp r = {a, omega, RAMP_PERIODS * period};
    grn_drive d = GRN_DRIVE_INIT;
    d.kind = GRN_DRIVE_CALLBACK;
    d.motion = ramped_sine;
    d.ctx = &r;
    assert_int_equal(grn_sim_drive(sim, 0, &d), GRN_OK);
    const size_t count = (size_t)FIT_PERIODS * SAMPLES_PER_PERIOD + 1;
    double *t = malloc(count * sizeof *t), *x = malloc((N + 1) * count * sizeof *x);
    assert_non_null(t);
    assert_non_null(x);
    for (size_t j = 0; j < count; j++) {
        t[j] = r.t_ramp + (double)j * dt_sample;
        assert_int_equal(grn_sim_advance_to(sim, t[j]), GRN_OK);
        for (size_t i = 0; i <= N; i++) {
            double ui[2];
            assert_int_equal(grn_sim_displacement(sim, i, ui), GRN_OK);
            x[i * count + j] = ui[0] - u[2 * i];
        }
    }
    for (size_t i = 0; i <= N; i++) {
        double amp, phase;
        assert_int_equal(grn_spectrum_dft(count, t, x + i * count, GRN_SPECTRUM_HANN, 1, &omega,
                                          &amp, &phase),
                         GRN_OK);
        re[i] = amp * cos(phase); /* u_i = amp cos(omega t + phase) = Re(U_i e^(i omega t)) */
        im[i] = amp * sin(phase);
    }
    free(t);
    free(x);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

typedef struct comparison {
    double difference, estimate, strain;
} comparison;

/* max_i |U_time - U_lin| / max_i |U_lin| and the linear answer's estimate. */
static comparison compare(double omega_ratio, double a_over_delta0)
{
    const double k2 = 1.5 * pow(HERTZ_K, 2.0 / 3.0) * cbrt(F0), omega_c = 2.0 * sqrt(k2 / MASS);
    const double delta0 = pow(F0 / HERTZ_K, 2.0 / 3.0), omega = omega_ratio * omega_c;
    const double a = a_over_delta0 * delta0;
    double mass[N + 1], spring[N], overlap[N + 2], re[N + 1], im[N + 1], tre[N + 1], tim[N + 1];
    for (size_t i = 0; i <= N; i++)
        mass[i] = MASS;
    for (size_t i = 0; i < N; i++)
        spring[i] = k2;
    for (size_t i = 0; i < N + 2; i++)
        overlap[i] = delta0;
    grn_linchain lin = GRN_LINCHAIN_INIT;
    lin.n = N + 1;
    lin.mass = mass;
    lin.stiffness = spring;
    assert_int_equal(grn_linchain_response(&lin, omega, GRN_LINCHAIN_DISPLACEMENT, 0, -a, re, im),
                     GRN_OK);
    /* -a: the library's drive is a cos(omega t); the run's a sin(omega t) is
     * Re(-i a e^(i omega t)): rotate the linear answer by -pi/2 */
    for (size_t i = 0; i <= N; i++) {
        const double r0 = re[i];
        re[i] = -im[i];
        im[i] = r0;
    }
    comparison c;
    assert_int_equal(grn_linchain_nonlinear_error(&lin, omega, GRN_LINCHAIN_DISPLACEMENT, 0, a,
                                                  overlap, &c.strain, &c.estimate),
                     GRN_OK);
    driven_response(omega, a, tre, tim);
    double size = 0.0, diff = 0.0;
    for (size_t i = 0; i <= N; i++) {
        size = fmax(size, hypot(re[i], im[i]));
        diff = fmax(diff, hypot(tre[i] - re[i], tim[i] - im[i]));
    }
    c.difference = diff / size;
    return c;
}

/* The check: a = 1e-4 delta0, in the pass band and above the cutoff. */
static void test_linear_limit(void **state)
{
    (void)state;
    const double ratios[2] = {0.5, 1.5};
    for (int k = 0; k < 2; k++) {
        const comparison c = compare(ratios[k], 1e-4);
        print_message("omega/omega_c %.2f, a = 1e-4 delta0: difference %.3e, estimate %.3e\n",
                      ratios[k], c.difference, c.estimate);
        assert_below(c.difference, 1e-3);
        assert_rel(c.strain, ratios[k] < 1.0 ? 1e-4 : 1e-4 * (1.0 + exp(-2.0 * acosh(1.5))), 1e-6);
    }
}

/* The estimate against driven runs where the nonlinearity dominates the
 * difference: within a factor 3 either way. */
static void test_nonlinear_error_estimate(void **state)
{
    (void)state;
    const double amplitudes[2] = {1e-2, 3e-2};
    for (int k = 0; k < 2; k++) {
        const comparison c = compare(0.5, amplitudes[k]);
        print_message("a = %g delta0: difference %.3e, estimate %.3e (eps %.3e)\n", amplitudes[k],
                      c.difference, c.estimate, c.strain);
        assert_below(c.difference, 3.0 * c.estimate);
        assert_below(c.estimate, 3.0 * c.difference);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_linear_limit),
        cmocka_unit_test(test_nonlinear_error_estimate),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
