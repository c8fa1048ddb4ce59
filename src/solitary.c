/*
 * The exact solitary wave of a chain of equal grains with a power-law
 * contact (solitary.h): Petviashvili's iteration on the travelling-wave
 * equation, spectral profiles, scaling and the launch on a chain. Uses
 * only the public API of the simulation.
 */
#include "granular/solitary.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "granular/spectrum.h"
#include "internal.h"

#define SOLITARY_PI 3.14159265358979323846
#define FIRST_HALF_WIDTH 8u   /* grains: the automatic window starts here */
#define MAX_HALF_WIDTH 256u   /* and doubles up to here */
#define MAX_EXPONENT 16.0
#define FIRST_POINTS_PER_GRAIN 16u /* the automatic grid starts here */
#define MIN_POINTS_PER_GRAIN 4u
#define MAX_POINTS_PER_GRAIN 1024u
/* The grid's round-off floor, relative to the peak: an FFT of n points
 * leaves about eps log2(n) of noise; values below this many eps count as
 * zero when the window is checked. */
#define TAIL_NOISE_EPS 16.0
#define EQUAL_MASS_RTOL 1e-12
#define TOUCH_ULPS 64.0

struct grn_solitary {
    double p;
    size_t n;          /* grid points */
    double h;          /* spacing, grains */
    double half;       /* half-width, grains */
    size_t n_cos;      /* cosine coefficients per profile: n/2 + 1 */
    double *strain_cos, *velocity_cos;
    double q1;         /* wavenumber of coefficient 1: 2 pi / (2 half) */
    double peak_strain, peak_velocity, energy, tail, residual;
    unsigned iterations;
};

/* Work arrays of one solve: the iterate and two complex spectra. */
typedef struct solve_work {
    size_t n;
    double h, half, L;
    double *u, *fr, *fi, *ur, *ui;
} solve_work;

/* Fourier multiplier of the hat function Lambda(x) = max(0, 1 - |x|):
 * (2 sin(q/2) / q)^2, 1 at q = 0. */
static double hat_multiplier(double q)
{
    if (q == 0.0)
        return 1.0;
    double b = 2.0 * sin(0.5 * q) / q;
    return b * b;
}

/* Fourier multiplier of the unit box on [-1/2, 1/2]: 2 sin(q/2) / q. */
static double box_multiplier(double q)
{
    return q == 0.0 ? 1.0 : 2.0 * sin(0.5 * q) / q;
}

/* Signed wavenumber of DFT index k on a window of length L. */
static double wavenumber(size_t k, size_t n, double L)
{
    double kk = k <= n / 2 ? (double)k : (double)k - (double)n;
    return 2.0 * SOLITARY_PI * kk / L;
}

static double power_force(double z, double p) { return z > 0.0 ? pow(z, p) : 0.0; }

static int work_alloc(solve_work *w, size_t n, double h, double half)
{
    w->n = n;
    w->h = h;
    w->half = half;
    w->L = 2.0 * half;
    w->u = malloc(5 * n * sizeof(double));
    if (!w->u)
        return GRN_ENOMEM;
    w->fr = w->u + n;
    w->fi = w->fr + n;
    w->ur = w->fi + n;
    w->ui = w->ur + n;
    return GRN_OK;
}

static double grid_x(const solve_work *w, size_t j) { return -w->half + (double)j * w->h; }

/* fr + i fi <- spectrum of f(u); ur + i ui <- spectrum of u. */
static int transform_iterate(solve_work *w, double p)
{
    for (size_t j = 0; j < w->n; j++) {
        w->fr[j] = power_force(w->u[j], p);
        w->fi[j] = 0.0;
        w->ur[j] = w->u[j];
        w->ui[j] = 0.0;
    }
    int rc = grn_spectrum_fft(w->n, w->fr, w->fi, GRN_SPECTRUM_FORWARD);
    if (rc == GRN_OK)
        rc = grn_spectrum_fft(w->n, w->ur, w->ui, GRN_SPECTRUM_FORWARD);
    return rc;
}

/* One Petviashvili step u <- S^{p/(p-1)} M f(u), S = <u,u> / <u, M f(u)>
 * (Parseval: the sums run over the spectra). Returns the residual
 * max |u - M f(u)| / max |u| of the iterate it started from. */
