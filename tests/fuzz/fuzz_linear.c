/*
 * Fuzz target: the linear modules on small fuzzed problems (orders up to
 * 12, FFT lengths up to 300): the eigensolvers (eigen.h), Bloch bands
 * (bands.h), spectra (spectrum.h) and linear chains (linchain.h).
 * Checked: documented statuses only (GRN_EUNSTABLE, which the headers say
 * finite input does not give, is a failure); a failed call writes no output
 * and leaves the FFT's data as they were; accepted eigenvalues are finite
 * and ascending, and on well-scaled problems the eigenpairs' residuals and
 * M-orthogonality are within 64 n eps ||A|| and 64 max(n, 1e3) eps
 * (inverse iteration: 1e3, eigen.h); an FFT round trip returns the
 * data within 64 eps log2(n) of their norm; band branches are finite,
 * ascending and within the edges; DFT amplitudes are at most twice the
 * largest sample, phases in [-pi, pi]; chain modes are ascending and >= 0,
 * responses finite; the static equilibrium of a fuzzed chain (equilibrium.h)
 * balances the forces it reports balanced.
 */
#include "fuzz_check.h"
#include "fuzz_input.h"

#include <granular/granular.h>

#include <float.h>
#include <math.h>
#include <string.h>

enum { MAX_N = 12, MAX_FFT = 300, MAX_SAMPLES = 64 };

static const double PI = 3.14159265358979323846;

/* A signed value, mostly of size `typical`, sometimes anything. */
static double value(fuzz_input *in, double typical)
{
    const double sign = (fuzz_byte(in) & 1) ? -1.0 : 1.0;
    return sign * ((fuzz_byte(in) & 7) ? fuzz_near(in, typical) : fuzz_double(in, typical));
}

static void fill_unset(double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        x[i] = FUZZ_UNSET;
}

