/*
 * Linear chains (linchain.h): the Hertz contact's linear stiffness, normal
 * modes through the tridiagonal eigensolvers of eigen.h, and the steady
 * harmonic response by Gaussian elimination with partial pivoting on the
 * complex tridiagonal system (K - omega^2 M + i omega C) U = F.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "granular/eigen.h"
#include "granular/linchain.h"
#include "internal.h"

int grn_linchain_hertz_stiffness(double k, double f0, double *k2)
{
    if (!k2 || !isfinite(k) || !isfinite(f0))
        return GRN_EINVAL;
    if (!(k > 0.0) || f0 < 0.0)
        return GRN_EDOMAIN;
    /* dF/dz = (3/2) k z0^(1/2) at z0 = (f0 / k)^(2/3) */
    const double value = 1.5 * cbrt(k) * cbrt(k) * cbrt(f0);
    if (!isfinite(value))
        return GRN_EDOMAIN;
    *k2 = value;
    return GRN_OK;
}

/* ------------------------------------------------------------------------ */
/* The chain                                                                */

static int finite_array(size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static int nonnegative_array(size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++)
        if (x[i] < 0.0)
            return 0;
    return 1;
}

static int check_chain(const grn_linchain *c)
{
    if (!c)
        return GRN_EINVAL;
    if (c->struct_size != sizeof *c)
        return GRN_EVERSION;
    const size_t n = c->n, links = n > 0 ? n - 1 : 0;
    if (n == 0 || !c->mass || (n > 1 && !c->stiffness))
        return GRN_EINVAL;
    if (!finite_array(n, c->mass) || (links && !finite_array(links, c->stiffness)) ||
        (c->damping && links && !finite_array(links, c->damping)) ||
        !finite_array(2, c->wall_stiffness) || !finite_array(2, c->wall_damping))
        return GRN_EINVAL;
    for (size_t i = 0; i < n; i++)
        if (!(c->mass[i] > 0.0))
            return GRN_EDOMAIN;
    if ((links && !nonnegative_array(links, c->stiffness)) ||
        (c->damping && links && !nonnegative_array(links, c->damping)) ||
        !nonnegative_array(2, c->wall_stiffness) || !nonnegative_array(2, c->wall_damping))
        return GRN_EDOMAIN;
    return GRN_OK;
}

/* Spring and dashpot to the left (side 0) or right (side 1) of grain i. */
static double link_stiffness(const grn_linchain *c, size_t i, int side)
{
    if (side == 0)
        return i > 0 ? c->stiffness[i - 1] : c->wall_stiffness[0];
    return i + 1 < c->n ? c->stiffness[i] : c->wall_stiffness[1];
}

static double link_damping(const grn_linchain *c, size_t i, int side)
{
    if (side == 0)
        return i > 0 ? (c->damping ? c->damping[i - 1] : 0.0) : c->wall_damping[0];
    return i + 1 < c->n ? (c->damping ? c->damping[i] : 0.0) : c->wall_damping[1];
}

/* The tridiagonal stiffness matrix: diag n, off n - 1 entries. */
static void stiffness_matrix(const grn_linchain *c, double *diag, double *off)
{
    for (size_t i = 0; i < c->n; i++) {
        diag[i] = link_stiffness(c, i, 0) + link_stiffness(c, i, 1);
        if (i + 1 < c->n)
            off[i] = -c->stiffness[i];
    }
}

/* ------------------------------------------------------------------------ */
/* Normal modes                                                             */

int grn_linchain_modes(const grn_linchain *chain, size_t first, size_t count, double *omega,
                       double *shapes)
{
    int rc = check_chain(chain);
    if (rc != GRN_OK)
        return rc;
    if (!omega || count == 0)
        return GRN_EINVAL;
    const size_t n = chain->n;
    if (first > n || count > n - first)
        return GRN_ERANGE;
    double *work = malloc(3 * n * sizeof *work); /* diag, off, lambda */
    if (!work)
        return GRN_ENOMEM;
    double *diag = work, *off = work + n, *lambda = work + 2 * n;
    stiffness_matrix(chain, diag, off);
    rc = grn_eigen_tridiagonal(n, diag, off, chain->mass, lambda, NULL);
    if (rc == GRN_OK && shapes)
        rc = grn_eigen_tridiagonal_vectors(n, diag, off, chain->mass, count, lambda + first,
                                           shapes);
    if (rc == GRN_OK)
        for (size_t j = 0; j < count; j++) {
            const double l = lambda[first + j];
            omega[j] = l > 0.0 ? sqrt(l) : 0.0; /* K is positive semidefinite */
        }
    free(work);
    return rc;
}

/* ------------------------------------------------------------------------ */
/* Harmonic response                                                        */

typedef struct cplx {
    double re, im;
} cplx;

static cplx cx(double re, double im)
{
    const cplx z = {re, im};
    return z;
}

static cplx cx_sub(cplx a, cplx b) { return cx(a.re - b.re, a.im - b.im); }