static int petviashvili_step(solve_work *w, double p, double *residual)
{
    int rc = transform_iterate(w, p);
    if (rc != GRN_OK)
        return rc;
    double uu = 0.0, umf = 0.0;
    for (size_t k = 0; k < w->n; k++) {
        double m = hat_multiplier(wavenumber(k, w->n, w->L));
        uu += w->ur[k] * w->ur[k] + w->ui[k] * w->ui[k];
        umf += m * (w->ur[k] * w->fr[k] + w->ui[k] * w->fi[k]);
        w->fr[k] *= m;
        w->fi[k] *= m;
    }
    if (!(umf > 0.0) || !isfinite(uu))
        return GRN_EUNSTABLE;
    double stab = pow(uu / umf, p / (p - 1.0));
    rc = grn_spectrum_fft(w->n, w->fr, w->fi, GRN_SPECTRUM_INVERSE);
    if (rc != GRN_OK)
        return rc;
    double diff = 0.0, top = 0.0;
    for (size_t j = 0; j < w->n; j++) {
        diff = fmax(diff, fabs(w->fr[j] - w->u[j]));
        top = fmax(top, fabs(w->u[j]));
        w->u[j] = stab * w->fr[j];
    }
    *residual = diff / top;
    return GRN_OK;
}

/* Iterate from a Gaussian until the residual reaches tol. */
static int solve(solve_work *w, double p, double tol, unsigned max_it, double *residual,
                 unsigned *iterations)
{
    for (size_t j = 0; j < w->n; j++) {
        double x = grid_x(w, j);
        w->u[j] = exp(-0.5 * x * x);
    }
    for (unsigned it = 1; it <= max_it; it++) {
        int rc = petviashvili_step(w, p, residual);
        if (rc != GRN_OK)
            return rc;
        if (*residual <= tol) {
            *iterations = it;
            return GRN_OK;
        }
    }
    return GRN_EUNSTABLE;
}

/* Whether the grid resolves f(u): the top quarter of its spectrum (|q| from
 * 3/4 of the Nyquist wavenumber up) is below the round-off floor of its
 * mean, sum_j f(u_j) (f >= 0). Leaves the spectra of f(u) and u in w. */
static int spectrum_is_resolved(solve_work *w, double p, int *resolved)
{
    int rc = transform_iterate(w, p);
    if (rc != GRN_OK)
        return rc;
    double top = 0.0;
    for (size_t k = 0; k < w->n; k++) {
        size_t from_zero = k <= w->n / 2 ? k : w->n - k;
        if (4 * from_zero >= 3 * (w->n / 2))
            top = fmax(top, hypot(w->fr[k], w->fi[k]));
    }
    *resolved = top <= TAIL_NOISE_EPS * DBL_EPSILON * w->fr[0];
    return GRN_OK;
}

/* Whether every grid value in the outer quarter of the window is below the
 * round-off floor of the peak. */
static int outer_quarter_is_zero(const solve_work *w)
{
    double peak = w->u[w->n / 2], floor = TAIL_NOISE_EPS * DBL_EPSILON * peak;
    for (size_t j = 0; j < w->n; j++)
        if (fabs(grid_x(w, j)) >= 0.75 * w->half && fabs(w->u[j]) > floor)
            return 0;
    return 1;
}

/* The even cosine coefficients a_k of a real even grid function given by
 * its DFT (re, im) on a window [-half, half): f(x) = sum_k a_k cos(q_k x).
 * The phase e^{i q_k half} moves the origin to x = 0; +k and -k combine. */
static void cosine_coefficients(const solve_work *w, const double *re, const double *im,
                                double *a)
{
    size_t n = w->n, nc = n / 2 + 1;
    for (size_t k = 0; k < nc; k++) {
        double q = wavenumber(k, n, w->L), c = cos(q * w->half), s = sin(q * w->half);
        double pos = (re[k] * c - im[k] * s) / (double)n;
        if (k == 0 || 2 * k == n) {
            a[k] = pos;
            continue;
        }
        size_t m = n - k; /* wavenumber -q */
        double neg = (re[m] * c + im[m] * s) / (double)n;
        a[k] = pos + neg;
    }
}