static int all_finite(size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static void check_ascending(const char *what, size_t n, const double *x)
{
    if (!all_finite(n, x))
        fuzz_fail("%s: a non-finite result", what);
    for (size_t i = 1; i < n; i++)
        if (x[i] < x[i - 1])
            fuzz_fail("%s: results not ascending (%.17g after %.17g)", what, x[i], x[i - 1]);
}

/* Entries in a range where the checks' own sums cannot overflow or lose
 * all their digits. */
static int well_scaled(size_t n, const double *a)
{
    for (size_t i = 0; i < n; i++)
        if (a[i] != 0.0 && !(fabs(a[i]) > 1e-100 && fabs(a[i]) < 1e100))
            return 0;
    return 1;
}

static int masses_moderate(size_t n, const double *mass)
{
    for (size_t i = 0; mass && i < n; i++)
        if (!(mass[i] > 1e-50 && mass[i] < 1e50))
            return 0;
    return 1;
}

/* Residuals and M-orthogonality of the dense problem (a, mass);
 * orthogonality to 64 max(n, spread) eps (spread: 1e3 for inverse
 * iteration, whose clusters have relative width 1e-3, eigen.h). */
static void check_pairs(const char *what, size_t n, const double *a, const double *mass,
                        size_t count, const double *lambda, const double *x, double spread)
{
    long double norm = 0.0L;
    for (size_t i = 0; i < n; i++) {
        long double row = 0.0L;
        for (size_t j = 0; j < n; j++) {
            const long double mi = mass ? mass[i] : 1.0, mj = mass ? mass[j] : 1.0;
            row += fabsl((long double)a[i * n + j]) / sqrtl(mi * mj);
        }
        norm = row > norm ? row : norm;
    }
    if (norm < 1e-250L)
        return;
    const long double tol = 64.0L * n * DBL_EPSILON * norm;
    for (size_t j = 0; j < count; j++) {
        for (size_t i = 0; i < n; i++) {
            const long double mi = mass ? mass[i] : 1.0;
            long double r = -(long double)lambda[j] * mi * x[j * n + i];
            for (size_t k = 0; k < n; k++)
                r += (long double)a[i * n + k] * x[j * n + k];
            if (fabsl(r) / sqrtl(mi) > tol)
                fuzz_fail("%s: residual %Lg of pair %zu above %Lg (n %zu)", what,
                          fabsl(r) / sqrtl(mi), j, tol, n);
        }
        for (size_t k = 0; k < count; k++) {
            long double dot = 0.0L;
            for (size_t i = 0; i < n; i++)
                dot += (long double)x[j * n + i] * (mass ? mass[i] : 1.0) * x[k * n + i];
            if (fabsl(dot - (j == k)) > 64.0L * fmax((double)n, spread) * DBL_EPSILON)
                fuzz_fail("%s: x_%zu^T M x_%zu = %Lg (n %zu)", what, j, k, dot, n);
        }
    }
}

static void fuzz_eigen(fuzz_input *in)
{
    const size_t n = 1 + fuzz_byte(in) % MAX_N;
    const uint8_t flags = fuzz_byte(in);
    double a[MAX_N * MAX_N] = {0}, d[MAX_N], e[MAX_N], mass[MAX_N];
    for (size_t i = 0; i < n; i++) {
        d[i] = value(in, 1.0);
        e[i] = value(in, 1.0);
        mass[i] = fuzz_near(in, 1.0);
        for (size_t j = 0; j <= i; j++)
            a[i * n + j] = a[j * n + i] = (flags & 8) ? value(in, 1.0) : (i == j ? d[i] : i == j + 1 ? e[j] : 0.0);
    }
    if ((flags & 16) && n > 1)
        a[n - 1] = nextafter(a[n - 1], INFINITY); /* no longer symmetric */
    const double *m = (flags & 1) ? mass : NULL;
    double lambda[MAX_N], x[MAX_N * MAX_N], lambda0[MAX_N], x0[MAX_N * MAX_N];
    fill_unset(lambda, n);
    fill_unset(x, n * n);
    memcpy(lambda0, lambda, sizeof lambda);
    memcpy(x0, x, sizeof x);
    double *vectors = (flags & 2) ? x : NULL;
    const int dense = (flags & 4) != 0;
    const char *what = dense ? "grn_eigen_dense" : "grn_eigen_tridiagonal";
    const int rc = dense ? grn_eigen_dense(n, a, m, lambda, vectors)
                         : grn_eigen_tridiagonal(n, d, e, m, lambda, vectors);
    FUZZ_EXPECT(what, rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(lambda, lambda0, sizeof lambda) || !fuzz_same_bytes(x, x0, sizeof x))
            fuzz_fail("%s wrote its outputs on failure (%d)", what, rc);
        return;
    }
    check_ascending(what, n, lambda);
    if (!dense) { /* the dense copy of the tridiagonal */
        memset(a, 0, sizeof a);
        for (size_t i = 0; i < n; i++) {
            a[i * n + i] = d[i];
            if (i + 1 < n)
                a[i * n + i + 1] = a[(i + 1) * n + i] = e[i];
        }
    }
    const int checkable = well_scaled(n * n, a) && masses_moderate(n, m);
    if (vectors && checkable)
        check_pairs(what, n, a, m, n, lambda, x, 1.0);
    if (dense)
        return;
    double y[MAX_N * MAX_N];
    fill_unset(y, n * n);
    const int rv = grn_eigen_tridiagonal_vectors(n, d, e, m, n, lambda, y);
    FUZZ_EXPECT("grn_eigen_tridiagonal_vectors", rv, GRN_OK);
    if (checkable)
        check_pairs("grn_eigen_tridiagonal_vectors", n, a, m, n, lambda, y, 1e3);
}