static cplx cx_mul(cplx a, cplx b)
{
    return cx(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}

/* a / b by Smith's method (no overflow of |b|^2); b != 0. */
static cplx cx_div(cplx a, cplx b)
{
    if (fabs(b.re) >= fabs(b.im)) {
        const double r = b.im / b.re, d = b.re + b.im * r;
        return cx((a.re + a.im * r) / d, (a.im - a.re * r) / d);
    }
    const double r = b.re / b.im, d = b.re * r + b.im;
    return cx((a.re * r + a.im) / d, (a.im * r - a.re) / d);
}

static double cx_size(cplx z) { return fabs(z.re) + fabs(z.im); }

static int cx_zero(cplx z) { return z.re == 0.0 && z.im == 0.0; }

/* One row of the driven system: the entries in columns i - 1, i, i + 1 and
 * the right-hand side. */
typedef struct system_row {
    cplx sub, diag, sup, rhs;
} system_row;

typedef struct drive_spec {
    double omega, amplitude;
    grn_linchain_drive kind;
    size_t grain;
} drive_spec;

/*
 * Row i of (K - omega^2 M + i omega C) U = F. A link (spring K, dashpot c)
 * adds K + i omega c to the diagonal of each grain it touches and
 * -(K + i omega c) between them. A displacement drive replaces row g by
 * U_g = A and moves the couplings to U_g into the neighbours' right-hand
 * sides.
 */
static system_row driven_row(const grn_linchain *c, const drive_spec *dr, size_t i)
{
    const double w = dr->omega;
    const double kl = link_stiffness(c, i, 0), kr = link_stiffness(c, i, 1);
    const double cl = link_damping(c, i, 0), cr = link_damping(c, i, 1);
    system_row r;
    r.diag = cx(kl + kr - w * w * c->mass[i], w * (cl + cr));
    r.sub = i > 0 ? cx(-kl, -w * cl) : cx(0.0, 0.0);
    r.sup = i + 1 < c->n ? cx(-kr, -w * cr) : cx(0.0, 0.0);
    r.rhs = cx(0.0, 0.0);
    const cplx a = cx(dr->amplitude, 0.0);
    if (dr->kind == GRN_LINCHAIN_FORCE) {
        if (i == dr->grain)
            r.rhs = a;
        return r;
    }
    if (i == dr->grain) {
        r.sub = r.sup = cx(0.0, 0.0);
        r.diag = cx(1.0, 0.0);
        r.rhs = a;
    } else if (i + 1 == dr->grain) {
        r.rhs = cx_sub(r.rhs, cx_mul(r.sup, a));
        r.sup = cx(0.0, 0.0);
    } else if (i == dr->grain + 1) {
        r.rhs = cx_sub(r.rhs, cx_mul(r.sub, a));
        r.sub = cx(0.0, 0.0);
    }
    return r;
}

/*
 * Gaussian elimination with partial pivoting, rows generated on the fly:
 * R is the row being reduced (columns i, i + 1), u0..u2 the rows of U,
 * y the transformed right-hand side, then back substitution into y.
 * GRN_EDOMAIN for an exactly singular system.
 */
static int solve_driven(const grn_linchain *c, const drive_spec *dr, cplx *u0, cplx *u1,
                        cplx *u2, cplx *y)
{
    const size_t n = c->n;
    const system_row r0 = driven_row(c, dr, 0);
    cplx a = r0.diag, b = r0.sup, carry = r0.rhs;
    for (size_t i = 0; i + 1 < n; i++) {
        const system_row next = driven_row(c, dr, i + 1);
        if (cx_size(next.sub) > cx_size(a)) {
            const cplx m = cx_div(a, next.sub);
            u0[i] = next.sub;
            u1[i] = next.diag;
            u2[i] = next.sup;
            y[i] = next.rhs;
            a = cx_sub(b, cx_mul(m, next.diag));
            b = cx_sub(cx(0.0, 0.0), cx_mul(m, next.sup));
            carry = cx_sub(carry, cx_mul(m, next.rhs));
        } else {
            if (cx_zero(a))
                return GRN_EDOMAIN;
            const cplx m = cx_div(next.sub, a);
            u0[i] = a;
            u1[i] = b;
            u2[i] = cx(0.0, 0.0);
            y[i] = carry;
            a = cx_sub(next.diag, cx_mul(m, b));
            b = next.sup;
            carry = cx_sub(next.rhs, cx_mul(m, carry));
        }
    }
    if (cx_zero(a))
        return GRN_EDOMAIN;
    u0[n - 1] = a;
    y[n - 1] = carry;
    for (size_t i = n; i-- > 0;) {
        cplx s = y[i];
        if (i + 1 < n)
            s = cx_sub(s, cx_mul(u1[i], y[i + 1]));
        if (i + 2 < n)
            s = cx_sub(s, cx_mul(u2[i], y[i + 2]));
        y[i] = cx_div(s, u0[i]);
        if (!isfinite(y[i].re) || !isfinite(y[i].im))
            return GRN_EDOMAIN;
    }
    return GRN_OK;
}

int grn_linchain_response(const grn_linchain *chain, double omega, grn_linchain_drive drive,
                          size_t grain, double amplitude, double *re, double *im)
{
    int rc = check_chain(chain);
    if (rc != GRN_OK)
        return rc;
    if (!re || !im || !isfinite(omega) || !isfinite(amplitude))
        return GRN_EINVAL;
    if (drive != GRN_LINCHAIN_DISPLACEMENT && drive != GRN_LINCHAIN_FORCE)
        return GRN_EINVAL;
    if (omega < 0.0)
        return GRN_EDOMAIN;
    if (grain >= chain->n)
        return GRN_ERANGE;
    const size_t n = chain->n;
    if (n > SIZE_MAX / 4 / sizeof(cplx))
        return GRN_ENOMEM;
    cplx *work = malloc(4 * n * sizeof *work);
    if (!work)
        return GRN_ENOMEM;
    const drive_spec dr = {omega, amplitude, drive, grain};
    cplx *y = work + 3 * n;
    rc = solve_driven(chain, &dr, work, work + n, work + 2 * n, y);
    if (rc == GRN_OK)
        for (size_t i = 0; i < n; i++) {
            re[i] = y[i].re;
            im[i] = y[i].im;
        }
    free(work);
    return rc;
}

/* The strain eps = max |Delta U_c| / delta_c of the response (re, im). */
static double largest_strain(const grn_linchain *c, const double *overlap, const double *re,
                             const double *im)
{
    const size_t n = c->n;
    double eps = 0.0;
    if (c->wall_stiffness[0] > 0.0)
        eps = fmax(eps, hypot(re[0], im[0]) / overlap[0]);
    if (c->wall_stiffness[1] > 0.0)
        eps = fmax(eps, hypot(re[n - 1], im[n - 1]) / overlap[n]);
    for (size_t i = 1; i < n; i++)
        if (c->stiffness[i - 1] > 0.0)
            eps = fmax(eps, hypot(re[i] - re[i - 1], im[i] - im[i - 1]) / overlap[i]);
    return eps;
}

/* The overlaps the estimate reads: finite (GRN_EINVAL) and > 0 (GRN_EDOMAIN). */
static int check_overlaps(const grn_linchain *c, const double *overlap)
{
    int rc = GRN_OK;
    for (size_t i = 0; i <= c->n; i++) {
        const double k = i == 0 ? c->wall_stiffness[0]
                         : i == c->n ? c->wall_stiffness[1]
                                     : c->stiffness[i - 1];
        if (!(k > 0.0))
            continue;
        if (!isfinite(overlap[i]))
            return GRN_EINVAL;
        if (!(overlap[i] > 0.0))
            rc = GRN_EDOMAIN;
    }
    return rc;
}

/* The relative change of the springs for the sensitivity S. */
#define SENSITIVITY_STEP 1e-6

int grn_linchain_nonlinear_error(const grn_linchain *chain, double omega, grn_linchain_drive drive,
                                 size_t grain, double amplitude, const double *overlap,
                                 double *strain, double *estimate)
{
    int rc = check_chain(chain);
    if (rc != GRN_OK)
        return rc;
    if (!overlap)
        return GRN_EINVAL;
    rc = check_overlaps(chain, overlap);
    if (rc != GRN_OK)
        return rc;
    const size_t n = chain->n;
    if (n > SIZE_MAX / 5 / sizeof(double))
        return GRN_ENOMEM;
    double *work = malloc((5 * n) * sizeof *work);
    if (!work)
        return GRN_ENOMEM;
    double *re = work, *im = work + n, *re_h = work + 2 * n, *im_h = work + 3 * n;
    double *springs = work + 4 * n;
    rc = grn_linchain_response(chain, omega, drive, grain, amplitude, re, im);
    grn_linchain stiffer = *chain;
    for (size_t i = 0; i + 1 < n; i++)
        springs[i] = chain->stiffness[i] * (1.0 + SENSITIVITY_STEP);
    stiffer.stiffness = n > 1 ? springs : chain->stiffness;
    stiffer.wall_stiffness[0] *= 1.0 + SENSITIVITY_STEP;
    stiffer.wall_stiffness[1] *= 1.0 + SENSITIVITY_STEP;
    if (rc == GRN_OK)
        rc = grn_linchain_response(&stiffer, omega, drive, grain, amplitude, re_h, im_h);
    double size = 0.0, change = 0.0;
    for (size_t i = 0; rc == GRN_OK && i < n; i++) {
        size = fmax(size, hypot(re[i], im[i]));
        change = fmax(change, hypot(re_h[i] - re[i], im_h[i] - im[i]));
    }
    if (rc == GRN_OK) {
        const double eps = largest_strain(chain, overlap, re, im);
        const double sens = size > 0.0 ? change / (SENSITIVITY_STEP * size) : 0.0;
        const double e = 3.0 / 32.0 * eps * eps * sens;
        if (!isfinite(e)) {
            rc = GRN_EDOMAIN;
        } else {
            if (strain)
                *strain = eps;
            if (estimate)
                *estimate = e;
        }
    }
    free(work);
    return rc;
}