/* Evaluate a cosine series at x (grains from the peak). */
static double cosine_series(const double *a, size_t nc, double q1, double x)
{
    double sum = 0.0;
    for (size_t k = nc; k-- > 0;)
        sum += a[k] * cos(q1 * (double)k * x);
    return sum;
}

/* Profiles from the converged iterate u: spectra of u (strain) and of
 * B f(u) (velocity, Eq. 2) as cosine series. */
static int store_profiles(grn_solitary *s, solve_work *w)
{
    int rc = transform_iterate(w, s->p);
    if (rc != GRN_OK)
        return rc;
    for (size_t k = 0; k < w->n; k++) {
        double b = box_multiplier(wavenumber(k, w->n, w->L));
        w->fr[k] *= b;
        w->fi[k] *= b;
    }
    cosine_coefficients(w, w->ur, w->ui, s->strain_cos);
    cosine_coefficients(w, w->fr, w->fi, s->velocity_cos);
    return GRN_OK;
}

static void profile_at(const grn_solitary *s, double x, double *strain, double *velocity)
{
    if (strain)
        *strain = cosine_series(s->strain_cos, s->n_cos, s->q1, x);
    if (velocity)
        *velocity = cosine_series(s->velocity_cos, s->n_cos, s->q1, x);
}

/* The tail: the first grid offset from the peak beyond which strain and
 * velocity stay below DBL_EPSILON of their peaks (the profiles decrease
 * with |x|; the grid values beyond are round-off). */
static void find_tail(grn_solitary *s)
{
    double x = 0.0;
    for (;; x += s->h) {
        double r, v;
        profile_at(s, x, &r, &v);
        if ((fabs(r) < DBL_EPSILON * s->peak_strain && fabs(v) < DBL_EPSILON * s->peak_velocity) ||
            x >= s->half)
            break;
    }
    s->tail = x;
}

/* Lattice energy of the wave with its velocity peak on a grain: grains at
 * whole offsets, contacts at half offsets. */
static double lattice_energy(const grn_solitary *s)
{
    double e = 0.0;
    long reach = (long)ceil(s->tail) + 1;
    for (long j = -reach; j <= reach; j++) {
        double r, v;
        profile_at(s, (double)j, NULL, &v);
        profile_at(s, (double)j + 0.5, &r, NULL);
        e += 0.5 * v * v + power_force(r, s->p + 1.0) / (s->p + 1.0);
    }
    return e;
}

static int check_options(const grn_solitary_options *o)
{
    if (o->struct_size != sizeof *o)
        return GRN_EVERSION;
    if (!(o->exponent > 1.0 && o->exponent <= MAX_EXPONENT))
        return GRN_EINVAL;
    if (o->points_per_grain != 0 &&
        (o->points_per_grain < MIN_POINTS_PER_GRAIN || o->points_per_grain > MAX_POINTS_PER_GRAIN ||
         o->points_per_grain % 2 != 0))
        return GRN_EINVAL;
    if (o->half_width == 1 || o->half_width > MAX_HALF_WIDTH)
        return GRN_EINVAL;
    if (!(o->tolerance >= 1e-15 && o->tolerance <= 1e-6) || o->max_iterations < 1)
        return GRN_EINVAL;
    return GRN_OK;
}

/* Solve on windows of half-width `half` and grids of `ppg` points per
 * grain, each doubled while automatic (0 in the options) and the tails do
 * not fit or f(u) is not resolved; leaves the converged grid in w. */
static int solve_window(const grn_solitary_options *o, solve_work *w, double *residual,
                        unsigned *iterations)
{
    unsigned half = o->half_width ? o->half_width : FIRST_HALF_WIDTH;
    unsigned ppg = o->points_per_grain ? o->points_per_grain : FIRST_POINTS_PER_GRAIN;
    for (;;) {
        size_t n = (size_t)half * 2u * ppg;
        int rc = work_alloc(w, n, 1.0 / ppg, (double)half);
        if (rc != GRN_OK)
            return rc;
        rc = solve(w, o->exponent, o->tolerance, o->max_iterations, residual, iterations);
        int resolved = 0;
        if (rc == GRN_OK)
            rc = spectrum_is_resolved(w, o->exponent, &resolved);
        if (rc != GRN_OK)
            return rc;
        int fits = outer_quarter_is_zero(w);
        if (resolved && fits)
            return GRN_OK;
        free(w->u);
        w->u = NULL;
        if (!resolved) {
            if (o->points_per_grain || 2u * ppg > MAX_POINTS_PER_GRAIN)
                return GRN_EDOMAIN;
            ppg *= 2u;
        } else {
            if (o->half_width || 2u * half > MAX_HALF_WIDTH)
                return GRN_EDOMAIN;
            half *= 2u;
        }
    }
}

