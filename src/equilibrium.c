/*
 * Static equilibrium of a network (see equilibrium.h): Levenberg-Marquardt
 * damped Newton on the force balance, the potential energy as merit
 * function, banded Cholesky solves. Written on the public API of the
 * network and the force laws; the overlaps follow the simulation's
 * formulas (sim.h, docs/theory.md) so that a simulation started from the
 * result is at rest to round-off.
 */
#include "granular/equilibrium.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Rest overlaps within this many ulps of the coordinates count as zero, as
 * in the simulation (sim.c). */
#define REST_OVERLAP_ULPS 64.0
/* Levenberg-Marquardt shift: the factor it grows or shrinks by, and the
 * fraction of the largest stiffness below which it becomes 0 (Newton). */
#define MU_FACTOR 4.0
#define MU_OFF 1e-10
/* The first gradient step moves a grain at most this fraction of the
 * smallest radius. */
#define FIRST_STEP_OF_RADIUS 1e-2
/* A grain farther than this many network sizes from its place escapes. */
#define ESCAPE_SIZES 10.0
/* A residual below this fraction of the force scale that has not halved in
 * STALL_STEPS iterations (steps taken or refused) is at round-off. */
#define STALL_LEVEL 1e-8
#define STALL_STEPS 4
/* A Cholesky pivot below this many n eps of the largest diagonal entry:
 * the matrix is singular or not positive definite. */
#define PIVOT_ULPS 64.0
/* The first guess: bisections for each contact's reference stiffness, and
 * the shift (of the largest stiffness) that makes a singular spring
 * network solvable. */
#define REFERENCE_BISECTIONS 40
#define GUESS_SHIFT 1e-9

typedef struct eq_grain {
    double r, m, x[2];
    double axis[2];     /* the network's axis (a wall: its normal) */
    double basis[2][2]; /* unit directions of its dofs */
    size_t dof;         /* first dof */
    unsigned ndof;      /* 0 (fixed, wall), 1 (axis, axial model) or 2 */
    int wall;
} eq_grain;

typedef struct eq_contact {
    size_t i, j;
    grn_force_law law;
    int linear;     /* overlap linear in u: a wall contact, or the axial model */
    double n0[2];   /* rest normal from i to j */
    double s[2];    /* rest separation x_j - x_i (sphere-sphere) */
    double len, z0, z_open;
} eq_contact;

/* The state at one set of dofs: potential, residual forces, stiffness. */
typedef struct eq_eval {
    double pi, residual, scale;
} eq_eval;

typedef struct problem {
    grn_model model;
    size_t n_grains, n_contacts, n_dof, band;
    eq_grain *g;
    eq_contact *c;
    double *f_ext, *q, *trial, *R, *R_trial, *K, *L, *dq;
    double escape, r_min;
    grn_equilibrium_report *rep;
} problem;

static int report_fail(grn_equilibrium_report *rep, int status, size_t grain, const char *fmt, ...)
    GRN_PRINTF_LIKE(4, 5);
static int report_fail(grn_equilibrium_report *rep, int status, size_t grain, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(rep->message, sizeof rep->message, fmt, ap);
    va_end(ap);
    rep->grain = grain;
    return status;
}

static int check_options(const grn_equilibrium_options *o, size_t n_grains,
                         grn_equilibrium_report *rep)
{
    if (o->struct_size != sizeof *o)
        return report_fail(rep, GRN_EVERSION, SIZE_MAX, "grn_equilibrium_options size %zu, expected %zu",
                           o->struct_size, sizeof *o);
    if (o->model != GRN_MODEL_AXIAL && o->model != GRN_MODEL_PLANAR)
        return report_fail(rep, GRN_EINVAL, SIZE_MAX, "unknown model %d", (int)o->model);
    if (!grn__finite2(o->body_accel) || !grn__positive(o->tolerance) || o->max_iterations == 0)
        return report_fail(rep, GRN_EINVAL, SIZE_MAX,
                           "the body acceleration must be finite, the tolerance > 0 and the "
                           "iterations >= 1");
    for (size_t g = 0; o->force && g < n_grains; g++)
        if (!grn__finite2(o->force + 2 * g))
            return report_fail(rep, GRN_EINVAL, g, "the force on grain %zu is not finite", g);
    return GRN_OK;
}