static void fuzz_bands(fuzz_input *in)
{
    const size_t p = fuzz_byte(in) % 7; /* 0 is invalid */
    double mass[8], k[8];
    for (size_t j = 0; j < p; j++) {
        mass[j] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1.0) : fuzz_double(in, 1.0);
        k[j] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1.0) : fuzz_double(in, 1.0);
    }
    const double q = (fuzz_byte(in) & 7) ? PI * fuzz_byte(in) / 255.0 : fuzz_double(in, 1.0);
    double w[8], w0[8], lo[8], hi[8], lo0[8], hi0[8];
    fill_unset(w, 8);
    fill_unset(lo, 8);
    fill_unset(hi, 8);
    memcpy(w0, w, sizeof w);
    memcpy(lo0, lo, sizeof lo);
    memcpy(hi0, hi, sizeof hi);
    const int rc = grn_bands_dispersion(p, mass, k, q, w);
    FUZZ_EXPECT("grn_bands_dispersion", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(w, w0, sizeof w))
            fuzz_fail("grn_bands_dispersion wrote omega on failure");
        return;
    }
    check_ascending("grn_bands_dispersion", p, w);
    const int re = grn_bands_edges(p, mass, k, lo, hi);
    FUZZ_EXPECT("grn_bands_edges", re, GRN_OK, GRN_EDOMAIN);
    if (re != GRN_OK) {
        if (!fuzz_same_bytes(lo, lo0, sizeof lo) || !fuzz_same_bytes(hi, hi0, sizeof hi))
            fuzz_fail("grn_bands_edges wrote its outputs on failure");
        return;
    }
    double top = 0.0;
    for (size_t j = 0; j < p; j++)
        top = fmax(top, hi[j]);
    const double tol2 = 64.0 * (double)(2 * p) * DBL_EPSILON * top * top;
    for (size_t j = 0; j < p; j++) {
        if (!(lo[j] <= hi[j]) || lo[j] < 0.0)
            fuzz_fail("grn_bands_edges: band %zu is [%g, %g]", j, lo[j], hi[j]);
        if (isfinite(tol2) && (w[j] * w[j] < lo[j] * lo[j] - tol2 || w[j] * w[j] > hi[j] * hi[j] + tol2))
            fuzz_fail("grn_bands_dispersion: branch %zu at q %g is %.17g, outside [%.17g, %.17g]",
                      j, q, w[j], lo[j], hi[j]);
    }
}

static void fuzz_fft(fuzz_input *in)
{
    const size_t n = fuzz_u16(in) % (MAX_FFT + 1); /* 0 is invalid */
    static double re[MAX_FFT], im[MAX_FFT], r0[MAX_FFT], i0[MAX_FFT];
    for (size_t j = 0; j < n; j++) {
        re[j] = r0[j] = value(in, 1.0);
        im[j] = i0[j] = value(in, 1.0);
    }
    const uint8_t dir_byte = fuzz_byte(in);
    const grn_spectrum_direction dir = (grn_spectrum_direction)(dir_byte % 3);
    const int rc = grn_spectrum_fft(n, re, im, dir);
    FUZZ_EXPECT("grn_spectrum_fft", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK) {
        if (n && (!fuzz_same_bytes(re, r0, n * sizeof *re) || !fuzz_same_bytes(im, i0, n * sizeof *im)))
            fuzz_fail("grn_spectrum_fft changed its data on failure");
        return;
    }
    if (!all_finite(n, re) || !all_finite(n, im))
        fuzz_fail("grn_spectrum_fft (n %zu): a non-finite result", n);
    const grn_spectrum_direction back = dir == GRN_SPECTRUM_FORWARD ? GRN_SPECTRUM_INVERSE : GRN_SPECTRUM_FORWARD;
    if (grn_spectrum_fft(n, re, im, back) != GRN_OK)
        return; /* the transform can exceed the limit its data met */
    long double err = 0.0L, norm = 0.0L, big = 0.0L;
    for (size_t j = 0; j < n; j++) { /* either order of the two gives x back */
        const long double dr = (long double)re[j] - r0[j], di = (long double)im[j] - i0[j];
        err += dr * dr + di * di;
        norm += (long double)r0[j] * r0[j] + (long double)i0[j] * i0[j];
        big = fmaxl(big, fmaxl(fabsl(r0[j]), fabsl(i0[j])));
    }
    double lg = 1.0;
    for (size_t m = 1; m < n; m <<= 1)
        lg += 1.0;
    if (norm > 0.0L && big > 1e-150L && big < 1e150L &&
        sqrtl(err / norm) > 64.0L * DBL_EPSILON * lg * (n & (n - 1) ? 4.0L : 1.0L))
        fuzz_fail("grn_spectrum_fft: round trip of length %zu off by %Lg of the norm", n,
                  sqrtl(err / norm));
}