int grn_solitary_create(grn_solitary **out, const grn_solitary_options *opts)
{
    if (!out)
        return GRN_EINVAL;
    *out = NULL;
    const grn_solitary_options defaults = GRN_SOLITARY_OPTIONS_INIT;
    const grn_solitary_options *o = opts ? opts : &defaults;
    int rc = check_options(o);
    if (rc != GRN_OK)
        return rc;
    solve_work w = {0};
    double residual = 0.0;
    unsigned iterations = 0;
    rc = solve_window(o, &w, &residual, &iterations);
    grn_solitary *s = NULL;
    if (rc == GRN_OK) {
        s = calloc(1, sizeof *s);
        size_t nc = w.n / 2 + 1;
        double *coef = s ? malloc(2 * nc * sizeof(double)) : NULL;
        if (!coef) {
            free(s);
            s = NULL;
            rc = GRN_ENOMEM;
        } else {
            s->p = o->exponent;
            s->n = w.n;
            s->h = w.h;
            s->half = w.half;
            s->n_cos = nc;
            s->strain_cos = coef;
            s->velocity_cos = coef + nc;
            s->q1 = 2.0 * SOLITARY_PI / w.L;
            s->residual = residual;
            s->iterations = iterations;
            rc = store_profiles(s, &w);
        }
    }
    free(w.u);
    if (rc != GRN_OK) {
        grn_solitary_destroy(s);
        return rc;
    }
    profile_at(s, 0.0, &s->peak_strain, &s->peak_velocity);
    find_tail(s);
    s->energy = lattice_energy(s);
    *out = s;
    return GRN_OK;
}

void grn_solitary_destroy(grn_solitary *w)
{
    if (!w)
        return;
    free(w->strain_cos);
    free(w);
}

int grn_solitary_get_info(const grn_solitary *w, grn_solitary_info *info)
{
    if (!w || !info)
        return GRN_EINVAL;
    if (info->struct_size != sizeof *info)
        return GRN_EVERSION;
    info->exponent = w->p;
    info->peak_strain = w->peak_strain;
    info->peak_velocity = w->peak_velocity;
    info->energy = w->energy;
    info->tail = w->tail;
    info->residual = w->residual;
    info->iterations = w->iterations;
    info->points = w->n;
    info->half_width = w->half;
    return GRN_OK;
}

/* The profile, exactly 0 beyond the tail. */
static void wave_at(const grn_solitary *w, double offset, double *strain, double *velocity)
{
    double r = 0.0, v = 0.0;
    if (fabs(offset) <= w->tail)
        profile_at(w, offset, strain ? &r : NULL, velocity ? &v : NULL);
    if (strain)
        *strain = r;
    if (velocity)
        *velocity = v;
}

int grn_solitary_sample(const grn_solitary *w, double offset, double *strain, double *velocity)
{
    if (!w || !isfinite(offset))
        return GRN_EINVAL;
    wave_at(w, offset, strain, velocity);
    return GRN_OK;
}

int grn_solitary_scale(const grn_solitary *w, double mass, double k, double v_peak,
                       double *strain_unit, double *time_unit)
{
    if (!w || !grn__positive(mass) || !grn__positive(k) || !grn__positive(v_peak))
        return GRN_EINVAL;
    /* v_peak = (a / T) W(0), a / T = sqrt(k/m) a^{(p+1)/2} */
    double a = pow(v_peak / (w->peak_velocity * sqrt(k / mass)), 2.0 / (w->p + 1.0));
    double T = sqrt(mass / k * pow(a, 1.0 - w->p));
    if (!isfinite(a) || !isfinite(T) || !(a > 0.0) || !(T > 0.0))
        return GRN_EDOMAIN;
    if (strain_unit)
        *strain_unit = a;
    if (time_unit)
        *time_unit = T;
    return GRN_OK;
}