/* The grains and their dofs; the loads on the free ones. */
static int setup_grains(problem *p, const grn_network *net, const grn_equilibrium_options *o)
{
    p->n_dof = 0;
    p->r_min = INFINITY;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY}, r_max = 0.0;
    for (size_t k = 0; k < p->n_grains; k++) {
        eq_grain *g = &p->g[k];
        double axis[2];
        grn_grain_kind kind;
        grn_network_grain(net, k, &g->m, &g->r, g->x, axis);
        g->axis[0] = axis[0];
        g->axis[1] = axis[1];
        grn_network_grain_kind(net, k, &kind);
        g->wall = kind == GRN_GRAIN_WALL;
        g->dof = p->n_dof;
        const int has_axis = axis[0] != 0.0 || axis[1] != 0.0;
        g->ndof = kind != GRN_GRAIN_FREE ? 0u : has_axis && p->model == GRN_MODEL_AXIAL ? 1u : 2u;
        g->basis[0][0] = g->ndof == 1 ? axis[0] : 1.0;
        g->basis[0][1] = g->ndof == 1 ? axis[1] : 0.0;
        g->basis[1][0] = 0.0;
        g->basis[1][1] = 1.0;
        const double *f = o->force ? o->force + 2 * k : NULL;
        if (g->ndof == 0 && f && (f[0] != 0.0 || f[1] != 0.0))
            return report_fail(p->rep, GRN_EINVAL, k, "grain %zu is fixed or a wall: it takes no load", k);
        for (unsigned a = 0; a < g->ndof; a++) {
            const double F[2] = {(f ? f[0] : 0.0) + g->m * o->body_accel[0],
                                 (f ? f[1] : 0.0) + g->m * o->body_accel[1]};
            p->f_ext[p->n_dof + a] = F[0] * g->basis[a][0] + F[1] * g->basis[a][1];
        }
        p->n_dof += g->ndof;
        if (!g->wall) {
            for (int d = 0; d < 2; d++)
                lo[d] = fmin(lo[d], g->x[d]), hi[d] = fmax(hi[d], g->x[d]);
            r_max = fmax(r_max, g->r);
            if (g->ndof > 0)
                p->r_min = fmin(p->r_min, g->r);
        }
    }
    p->escape = ESCAPE_SIZES * (hypot(hi[0] - lo[0], hi[1] - lo[1]) + 2.0 * r_max);
    return GRN_OK;
}

/* A contact's rest geometry, as the simulation sets it up (sim.c): the
 * normal from i to j, the rest overlap (0 within round-off of the
 * coordinates), the overlap below which it is open. */
static int setup_contact(problem *p, eq_contact *c, size_t index)
{
    const eq_grain *gi = &p->g[c->i], *gj = &p->g[c->j];
    if (gi->ndof == 0 && gj->ndof == 0)
        return report_fail(p->rep, GRN_EINVAL, c->i,
                           "contact %zu joins grains %zu and %zu, which never move", index, c->i, c->j);
    double z0, scale;
    if (gi->wall || gj->wall) {
        const eq_grain *w = gi->wall ? gi : gj, *g = gi->wall ? gj : gi;
        const double sign = gi->wall ? 1.0 : -1.0;
        const double L = (g->x[0] - w->x[0]) * w->axis[0] + (g->x[1] - w->x[1]) * w->axis[1];
        if (!(L > 0.0) || !isfinite(L))
            return report_fail(p->rep, GRN_EINVAL, c->i,
                               "contact %zu: a grain is not on the side its wall's normal points to",
                               index);
        z0 = g->r - L;
        scale = g->r + fabs(g->x[0]) + fabs(g->x[1]) + fabs(w->x[0]) + fabs(w->x[1]);
        c->n0[0] = sign * w->axis[0];
        c->n0[1] = sign * w->axis[1];
        c->z_open = DBL_EPSILON * DBL_EPSILON * g->r;
        c->linear = 1;
    } else {
        c->s[0] = gj->x[0] - gi->x[0];
        c->s[1] = gj->x[1] - gi->x[1];
        double L = sqrt(c->s[0] * c->s[0] + c->s[1] * c->s[1]);
        if (!isfinite(L))
            L = hypot(c->s[0], c->s[1]);
        if (!(L > 0.0) || !isfinite(L))
            return report_fail(p->rep, GRN_EINVAL, c->i,
                               "contact %zu joins grains %zu and %zu at the same place or too far apart",
                               index, c->i, c->j);
        const double rsum = gi->r + gj->r;
        z0 = rsum - L;
        scale = rsum + fabs(gi->x[0]) + fabs(gi->x[1]) + fabs(gj->x[0]) + fabs(gj->x[1]);
        c->len = L;
        c->n0[0] = c->s[0] / L;
        c->n0[1] = c->s[1] / L;
        c->z_open = DBL_EPSILON * DBL_EPSILON * rsum;
        c->linear = p->model == GRN_MODEL_AXIAL;
    }
    c->z0 = fabs(z0) <= REST_OVERLAP_ULPS * DBL_EPSILON * scale ? 0.0 : z0;
    return GRN_OK;
}

