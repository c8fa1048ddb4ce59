/*
 * The exact solitary wave (solitary.h): the profile solves the
 * travelling-wave equation, converges with the grid, scales with the
 * amplitude, and a wave placed on a chain crosses 200 grains keeping its
 * amplitude, its energy and its exact speed; a striker's wave does not.
 *
 * Error model of the runs. The placed state is the exact wave to the
 * profile's accuracy (residual 1e-14, grid-converged to round-off), so
 * what changes the wave in a run is the integrator: Yoshida's sixth-order
 * composition at dt = T/40 (T the wave's time unit, solitary.h) has a
 * global error of order (dt/T)^6 ~ 2.4e-10 per unit time times the
 * run's 200 T, and the step series below (dt = T/20, T/40) shows it: the
 * amplitude's change falls by about 2^6 per halving. The peaks are located
 * by a degree-6 polynomial through seven samples around the largest
 * (interpolation error of order (dt/T)^7), far below the 1e-6 the wave is
 * held to.
 */
#include "test_util.h"

#include "granular/solitary.h"

#define N_GRAINS 240u
#define CROSSING 200u        /* grains between the two timing grains */
#define START_OFFSET 5u      /* first timing grain: this many grains ahead of the centre */
#define WINDOW 12.0          /* grains either side of the peak held to be "the wave" */
#define FIT_POINTS 7         /* samples of the peak fit */

/* ---- the profile ----------------------------------------------------------------- */

static grn_solitary *make_profile(double p, unsigned points_per_grain)
{
    grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;
    o.exponent = p;
    o.points_per_grain = points_per_grain;
    grn_solitary *w = NULL;
    assert_ok(grn_solitary_create(&w, &o));
    return w;
}

static grn_solitary_info info_of(const grn_solitary *w)
{
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    assert_ok(grn_solitary_get_info(w, &info));
    return info;
}

static double strain_at(const grn_solitary *w, double x)
{
    double r;
    assert_ok(grn_solitary_sample(w, x, &r, NULL));
    return r;
}

static double velocity_at(const grn_solitary *w, double x)
{
    double v;
    assert_ok(grn_solitary_sample(w, x, NULL, &v));
    return v;
}

/* Gauss-Legendre nodes and weights on [-1, 1], 20 points (exact for
 * polynomials of degree 39; the integrands below are analytic). */
static const double gl_x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                                0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                                0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                                0.9931285991850949};
static const double gl_w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                                0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                                0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                                0.0176140071391521};

/* integral over [lo, hi] of g(y) f(R(y)), g given by its value at y. */
static double integrate_force(const grn_solitary *w, double p, double lo, double hi,
                              double (*g)(double y, double x), double x)
{
    double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo), sum = 0.0;
    for (int i = 0; i < 10; i++)
        for (int s = -1; s <= 1; s += 2) {
            double y = mid + s * half * gl_x[i], r = strain_at(w, y);
            sum += gl_w[i] * g(y, x) * (r > 0.0 ? pow(r, p) : 0.0);
        }
    return half * sum;
}

static double hat(double y, double x) { return 1.0 - fabs(x - y); }
static double one(double y, double x)
{
    (void)y;
    (void)x;
    return 1.0;
}

/* Eq. 1 in integral form R(x) = int Lambda(x - y) f(R(y)) dy and Eq. 2,
 * W(x) = int_{x-1/2}^{x+1/2} f(R), by quadrature of the sampled profile on
 * the pieces where the kernels are smooth, at points off the grid: an
 * independent check of the spectral solve. */
static void assert_profile_solves_its_equations(double p, double tol)
{
    grn_solitary *w = make_profile(p, 16);
    grn_solitary_info in = info_of(w);
    const double xs[] = {0.0, 0.013, 0.37, 0.5, 1.01, 1.77, 2.5, 3.3};
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
        double x = xs[i];
        double R = integrate_force(w, p, x - 1.0, x, hat, x) + integrate_force(w, p, x, x + 1.0, hat, x);
        double W = integrate_force(w, p, x - 0.5, x + 0.5, one, x);
        assert_near(strain_at(w, x), R, tol * in.peak_strain);
        assert_near(velocity_at(w, x), W, tol * in.peak_velocity);
    }
    grn_solitary_destroy(w);
}

/* The profile solves Eq. 1 and 2 to its residual (1e-14) plus the
 * quadrature's round-off: 1e-12 of the peak, 100 times below the 1e-10
 * asked of it. */