static void fuzz_dft(fuzz_input *in)
{
    const size_t n = fuzz_byte(in) % (MAX_SAMPLES + 1);
    double t[MAX_SAMPLES], x[MAX_SAMPLES], omega[4];
    double now = (fuzz_byte(in) & 3) ? 0.0 : value(in, 1.0);
    double xmax = 0.0;
    for (size_t j = 0; j < n; j++) {
        t[j] = now;
        now += (fuzz_byte(in) & 15) ? fuzz_near(in, 0.01) : value(in, 0.01);
        x[j] = value(in, 1.0);
        xmax = fmax(xmax, fabs(x[j]));
    }
    const size_t n_omega = fuzz_byte(in) % 5;
    for (size_t f = 0; f < n_omega; f++)
        omega[f] = (fuzz_byte(in) & 7) ? fuzz_near(in, 100.0) : value(in, 100.0);
    const grn_spectrum_window window = (grn_spectrum_window)(fuzz_byte(in) % 3);
    double amp[4], ph[4], amp0[4], ph0[4];
    fill_unset(amp, 4);
    fill_unset(ph, 4);
    memcpy(amp0, amp, sizeof amp);
    memcpy(ph0, ph, sizeof ph);
    const uint8_t outs = fuzz_byte(in);
    double *a = (outs & 1) ? amp : NULL, *p = (outs & 2) ? ph : NULL;
    const int rc = grn_spectrum_dft(n, t, x, window, n_omega, omega, a, p);
    FUZZ_EXPECT("grn_spectrum_dft", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK || !a || !p) {
        if ((rc != GRN_OK || !a) && !fuzz_same_bytes(amp, amp0, sizeof amp))
            fuzz_fail("grn_spectrum_dft wrote an amplitude it should not have");
        if ((rc != GRN_OK || !p) && !fuzz_same_bytes(ph, ph0, sizeof ph))
            fuzz_fail("grn_spectrum_dft wrote a phase it should not have");
        if (rc != GRN_OK)
            return;
    }
    for (size_t f = 0; f < n_omega; f++) {
        if (a && !(amp[f] >= 0.0 && amp[f] <= 2.0 * xmax * (1.0 + 1e-12) + DBL_MIN))
            fuzz_fail("grn_spectrum_dft: amplitude %g with samples up to %g", amp[f], xmax);
        if (p && !(ph[f] >= -PI && ph[f] <= PI))
            fuzz_fail("grn_spectrum_dft: phase %g", ph[f]);
    }
}