/* Grain k's displacement at the dofs q. */
static void displacement(const problem *p, size_t k, const double *q, double u[2])
{
    const eq_grain *g = &p->g[k];
    u[0] = u[1] = 0.0;
    for (unsigned a = 0; a < g->ndof; a++) {
        u[0] += q[g->dof + a] * g->basis[a][0];
        u[1] += q[g->dof + a] * g->basis[a][1];
    }
}

/* Overlap of contact c at q, its normal n (from i to j) and, for a
 * sphere-sphere contact of the planar model, the centre distance D (0
 * otherwise: no geometric term). */
static double overlap(const problem *p, const eq_contact *c, const double *q, double n[2], double *D)
{
    double ui[2], uj[2];
    displacement(p, c->i, q, ui);
    displacement(p, c->j, q, uj);
    const double du[2] = {uj[0] - ui[0], uj[1] - ui[1]};
    if (c->linear) {
        n[0] = c->n0[0];
        n[1] = c->n0[1];
        *D = 0.0;
        return c->z0 - (n[0] * du[0] + n[1] * du[1]);
    }
    const double d[2] = {c->s[0] + du[0], c->s[1] + du[1]};
    *D = hypot(d[0], d[1]);
    n[0] = d[0] / *D;
    n[1] = d[1] / *D;
    return c->z0 - grn__stretch_numerator(c->s[0], c->s[1], du[0], du[1]) / (*D + c->len);
}

/* Add the 2x2 block S, with sign, between the dofs of grains a and b to
 * the lower band of K (K[d (band + 1) + d - e] holds K_de, e <= d). */
static void add_block(problem *p, size_t a, size_t b, double sign, const double S[2][2])
{
    const eq_grain *ga = &p->g[a], *gb = &p->g[b];
    for (unsigned x = 0; x < ga->ndof; x++)
        for (unsigned y = 0; y < gb->ndof; y++) {
            const size_t d = ga->dof + x, e = gb->dof + y;
            if (e > d)
                continue;
            const double *ba = ga->basis[x], *bb = gb->basis[y];
            const double v = ba[0] * (S[0][0] * bb[0] + S[0][1] * bb[1]) +
                             ba[1] * (S[1][0] * bb[0] + S[1][1] * bb[1]);
            p->K[d * (p->band + 1) + (d - e)] += sign * v;
        }
}

/* Add the force F along n on grain j (and -F on i) to the residual R. */
static void add_force(const problem *p, const eq_contact *c, double F, const double n[2], double *R)
{
    const size_t ends[2] = {c->i, c->j};
    for (int end = 0; end < 2; end++) {
        const eq_grain *g = &p->g[ends[end]];
        const double f = end == 0 ? -F : F;
        for (unsigned a = 0; a < g->ndof; a++)
            R[g->dof + a] += f * (n[0] * g->basis[a][0] + n[1] * g->basis[a][1]);
    }
}

/* Potential, residual forces R = -grad Pi and (with_k) the stiffness
 * K = -dR/dq at q. A contact adds S = k n n^T - (F/D)(I - n n^T) between
 * its grains: dF/dz along the normal and, in the planar model, the
 * rotation of the normal (F/D: a compressed contact softens across it). */