static void test_profile_solves_the_travelling_wave_equation(void **state)
{
    (void)state;
    assert_profile_solves_its_equations(1.5, 1e-12);
    assert_profile_solves_its_equations(2.0, 1e-12);
    assert_profile_solves_its_equations(1.2, 1e-12);
}

/* Spectral convergence: the profile on 8, 16 and 32 points per grain
 * agrees with the one on 64 to round-off (1e-13 of the peak) at off-grid
 * offsets, and the residual is below the tolerance on every grid; 4 points
 * per grain leave the top of the spectrum of f(R) above round-off and are
 * refused. */
static void test_profile_converges_with_the_grid(void **state)
{
    (void)state;
    grn_solitary *fine = make_profile(1.5, 64);
    grn_solitary_info fi = info_of(fine);
    const unsigned grids[] = {8, 16, 32};
    for (size_t g = 0; g < 3; g++) {
        grn_solitary *w = make_profile(1.5, grids[g]);
        grn_solitary_info in = info_of(w);
        assert_below(in.residual, 1e-14);
        for (double x = 0.0; x < 6.0; x += 0.237) {
            assert_near(strain_at(w, x), strain_at(fine, x), 1e-13 * fi.peak_strain);
            assert_near(velocity_at(w, x), velocity_at(fine, x), 1e-13 * fi.peak_velocity);
        }
        grn_solitary_destroy(w);
    }
    grn_solitary_destroy(fine);
    grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;
    o.points_per_grain = 4;
    grn_solitary *coarse = NULL;
    assert_status(grn_solitary_create(&coarse, &o), GRN_EDOMAIN);
    assert_null(coarse);
}

/* The automatic grid and window follow the exponent: a narrow wave (p = 5)
 * gets a finer grid, a wide one (p = 1.1) a longer window, and both match
 * the profile made on a fixed finer grid to round-off. */
static void test_automatic_grid_and_window(void **state)
{
    (void)state;
    const double ps[] = {5.0, 1.1};
    for (size_t i = 0; i < 2; i++) {
        grn_solitary *w = make_profile(ps[i], 0), *fine = make_profile(ps[i], 128);
        grn_solitary_info in = info_of(w), fi = info_of(fine);
        assert_true(in.points / (2.0 * in.half_width) >= (ps[i] > 2.0 ? 32.0 : 16.0));
        assert_true(in.half_width >= (ps[i] < 1.2 ? 16.0 : 8.0));
        for (double x = 0.0; x < in.tail; x += 0.173) {
            assert_near(strain_at(w, x), strain_at(fine, x), 1e-13 * fi.peak_strain);
            assert_near(velocity_at(w, x), velocity_at(fine, x), 1e-13 * fi.peak_velocity);
        }
        grn_solitary_destroy(w);
        grn_solitary_destroy(fine);
    }
}

/* The Hertz wave: even, peak 1.4873593743494 (independent of the grid and
 * the window to 1e-13), width: 5 grains above 1e-3 of the peak speed
 * (docs/solitary-wave.md), tails below DBL_EPSILON beyond about 5 grains. */
static void test_hertz_profile_shape(void **state)
{
    (void)state;
    grn_solitary *w = make_profile(1.5, 16);
    grn_solitary_info in = info_of(w);
    assert_rel(in.peak_strain, 1.4873593743494, 1e-13);
    assert_true(in.tail > 4.5 && in.tail < 5.5);
    for (double x = 0.1; x < 5.0; x += 0.3) {
        assert_near(strain_at(w, -x), strain_at(w, x), 1e-15);
        assert_true(velocity_at(w, x) < velocity_at(w, x - 0.1));
    }
    int above = 0;
    for (int j = -6; j <= 6; j++)
        above += velocity_at(w, j) > 1e-3 * in.peak_velocity;
    assert_int_equal(above, 5);
    assert_true(strain_at(w, in.tail + 0.01) == 0.0);
    grn_solitary_destroy(w);
}

/* The lattice energy is the same at every phase of the wave (it is the
 * energy of one solution at different times) to round-off. */
static void test_lattice_energy_is_independent_of_the_phase(void **state)
{
    (void)state;
    grn_solitary *w = make_profile(1.5, 16);
    grn_solitary_info in = info_of(w);
    for (double phase = 0.0; phase < 1.0; phase += 0.125) {
        double e = 0.0;
        for (int j = -8; j <= 8; j++) {
            double v = velocity_at(w, j - phase), r = strain_at(w, j + 0.5 - phase);
            e += 0.5 * v * v + pow(r, 2.5) / 2.5;
        }
        assert_rel(e, in.energy, 1e-13);
    }
    grn_solitary_destroy(w);
}