int grn_solitary_speed(const grn_solitary *w, double mass, double k, double v_peak,
                       double *grains_per_second)
{
    if (!grains_per_second)
        return GRN_EINVAL;
    double T;
    int rc = grn_solitary_scale(w, mass, k, v_peak, NULL, &T);
    if (rc != GRN_OK)
        return rc;
    *grains_per_second = 1.0 / T;
    return GRN_OK;
}

/* ---- the launch ------------------------------------------------------------------ */

/* A chain of the simulation as the launch sees it. */
typedef struct chain_view {
    size_t first, n;
    double axis[2];
    double mass, k, p;
} chain_view;

/* The exponent of a conservative power law (Hertz: 3/2), or 0. */
static double law_exponent(const grn_force_law *law)
{
    if (law->type == grn_force_hertz)
        return 1.5;
    if (law->type == grn_force_power)
        return law->params[1];
    return 0.0;
}

static int check_masses_and_spacing(grn_sim *sim, chain_view *c)
{
    double r_prev = 0.0, x_prev[2] = {0.0, 0.0};
    for (size_t i = 0; i < c->n; i++) {
        size_t g = c->first + i;
        double m, r, x[2];
        int rc = grn_sim_grain(sim, g, &m, &r, x);
        if (rc != GRN_OK)
            return grn_sim_set_error(sim, rc, "launch: grain %zu of the chain is missing", i + 1);
        if (i == 0)
            c->mass = m;
        if (!isfinite(m) || fabs(m - c->mass) > EQUAL_MASS_RTOL * c->mass)
            return grn_sim_set_error(sim, GRN_EINVAL,
                                     "launch: grain %zu of the chain has mass %g kg, grain 1 %g kg: "
                                     "the exact wave needs equal masses",
                                     i + 1, m, c->mass);
        if (i > 0) {
            double d = hypot(x[0] - x_prev[0], x[1] - x_prev[1]);
            double scale = fmax(fmax(fabs(x[0]), fabs(x[1])), r + r_prev);
            if (fabs(d - (r + r_prev)) > TOUCH_ULPS * DBL_EPSILON * scale)
                return grn_sim_set_error(
                    sim, GRN_EINVAL,
                    "launch: grains %zu and %zu of the chain are %.17g m apart, not touching "
                    "(radii sum %.17g m): the exact wave needs no gap and no precompression",
                    i, i + 1, d, r + r_prev);
        }
        r_prev = r;
        x_prev[0] = x[0];
        x_prev[1] = x[1];
    }
    return GRN_OK;
}

/* One law of the chain, found on a contact between consecutive grains. */
static int check_chain_law(grn_sim *sim, chain_view *c, size_t pair, const grn_force_law *law,
                           int *seen)
{
    double p = law_exponent(law);
    if (p <= 1.0)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: the contact of grains %zu and %zu of the chain has the "
                                 "law \"%s\", not a conservative power law k z^p with p > 1",
                                 pair + 1, pair + 2, law->type ? law->type->name : "?");
    if (!*seen) {
        c->k = law->params[0];
        c->p = p;
        *seen = 1;
    } else if (law->params[0] != c->k || p != c->p)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: the contacts of the chain have different laws (k %g, p %g "
                                 "and k %g, p %g): the exact wave needs one law",
                                 c->k, c->p, law->params[0], p);
    return GRN_OK;
}

/* Every pair of consecutive grains has its contact, all with one power
 * law; no other contact touches the chain except at its ends. */