static eq_eval evaluate(problem *p, const double *q, double *R, int with_k)
{
    eq_eval ev = {0.0, 0.0, 0.0};
    for (size_t d = 0; d < p->n_dof; d++) {
        R[d] = p->f_ext[d];
        ev.pi -= p->f_ext[d] * q[d];
        ev.scale = fmax(ev.scale, fabs(p->f_ext[d]));
    }
    if (with_k)
        memset(p->K, 0, p->n_dof * (p->band + 1) * sizeof *p->K);
    for (size_t m = 0; m < p->n_contacts; m++) {
        const eq_contact *c = &p->c[m];
        double n[2], D, F, U, k;
        double z = overlap(p, c, q, n, &D);
        if (z <= c->z_open)
            z = 0.0;
        grn_force_law_eval(&c->law, 1, &z, &F, &U, &k);
        ev.pi += U;
        ev.scale = fmax(ev.scale, fabs(F));
        add_force(p, c, F, n, R);
        if (!with_k)
            continue;
        const double geo = D > 0.0 ? F / D : 0.0;
        const double S[2][2] = {{k * n[0] * n[0] - geo * (1.0 - n[0] * n[0]), (k + geo) * n[0] * n[1]},
                                {(k + geo) * n[0] * n[1], k * n[1] * n[1] - geo * (1.0 - n[1] * n[1])}};
        add_block(p, c->i, c->i, 1.0, S);
        add_block(p, c->j, c->j, 1.0, S);
        add_block(p, c->i, c->j, -1.0, S);
        add_block(p, c->j, c->i, -1.0, S);
    }
    for (size_t d = 0; d < p->n_dof; d++)
        ev.residual = fmax(ev.residual, fabs(R[d]));
    return ev;
}

/* Banded Cholesky factorisation L L^T of K + mu I into p->L: GRN_OK, or
 * GRN_EUNSTABLE with *weak the dof whose pivot is not clearly positive. */
static int factor(problem *p, double mu, size_t *weak)
{
    const size_t w = p->band + 1, n = p->n_dof;
    double largest = 0.0;
    for (size_t d = 0; d < n; d++)
        largest = fmax(largest, fabs(p->K[d * w]) + mu);
    const double floor = PIVOT_ULPS * (double)n * DBL_EPSILON * largest;
    for (size_t d = 0; d < n; d++) {
        const size_t e0 = d > p->band ? d - p->band : 0;
        for (size_t e = e0; e <= d; e++) {
            double sum = p->K[d * w + (d - e)] + (e == d ? mu : 0.0);
            for (size_t k = e0; k < e; k++) /* e - band <= d - band <= e0 */
                sum -= p->L[d * w + (d - k)] * p->L[e * w + (e - k)];
            if (e < d) {
                p->L[d * w + (d - e)] = sum / p->L[e * w];
            } else if (!(sum > floor)) {
                *weak = d;
                return GRN_EUNSTABLE;
            } else {
                p->L[d * w] = sqrt(sum);
            }
        }
    }
    return GRN_OK;
}

/* Solve L L^T x = b (x may be b). */
static void solve(const problem *p, const double *b, double *x)
{
    const size_t w = p->band + 1, n = p->n_dof;
    for (size_t d = 0; d < n; d++) {
        double sum = b[d];
        for (size_t k = d > p->band ? d - p->band : 0; k < d; k++)
            sum -= p->L[d * w + (d - k)] * x[k];
        x[d] = sum / p->L[d * w];
    }
    for (size_t d = n; d-- > 0;) {
        double sum = x[d];
        for (size_t k = d + 1; k < n && k <= d + p->band; k++)
            sum -= p->L[k * w + (k - d)] * x[k];
        x[d] = sum / p->L[d * w];
    }
}

/* The grain that owns dof d. */
static size_t grain_of(const problem *p, size_t d)
{
    size_t k = 0;
    while (k + 1 < p->n_grains && !(p->g[k].ndof > 0 && d >= p->g[k].dof && d < p->g[k].dof + p->g[k].ndof))
        k++;
    return k;
}

/* A free grain farther than the escape distance from its place, or SIZE_MAX. */
static size_t escaped(const problem *p, const double *q)
{
    for (size_t k = 0; k < p->n_grains; k++) {
        double u[2];
        displacement(p, k, q, u);
        if (!(hypot(u[0], u[1]) <= p->escape))
            return k;
    }
    return SIZE_MAX;
}

static double diag_max(const problem *p)
{
    double m = 0.0;
    for (size_t d = 0; d < p->n_dof; d++)
        m = fmax(m, fabs(p->K[d * (p->band + 1)]));
    return m;
}

/* The shift to restart from: the larger of a small share of the stiffness
 * and the one whose gradient step moves a grain FIRST_STEP_OF_RADIUS of
 * the smallest radius. */