/* c = sqrt(k/m) a^{(p-1)/2}, v_peak = (a/T) W(0): speeds follow
 * v_peak^{(p-1)/(p+1)} and (k/m)^{1/(p+1)}. */
static void test_speed_scales_with_amplitude_mass_and_stiffness(void **state)
{
    (void)state;
    grn_solitary *w = make_profile(1.5, 16);
    grn_solitary_info in = info_of(w);
    double c1, c2, c3, a, T;
    assert_ok(grn_solitary_speed(w, 1.0, 1.0, in.peak_velocity, &c1));
    assert_rel(c1, 1.0, 1e-15);
    assert_ok(grn_solitary_scale(w, 1.0, 1.0, in.peak_velocity, &a, &T));
    assert_rel(a, 1.0, 1e-15);
    assert_ok(grn_solitary_speed(w, TU_MASS, GRN_PAPER_HERTZ_K, 1.0, &c1));
    assert_ok(grn_solitary_speed(w, TU_MASS, GRN_PAPER_HERTZ_K, 32.0, &c2));
    assert_rel(c2 / c1, 2.0, 1e-14); /* 32^{1/5} */
    assert_ok(grn_solitary_speed(w, 4.0 * TU_MASS, GRN_PAPER_HERTZ_K, 1.0, &c3));
    assert_rel(c1 / c3, pow(4.0, 0.4), 1e-14);
    grn_solitary_destroy(w);
}

/* ---- runs on a chain ------------------------------------------------------------- */

/* A chain of N_GRAINS paper grains (Hertz, k = GRN_PAPER_HERTZ_K) and a
 * simulation of it with the given integrator and step. */
typedef struct chain_run {
    grn_network *net;
    grn_sim *sim;
    size_t chain, first;
    double axis[2];
} chain_run;