static int check_contacts(grn_sim *sim, chain_view *c)
{
    size_t n_contacts;
    int rc = grn_sim_contact_count(sim, &n_contacts);
    if (rc != GRN_OK)
        return rc;
    size_t pairs = 0;
    int seen = 0;
    const size_t first = c->first, last = c->first + c->n - 1;
    for (size_t ct = 0; ct < n_contacts; ct++) {
        size_t i, j;
        grn_force_law law;
        rc = grn_sim_contact(sim, ct, &i, &j, &law);
        if (rc != GRN_OK)
            return rc;
        int in_i = i >= first && i <= last, in_j = j >= first && j <= last;
        if (!in_i && !in_j)
            continue;
        size_t lo = i < j ? i : j, hi = i < j ? j : i;
        if (in_i && in_j && hi == lo + 1) {
            rc = check_chain_law(sim, c, lo - first, &law, &seen);
            if (rc != GRN_OK)
                return rc;
            pairs++;
            continue;
        }
        size_t inside = in_i ? i : j;
        if ((in_i && in_j) || (inside != first && inside != last))
            return grn_sim_set_error(sim, GRN_EINVAL,
                                     "launch: contact %zu touches grain %zu of the chain from outside "
                                     "the chain: only grains 1 and n may have other contacts",
                                     ct, inside - first + 1);
    }
    if (pairs != c->n - 1)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: the chain has %zu contacts between consecutive grains, "
                                 "not %zu",
                                 pairs, c->n - 1);
    return GRN_OK;
}

static int read_chain(grn_sim *sim, size_t chain, chain_view *c)
{
    int rc = grn_sim_chain(sim, chain, &c->first, &c->n, c->axis);
    if (rc != GRN_OK)
        return grn_sim_set_error(sim, rc, "launch: chain %zu: no such chain", chain);
    if (c->n < 2)
        return grn_sim_set_error(sim, GRN_EINVAL, "launch: chain %zu has %zu grain", chain, c->n);
    rc = check_masses_and_spacing(sim, c);
    if (rc == GRN_OK)
        rc = check_contacts(sim, c);
    return rc;
}

/* The chain's grains' velocities and displacements, for a rollback. */
static int save_chain(grn_sim *sim, const chain_view *c, double *saved)
{
    for (size_t i = 0; i < c->n; i++) {
        int rc = grn_sim_velocity(sim, c->first + i, saved + 4 * i);
        if (rc == GRN_OK)
            rc = grn_sim_displacement(sim, c->first + i, saved + 4 * i + 2);
        if (rc != GRN_OK)
            return grn_sim_set_error(sim, GRN_ESTATE,
                                     "launch: the simulation is unstable: call grn_sim_reset()");
    }
    return GRN_OK;
}

static void restore_chain(grn_sim *sim, const chain_view *c, const double *saved, size_t upto)
{
    for (size_t i = 0; i < upto; i++) {
        (void)grn_sim_set_velocity(sim, c->first + i, saved + 4 * i);
        (void)grn_sim_set_displacement(sim, c->first + i, saved + 4 * i + 2);
    }
}

/* Strain (m) of the contact between chain grains i + 1 and i + 2 (0-based
 * i), whose place along the chain is i + 3/2 in grain numbers. */
static double contact_strain(const grn_solitary *w, double center, double a, size_t i)
{
    double r;
    wave_at(w, (double)i + 1.5 - center, &r, NULL);
    return a * r;
}

/* Set every grain: velocity (a/T) W(j - center) along dir * axis,
 * displacement the sum of the strains of the contacts ahead of it. */
static int set_wave(const grn_solitary *w, grn_sim *sim, const chain_view *c, double center,
                    int dir, double a, double T, size_t *done)
{
    double behind = 0.0; /* strains summed over the contacts already passed */
    for (size_t step = 0; step < c->n; step++) {
        /* walk from the front: toward grain n the front is grain n */
        size_t i = dir > 0 ? c->n - 1 - step : step;
        double W;
        wave_at(w, (double)(i + 1) - center, NULL, &W);
        double v = dir * (a / T) * W, u = dir * behind;
        const double vel[2] = {v * c->axis[0], v * c->axis[1]};
        const double disp[2] = {u * c->axis[0], u * c->axis[1]};
        int rc = grn_sim_set_velocity(sim, c->first + i, vel);
        if (rc == GRN_OK)
            rc = grn_sim_set_displacement(sim, c->first + i, disp);
        if (rc != GRN_OK)
            return rc;
        *done = step + 1;
        /* the contact behind grain i: i-1,i toward grain n; i,i+1 toward grain 1 */
        if (dir > 0 && i > 0)
            behind += contact_strain(w, center, a, i - 1);
        else if (dir < 0 && i + 1 < c->n)
            behind += contact_strain(w, center, a, i);
    }
    return GRN_OK;
}