static double restart_shift(const problem *p, const eq_eval *ev)
{
    return fmax(1e-3 * diag_max(p), ev->residual / (FIRST_STEP_OF_RADIUS * p->r_min));
}

/* The stiffness dF/dz of a law at the overlap where it carries the force
 * F (geometric bisection between 1e-30 and 1 of z_max; at z_max if it
 * never carries F before). */
static double reference_stiffness(const grn_force_law *law, double F, double z_max)
{
    double lo = 1e-30 * z_max, hi = z_max, f, k;
    grn_force_law_eval(law, 1, &hi, &f, NULL, &k);
    if (f <= F)
        return k;
    for (int it = 0; it < REFERENCE_BISECTIONS; it++) {
        double mid = sqrt(lo * hi);
        grn_force_law_eval(law, 1, &mid, &f, NULL, NULL);
        if (f < F)
            lo = mid;
        else
            hi = mid;
    }
    grn_force_law_eval(law, 1, &hi, &f, NULL, &k);
    return k;
}

/* The first guess: every contact a linear spring of the stiffness its law
 * has when it carries the largest load F_s, solved once (for a chain
 * loaded at its end this is the answer up to the law's curvature); kept
 * if its potential is below that of the reference positions. Contacts
 * that carry no stiffness at first touch (Hertz) would otherwise let the
 * load travel one contact per step. */
static void first_guess(problem *p)
{
    double F_s = 0.0;
    for (size_t d = 0; d < p->n_dof; d++)
        F_s = fmax(F_s, fabs(p->f_ext[d]));
    if (!(F_s > 0.0))
        return;
    memset(p->K, 0, p->n_dof * (p->band + 1) * sizeof *p->K);
    for (size_t m = 0; m < p->n_contacts; m++) {
        const eq_contact *c = &p->c[m];
        const double z_max = p->g[c->i].r + p->g[c->j].r;
        const double k = reference_stiffness(&c->law, F_s, z_max);
        const double S[2][2] = {{k * c->n0[0] * c->n0[0], k * c->n0[0] * c->n0[1]},
                                {k * c->n0[0] * c->n0[1], k * c->n0[1] * c->n0[1]}};
        add_block(p, c->i, c->i, 1.0, S);
        add_block(p, c->j, c->j, 1.0, S);
        add_block(p, c->i, c->j, -1.0, S);
        add_block(p, c->j, c->i, -1.0, S);
    }
    size_t weak;
    const double shift = GUESS_SHIFT * diag_max(p);
    if (!(shift > 0.0) || factor(p, shift, &weak) != GRN_OK)
        return;
    solve(p, p->f_ext, p->trial);
    const eq_eval at_guess = evaluate(p, p->trial, p->R_trial, 0);
    const eq_eval at_rest = evaluate(p, p->q, p->R, 0);
    if (at_guess.pi < at_rest.pi)
        memcpy(p->q, p->trial, p->n_dof * sizeof *p->q);
}

/* The damped Newton iteration (file comment of equilibrium.h). */
static int iterate(problem *p, const grn_equilibrium_options *o)
{
    grn_equilibrium_report *rep = p->rep;
    first_guess(p);
    eq_eval ev = evaluate(p, p->q, p->R, 1);
    double mu = 0.0, best = ev.residual;
    unsigned since_best = 0;
    size_t weak = SIZE_MAX;
    for (rep->iterations = 0;; rep->iterations++) {
        rep->residual = ev.residual;
        rep->force_scale = ev.scale;
        if (ev.residual <= o->tolerance * ev.scale ||
            (ev.residual <= STALL_LEVEL * ev.scale && since_best >= STALL_STEPS))
            break;
        if (rep->iterations == o->max_iterations)
            return report_fail(rep, GRN_ENOEVENT, SIZE_MAX,
                               "no equilibrium found in %u iterations (largest net force %.3g N of %.3g N)",
                               o->max_iterations, ev.residual, ev.scale);
        since_best++;
        if (factor(p, mu, &weak) != GRN_OK) {
            mu = mu == 0.0 ? restart_shift(p, &ev) : MU_FACTOR * mu;
            continue;
        }
        solve(p, p->R, p->dq);
        for (size_t d = 0; d < p->n_dof; d++)
            p->trial[d] = p->q[d] + p->dq[d];
        const eq_eval tr = evaluate(p, p->trial, p->R_trial, 0);
        if (!(tr.pi < ev.pi || tr.residual <= 0.5 * ev.residual) || !isfinite(tr.pi)) {
            mu = mu == 0.0 ? restart_shift(p, &ev) : MU_FACTOR * mu;
            continue;
        }
        memcpy(p->q, p->trial, p->n_dof * sizeof *p->q);
        ev = evaluate(p, p->q, p->R, 1);
        const size_t away = escaped(p, p->q);
        if (away != SIZE_MAX)
            return report_fail(rep, GRN_EDOMAIN, away,
                               "no equilibrium: grain %zu escapes (its loads are not balanced by any "
                               "contact)", away);
        mu /= MU_FACTOR;
        if (mu < MU_OFF * diag_max(p))
            mu = 0.0;
        if (ev.residual <= 0.5 * best) {
            since_best = 0;
            best = ev.residual;
        }
    }
    if (p->n_dof > 0 && factor(p, 0.0, &weak) != GRN_OK) {
        const size_t g = grain_of(p, weak);
        return report_fail(rep, GRN_EUNSTABLE, g,
                           "the forces balance but grain %zu is free to move along a direction no "
                           "contact resists, or that compressed contacts push it along (a mechanism "
                           "or an unstable equilibrium)", g);
    }
    return GRN_OK;
}