static chain_run make_chain_run(const grn_integrator_type *it, double dt, grn_model model,
                                const double axis[2])
{
    chain_run r;
    assert_ok(grn_network_create(&r.net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = N_GRAINS;
    spec.axis[0] = axis[0];
    spec.axis[1] = axis[1];
    assert_ok(grn_chain_add(r.net, &spec, &r.chain));
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.integrator = it;
    o.dt = dt;
    o.model = model;
    assert_ok(grn_sim_create(&r.sim, r.net, &o));
    size_t n;
    assert_ok(grn_sim_chain(r.sim, r.chain, &r.first, &n, r.axis));
    return r;
}

static void free_chain_run(chain_run *r)
{
    grn_sim_destroy(r->sim);
    grn_network_destroy(r->net);
}

/* Speed of chain grain k (1-based) along dir * axis. */
static double speed_along(const chain_run *r, size_t k, int dir)
{
    double v[2];
    assert_ok(grn_sim_velocity(r->sim, r->first + k - 1, v));
    return dir * (v[0] * r->axis[0] + v[1] * r->axis[1]);
}

/* The maximum of the polynomial of degree FIT_POINTS - 1 through samples
 * y[i] at s = i - 3 (time (t - t_mid) / dt): monomial coefficients by
 * elimination on the Vandermonde system, then Newton on p'(s) = 0. */
static void fit_peak(const double *y, double *s_peak, double *y_peak)
{
    double A[FIT_POINTS][FIT_POINTS + 1];
    for (int i = 0; i < FIT_POINTS; i++) {
        double s = i - 3, pw = 1.0;
        for (int j = 0; j < FIT_POINTS; j++, pw *= s)
            A[i][j] = pw;
        A[i][FIT_POINTS] = y[i];
    }
    for (int c = 0; c < FIT_POINTS; c++) {
        int piv = c;
        for (int i = c + 1; i < FIT_POINTS; i++)
            if (fabs(A[i][c]) > fabs(A[piv][c]))
                piv = i;
        for (int j = 0; j <= FIT_POINTS; j++) {
            double t = A[c][j];
            A[c][j] = A[piv][j];
            A[piv][j] = t;
        }
        for (int i = 0; i < FIT_POINTS; i++) {
            if (i == c)
                continue;
            double f = A[i][c] / A[c][c];
            for (int j = c; j <= FIT_POINTS; j++)
                A[i][j] -= f * A[c][j];
        }
    }
    double a[FIT_POINTS];
    for (int i = 0; i < FIT_POINTS; i++)
        a[i] = A[i][FIT_POINTS] / A[i][i];
    double s = 0.0;
    for (int it = 0; it < 50; it++) {
        double d1 = 0.0, d2 = 0.0;
        for (int j = FIT_POINTS - 1; j >= 1; j--)
            d1 = d1 * s + j * a[j];
        for (int j = FIT_POINTS - 1; j >= 2; j--)
            d2 = d2 * s + j * (j - 1) * a[j];
        s -= d1 / d2;
    }
    double val = 0.0;
    for (int j = FIT_POINTS - 1; j >= 0; j--)
        val = val * s + a[j];
    *s_peak = s;
    *y_peak = val;
}

/* Step until grain k's speed has passed its maximum, keeping the last
 * FIT_POINTS samples, and locate the maximum (time, speed). */
static void step_to_peak(const chain_run *r, size_t k, int dir, double *t_peak, double *v_peak)
{
    double y[FIT_POINTS], t = 0.0, dt = 0.0;
    assert_ok(grn_sim_dt(r->sim, &dt));
    for (int i = 0; i < FIT_POINTS; i++)
        y[i] = -INFINITY;
    for (;;) {
        assert_ok(grn_sim_step(r->sim, 1));
        memmove(y, y + 1, (FIT_POINTS - 1) * sizeof y[0]);
        y[FIT_POINTS - 1] = speed_along(r, k, dir);
        int is_max = y[3] > 0.0;
        for (int i = 0; i < FIT_POINTS; i++)
            is_max = is_max && y[i] <= y[3];
        if (is_max)
            break;
    }
    assert_ok(grn_sim_time(r->sim, &t));
    double s;
    fit_peak(y, &s, v_peak);
    *t_peak = t + (s - 3.0) * dt;
}

/* What a run of the exact wave over CROSSING grains measured. */
typedef struct crossing {
    double v_start, v_end;   /* peak speeds at the two timing grains, m/s */
    double t_start, t_end;   /* their times, s */
    double outside_fraction; /* energy outside the moving window / total, at the end */
    double energy_error;     /* |E_end - E_placed| / E_placed */
} crossing;

/* Energy of the grains within WINDOW of chain grain `center` (1-based). */
static double window_energy(const chain_run *r, size_t center)
{
    size_t grains[64], n = 0;
    for (size_t k = center - (size_t)WINDOW; k <= center + (size_t)WINDOW; k++)
        grains[n++] = r->first + k - 1;
    double e;
    assert_ok(grn_probe_grains_energy(r->sim, n, grains, &e));
    return e;
}

static double total_energy(const grn_sim *sim)
{
    double kin, pot;
    assert_ok(grn_probe_energy(sim, &kin, &pot));
    return kin + pot;
}

/* Place the exact wave (peak speed v_peak) at `center` moving in `dir`,
 * and time its peak at the grain START_OFFSET ahead and CROSSING further. */
static crossing cross_chain(const grn_integrator_type *it, double dt_over_T, grn_model model,
                            const double axis[2], double center, int dir, double v_peak)
{
    grn_solitary *w = make_profile(1.5, 16);
    double T;
    assert_ok(grn_solitary_scale(w, TU_MASS, GRN_PAPER_HERTZ_K, v_peak, NULL, &T));
    chain_run r = make_chain_run(it, dt_over_T * T, model, axis);
    assert_ok(grn_solitary_place(w, r.sim, r.chain, center, (grn_solitary_direction)dir, v_peak));
    double e0 = total_energy(r.sim);
    size_t k0 = (size_t)lround(center) + (dir > 0 ? START_OFFSET : (size_t)0) -
                (dir > 0 ? (size_t)0 : START_OFFSET);
    size_t k1 = dir > 0 ? k0 + CROSSING : k0 - CROSSING;
    crossing c;
    step_to_peak(&r, k0, dir, &c.t_start, &c.v_start);
    step_to_peak(&r, k1, dir, &c.t_end, &c.v_end);
    double e1 = total_energy(r.sim);
    c.outside_fraction = 1.0 - window_energy(&r, k1) / e1;
    c.energy_error = fabs(e1 - e0) / e0;
    free_chain_run(&r);
    grn_solitary_destroy(w);
    return c;
}

/* Relative change of the peak speed over the crossing. */
static double amplitude_change(const crossing *c) { return c->v_end / c->v_start - 1.0; }

/* Measured speed (grains per second) over exact speed, minus 1. */
static double speed_error(const crossing *c, double v_peak)
{
    grn_solitary *w = make_profile(1.5, 16);
    double exact;
    assert_ok(grn_solitary_speed(w, TU_MASS, GRN_PAPER_HERTZ_K, v_peak, &exact));
    grn_solitary_destroy(w);
    return CROSSING / (c->t_end - c->t_start) / exact - 1.0;
}

/* The exact wave after 200 grains, Yoshida 6 at T/20 and T/40: (file
 * comment) the changes are integration errors of sixth order, so the
 * halving divides them by 2^6 = 64 (asserted within a factor of 2, which
 * also proves they are not a property of the wave: their limit is 0), and
 * at T/40 the amplitude has changed by far less than 1e-6, less than 1e-8
 * of the energy lies outside the window of +-12 grains that moves with the
 * wave (the wave itself holds all but 1e-15 of its energy within 5 grains
 * of its peak), and the measured speed is the exact one: the peak times
 * are fitted to (dt/T)^7 T, 4e-14 of the crossing time, so the speed's
 * error is the integrator's phase error, bounded by the same Richardson
 * argument (below 1e-9). */
static void assert_exact_wave_keeps_its_shape(grn_model model, const double axis[2],
                                              double center, int dir, double v_peak)
{
    crossing coarse = cross_chain(grn_integrator_yoshida6, 1.0 / 20.0, model, axis, center, dir,
                                  v_peak);
    crossing fine = cross_chain(grn_integrator_yoshida6, 1.0 / 40.0, model, axis, center, dir,
                                v_peak);
    double ratio = amplitude_change(&coarse) / amplitude_change(&fine);
    assert_true(ratio > 32.0 && ratio < 128.0);
    assert_below(fabs(amplitude_change(&fine)), 1e-6);
    assert_below(fabs(fine.v_start / v_peak - 1.0), 1e-6);
    assert_below(fine.outside_fraction, 1e-8);
    assert_below(fine.energy_error, 1e-8);
    double speed_ratio = speed_error(&coarse, v_peak) / speed_error(&fine, v_peak);
    assert_true(speed_ratio > 32.0 && speed_ratio < 128.0);
    assert_below(fabs(speed_error(&fine, v_peak)), 1e-9);
}

static void test_exact_wave_crosses_200_grains_toward_grain_n(void **state)
{
    (void)state;
    const double axis[2] = {1.0, 0.0};
    assert_exact_wave_keeps_its_shape(GRN_MODEL_AXIAL, axis, 15.3, GRN_SOLITARY_TOWARD_LAST, 0.5);
}

static void test_exact_wave_crosses_200_grains_toward_grain_1(void **state)
{
    (void)state;
    const double axis[2] = {1.0, 0.0};
    assert_exact_wave_keeps_its_shape(GRN_MODEL_AXIAL, axis, N_GRAINS + 1 - 15.3,
                                      GRN_SOLITARY_TOWARD_FIRST, 0.5);
}

/* Any amplitude (the wave's own time unit sets the step), any axis, the
 * planar model, a centre between grains. */
static void test_exact_wave_at_any_amplitude_axis_and_model(void **state)
{
    (void)state;
    const double diagonal[2] = {0.6, -0.8};
    assert_exact_wave_keeps_its_shape(GRN_MODEL_PLANAR, diagonal, 12.5, GRN_SOLITARY_TOWARD_LAST,
                                      1e-3);
    assert_exact_wave_keeps_its_shape(GRN_MODEL_AXIAL, diagonal, 20.75, GRN_SOLITARY_TOWARD_LAST,
                                      20.0);
}

/* The paper's launch on the same chain: grain N_GRAINS struck at v_imp
 * toward grain 1, timed at grains N_GRAINS - 20 and 200 grains further. */
static crossing cross_striker(double dt_over_T, double v_imp)
{
    grn_solitary *w = make_profile(1.5, 16);
    double T;
    assert_ok(grn_solitary_scale(w, TU_MASS, GRN_PAPER_HERTZ_K, 0.68 * v_imp, NULL, &T));
    grn_solitary_destroy(w);
    const double axis[2] = {1.0, 0.0};
    chain_run r = make_chain_run(grn_integrator_yoshida6, dt_over_T * T, GRN_MODEL_AXIAL, axis);
    assert_ok(grn_sim_strike_chain(r.sim, r.chain, v_imp));
    double e0 = total_energy(r.sim);
    crossing c;
    step_to_peak(&r, N_GRAINS - 20, -1, &c.t_start, &c.v_start);
    step_to_peak(&r, N_GRAINS - 20 - CROSSING, -1, &c.t_end, &c.v_end);
    double e1 = total_energy(r.sim);
    c.outside_fraction = 1.0 - window_energy(&r, N_GRAINS - 20 - CROSSING) / e1;
    c.energy_error = fabs(e1 - e0) / e0;
    free_chain_run(&r);
    return c;
}

/* A striker's wave leaves a tail behind it: 0.6 % of the striker's energy
 * (the leading fraction 0.99366 of docs/solitary-wave.md) lies outside the
 * window of the leading wave after 200 grains, 10^5 times the 1e-8 the
 * exact launch is held to; the exact launch holds all but round-off. */
static void test_striker_leaves_a_tail_and_the_exact_launch_does_not(void **state)
{
    (void)state;
    crossing striker = cross_striker(1.0 / 40.0, 1.0);
    const double axis[2] = {1.0, 0.0};
    crossing exact = cross_chain(grn_integrator_yoshida6, 1.0 / 40.0, GRN_MODEL_AXIAL, axis,
                                 N_GRAINS + 1 - 15.3, GRN_SOLITARY_TOWARD_FIRST, 0.681632351);
    assert_true(striker.outside_fraction > 1e-3);
    assert_below(exact.outside_fraction, 1e-8);
}

/* ---- the launch's state and its refusals ----------------------------------------- */

/* A network with one chain of n paper grains and the given law; extra: a
 * loose grain touching chain grain 10 from the side. */
static grn_network *chain_net(size_t n, const grn_force_law *law, int extra, size_t *chain)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = n;
    spec.law = *law;
    assert_ok(grn_chain_add(net, &spec, chain));
    if (extra) {
        const double pos[2] = {10 * TU_DIAMETER, TU_DIAMETER};
        size_t g, k10;
        assert_ok(grn_network_add_grain(net, TU_MASS, 0.5 * TU_DIAMETER, pos, NULL, &g));
        assert_ok(grn_chain_grain(net, *chain, 10, &k10));
        assert_ok(grn_network_add_contact(net, g, k10, law, NULL));
    }
    return net;
}

static grn_force_law hertz(void)
{
    grn_force_law law;
    assert_ok(grn_force_law_hertz(GRN_PAPER_HERTZ_K, &law));
    return law;
}

/* The placed state is the profile: grain velocities (a/T) W(k - center),
 * strains u_k - u_{k+1} = a R(k + 1/2 - center), rest ahead of the wave, and
 * grn_solitary_launch() gives the same state as grn_solitary_place(). */
static void test_placed_state_is_the_profile(void **state)
{
    (void)state;
    const grn_force_law law = hertz();
    size_t chain;
    grn_network *net = chain_net(30, &law, 0, &chain);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL), *twin = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_solitary *w = make_profile(1.5, 16);
    const double center = 12.25, v_peak = 0.3;
    double a, T;
    assert_ok(grn_solitary_scale(w, TU_MASS, GRN_PAPER_HERTZ_K, v_peak, &a, &T));
    for (int dir = -1; dir <= 1; dir += 2) {
        assert_ok(grn_solitary_place(w, sim, chain, center, (grn_solitary_direction)dir, v_peak));
        assert_ok(grn_solitary_launch(twin, chain, center, (grn_solitary_direction)dir, v_peak));
        for (size_t k = 1; k <= 30; k++) {
            size_t g = tu_chain_grain(net, chain, k);
            assert_near(tu_vx(sim, g), dir * a / T * velocity_at(w, (double)k - center), 1e-15 * v_peak);
            assert_true(tu_vx(sim, g) == tu_vx(twin, g) && tu_ux(sim, g) == tu_ux(twin, g));
            if (k < 30) {
                size_t h = tu_chain_grain(net, chain, k + 1);
                assert_near(tu_ux(sim, g) - tu_ux(sim, h), a * strain_at(w, (double)k + 0.5 - center),
                            1e-14 * a);
            }
        }
        size_t front = tu_chain_grain(net, chain, dir > 0 ? 30 : 1);
        assert_true(tu_ux(sim, front) == 0.0 && tu_vx(sim, front) == 0.0);
    }
    grn_solitary_destroy(w);
    grn_sim_destroy(sim);
    grn_sim_destroy(twin);
    grn_network_destroy(net);
}