static void fuzz_linchain(fuzz_input *in)
{
    const size_t n = fuzz_byte(in) % (MAX_N + 1);
    double mass[MAX_N], k[MAX_N], c[MAX_N];
    for (size_t i = 0; i < n; i++) {
        mass[i] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1e-3) : fuzz_double(in, 1e-3);
        k[i] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1e7) : fuzz_double(in, 1e7);
        c[i] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1.0) : fuzz_double(in, 1.0);
    }
    const uint8_t flags = fuzz_byte(in);
    grn_linchain chain = GRN_LINCHAIN_INIT;
    chain.n = n;
    chain.mass = (flags & 1) || n == 0 ? mass : NULL;
    chain.stiffness = (flags & 2) || n < 2 ? k : NULL;
    chain.damping = (flags & 4) ? c : NULL;
    for (int s = 0; s < 2; s++) {
        chain.wall_stiffness[s] = (fuzz_byte(in) & 1) ? 0.0 : fuzz_near(in, 1e7);
        chain.wall_damping[s] = (fuzz_byte(in) & 3) ? 0.0 : fuzz_near(in, 1.0);
    }
    if (flags & 8)
        chain.struct_size = 7;
    double w[MAX_N], x[MAX_N * MAX_N], w0[MAX_N], x0[MAX_N * MAX_N];
    fill_unset(w, MAX_N);
    fill_unset(x, MAX_N * MAX_N);
    memcpy(w0, w, sizeof w);
    memcpy(x0, x, sizeof x);
    const size_t first = fuzz_index(in, n), count = fuzz_index(in, n);
    const int rc = grn_linchain_modes(&chain, first, count, w, (flags & 16) ? x : NULL);
    FUZZ_EXPECT("grn_linchain_modes", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_ERANGE,
                GRN_EVERSION);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(w, w0, sizeof w) || !fuzz_same_bytes(x, x0, sizeof x))
            fuzz_fail("grn_linchain_modes wrote its outputs on failure (%d)", rc);
    } else {
        check_ascending("grn_linchain_modes", count, w);
        if (w[0] < 0.0)
            fuzz_fail("grn_linchain_modes: omega %g < 0", w[0]);
    }
    double re[MAX_N], im[MAX_N], re0[MAX_N], im0[MAX_N];
    fill_unset(re, MAX_N);
    fill_unset(im, MAX_N);
    memcpy(re0, re, sizeof re);
    memcpy(im0, im, sizeof im);
    const double omega = (fuzz_byte(in) & 7) ? fuzz_near(in, 1e5) : value(in, 1e5);
    const grn_linchain_drive drive = (grn_linchain_drive)(fuzz_byte(in) % 3);
    const size_t grain = fuzz_index(in, n);
    const double amplitude = value(in, 1e-6);
    const int rr = grn_linchain_response(&chain, omega, drive, grain, amplitude, re, im);
    FUZZ_EXPECT("grn_linchain_response", rr, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_ERANGE,
                GRN_EVERSION);
    if (rr != GRN_OK) {
        if (!fuzz_same_bytes(re, re0, sizeof re) || !fuzz_same_bytes(im, im0, sizeof im))
            fuzz_fail("grn_linchain_response wrote its outputs on failure (%d)", rr);
        return;
    }
    if (!all_finite(n, re) || !all_finite(n, im))
        fuzz_fail("grn_linchain_response: a non-finite amplitude");
    if (drive == GRN_LINCHAIN_DISPLACEMENT && !(re[grain] == amplitude && im[grain] == 0.0))
        fuzz_fail("grn_linchain_response: the driven grain moves by %g + %g i, not %g",
                  re[grain], im[grain], amplitude);
    double overlap[MAX_N + 1], eps = FUZZ_UNSET, est = FUZZ_UNSET;
    for (size_t i = 0; i <= n; i++)
        overlap[i] = (fuzz_byte(in) & 15) ? fuzz_near(in, 1e-6) : value(in, 1e-6);
    const int rn = grn_linchain_nonlinear_error(&chain, omega, drive, grain, amplitude, overlap, &eps,
                                                &est);
    FUZZ_EXPECT("grn_linchain_nonlinear_error", rn, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_ENOMEM);
    if (rn != GRN_OK ? (eps != FUZZ_UNSET || est != FUZZ_UNSET)
                     : !(isfinite(eps) && eps >= 0.0 && isfinite(est) && est >= 0.0))
        fuzz_fail("grn_linchain_nonlinear_error: status %d, strain %g, estimate %g", rn, eps, est);
    double k2 = FUZZ_UNSET;
    const double hk = value(in, GRN_PAPER_HERTZ_K), f0 = value(in, 10.0);
    const int rh = grn_linchain_hertz_stiffness(hk, f0, &k2);
    FUZZ_EXPECT("grn_linchain_hertz_stiffness", rh, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rh != GRN_OK ? k2 != FUZZ_UNSET : !(isfinite(k2) && k2 >= 0.0))
        fuzz_fail("grn_linchain_hertz_stiffness(%g, %g): status %d, k2 %g", hk, f0, rh, k2);
}

/* A fuzzed straight chain along x (spacing near touching, the first grain
 * fixed or not, Hertz contacts, static forces near 10 N on any grain) in
 * either model. Checked: documented statuses; u untouched on failure; on
 * success u finite and every free grain's net force (recomputed here in
 * the axial model) within 1e-8 of the force scale. */