/* The largest index distance between two dofs that share a contact. */
static size_t bandwidth(const problem *p)
{
    size_t b = 0;
    for (size_t m = 0; m < p->n_contacts; m++) {
        const eq_grain *gi = &p->g[p->c[m].i], *gj = &p->g[p->c[m].j];
        if (gi->ndof == 0 || gj->ndof == 0)
            continue;
        const size_t lo = gi->dof < gj->dof ? gi->dof : gj->dof;
        const size_t hi = gi->dof < gj->dof ? gj->dof + gj->ndof - 1 : gi->dof + gi->ndof - 1;
        b = hi - lo > b ? hi - lo : b;
    }
    return b > 0 ? b : 1;
}

static void release(problem *p)
{
    free(p->g);
    free(p->c);
    free(p->f_ext);
    free(p->q);
    free(p->trial);
    free(p->R);
    free(p->R_trial);
    free(p->K);
    free(p->L);
    free(p->dq);
}

static int allocate(problem *p)
{
    const size_t n = p->n_dof ? p->n_dof : 1, w = p->band + 1;
    if (w > SIZE_MAX / sizeof(double) / n)
        return GRN_ENOMEM;
    p->q = calloc(n, sizeof *p->q);
    p->trial = malloc(n * sizeof *p->trial);
    p->R = malloc(n * sizeof *p->R);
    p->R_trial = malloc(n * sizeof *p->R_trial);
    p->dq = malloc(n * sizeof *p->dq);
    p->K = malloc(n * w * sizeof *p->K);
    p->L = malloc(n * w * sizeof *p->L);
    return p->q && p->trial && p->R && p->R_trial && p->dq && p->K && p->L ? GRN_OK : GRN_ENOMEM;
}

/* Read the network into p. */
static int setup(problem *p, const grn_network *net, const grn_equilibrium_options *o)
{
    p->model = o->model;
    grn_network_grain_count(net, &p->n_grains);
    grn_network_contact_count(net, &p->n_contacts);
    if (p->n_grains == 0)
        return report_fail(p->rep, GRN_EINVAL, SIZE_MAX, "the network has no grains");
    p->g = calloc(p->n_grains, sizeof *p->g);
    p->c = calloc(p->n_contacts ? p->n_contacts : 1, sizeof *p->c);
    p->f_ext = calloc(2 * p->n_grains, sizeof *p->f_ext);
    if (!p->g || !p->c || !p->f_ext)
        return report_fail(p->rep, GRN_ENOMEM, SIZE_MAX, "out of memory");
    int rc = setup_grains(p, net, o);
    for (size_t m = 0; rc == GRN_OK && m < p->n_contacts; m++) {
        eq_contact *c = &p->c[m];
        grn_network_contact(net, m, &c->i, &c->j, &c->law);
        rc = setup_contact(p, c, m);
    }
    if (rc != GRN_OK)
        return rc;
    p->band = bandwidth(p);
    if (allocate(p) != GRN_OK)
        return report_fail(p->rep, GRN_ENOMEM, SIZE_MAX, "out of memory for %zu dofs of band %zu",
                           p->n_dof, p->band);
    return GRN_OK;
}