static int check_launch_args(grn_sim *sim, double center, grn_solitary_direction direction,
                             double v_peak)
{
    if (!isfinite(center))
        return grn_sim_set_error(sim, GRN_EINVAL, "launch: center must be finite (got %g)", center);
    if (direction != GRN_SOLITARY_TOWARD_FIRST && direction != GRN_SOLITARY_TOWARD_LAST)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: direction must be GRN_SOLITARY_TOWARD_FIRST (-1) or "
                                 "GRN_SOLITARY_TOWARD_LAST (1), got %d",
                                 (int)direction);
    if (!grn__positive(v_peak))
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: v_peak must be finite and > 0 (got %g)", v_peak);
    return GRN_OK;
}

/* The tails fit: below round-off at the contacts and grains beyond the ends. */
static int check_fit(const grn_solitary *w, grn_sim *sim, const chain_view *c, double center)
{
    if (center - 0.5 > w->tail && (double)c->n + 0.5 - center > w->tail)
        return GRN_OK;
    return grn_sim_set_error(sim, GRN_EDOMAIN,
                             "launch: center %g is too close to an end of the %zu-grain chain: "
                             "the wave's tails reach %g grains from its peak, so the center must "
                             "lie in (%g, %g)",
                             center, c->n, w->tail, w->tail + 0.5, (double)c->n + 0.5 - w->tail);
}

int grn_solitary_place(const grn_solitary *w, grn_sim *sim, size_t chain, double center,
                       grn_solitary_direction direction, double v_peak)
{
    if (!sim)
        return GRN_EINVAL;
    if (!w)
        return grn_sim_set_error(sim, GRN_EINVAL, "launch: the profile is NULL");
    int rc = check_launch_args(sim, center, direction, v_peak);
    chain_view c;
    if (rc == GRN_OK)
        rc = read_chain(sim, chain, &c);
    if (rc != GRN_OK)
        return rc;
    if (c.p != w->p)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "launch: the chain's law has p = %g, the profile p = %g", c.p, w->p);
    rc = check_fit(w, sim, &c, center);
    if (rc != GRN_OK)
        return rc;
    double a, T;
    rc = grn_solitary_scale(w, c.mass, c.k, v_peak, &a, &T);
    /* the wave's energy k a^{p+1} E~ must be a finite number of joules */
    if (rc != GRN_OK || !isfinite(c.k * pow(a, c.p + 1.0) * w->energy) || !isfinite(a / T))
        return grn_sim_set_error(sim, GRN_EDOMAIN,
                                 "launch: a wave of peak speed %g m/s on grains of %g kg with k = %g "
                                 "has a scale out of the range of doubles",
                                 v_peak, c.mass, c.k);
    double *saved = malloc(4 * c.n * sizeof(double));
    if (!saved)
        return grn_sim_set_error(sim, GRN_ENOMEM, "launch: out of memory");
    rc = save_chain(sim, &c, saved);
    size_t done = 0;
    if (rc == GRN_OK)
        rc = set_wave(w, sim, &c, center, (int)direction, a, T, &done);
    if (rc != GRN_OK && done > 0) {
        char msg[GRN_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", grn_sim_last_error(sim));
        restore_chain(sim, &c, saved, c.n);
        rc = grn_sim_set_error(sim, rc, "launch: %s", msg);
    }
    free(saved);
    return rc;
}

int grn_solitary_launch(grn_sim *sim, size_t chain, double center,
                        grn_solitary_direction direction, double v_peak)
{
    if (!sim)
        return GRN_EINVAL;
    chain_view c;
    int rc = check_launch_args(sim, center, direction, v_peak);
    if (rc == GRN_OK)
        rc = read_chain(sim, chain, &c);
    if (rc != GRN_OK)
        return rc;
    grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;
    o.exponent = c.p;
    grn_solitary *w = NULL;
    rc = grn_solitary_create(&w, &o);
    if (rc != GRN_OK)
        return grn_sim_set_error(sim, rc, "launch: the profile of p = %g could not be made: %s",
                                 c.p, grn_strerror(rc));
    rc = grn_solitary_place(w, sim, chain, center, direction, v_peak);
    grn_solitary_destroy(w);
    return rc;
}