static void fuzz_equilibrium(fuzz_input *in)
{
    enum { N = 8 };
    const size_t n = 1 + fuzz_byte(in) % N;
    const uint8_t flags = fuzz_byte(in);
    grn_network *net = NULL;
    if (grn_network_create(&net) != GRN_OK)
        fuzz_fail("grn_network_create failed");
    const double axis[2] = {1.0, 0.0}, r = 2.5e-3;
    const double k = (fuzz_byte(in) & 7) ? fuzz_near(in, 5e9) : 5e9;
    double x = 0.0, force[2 * N], gap[N];
    grn_force_law hertz;
    int law_ok = grn_force_law_hertz(k, &hertz) == GRN_OK;
    for (size_t i = 0; i < n; i++) {
        gap[i] = (fuzz_byte(in) & 3) ? 0.0 : value(in, 1e-6);
        if (!(fabs(gap[i]) < r))
            gap[i] = 0.0;
        x += i == 0 ? 0.0 : 2.0 * r - gap[i];
        const double p[2] = {x, 0.0};
        if (grn_network_add_grain(net, 0.517e-3, r, p, axis, NULL) != GRN_OK)
            fuzz_fail("grn_network_add_grain failed at x = %g", x);
        if (i > 0 && law_ok && grn_network_add_contact(net, i - 1, i, &hertz, NULL) != GRN_OK)
            fuzz_fail("grn_network_add_contact failed");
        force[2 * i] = (fuzz_byte(in) & 3) ? 0.0 : value(in, 10.0);
        force[2 * i + 1] = (fuzz_byte(in) & 7) ? 0.0 : value(in, 1.0);
    }
    if ((flags & 1) && grn_network_fix_grain(net, 0) != GRN_OK)
        fuzz_fail("grn_network_fix_grain failed");
    if (flags & 1)
        force[0] = force[1] = (flags & 2) ? 1.0 : 0.0; /* a load on the fixed grain: refused */
    grn_equilibrium_options o = GRN_EQUILIBRIUM_OPTIONS_INIT;
    o.force = force;
    o.model = (flags & 4) ? GRN_MODEL_PLANAR : GRN_MODEL_AXIAL;
    o.max_iterations = 1u + fuzz_byte(in) % 200u;
    double u[2 * N], u0[2 * N];
    fill_unset(u, 2 * N);
    memcpy(u0, u, sizeof u);
    grn_equilibrium_report rep;
    const int rc = grn_equilibrium_solve(net, &o, u, &rep);
    FUZZ_EXPECT("grn_equilibrium_solve", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_EUNSTABLE,
                GRN_ENOEVENT);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(u, u0, sizeof u))
            fuzz_fail("grn_equilibrium_solve wrote u on failure (%d)", rc);
        if (rep.message[0] == '\0')
            fuzz_fail("grn_equilibrium_solve failed (%d) without a message", rc);
        grn_network_destroy(net);
        return;
    }
    if (!all_finite(2 * n, u))
        fuzz_fail("grn_equilibrium_solve: a non-finite displacement");
    if (o.model == GRN_MODEL_AXIAL && law_ok) {
        for (size_t i = (flags & 1) ? 1 : 0; i < n; i++) {
            double net_force = force[2 * i];
            double pos_i[2], pos_j[2];
            for (int side = -1; side <= 1; side += 2) {
                const size_t j = i + (size_t)side;
                if ((side < 0 && i == 0) || j >= n)
                    continue;
                grn_network_grain(net, i, NULL, NULL, pos_i, NULL);
                grn_network_grain(net, j, NULL, NULL, pos_j, NULL);
                const double lo = side < 0 ? pos_j[0] + u[2 * j] : pos_i[0] + u[2 * i];
                const double hi = side < 0 ? pos_i[0] + u[2 * i] : pos_j[0] + u[2 * j];
                const double z = 2.0 * r - (hi - lo);
                const double F = z > 0.0 ? k * z * sqrt(z) : 0.0;
                net_force += side < 0 ? F : -F;
            }
            if (!(fabs(net_force) <= 1e-8 * rep.force_scale))
                fuzz_fail("grn_equilibrium_solve: grain %zu has the net force %g N (scale %g N)", i,
                          net_force, rep.force_scale);
        }
    }
    grn_network_destroy(net);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_input in = {data, size, 0};
    const uint8_t which = fuzz_byte(&in);
    if (which & 1)
        fuzz_eigen(&in);
    if (which & 2)
        fuzz_bands(&in);
    if (which & 4)
        fuzz_fft(&in);
    if (which & 8)
        fuzz_dft(&in);
    if (which & 16)
        fuzz_linchain(&in);
    if (which & 32)
        fuzz_equilibrium(&in);
    return 0;
}