int grn_equilibrium_solve(const grn_network *net, const grn_equilibrium_options *opts, double *u,
                          grn_equilibrium_report *report)
{
    grn_equilibrium_report local;
    memset(&local, 0, sizeof local);
    grn_equilibrium_report *rep = report ? report : &local;
    memset(rep, 0, sizeof *rep);
    rep->grain = SIZE_MAX;
    if (!net || !u)
        return report_fail(rep, GRN_EINVAL, SIZE_MAX, "the network and the output must not be NULL");
    const grn_equilibrium_options defaults = GRN_EQUILIBRIUM_OPTIONS_INIT;
    const grn_equilibrium_options *o = opts ? opts : &defaults;
    size_t n_grains = 0;
    grn_network_grain_count(net, &n_grains);
    int rc = check_options(o, n_grains, rep);
    if (rc != GRN_OK)
        return rc;
    problem p;
    memset(&p, 0, sizeof p);
    p.rep = rep;
    rc = setup(&p, net, o);
    if (rc == GRN_OK)
        rc = iterate(&p, o);
    if (rc == GRN_OK) {
        for (size_t k = 0; k < p.n_grains; k++)
            displacement(&p, k, p.q, u + 2 * k);
        rep->message[0] = '\0';
    }
    release(&p);
    return rc;
}

int grn_equilibrium_start(grn_sim *sim, const grn_network *net, const grn_equilibrium_options *opts,
                          const double *u)
{
    if (!sim || !net || !u)
        return GRN_EINVAL;
    const grn_equilibrium_options defaults = GRN_EQUILIBRIUM_OPTIONS_INIT;
    const grn_equilibrium_options *o = opts ? opts : &defaults;
    grn_equilibrium_report rep;
    memset(&rep, 0, sizeof rep);
    size_t n_net = 0, n_sim = 0;
    grn_model model;
    grn_network_grain_count(net, &n_net);
    int rc = grn_sim_grain_count(sim, &n_sim);
    if (rc == GRN_OK)
        rc = grn_sim_model(sim, &model);
    if (rc != GRN_OK)
        return rc;
    rc = check_options(o, n_net, &rep);
    if (rc != GRN_OK)
        return grn_sim_set_error(sim, rc, "%s", rep.message);
    if (n_net != n_sim || model != o->model)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "the network (%zu grains) and the options' model do not match the "
                                 "simulation (%zu grains)", n_net, n_sim);
    rc = grn_sim_reset(sim);
    for (size_t g = 0; rc == GRN_OK && g < n_net; g++) {
        grn_grain_kind kind;
        grn_network_grain_kind(net, g, &kind);
        if (kind != GRN_GRAIN_FREE)
            continue;
        const double zero[2] = {0.0, 0.0};
        if (o->force && (o->force[2 * g] != 0.0 || o->force[2 * g + 1] != 0.0))
            rc = grn_sim_set_force(sim, g, o->force + 2 * g);
        if (rc == GRN_OK)
            rc = grn_sim_set_displacement(sim, g, u + 2 * g);
        if (rc == GRN_OK)
            rc = grn_sim_set_velocity(sim, g, zero);
    }
    if (rc == GRN_OK)
        rc = grn_sim_set_body_force(sim, o->body_accel);
    if (rc != GRN_OK)
        grn_sim_reset(sim);
    return rc;
}

/* The problem of a network in the model of o, for the linearisation
 * (loads do not matter; the report keeps the message). */
static int setup_linear(problem *p, const grn_network *net, const grn_equilibrium_options *opts,
                        grn_equilibrium_report *rep)
{
    const grn_equilibrium_options defaults = GRN_EQUILIBRIUM_OPTIONS_INIT;
    grn_equilibrium_options o = opts ? *opts : defaults;
    memset(p, 0, sizeof *p);
    memset(rep, 0, sizeof *rep);
    p->rep = rep;
    if (!net)
        return GRN_EINVAL;
    if (opts && opts->struct_size != sizeof *opts)
        return GRN_EVERSION;
    o.force = NULL;
    size_t n_grains = 0;
    grn_network_grain_count(net, &n_grains);
    int rc = check_options(&o, n_grains, rep);
    return rc == GRN_OK ? setup(p, net, &o) : rc;
}