/* The tails-fit rule at its edges: center - 1/2 > tail is refused at
 * equality and accepted just above; the message names the allowed range. */
static void test_centre_must_leave_room_for_the_tails(void **state)
{
    (void)state;
    const grn_force_law law = hertz();
    size_t chain;
    grn_network *net = chain_net(20, &law, 0, &chain);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_solitary *w = make_profile(1.5, 16);
    grn_solitary_info in = info_of(w);
    const double lo = in.tail + 0.5, hi = 20.5 - in.tail;
    assert_status(grn_solitary_place(w, sim, chain, lo, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_EDOMAIN);
    assert_non_null(strstr(grn_sim_last_error(sim), "too close"));
    assert_status(grn_solitary_place(w, sim, chain, hi, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_EDOMAIN);
    assert_ok(grn_solitary_place(w, sim, chain, lo + 1e-9, GRN_SOLITARY_TOWARD_LAST, 1.0));
    assert_ok(grn_solitary_place(w, sim, chain, hi - 1e-9, GRN_SOLITARY_TOWARD_FIRST, 1.0));
    grn_solitary_destroy(w);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Refused laws: dissipative, linear, a power law of another exponent than
 * the profile's; a contact from outside in the middle of the chain. */
static void assert_refused(const grn_force_law *law, int extra, const char *words)
{
    size_t chain;
    grn_network *net = chain_net(30, law, extra, &chain);
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    grn_solitary *w = make_profile(1.5, 16);
    assert_status(grn_solitary_place(w, sim, chain, 15.0, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_EINVAL);
    assert_non_null(strstr(grn_sim_last_error(sim), words));
    for (size_t k = 1; k <= 30; k++)
        assert_true(tu_vx(sim, tu_chain_grain(net, chain, k)) == 0.0);
    grn_solitary_destroy(w);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_launch_refuses_other_laws_and_side_contacts(void **state)
{
    (void)state;
    grn_force_law law;
    assert_ok(grn_force_law_tsuji(GRN_PAPER_HERTZ_K, 0.1, 0.5 * TU_MASS, &law));
    assert_refused(&law, 0, "not a conservative power law");
    assert_ok(grn_force_law_linear(1e6, &law));
    assert_refused(&law, 0, "not a conservative power law");
    assert_ok(grn_force_law_power(1e12, 2.0, &law));
    assert_refused(&law, 0, "p = 2");
    law = hertz();
    assert_refused(&law, 1, "from outside the chain");
    size_t chain;
    grn_network *one = chain_net(1, &law, 0, &chain), *net = chain_net(30, &law, 0, &chain);
    grn_sim *sim_one = tu_sim(one, 1e-9, GRN_MODEL_AXIAL), *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_status(grn_solitary_launch(sim_one, chain, 1.0, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_EINVAL);
    assert_non_null(strstr(grn_sim_last_error(sim_one), "has 1 grain"));
    /* a wave whose energy k a^{5/2} E overflows (a = 1e234 m) */
    assert_status(grn_solitary_launch(sim, chain, 15.0, GRN_SOLITARY_TOWARD_LAST, 1e300), GRN_EDOMAIN);
    assert_non_null(strstr(grn_sim_last_error(sim), "out of the range of doubles"));
    grn_sim_destroy(sim_one);
    grn_sim_destroy(sim);
    grn_network_destroy(one);
    grn_network_destroy(net);
}

/* A power law with p = 2 launches through grn_solitary_launch() (its own
 * profile) and keeps its amplitude over 20 grains (Yoshida 6 at T/40). */
static void test_launch_with_a_power_law(void **state)
{
    (void)state;
    grn_force_law law;
    assert_ok(grn_force_law_power(1e12, 2.0, &law));
    size_t chain;
    grn_network *net = chain_net(40, &law, 0, &chain);
    grn_solitary *w = make_profile(2.0, 16);
    double T;
    assert_ok(grn_solitary_scale(w, TU_MASS, 1e12, 0.2, NULL, &T));
    grn_solitary_destroy(w);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.integrator = grn_integrator_yoshida6;
    o.dt = T / 40.0;
    chain_run r = {net, NULL, chain, 0, {0.0, 0.0}};
    assert_ok(grn_sim_create(&r.sim, net, &o));
    size_t n;
    assert_ok(grn_sim_chain(r.sim, chain, &r.first, &n, r.axis));
    assert_ok(grn_solitary_launch(r.sim, chain, 8.0, GRN_SOLITARY_TOWARD_LAST, 0.2));
    double t0, v0, t1, v1;
    step_to_peak(&r, 10, 1, &t0, &v0);
    step_to_peak(&r, 30, 1, &t1, &v1);
    assert_rel(v0, 0.2, 1e-8);
    assert_rel(v1, 0.2, 1e-8);
    free_chain_run(&r);
}

/* A fixed grain in the chain: the launch fails on it and the grains it had
 * already set are back where they were. */
static void test_failed_launch_leaves_the_chain_as_it_was(void **state)
{
    (void)state;
    const grn_force_law law = hertz();
    size_t chain;
    grn_network *net = chain_net(30, &law, 0, &chain);
    assert_ok(grn_network_fix_grain(net, tu_chain_grain(net, chain, 3)));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_strike_chain(sim, chain, 1.0));
    assert_ok(grn_sim_step(sim, 3000));
    double v[30], u[30];
    for (size_t k = 1; k <= 30; k++) {
        v[k - 1] = tu_vx(sim, tu_chain_grain(net, chain, k));
        u[k - 1] = tu_ux(sim, tu_chain_grain(net, chain, k));
    }
    assert_status(grn_solitary_launch(sim, chain, 15.0, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_EINVAL);
    assert_non_null(strstr(grn_sim_last_error(sim), "fixed grain"));
    for (size_t k = 1; k <= 30; k++) {
        assert_true(tu_vx(sim, tu_chain_grain(net, chain, k)) == v[k - 1]);
        assert_true(tu_ux(sim, tu_chain_grain(net, chain, k)) == u[k - 1]);
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* An unstable simulation: GRN_ESTATE, as its setters give. */
static void test_launch_on_an_unstable_simulation(void **state)
{
    (void)state;
    const grn_force_law law = hertz();
    size_t chain;
    grn_network *net = chain_net(30, &law, 0, &chain);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = 1e-5;
    o.check_interval = 1u;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    assert_ok(grn_sim_strike_chain(sim, chain, 10.0));
    assert_status(grn_sim_step(sim, 10000), GRN_EUNSTABLE);
    assert_status(grn_solitary_launch(sim, chain, 15.0, GRN_SOLITARY_TOWARD_LAST, 1.0), GRN_ESTATE);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* The chains of the paper's Y (grain 1 of each touches the junction grain,
 * at 30 degrees TBC1 also touches BBC1): each accepts the launch toward the
 * junction, which stays at rest, and the energy placed is the wave's,
 * k a^{5/2} times the dimensionless energy, to round-off. */
static void test_launch_on_the_chains_of_a_y(void **state)
{
    (void)state;
    const double angles[] = {60.0, 30.0};
    for (size_t a = 0; a < 2; a++) {
        grn_yjunction_layout layout = GRN_YJUNCTION_LAYOUT_INIT;
        grn_network *net = tu_paper_y(angles[a], &layout);
        grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
        grn_solitary *w = make_profile(1.5, 0);
        grn_solitary_info in = info_of(w);
        double sa;
        assert_ok(grn_solitary_scale(w, layout.mass[0], layout.law.params[0], 0.7, &sa, NULL));
        for (size_t c = 0; c < GRN_YJUNCTION_CHAINS; c++) {
            assert_ok(grn_sim_reset(sim));
            assert_ok(grn_solitary_place(w, sim, layout.chain[c], 25.5, GRN_SOLITARY_TOWARD_FIRST, 0.7));
            double v[2], kin, pot;
            assert_ok(grn_sim_velocity(sim, layout.junction, v));
            assert_true(v[0] == 0.0 && v[1] == 0.0);
            assert_ok(grn_probe_energy(sim, &kin, &pot));
            assert_rel(kin + pot, layout.law.params[0] * pow(sa, 2.5) * in.energy, 1e-13);
        }
        grn_solitary_destroy(w);
        grn_sim_destroy(sim);
        grn_network_destroy(net);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_profile_solves_the_travelling_wave_equation),
        cmocka_unit_test(test_profile_converges_with_the_grid),
        cmocka_unit_test(test_automatic_grid_and_window),
        cmocka_unit_test(test_hertz_profile_shape),
        cmocka_unit_test(test_lattice_energy_is_independent_of_the_phase),
        cmocka_unit_test(test_speed_scales_with_amplitude_mass_and_stiffness),
        cmocka_unit_test(test_exact_wave_crosses_200_grains_toward_grain_n),
        cmocka_unit_test(test_exact_wave_crosses_200_grains_toward_grain_1),
        cmocka_unit_test(test_exact_wave_at_any_amplitude_axis_and_model),
        cmocka_unit_test(test_striker_leaves_a_tail_and_the_exact_launch_does_not),
        cmocka_unit_test(test_placed_state_is_the_profile),
        cmocka_unit_test(test_centre_must_leave_room_for_the_tails),
        cmocka_unit_test(test_launch_refuses_other_laws_and_side_contacts),
        cmocka_unit_test(test_launch_with_a_power_law),
        cmocka_unit_test(test_failed_launch_leaves_the_chain_as_it_was),
        cmocka_unit_test(test_launch_on_an_unstable_simulation),
        cmocka_unit_test(test_launch_on_the_chains_of_a_y),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