int grn_equilibrium_dofs(const grn_network *net, const grn_equilibrium_options *opts, size_t *count,
                         size_t *grain, double *direction)
{
    if (!count)
        return GRN_EINVAL;
    problem p;
    grn_equilibrium_report rep;
    int rc = setup_linear(&p, net, opts, &rep);
    if (rc == GRN_OK) {
        *count = p.n_dof;
        for (size_t k = 0; k < p.n_grains; k++)
            for (unsigned a = 0; a < p.g[k].ndof; a++) {
                const size_t d = p.g[k].dof + a;
                if (grain)
                    grain[d] = k;
                if (direction) {
                    direction[2 * d] = p.g[k].basis[a][0];
                    direction[2 * d + 1] = p.g[k].basis[a][1];
                }
            }
    }
    release(&p);
    return rc;
}

/* K at the displacements u into the dense row-major dst (n_dof^2). */
static int dense_stiffness(problem *p, const double *u, double *dst)
{
    for (size_t k = 0; k < p->n_grains; k++) {
        const eq_grain *g = &p->g[k];
        if (g->ndof > 0 && !grn__finite2(u + 2 * k))
            return GRN_EINVAL;
        for (unsigned a = 0; a < g->ndof; a++)
            p->q[g->dof + a] = u[2 * k] * g->basis[a][0] + u[2 * k + 1] * g->basis[a][1];
    }
    evaluate(p, p->q, p->R, 1);
    const size_t n = p->n_dof, w = p->band + 1;
    for (size_t d = 0; d < n; d++)
        for (size_t e = 0; e < n; e++) {
            const size_t hi = d > e ? d : e, lo = d > e ? e : d;
            dst[d * n + e] = hi - lo <= p->band ? p->K[hi * w + (hi - lo)] : 0.0;
        }
    return GRN_OK;
}

int grn_equilibrium_stiffness(const grn_network *net, const grn_equilibrium_options *opts,
                              const double *u, double *K)
{
    if (!u || !K)
        return GRN_EINVAL;
    problem p;
    grn_equilibrium_report rep;
    int rc = setup_linear(&p, net, opts, &rep);
    if (rc == GRN_OK && p.n_dof > 0 && p.n_dof > SIZE_MAX / sizeof(double) / p.n_dof)
        rc = GRN_ENOMEM;
    double *dense = rc == GRN_OK ? malloc((p.n_dof ? p.n_dof * p.n_dof : 1) * sizeof *dense) : NULL;
    if (rc == GRN_OK && !dense)
        rc = GRN_ENOMEM;
    if (rc == GRN_OK)
        rc = dense_stiffness(&p, u, dense);
    if (rc == GRN_OK)
        memcpy(K, dense, p.n_dof * p.n_dof * sizeof *K);
    free(dense);
    release(&p);
    return rc;
}

int grn_equilibrium_modes(const grn_network *net, const grn_equilibrium_options *opts,
                          const double *u, double *omega, double *shapes)
{
    if (!u || !omega)
        return GRN_EINVAL;
    problem p;
    grn_equilibrium_report rep;
    int rc = setup_linear(&p, net, opts, &rep);
    const size_t n = p.n_dof;
    if (rc == GRN_OK && n == 0)
        rc = GRN_EDOMAIN;
    if (rc == GRN_OK && n > SIZE_MAX / sizeof(double) / n)
        rc = GRN_ENOMEM;
    double *dense = NULL, *mass = NULL, *lambda = NULL;
    if (rc == GRN_OK) {
        dense = malloc(n * n * sizeof *dense);
        mass = malloc(n * sizeof *mass);
        lambda = malloc(n * sizeof *lambda);
        rc = dense && mass && lambda ? GRN_OK : GRN_ENOMEM;
    }
    if (rc == GRN_OK)
        rc = dense_stiffness(&p, u, dense);
    for (size_t k = 0; rc == GRN_OK && k < p.n_grains; k++)
        for (unsigned a = 0; a < p.g[k].ndof; a++)
            mass[p.g[k].dof + a] = p.g[k].m;
    if (rc == GRN_OK)
        rc = grn_eigen_dense(n, dense, mass, lambda, shapes);
    for (size_t j = 0; rc == GRN_OK && j < n; j++)
        omega[j] = lambda[j] >= 0.0 ? sqrt(lambda[j]) : -sqrt(-lambda[j]);
    free(dense);
    free(mass);
    free(lambda);
    release(&p);
    return rc;
}
