/*
 * Force kernels. Chain contacts form runs (sim_internal.h) evaluated by
 * tight loops: in the axial model consecutive dofs with overlap
 * z0 + q[k] - q[k+1], in the planar model consecutive grains in the plane.
 * Every other contact is "general". Axial model: z = z0 + sum_m c_m q[d_m]
 * over at most four dofs, the linearisation z = z0 - n.(u_j - u_i) of DESIGN
 * section 4. Planar model (runs and general contacts):
 * z = z0 - (|s + du| - |s|), s the rest separation and du = u_j - u_i,
 * computed as (2 s.du + du.du) / (|s + du| + |s|) so that no round-off
 * appears at rest. Contacts go to their law in blocks of GRN_BLOCK; the
 * built-in Hertz law is evaluated inline.
 *
 * An overlap up to z_open = eps^2 (r_i + r_j) (eps the double precision,
 * 2.5e-34 m for the paper's grains) counts as open: its law sees 0. Such
 * overlaps occur only in the far precursor of a wave, whose amplitude falls
 * faster than exponentially through them into the subnormal numbers, and
 * arithmetic on subnormals is slow (dense stepping of the paper's Y took
 * 1.4x as long with it: bench/bench_awake). Their Hertz force, below
 * 6e-40 N for the paper's grains, is below eps^2 times that of any overlap
 * above 1e-9 d (the paper's waves reach 2.7e-4 d), so dropping it changes
 * nothing at double precision. The
 * contact energies (sim.c) keep the law's exact value.
 */
#include <stdlib.h>
#include <string.h>

#include "kernel.h"

/* Awake windows of at least this many contacts take the vectorised loops
 * (and so do dense runs when the vectors are wide enough:
 * grn__vector_doubles(), two_pass_hertz(), planar_two_pass()); shorter ones
 * the scalar ones (a vector loop's set-up outweighs its gain). */
#define CLOSED_LOOP_MIN 8
/* Contacts tested together for "all open" by the dense Hertz loop. */
#define HERTZ_GROUP 8
/* Dense stepping without 8-wide vectors: a run whose last grouped
 * evaluation found more than this share of its groups with a closed
 * contact takes the two-pass loop, which gives the same bits, and the
 * grouped loop looks again every REGROUP_EVERY evaluations. On a chain of
 * 152 grains with AVX2 (bench_awake) a dense step cost 1.07 ns per grain
 * with every contact open and 3.35 with every one closed, the two-pass
 * loop 1.55 either way: it pays above about a quarter closed. */
#define CLOSED_SHARE 0.25
#define REGROUP_EVERY 64u

static size_t min_size(size_t a, size_t b) { return a < b ? a : b; }

/* The overlap z a law sees: 0 up to z_open = zf (file comment). */
static inline double open_below(double z, double zf) { return z > zf ? z : 0.0; }

/* ---- plan --------------------------------------------------------------- */

/* A contact joins a run when it links consecutive chain grains that move
 * alike: along one axis in the axial model (the linearised overlap is
 * z0 + q[i] - q[j]), in the plane in the planar model. */
static int qualifies_for_run(const grn_sim *s, size_t c)
{
    size_t i = s->ci[c], j = s->cj[c];
    if (s->kinematic[i] || s->kinematic[j]) /* fixed grains and walls: general contacts */
        return 0;
    if (s->model == GRN_MODEL_PLANAR)
        return s->ndof[i] == 2 && s->ndof[j] == 2 && s->dof0[j] == s->dof0[i] + 2;
    return s->ndof[i] == 1 && s->ndof[j] == 1 && s->dof0[j] == s->dof0[i] + 1 &&
           s->gcoef[4 * c] == 1.0 && s->gcoef[4 * c + 1] == -1.0;
}

static int extends_run(const grn_sim *s, const grn__run *r, size_t c)
{
    return c == r->c0 + r->count && s->dof0[s->ci[c]] == r->d0 + r->stride * r->count &&
           s->claw[c] == r->law;
}

static int same_rest_separation(const grn_sim *s, size_t a, size_t b)
{
    return s->rest_len[a] == s->rest_len[b] && s->normal[2 * a] == s->normal[2 * b] &&
           s->normal[2 * a + 1] == s->normal[2 * b + 1];
}

static void finish_run(const grn_sim *s, grn__run *r)
{
    r->z0 = s->z0[r->c0];
    r->im = s->im[r->d0];
    r->z_open = s->z_open[r->c0];
    for (size_t k = 1; k < r->count; k++)
        r->z_open = s->z_open[r->c0 + k] < r->z_open ? s->z_open[r->c0 + k] : r->z_open;
    r->uniform = 1;
    for (size_t k = 0; k < r->count && r->uniform; k++)
        r->uniform = s->z0[r->c0 + k] == r->z0 &&
                     (r->stride == 1 || same_rest_separation(s, r->c0, r->c0 + k));
    for (size_t d = r->d0; d < r->d0 + r->stride * (r->count + 1) && r->uniform; d++)
        r->uniform = s->im[d] == r->im;
    if (r->stride == 2) {
        r->L = s->rest_len[r->c0];
        r->sx = r->L * s->normal[2 * r->c0];
        r->sy = r->L * s->normal[2 * r->c0 + 1];
    }
}

/* Stable counting sort of the general list by law index. */
static int sort_general_by_law(grn_sim *s)
{
    size_t *count = calloc(s->n_laws + 1, sizeof *count);
    size_t *sorted = malloc((s->plan.n_general ? s->plan.n_general : 1) * sizeof *sorted);
    if (!count || !sorted) {
        free(count);
        free(sorted);
        return GRN_ENOMEM;
    }
    for (size_t k = 0; k < s->plan.n_general; k++)
        count[s->claw[s->plan.general[k]] + 1]++;
    for (size_t l = 0; l < s->n_laws; l++)
        count[l + 1] += count[l];
    for (size_t k = 0; k < s->plan.n_general; k++)
        sorted[count[s->claw[s->plan.general[k]]]++] = s->plan.general[k];
    memcpy(s->plan.general, sorted, s->plan.n_general * sizeof *sorted);
    free(count);
    free(sorted);
    return GRN_OK;
}

static void plan_runs(grn_sim *s, unsigned char *written)
{
    const size_t stride = s->model == GRN_MODEL_PLANAR ? 2 : 1;
    grn__run *cur = NULL;
    for (size_t c = 0; c < s->n_contacts; c++) {
        if (!qualifies_for_run(s, c)) {
            s->plan.general[s->plan.n_general++] = c;
            cur = NULL;
            continue;
        }
        if (cur && extends_run(s, cur, c)) {
            cur->count++;
            continue;
        }
        cur = &s->plan.runs[s->plan.n_runs++];
        memset(cur, 0, sizeof *cur);
        cur->d0 = s->dof0[s->ci[c]];
        cur->stride = stride;
        cur->c0 = c;
        cur->count = 1;
        cur->law = s->claw[c];
    }
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        grn__run *run = &s->plan.runs[r];
        const size_t last = run->d0 + stride * run->count;
        finish_run(s, run);
        run->win[0] = (grn__window){0, run->count};
        run->n_win = 1;
        /* an end grain already written by an earlier run is added to, not set */
        run->shares_first = written[run->d0];
        run->shares_last = written[last];
        for (size_t d = run->d0; d < last + stride; d++)
            written[d] = 1;
    }
}

/* Whether every dissipative contact is evaluated by a loop that records
 * its power (the axial run loops: record_power()); the planar runs and the
 * general contacts do not. */
static int powers_recordable(const grn_sim *s)
{
    for (size_t k = 0; k < s->plan.n_runs; k++)
        if (s->plan.runs[k].stride != 1 && grn__law_dissipative(&s->laws[s->plan.runs[k].law]))
            return 0;
    for (size_t k = 0; k < s->plan.n_general; k++)
        if (grn__law_dissipative(&s->laws[s->claw[s->plan.general[k]]]))
            return 0;
    return 1;
}

void grn__kernel_free(grn__plan *plan)
{
    free(plan->runs);
    free(plan->general);
    free(plan->zero_dofs);
}

int grn__kernel_plan(grn_sim *s)
{
    size_t nc = s->n_contacts ? s->n_contacts : 1;
    s->plan.runs = malloc(nc * sizeof *s->plan.runs);
    s->plan.general = malloc(nc * sizeof *s->plan.general);
    s->plan.zero_dofs = malloc(s->n_dof * sizeof *s->plan.zero_dofs);
    unsigned char *written = calloc(s->n_dof, 1);
    if (!s->plan.runs || !s->plan.general || !s->plan.zero_dofs || !written) {
        free(written);
        return GRN_ENOMEM;
    }
    s->plan.n_runs = s->plan.n_general = s->plan.n_zero_dofs = 0;
    s->plan.vector_doubles = grn__vector_doubles();
    plan_runs(s, written);
    int rc = sort_general_by_law(s);
    for (size_t d = 0; d < s->n_dof; d++)
        if (!written[d])
            s->plan.zero_dofs[s->plan.n_zero_dofs++] = d;
    free(written);
    s->ledger.power_recordable = powers_recordable(s);
    return rc;
}

/* ---- axial runs --------------------------------------------------------- */

/* Record contact c's dissipated power p of this evaluation, for
 * grn__kernel_power_recorded(): kept only when p != 0 (open contacts cost
 * nothing later), without a branch (open and closed contacts alternate
 * behind a wave). The slot written is at most the count of contacts seen
 * so far, inside the array. */
static GRN_ALWAYS_INLINE void record_power(grn_sim *s, size_t c, double p)
{
    s->ledger.rec_contacts[s->ledger.n_rec] = c;
    s->ledger.rec_power[s->ledger.n_rec] = p;
    s->ledger.n_rec += p != 0.0;
}

static void run_block_overlaps(const grn_sim *s, const grn__run *r, size_t b, size_t nb,
                               const double *restrict q, double *restrict z)
{
    const double *restrict qb = q + r->d0 + b;
    const double zf = r->z_open;
    if (r->uniform) {
        const double z0 = r->z0;
        for (size_t k = 0; k < nb; k++)
            z[k] = open_below(z0 + qb[k] - qb[k + 1], zf);
    } else {
        const double *restrict z0 = s->z0 + r->c0 + b;
        for (size_t k = 0; k < nb; k++)
            z[k] = open_below(z0[k] + qb[k] - qb[k + 1], zf);
    }
}

/* dof d0+b+k is pushed forward by contact k-1 (f[k]) and back by contact k
 * (f[k+1]); f[0] is the previous block's last force. */
static void run_block_accel(const grn_sim *s, const grn__run *r, size_t b, size_t nb,
                            const double *restrict f, double *restrict a)
{
    double *restrict ab = a + r->d0 + b;
    if (r->uniform) {
        const double im = r->im;
        for (size_t k = 0; k < nb; k++)
            ab[k] = (f[k] - f[k + 1]) * im;
    } else {
        const double *restrict imb = s->im + r->d0 + b;
        for (size_t k = 0; k < nb; k++)
            ab[k] = (f[k] - f[k + 1]) * imb[k];
    }
}

/* Any law: blocks of overlaps -> one law call -> accelerations, for the
 * contacts lo .. hi-1 of the run (dofs lo .. hi-1 are written). Returns the
 * force of contact hi-1. */
static double run_forces_batched(grn_sim *s, const grn__run *r, size_t lo, size_t hi,
                                 const double *q, double *a)
{
    const grn_force_law *law = &s->laws[r->law];
    double carry = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        size_t nb = min_size(GRN_BLOCK, hi - b);
        run_block_overlaps(s, r, b, nb, q, s->plan.zbuf);
        law->type->eval(law->params, nb, s->plan.zbuf, s->plan.fbuf + 1, NULL, NULL);
        s->plan.fbuf[0] = carry;
        run_block_accel(s, r, b, nb, s->plan.fbuf, a);
        carry = s->plan.fbuf[nb];
    }
    return carry;
}

/* Overlap rates zdot[k] = v[k] - v[k+1] of contacts b .. b+nb-1 of an axial run. */
static void run_block_rates(const grn__run *r, size_t b, size_t nb, const double *restrict v,
                            double *restrict zdot)
{
    const double *restrict vb = v + r->d0 + b;
    for (size_t k = 0; k < nb; k++)
        zdot[k] = vb[k] - vb[k + 1];
}

/* A dissipative law on an axial run (run_forces_batched() with the overlap
 * rates): contacts lo .. hi-1; returns the force of contact hi-1. */
static double run_forces_damped(grn_sim *s, const grn__run *r, size_t lo, size_t hi,
                                const double *q, const double *v, double *a)
{
    const grn_force_law *law = &s->laws[r->law];
    double carry = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        size_t nb = min_size(GRN_BLOCK, hi - b);
        run_block_overlaps(s, r, b, nb, q, s->plan.zbuf);
        run_block_rates(r, b, nb, v, s->plan.rbuf);
        law->type->eval_rate(law->params, nb, s->plan.zbuf, s->plan.rbuf, s->plan.fbuf + 1, s->plan.pbuf, NULL, NULL);
        s->plan.fbuf[0] = carry;
        run_block_accel(s, r, b, nb, s->plan.fbuf, a);
        carry = s->plan.fbuf[nb];
        for (size_t k = 0; k < nb; k++)
            record_power(s, r->c0 + b + k, s->plan.pbuf[k]);
    }
    return carry;
}

/* The damped Hertz laws (Tsuji: F = k z^{3/2} + c z^{1/4} zdot, c = eta;
 * Kuwabara-Kono: F = k z^{3/2} + c z^{1/2} zdot, c = (3/2) A k), clipped at
 * zero, with the arithmetic of force.c's rate_tsuji() and
 * rate_kuwabara_kono() (the same bits); *elastic receives k z^{3/2}. */
static GRN_ALWAYS_INLINE double damped_hertz_force(int tsuji, double k, double c, double zp,
                                                   double zdot, double *elastic)
{
    const double r2 = sqrt(zp), g = c * (tsuji ? sqrt(r2) : r2);
    const double fe = k * zp * r2, total = fe + g * zdot;
    *elastic = fe;
    return total > 0.0 ? total : 0.0;
}

/* k and c of a damped Hertz law (damped_hertz_force()). */
static void damped_hertz_constants(const grn_force_law *law, double *k, double *c)
{
    *k = law->params[0];
    *c = law->type == grn_force_tsuji ? law->params[1] : 1.5 * law->params[1] * law->params[0];
}

/* A damped Hertz law on a uniform axial run in one pass, grouped as
 * run_forces_hertz() below: a group of HERTZ_GROUP open contacts costs one
 * test (open contacts carry no force whatever their rate). Returns the force
 * of contact hi-1. */
static GRN_ALWAYS_INLINE double damped_run_pass(int tsuji, grn_sim *s, const grn__run *r,
                                                double k, double c, size_t lo, size_t hi,
                                                const double *restrict q,
                                                const double *restrict v, double *restrict a,
                                                size_t *closed_groups)
{
    size_t closed = 0;
    const double *restrict qr = q + r->d0, *restrict vr = v + r->d0;
    double *restrict ar = a + r->d0;
    const double z0 = r->z0, im = r->im, zf = r->z_open;
    double f_behind = 0.0, fe;
    size_t m = lo;
    for (; m + HERTZ_GROUP <= hi; m += HERTZ_GROUP) {
        double z[HERTZ_GROUP];
        int any = 0;
        for (size_t j = 0; j < HERTZ_GROUP; j++) {
            z[j] = z0 + qr[m + j] - qr[m + j + 1];
            any |= z[j] > zf;
        }
        if (!any) {
            ar[m] = f_behind * im;
            for (size_t j = 1; j < HERTZ_GROUP; j++)
                ar[m + j] = 0.0;
            f_behind = 0.0;
            continue;
        }
        closed++;
        for (size_t j = 0; j < HERTZ_GROUP; j++) {
            const double zdot = vr[m + j] - vr[m + j + 1];
            const double f = damped_hertz_force(tsuji, k, c, open_below(z[j], zf), zdot, &fe);
            ar[m + j] = (f_behind - f) * im;
            f_behind = f;
            record_power(s, r->c0 + m + j, (f - fe) * zdot);
        }
    }
    for (; m < hi; m++) {
        const double z = z0 + qr[m] - qr[m + 1], zdot = vr[m] - vr[m + 1];
        const double f = damped_hertz_force(tsuji, k, c, open_below(z, zf), zdot, &fe);
        ar[m] = (f_behind - f) * im;
        f_behind = f;
        record_power(s, r->c0 + m, (f - fe) * zdot);
    }
    *closed_groups = closed;
    return f_behind;
}

/* damped_run_pass() for run r's law; records whether the run was mostly
 * closed, as for the Hertz law (CLOSED_SHARE). */
static double run_forces_damped_hertz(grn_sim *s, grn__run *r, const grn_force_law *law,
                                      size_t lo, size_t hi, const double *q, const double *v,
                                      double *a)
{
    double k, c, carry;
    size_t closed;
    damped_hertz_constants(law, &k, &c);
    if (law->type == grn_force_tsuji)
        carry = damped_run_pass(1, s, r, k, c, lo, hi, q, v, a, &closed);
    else
        carry = damped_run_pass(0, s, r, k, c, lo, hi, q, v, a, &closed);
    r->mostly_closed = (double)closed > CLOSED_SHARE * (double)((hi - lo) / HERTZ_GROUP);
    return carry;
}

/* Whether a law is one of the damped Hertz laws the kernel evaluates inline. */
static int damped_hertz(const grn_force_law *law)
{
    return law->type == grn_force_tsuji || law->type == grn_force_kuwabara_kono;
}

/* The built-in Hertz law on a uniform run, in one pass: overlap, the same
 * F = k z^{3/2} as force.c, and the acceleration from the two neighbouring
 * forces, for contacts lo .. hi-1 (dense stepping: most contacts of a chain
 * are open at any time). A group of HERTZ_GROUP contacts that are all open
 * costs one well-predicted test and no square root; a group with a closed
 * contact takes branch-free square roots, so that the mixed pattern behind
 * a wave (gaps opening and closing) costs no branch mispredictions. */
static double run_forces_hertz(const grn__run *r, double k, size_t lo, size_t hi,
                               const double *restrict q, double *restrict a,
                               size_t *closed_groups)
{
    const double *restrict qr = q + r->d0;
    double *restrict ar = a + r->d0;
    const double z0 = r->z0, im = r->im, zf = r->z_open;
    double f_behind = 0.0;
    size_t m = lo, closed = 0;
    /* groups of HERTZ_GROUP contacts: one test per group for "all open",
     * branch-free square roots inside a group that has a closed contact */
    for (; m + HERTZ_GROUP <= hi; m += HERTZ_GROUP) {
        double z[HERTZ_GROUP];
        int any = 0;
        for (size_t j = 0; j < HERTZ_GROUP; j++) {
            z[j] = z0 + qr[m + j] - qr[m + j + 1];
            any |= z[j] > zf;
        }
        if (!any) {
            ar[m] = im * f_behind; /* (the Hertz loop's value) */
            for (size_t j = 1; j < HERTZ_GROUP; j++)
                ar[m + j] = 0.0;
            f_behind = 0.0;
            continue;
        }
        closed++;
        for (size_t j = 0; j < HERTZ_GROUP; j++) {
            const double zp = open_below(z[j], zf);
            const double f = k * zp * sqrt(zp);
            ar[m + j] = (f_behind - f) * im;
            f_behind = f;
        }
    }
    for (; m < hi; m++) {
        const double z = z0 + qr[m] - qr[m + 1];
        const double f = z > zf ? k * z * sqrt(z) : 0.0;
        ar[m] = (f_behind - f) * im;
        f_behind = f;
    }
    *closed_groups = closed;
    return f_behind;
}

/* The built-in Hertz law on a uniform run whose contacts are mostly closed
 * (the awake window of a run with sleeping grains), or on any run when the
 * vectors are 8 wide: the same arithmetic as run_forces_hertz(), in two
 * passes per block, forces then accelerations, which the compiler
 * vectorises (a vector square root beats a branch that is seldom taken, and
 * 8-wide square roots beat skipping the open contacts). */
GRN_VECTOR_BODY double run_forces_hertz_closed_body(grn_sim *s, const grn__run *r, double k,
                                                     size_t lo, size_t hi, const double *restrict q,
                                                     double *restrict a)
{
    const double *restrict qr = q + r->d0;
    double *restrict ar = a + r->d0;
    double *restrict f = s->plan.fbuf;
    const double z0 = r->z0, im = r->im, zf = r->z_open;
    double carry = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        const size_t nb = min_size(GRN_BLOCK, hi - b);
        const double *restrict qb = qr + b;
        for (size_t m = 0; m < nb; m++) {
            const double z = z0 + qb[m] - qb[m + 1];
            const double zp = open_below(z, zf);
            f[m + 1] = k * zp * sqrt(zp);
        }
        f[0] = carry;
        double *restrict ab = ar + b;
        for (size_t m = 0; m < nb; m++)
            ab[m] = (f[m] - f[m + 1]) * im;
        carry = f[nb];
    }
    return carry;
}

GRN_VECTOR_CLONES(double, run_forces_hertz_closed,
                  (grn_sim *s, const grn__run *r, double k, size_t lo, size_t hi,
                   const double *restrict q, double *restrict a),
                  (s, r, k, lo, hi, q, a))

/* damped_run_pass() in two passes per block, forces then accelerations,
 * for the cases run_forces_hertz_closed() serves (two_pass_hertz()): the
 * same arithmetic per contact (damped_hertz_force()), every contact's
 * square roots taken, so that the compiler vectorises the first pass. */
GRN_VECTOR_BODY double damped_closed_body(grn_sim *s, const grn__run *r, int tsuji, double k,
                                          double c, size_t lo, size_t hi,
                                          const double *restrict q, const double *restrict v,
                                          double *restrict a)
{
    const double *restrict qr = q + r->d0, *restrict vr = v + r->d0;
    double *restrict ar = a + r->d0;
    double *restrict f = s->plan.fbuf;
    const double z0 = r->z0, im = r->im, zf = r->z_open;
    double carry = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        const size_t nb = min_size(GRN_BLOCK, hi - b);
        const double *restrict qb = qr + b, *restrict vb = vr + b;
        double *restrict fe = s->plan.pbuf, *restrict zdot = s->plan.rbuf;
        if (tsuji) {
            for (size_t m = 0; m < nb; m++) {
                zdot[m] = vb[m] - vb[m + 1];
                f[m + 1] = damped_hertz_force(1, k, c, open_below(z0 + qb[m] - qb[m + 1], zf),
                                              zdot[m], &fe[m]);
            }
        } else {
            for (size_t m = 0; m < nb; m++) {
                zdot[m] = vb[m] - vb[m + 1];
                f[m + 1] = damped_hertz_force(0, k, c, open_below(z0 + qb[m] - qb[m + 1], zf),
                                              zdot[m], &fe[m]);
            }
        }
        f[0] = carry;
        double *restrict ab = ar + b;
        for (size_t m = 0; m < nb; m++)
            ab[m] = im * (f[m] - f[m + 1]);
        for (size_t m = 0; m < nb; m++)
            record_power(s, r->c0 + b + m, (f[m + 1] - fe[m]) * zdot[m]);
        carry = f[nb];
    }
    return carry;
}

GRN_VECTOR_CLONES(double, damped_closed,
                  (grn_sim *s, const grn__run *r, int tsuji, double k, double c, size_t lo,
                   size_t hi, const double *restrict q, const double *restrict v,
                   double *restrict a),
                  (s, r, tsuji, k, c, lo, hi, q, v, a))

/* Whether the Hertz forces of contacts lo .. hi-1 of axial run r take the
 * two-pass loop: the awake windows of sleeping grains, every run where the
 * vectors are 8 wide, and a dense run mostly closed at its last grouped
 * evaluation (CLOSED_SHARE), but for every REGROUP_EVERY-th evaluation. */
static int two_pass_hertz(const grn_sim *s, const grn__run *r, size_t lo, size_t hi)
{
    if (hi - lo < CLOSED_LOOP_MIN)
        return 0;
    return s->sleep.sleeping || s->plan.vector_doubles >= 8 ||
           (r->mostly_closed && s->plan.evals % REGROUP_EVERY != 0);
}

/* Whether a damped Hertz law on contacts lo .. hi-1 of axial run r takes
 * the two-pass loop: as two_pass_hertz(), but not merely for wide vectors
 * (with two square roots per contact the grouped loop, which skips open
 * contacts, was faster on a mostly open chain: bench_chain --law tsuji). */
static int two_pass_damped(const grn_sim *s, const grn__run *r, size_t lo, size_t hi)
{
    if (hi - lo < CLOSED_LOOP_MIN)
        return 0;
    return s->sleep.sleeping || (r->mostly_closed && s->plan.evals % REGROUP_EVERY != 0);
}

/* Accelerations of the run's awake dofs lo .. hi (an interval of
 * grn__run_intervals()) from the contacts between them; the contacts to
 * sleeping neighbours are open (sleep.c). An end dof shared with another
 * run is added to rather than set. */
static void interval_forces(grn_sim *s, grn__run *r, size_t lo, size_t hi, const double *q,
                            const double *v, double *a)
{
    const size_t first = r->d0 + lo, last = r->d0 + hi;
    const int add_first = r->shares_first && lo == 0;
    const int add_last = r->shares_last && hi == r->count;
    const double first_before = a[first];
    if (first == last) {
        /* a lone awake dof: no contact of this run acts on it */
        a[first] = add_first || add_last ? first_before : 0.0;
        return;
    }
    const grn_force_law *law = &s->laws[r->law];
    double carry;
    if (law->type == grn_force_hertz && r->uniform && two_pass_hertz(s, r, lo, hi)) {
        carry = run_forces_hertz_closed(s, r, law->params[0], lo, hi, q, a);
    } else if (law->type == grn_force_hertz && r->uniform) {
        size_t closed;
        carry = run_forces_hertz(r, law->params[0], lo, hi, q, a, &closed);
        r->mostly_closed = (double)closed > CLOSED_SHARE * (double)((hi - lo) / HERTZ_GROUP);
    } else if (damped_hertz(law) && r->uniform && two_pass_damped(s, r, lo, hi)) {
        double k, c;
        damped_hertz_constants(law, &k, &c);
        carry = damped_closed(s, r, law->type == grn_force_tsuji, k, c, lo, hi, q, v, a);
    } else if (damped_hertz(law) && r->uniform)
        carry = run_forces_damped_hertz(s, r, law, lo, hi, q, v, a);
    else if (grn__law_dissipative(law))
        carry = run_forces_damped(s, r, lo, hi, q, v, a);
    else
        carry = run_forces_batched(s, r, lo, hi, q, a);
    double a_last = carry * s->im[last];
    a[last] = add_last ? a[last] + a_last : a_last;
    if (add_first)
        a[first] += first_before;
}

/* ---- planar runs ---------------------------------------------------------- */

/*
 * Force vector (fx, fy) on the second grain of a planar contact with rest
 * separation (sx, sy), |s| = L, relative displacement (ux, uy) and rest
 * overlap z0, for a Hertz law of constant k. As planar_block(): the overlap
 * z0 - (2 s.u + u.u) / (|s + u| + L) has no round-off at rest, and a contact
 * touching at rest is open exactly when 2 s.u + u.u >= 0 (no square root).
 */
/* The overlap *z, the unit normal n and the force magnitude (+0 when the
 * contact is open) of a planar contact from its stretch numerator num: the
 * arithmetic both planar Hertz loops share, so that they agree bit for bit. */
static inline double planar_hertz_magnitude(double k, double z0, double zf, double sx,
                                            double sy, double L, double ux, double uy,
                                            double num, double *z, double n[2])
{
    const double dx = sx + ux, dy = sy + uy, D = sqrt(dx * dx + dy * dy);
    *z = z0 - num / (D + L);
    const double zp = open_below(*z, zf);
    n[0] = dx / D;
    n[1] = dy / D;
    return k * zp * sqrt(zp);
}

static void planar_hertz_force(double k, double z0, double zf, double sx, double sy, double L,
                               double ux, double uy, double f[2])
{
    const double num = grn__stretch_numerator(sx, sy, ux, uy);
    f[0] = f[1] = 0.0;
    if (z0 == 0.0 && num >= 0.0)
        return;
    double z, n[2];
    const double F = planar_hertz_magnitude(k, z0, zf, sx, sy, L, ux, uy, num, &z, n);
    f[0] = z > zf ? F * n[0] : 0.0;
    f[1] = z > zf ? F * n[1] : 0.0;
}

/* The built-in Hertz law on a planar run, contacts lo .. hi-1 in one pass
 * (grains lo .. hi-1 are written; f receives the force of contact hi-1).
 * Each grain is pushed by the contact behind it and back by the one ahead.
 * Not inlined: inlined into the kernel, its code changed with what else was
 * inlined there (18 % of a planar sweep when the axial two-pass loop became
 * a function of its own). */
GRN_NOINLINE
static void planar_run_hertz(const grn_sim *s, const grn__run *r, double k, size_t lo, size_t hi,
                             const double *restrict q, double *restrict a, double f[2])
{
    const double *restrict qr = q + r->d0;
    double *restrict ar = a + r->d0;
    const double *restrict imr = s->im + r->d0;
    double behind[2] = {0.0, 0.0};
    for (size_t m = lo; m < hi; m++) {
        double sx, sy, L;
        grn__planar_rest(s, r, m, &sx, &sy, &L);
        const double ux = qr[2 * m + 2] - qr[2 * m], uy = qr[2 * m + 3] - qr[2 * m + 1];
        planar_hertz_force(k, r->uniform ? r->z0 : s->z0[r->c0 + m], r->z_open, sx, sy, L, ux,
                           uy, f);
        ar[2 * m] = (behind[0] - f[0]) * imr[2 * m];
        ar[2 * m + 1] = (behind[1] - f[1]) * imr[2 * m + 1];
        behind[0] = f[0];
        behind[1] = f[1];
    }
}

/* planar_run_hertz() on the awake windows of sleeping grains (mostly closed
 * contacts: 1.4x faster than planar_run_hertz() on the paper's planar sweep
 * with AVX2, 1.2x with SSE2) and on every run where the vectors are 4 wide
 * or more (planar_two_pass()): the same arithmetic per contact, in two passes
 * per block, forces then accelerations, with every contact's square roots
 * and divisions taken, so that the compiler vectorises the first pass. The
 * rest separations come from the contact arrays, which for a uniform run
 * hold the run's own values. */
GRN_VECTOR_BODY void planar_run_hertz_wide_body(const grn_sim *s, const grn__run *r, double k,
                                                 size_t lo, size_t hi, const double *restrict q,
                                                 double *restrict a, double f[2])
{
    const double *restrict qr = q + r->d0;
    double *restrict ar = a + r->d0;
    const double *restrict imr = s->im + r->d0;
    const double *restrict nr = s->normal + 2 * r->c0, *restrict Lr = s->rest_len + r->c0;
    const double *restrict z0r = s->z0 + r->c0;
    double fx[GRN_BLOCK + 1], fy[GRN_BLOCK + 1];
    fx[0] = fy[0] = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        const size_t nb = min_size(GRN_BLOCK, hi - b);
        const double *restrict qb = qr + 2 * b;
        for (size_t m = 0; m < nb; m++) {
            const size_t c = b + m;
            const double L = Lr[c], sx = L * nr[2 * c], sy = L * nr[2 * c + 1];
            const double ux = qb[2 * m + 2] - qb[2 * m], uy = qb[2 * m + 3] - qb[2 * m + 1];
            double z, n[2];
            const double F = planar_hertz_magnitude(k, z0r[c], r->z_open, sx, sy, L, ux, uy,
                                                    grn__stretch_numerator(sx, sy, ux, uy), &z, n);
            /* F n + 0: F n where the contact is closed, +0 where it is open
             * (F = +0), planar_hertz_force()'s values up to the sign of a
             * zero (which no position or velocity sees), without the
             * conditional that keeps the compiler from vectorising the loop
             * without AVX-512's masks (it may not evaluate the divisions
             * for n where the source does not) */
            fx[m + 1] = F * n[0] + 0.0;
            fy[m + 1] = F * n[1] + 0.0;
        }
        double *restrict ab = ar + 2 * b;
        const double *restrict imb = imr + 2 * b;
        for (size_t m = 0; m < nb; m++) {
            ab[2 * m] = (fx[m] - fx[m + 1]) * imb[2 * m];
            ab[2 * m + 1] = (fy[m] - fy[m + 1]) * imb[2 * m + 1];
        }
        fx[0] = fx[nb];
        fy[0] = fy[nb];
    }
    f[0] = fx[0];
    f[1] = fy[0];
}

GRN_VECTOR_CLONES_VOID(planar_run_hertz_wide,
                       (const grn_sim *s, const grn__run *r, double k, size_t lo, size_t hi,
                        const double *restrict q, double *restrict a, double f[2]),
                       (s, r, k, lo, hi, q, a, f))

/* Overlaps, current unit normals and (v non-NULL) overlap rates
 * zdot = -n.(v_j - v_i) of contacts b .. b+nb-1 of a planar run, into the
 * kernel's buffers. */
static void planar_block_state(grn_sim *s, const grn__run *r, size_t b, size_t nb,
                               const double *q, const double *v)
{
    const double *qr = q + r->d0;
    for (size_t k = 0; k < nb; k++) {
        const size_t m = b + k;
        double sx, sy, L;
        grn__planar_rest(s, r, m, &sx, &sy, &L);
        const double ux = qr[2 * m + 2] - qr[2 * m], uy = qr[2 * m + 3] - qr[2 * m + 1];
        const double dx = sx + ux, dy = sy + uy, D = sqrt(dx * dx + dy * dy);
        s->plan.nbuf[2 * k] = dx / D;
        s->plan.nbuf[2 * k + 1] = dy / D;
        s->plan.zbuf[k] = open_below(
            s->z0[r->c0 + m] - grn__stretch_numerator(sx, sy, ux, uy) / (D + L), r->z_open);
        if (v) {
            const double *vr = v + r->d0;
            s->plan.rbuf[k] = -(s->plan.nbuf[2 * k] * (vr[2 * m + 2] - vr[2 * m]) +
                           s->plan.nbuf[2 * k + 1] * (vr[2 * m + 3] - vr[2 * m + 1]));
        }
    }
}

/* Any law on a planar run: blocks of overlaps and normals -> one law call ->
 * accelerations, for contacts lo .. hi-1 (as planar_run_hertz()); v is
 * non-NULL for a dissipative law, which is evaluated with the overlap rates. */
static void planar_run_batched(grn_sim *s, const grn__run *r, size_t lo, size_t hi,
                               const double *q, const double *v, double *a, double f[2])
{
    const grn_force_law *law = &s->laws[r->law];
    double *ar = a + r->d0;
    const double *imr = s->im + r->d0;
    double behind[2] = {0.0, 0.0};
    f[0] = f[1] = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        size_t nb = min_size(GRN_BLOCK, hi - b);
        planar_block_state(s, r, b, nb, q, v);
        if (v)
            law->type->eval_rate(law->params, nb, s->plan.zbuf, s->plan.rbuf, s->plan.fbuf, NULL, NULL, NULL);
        else
            law->type->eval(law->params, nb, s->plan.zbuf, s->plan.fbuf, NULL, NULL);
        for (size_t k = 0; k < nb; k++) {
            const size_t m = b + k;
            f[0] = s->plan.fbuf[k] * s->plan.nbuf[2 * k];
            f[1] = s->plan.fbuf[k] * s->plan.nbuf[2 * k + 1];
            ar[2 * m] = (behind[0] - f[0]) * imr[2 * m];
            ar[2 * m + 1] = (behind[1] - f[1]) * imr[2 * m + 1];
            behind[0] = f[0];
            behind[1] = f[1];
        }
    }
}

/* Whether the Hertz forces of contacts lo .. hi-1 of a planar run take the
 * two-pass loop: the awake windows of sleeping grains, and every run where
 * the vectors are 4 wide or more. Dense, the branching loop's test for an
 * open contact mispredicts behind a wave, where rounding leaves the
 * stretches of contacts at rest of either sign: with AVX2 the two-pass loop
 * was 5-10 % faster on the paper's dense planar sweep and 1.02-1.34x on
 * its 60 degree "+" run with N = 400 (2 % of the contacts closed); with
 * SSE2 it was 1.3x slower on the sweep (two-wide square roots and
 * divisions). */
static int planar_two_pass(const grn_sim *s, size_t lo, size_t hi)
{
    if (hi - lo < CLOSED_LOOP_MIN)
        return 0;
    return s->sleep.sleeping || s->plan.vector_doubles >= 4;
}

/* Accelerations of the awake grains lo .. hi of a planar run (as
 * interval_forces()). */
static void planar_interval_forces(grn_sim *s, const grn__run *r, size_t lo, size_t hi,
                                   const double *q, const double *v, double *a)
{
    const size_t first = r->d0 + 2 * lo, last = r->d0 + 2 * hi;
    const int add_first = r->shares_first && lo == 0;
    const int add_last = r->shares_last && hi == r->count;
    const double first_before[2] = {a[first], a[first + 1]};
    if (first == last) {
        for (int c = 0; c < 2; c++)
            a[first + c] = add_first || add_last ? first_before[c] : 0.0;
        return;
    }
    const grn_force_law *law = &s->laws[r->law];
    double f[2] = {0.0, 0.0};
    if (law->type == grn_force_hertz && planar_two_pass(s, lo, hi))
        planar_run_hertz_wide(s, r, law->params[0], lo, hi, q, a, f);
    else if (law->type == grn_force_hertz)
        planar_run_hertz(s, r, law->params[0], lo, hi, q, a, f);
    else
        planar_run_batched(s, r, lo, hi, q, grn__law_dissipative(law) ? v : NULL, a, f);
    for (int c = 0; c < 2; c++) {
        const double a_last = f[c] * s->im[last + c];
        a[last + c] = add_last ? a[last + c] + a_last : a_last;
        if (add_first)
            a[first + c] += first_before[c];
    }
}

/* The forces of run r's awake intervals: those kept in run_iv while they
 * are up to date (dense stepping, or sleeping grains with the lists up to
 * date: sleep.c), computed otherwise. */
static void run_forces(grn_sim *s, size_t run, int cached, const double *q, const double *v,
                       double *a)
{
    grn__run *r = &s->plan.runs[run];
    size_t own[2 * GRN_RUN_INTERVALS];
    const size_t *iv = cached ? s->sleep.run_iv + 2 * GRN_RUN_INTERVALS * run : own;
    const size_t n = cached ? s->sleep.run_n_iv[run] : grn__run_intervals(r, own);
    for (size_t k = 0; k < n; k++) {
        if (r->stride == 2)
            planar_interval_forces(s, r, iv[2 * k], iv[2 * k + 1], q, v, a);
        else
            interval_forces(s, r, iv[2 * k], iv[2 * k + 1], q, v, a);
    }
}

/* ---- general contacts ----------------------------------------------------- */

static double axial_overlap(const grn_sim *s, size_t c, const double *q)
{
    const size_t *d = s->gdof + 4 * c;
    const double *w = s->gcoef + 4 * c;
    return s->z0[c] + w[0] * q[d[0]] + w[1] * q[d[1]] + w[2] * q[d[2]] + w[3] * q[d[3]];
}

/* Planar overlap of contact c; n receives the current unit normal i -> j. */
static double planar_overlap(const grn_sim *s, size_t c, const double *q, double n[2])
{
    const size_t di = s->dof0[s->ci[c]], dj = s->dof0[s->cj[c]];
    const double L = s->rest_len[c];
    const double sx = L * s->normal[2 * c], sy = L * s->normal[2 * c + 1];
    const double ux = q[dj] - q[di], uy = q[dj + 1] - q[di + 1];
    const double dx = sx + ux, dy = sy + uy;
    const double D = sqrt(dx * dx + dy * dy);
    n[0] = dx / D;
    n[1] = dy / D;
    return s->z0[c] - grn__stretch_numerator(sx, sy, ux, uy) / (D + L);
}

/* Overlap rate of an axial general contact: z is linear in q. */
static double axial_rate(const grn_sim *s, size_t c, const double *v)
{
    const size_t *d = s->gdof + 4 * c;
    const double *w = s->gcoef + 4 * c;
    return w[0] * v[d[0]] + w[1] * v[d[1]] + w[2] * v[d[2]] + w[3] * v[d[3]];
}

/* Overlap rate -n.(v_j - v_i) of a planar general contact with unit normal n. */
static double planar_rate(const grn_sim *s, size_t c, const double n[2], const double *v)
{
    const size_t di = s->dof0[s->ci[c]], dj = s->dof0[s->cj[c]];
    return -(n[0] * (v[dj] - v[di]) + n[1] * (v[dj + 1] - v[di + 1]));
}

static void axial_scatter(grn_sim *s, size_t c, double F, double *a)
{
    const size_t *d = s->gdof + 4 * c;
    const double *w = s->gcoef + 4 * c;
    for (int m = 0; m < 4; m++)
        a[d[m]] -= F * w[m] * s->im[d[m]];
}

static void planar_scatter(grn_sim *s, size_t c, double F, const double n[2], double *a)
{
    const size_t di = s->dof0[s->ci[c]], dj = s->dof0[s->cj[c]];
    const double fx = F * n[0], fy = F * n[1];
    a[di] -= fx * s->im[di];
    a[di + 1] -= fy * s->im[di + 1];
    a[dj] += fx * s->im[dj];
    a[dj + 1] += fy * s->im[dj + 1];
}

/* Axial model: one block of general contacts, all of one law; the built-in
 * Hertz law inline (the few junction contacts of a Y do not pay a call). */
static void axial_block(grn_sim *s, const size_t *list, size_t nb, const grn_force_law *law,
                        const double *q, const double *v, double *a)
{
    if (law->type == grn_force_hertz) {
        const double k = law->params[0];
        for (size_t m = 0; m < nb; m++) {
            const double z = axial_overlap(s, list[m], q);
            if (z > s->z_open[list[m]])
                axial_scatter(s, list[m], k * z * sqrt(z), a);
        }
        return;
    }
    for (size_t k = 0; k < nb; k++)
        s->plan.zbuf[k] = open_below(axial_overlap(s, list[k], q), s->z_open[list[k]]);
    if (grn__law_dissipative(law)) {
        for (size_t k = 0; k < nb; k++)
            s->plan.rbuf[k] = axial_rate(s, list[k], v);
        law->type->eval_rate(law->params, nb, s->plan.zbuf, s->plan.rbuf, s->plan.fbuf, NULL, NULL, NULL);
    } else
        law->type->eval(law->params, nb, s->plan.zbuf, s->plan.fbuf, NULL, NULL);
    for (size_t k = 0; k < nb; k++)
        if (s->plan.fbuf[k] != 0.0)
            axial_scatter(s, list[k], s->plan.fbuf[k], a);
}

/*
 * Planar model: one block of general contacts, all of one law. A contact
 * touching at rest (z0 = 0) is open exactly when 2 s.du + du.du >= 0, the
 * numerator of its overlap: such contacts, most of a chain at any time, skip
 * the square root and carry no force (F(z <= 0) = 0 for every law). The
 * others get their overlap and unit normal, then one law call.
 */
static void planar_block(grn_sim *s, const size_t *list, size_t nb, const grn_force_law *law,
                         const double *q, const double *v, double *a)
{
    if (s->linear_contact[list[0]]) {
        /* a wall's contacts: the overlap is linear in the plane too */
        axial_block(s, list, nb, law, q, v, a);
        return;
    }
    size_t closed[GRN_BLOCK], m = 0;
    for (size_t k = 0; k < nb; k++) {
        const size_t c = list[k], di = s->dof0[s->ci[c]], dj = s->dof0[s->cj[c]];
        const double L = s->rest_len[c];
        const double sx = L * s->normal[2 * c], sy = L * s->normal[2 * c + 1];
        const double ux = q[dj] - q[di], uy = q[dj + 1] - q[di + 1];
        const double num = grn__stretch_numerator(sx, sy, ux, uy);
        if (s->z0[c] == 0.0 && num >= 0.0)
            continue;
        const double dx = sx + ux, dy = sy + uy, D = sqrt(dx * dx + dy * dy);
        s->plan.nbuf[2 * m] = dx / D;
        s->plan.nbuf[2 * m + 1] = dy / D;
        s->plan.zbuf[m] = open_below(s->z0[c] - num / (D + L), s->z_open[c]);
        closed[m++] = c;
    }
    if (m == 0)
        return;
    if (law->type == grn_force_hertz) {
        const double k = law->params[0];
        for (size_t c = 0; c < m; c++) {
            const double z = s->plan.zbuf[c];
            if (z > 0.0)
                planar_scatter(s, closed[c], k * z * sqrt(z), s->plan.nbuf + 2 * c, a);
        }
        return;
    }
    if (grn__law_dissipative(law)) {
        for (size_t k = 0; k < m; k++)
            s->plan.rbuf[k] = planar_rate(s, closed[k], s->plan.nbuf + 2 * k, v);
        law->type->eval_rate(law->params, m, s->plan.zbuf, s->plan.rbuf, s->plan.fbuf, NULL, NULL, NULL);
    } else
        law->type->eval(law->params, m, s->plan.zbuf, s->plan.fbuf, NULL, NULL);
    for (size_t k = 0; k < m; k++)
        planar_scatter(s, closed[k], s->plan.fbuf[k], s->plan.nbuf + 2 * k, a);
}

/* One block of general contacts list[0 .. nb-1], all of one law. */
static void general_block(grn_sim *s, const size_t *list, size_t nb, const double *q,
                          const double *v, double *a)
{
    const grn_force_law *law = &s->laws[s->claw[list[0]]];
    if (s->model == GRN_MODEL_PLANAR)
        planar_block(s, list, nb, law, q, v, a);
    else
        axial_block(s, list, nb, law, q, v, a);
}

/* The general contacts list[0 .. n-1] (sorted by law), in blocks of one law. */
static void general_forces(grn_sim *s, const size_t *list, size_t n, const double *q,
                           const double *v, double *a)
{
    size_t g = 0;
    while (g < n) {
        size_t law = s->claw[list[g]], nb = 1;
        while (nb < GRN_BLOCK && g + nb < n && s->claw[list[g + nb]] == law)
            nb++;
        general_block(s, list + g, nb, q, v, a);
        g += nb;
    }
}

static void clear_dofs(const size_t *dofs, size_t n, double *a)
{
    for (size_t k = 0; k < n; k++)
        a[dofs[k]] = 0.0;
}

/* The dofs outside runs and the general contacts of part k of the hubs:
 * all of them at once while every hub is awake (one part), otherwise those
 * of the k-th awake hub (sleep.c: a sleeping hub's contacts are open). */
static void hub_part(const grn_sim *s, int listed, size_t k, const size_t **dofs, size_t *n_dofs,
                     const size_t **general, size_t *n_general)
{
    if (s->sleep.n_hubs_asleep == 0) {
        *dofs = s->plan.zero_dofs, *n_dofs = s->plan.n_zero_dofs;
        *general = s->plan.general, *n_general = s->plan.n_general;
        return;
    }
    const grn__hub *hub = &s->sleep.hubs[listed ? s->sleep.awake_hubs[k] : k];
    *dofs = s->sleep.hub_dofs + hub->dof0, *n_dofs = hub->awake ? hub->n_dofs : 0;
    *general = s->sleep.hub_general + hub->gen0, *n_general = hub->awake ? hub->n_general : 0;
}

/* Fixed grains and walls do not accelerate (the kernel gave them the forces
 * on them times an inverse mass of 1, sim.c). */
static void kinematic_accel(grn_sim *s, double *a)
{
    for (size_t k = 0; k < s->n_kin_dofs; k++)
        a[s->kin_dofs[k]] = 0.0;
}

/* While grains sleep and the awake lists are up to date (sleep.c), only the
 * runs with an awake grain and the awake hubs are looked at. */
void grn__kernel_accel(grn_sim *s, const double *q, const double *v, double *a)
{
    s->plan.last_a = a;
    s->plan.evals++;
    s->ledger.n_rec = 0;
    const int listed = s->sleep.sleeping && !s->sleep.ranges_dirty;
    const int cached = !s->sleep.sleeping || !s->sleep.ranges_dirty;
    const size_t parts = s->sleep.n_hubs_asleep == 0 ? 1 : listed ? s->sleep.n_awake_hubs : s->sleep.n_hubs;
    const size_t n_runs = listed ? s->sleep.n_active_runs : s->plan.n_runs;
    const size_t *dofs, *general;
    size_t n_dofs, n_general;
    for (size_t k = 0; k < parts; k++) {
        hub_part(s, listed, k, &dofs, &n_dofs, &general, &n_general);
        clear_dofs(dofs, n_dofs, a);
    }
    for (size_t k = 0; k < n_runs; k++)
        run_forces(s, listed ? s->sleep.active_runs[k] : k, cached, q, v, a);
    for (size_t k = 0; k < parts; k++) {
        hub_part(s, listed, k, &dofs, &n_dofs, &general, &n_general);
        general_forces(s, general, n_general, q, v, a);
    }
    kinematic_accel(s, a);
}

/* ---- dissipated power ---------------------------------------------------- */

/* Contact c dissipates p at the end of a step of h: by the trapezoidal
 * rule its entry gains p h/2 now and p h'/2 after the next step of h'
 * (grn__kernel_power(), from the list of contacts that dissipate). Only
 * contacts with p != 0 are listed, so open contacts cost nothing. */
static GRN_ALWAYS_INLINE void account_contact(grn_sim *s, size_t c, double p, double h)
{
    if (p == 0.0)
        return;
    s->ledger.contact_dissipated[c] += 0.5 * p * h;
    s->ledger.hot_contacts[s->ledger.n_hot] = c;
    s->ledger.hot_power[s->ledger.n_hot++] = p;
}

/* The dissipated powers of law `law` over the overlaps s->plan.zbuf and rates
 * s->plan.rbuf of n contacts, contact k being c0 + k (list NULL) or list[k],
 * into their ledger entries (account_contact()); returns the sum. */
static double block_power(grn_sim *s, const grn_force_law *law, size_t n, size_t c0,
                          const size_t *list, double h)
{
    law->type->eval_rate(law->params, n, s->plan.zbuf, s->plan.rbuf, NULL, s->plan.pbuf, NULL, NULL);
    double sum = 0.0;
    for (size_t k = 0; k < n; k++) {
        account_contact(s, list ? list[k] : c0 + k, s->plan.pbuf[k], h);
        sum += s->plan.pbuf[k];
    }
    return sum;
}

/* run_power() for a damped Hertz law on a uniform axial run: the same
 * values as block_power() (the forces of damped_hertz_force()), a group of
 * open contacts costing its test alone. */
static GRN_ALWAYS_INLINE double damped_power_pass(int tsuji, grn_sim *s, const grn__run *r,
                                                  double k, double c, size_t lo, size_t hi,
                                                  const double *restrict q,
                                                  const double *restrict v, double h)
{
    const double *restrict qr = q + r->d0, *restrict vr = v + r->d0;
    const double z0 = r->z0, zf = r->z_open;
    double sum = 0.0;
    size_t m = lo;
    for (;; m += HERTZ_GROUP) {
        const int full = m + HERTZ_GROUP <= hi;
        const size_t end = full ? m + HERTZ_GROUP : hi;
        if (full) { /* a fixed count: the test vectorises */
            int any = 0;
            for (size_t j = 0; j < HERTZ_GROUP; j++)
                any |= z0 + qr[m + j] - qr[m + j + 1] > zf;
            if (!any)
                continue;
        }
        for (size_t j = m; j < end; j++) {
            const double z = open_below(z0 + qr[j] - qr[j + 1], zf);
            if (z == 0.0)
                continue;
            const double zdot = vr[j] - vr[j + 1];
            double fe;
            const double f = damped_hertz_force(tsuji, k, c, z, zdot, &fe);
            const double p = (f - fe) * zdot;
            account_contact(s, r->c0 + j, p, h);
            sum += p;
        }
        if (!full)
            break;
    }
    return sum;
}

/* Dissipated power of contacts lo .. hi-1 of run r (its law dissipative). */
static double run_power(grn_sim *s, const grn__run *r, size_t lo, size_t hi, const double *q,
                        const double *v, double h)
{
    const grn_force_law *law = &s->laws[r->law];
    if (damped_hertz(law) && r->uniform && r->stride == 1) {
        double k, c;
        damped_hertz_constants(law, &k, &c);
        return law->type == grn_force_tsuji ? damped_power_pass(1, s, r, k, c, lo, hi, q, v, h)
                                            : damped_power_pass(0, s, r, k, c, lo, hi, q, v, h);
    }
    double sum = 0.0;
    for (size_t b = lo; b < hi; b += GRN_BLOCK) {
        size_t nb = min_size(GRN_BLOCK, hi - b);
        if (r->stride == 2) {
            planar_block_state(s, r, b, nb, q, v);
        } else {
            run_block_overlaps(s, r, b, nb, q, s->plan.zbuf);
            run_block_rates(r, b, nb, v, s->plan.rbuf);
        }
        sum += block_power(s, law, nb, r->c0 + b, NULL, h);
    }
    return sum;
}

/* Dissipated power of general contacts list[0 .. nb-1], all of law `law`. */
static double general_power(grn_sim *s, const size_t *list, size_t nb, const grn_force_law *law,
                            const double *q, const double *v, double h)
{
    for (size_t k = 0; k < nb; k++) {
        const size_t c = list[k];
        if (s->model == GRN_MODEL_PLANAR && !s->linear_contact[c]) {
            double n[2];
            s->plan.zbuf[k] = open_below(planar_overlap(s, c, q, n), s->z_open[c]);
            s->plan.rbuf[k] = planar_rate(s, c, n, v);
        } else {
            s->plan.zbuf[k] = open_below(axial_overlap(s, c, q), s->z_open[c]);
            s->plan.rbuf[k] = axial_rate(s, c, v);
        }
    }
    return block_power(s, law, nb, 0, list, h);
}

/* Dissipated power of the general contacts list[0 .. n-1] (sorted by law). */
static double general_list_power(grn_sim *s, const size_t *list, size_t n, const double *q,
                                 const double *v, double h)
{
    double sum = 0.0;
    size_t g = 0;
    while (g < n) {
        size_t law = s->claw[list[g]], nb = 1;
        while (nb < GRN_BLOCK && g + nb < n && s->claw[list[g + nb]] == law)
            nb++;
        if (grn__law_dissipative(&s->laws[law]))
            sum += general_power(s, list + g, nb, &s->laws[law], q, v, h);
        g += nb;
    }
    return sum;
}

double grn__kernel_power_recorded(grn_sim *s, double h)
{
    for (size_t k = 0; k < s->ledger.n_hot; k++)
        s->ledger.contact_dissipated[s->ledger.hot_contacts[k]] += 0.5 * s->ledger.hot_power[k] * h;
    double sum = 0.0;
    for (size_t k = 0; k < s->ledger.n_rec; k++) {
        const size_t c = s->ledger.rec_contacts[k];
        const double p_end = s->ledger.rec_power[k];
        s->ledger.contact_dissipated[c] += 0.5 * p_end * h;
        s->ledger.hot_contacts[k] = c;
        s->ledger.hot_power[k] = p_end;
        sum += p_end;
    }
    s->ledger.n_hot = s->ledger.n_rec;
    return sum;
}

/* The awake contacts only, as grn__kernel_accel() looks at them: a contact
 * to a sleeping grain is open and dissipates nothing (it was open, P_c = 0,
 * when its grain fell asleep). First the contacts that dissipated at the
 * last look get the second half of their trapezoid, then the list is made
 * anew. */
double grn__kernel_power(grn_sim *s, const double *q, const double *v, double h)
{
    for (size_t k = 0; k < s->ledger.n_hot; k++)
        s->ledger.contact_dissipated[s->ledger.hot_contacts[k]] += 0.5 * s->ledger.hot_power[k] * h;
    s->ledger.n_hot = 0;
    const int listed = s->sleep.sleeping && !s->sleep.ranges_dirty;
    const int cached = !s->sleep.sleeping || !s->sleep.ranges_dirty;
    const size_t parts = s->sleep.n_hubs_asleep == 0 ? 1 : listed ? s->sleep.n_awake_hubs : s->sleep.n_hubs;
    const size_t n_runs = listed ? s->sleep.n_active_runs : s->plan.n_runs;
    double sum = 0.0;
    for (size_t k = 0; k < n_runs; k++) {
        const size_t run = listed ? s->sleep.active_runs[k] : k;
        grn__run *r = &s->plan.runs[run];
        if (!grn__law_dissipative(&s->laws[r->law]))
            continue;
        size_t own[2 * GRN_RUN_INTERVALS];
        const size_t *iv = cached ? s->sleep.run_iv + 2 * GRN_RUN_INTERVALS * run : own;
        const size_t n = cached ? s->sleep.run_n_iv[run] : grn__run_intervals(r, own);
        for (size_t m = 0; m < n; m++)
            sum += run_power(s, r, iv[2 * m], iv[2 * m + 1], q, v, h);
    }
    for (size_t k = 0; k < parts; k++) {
        const size_t *dofs, *general;
        size_t n_dofs, n_general;
        hub_part(s, listed, k, &dofs, &n_dofs, &general, &n_general);
        sum += general_list_power(s, general, n_general, q, v, h);
    }
    return sum;
}

void grn__kernel_overlaps(const grn_sim *s, size_t c0, size_t n, double *z)
{
    double normal[2];
    for (size_t k = 0; k < n; k++)
        z[k] = s->model == GRN_MODEL_PLANAR && !s->linear_contact[c0 + k]
                   ? planar_overlap(s, c0 + k, s->q, normal)
                   : axial_overlap(s, c0 + k, s->q);
}

double grn__kernel_contact_force(const grn_sim *s, size_t c, const double *q, const double *v,
                                 double n[2])
{
    double z, zdot;
    if (s->model == GRN_MODEL_PLANAR && !s->linear_contact[c]) {
        z = planar_overlap(s, c, q, n);
        zdot = planar_rate(s, c, n, v);
    } else {
        n[0] = s->normal[2 * c];
        n[1] = s->normal[2 * c + 1];
        z = axial_overlap(s, c, q);
        zdot = axial_rate(s, c, v);
    }
    z = open_below(z, s->z_open[c]);
    const grn_force_law *law = &s->laws[s->claw[c]];
    double F = 0.0;
    if (grn__law_dissipative(law))
        law->type->eval_rate(law->params, 1, &z, &zdot, &F, NULL, NULL, NULL);
    else
        law->type->eval(law->params, 1, &z, &F, NULL, NULL);
    return F;
}

void grn__kernel_force_on(const grn_sim *s, size_t c, size_t g, double F[2])
{
    double n[2];
    const double f = grn__kernel_contact_force(s, c, s->q, s->v, n);
    const double sign = s->cj[c] == g ? 1.0 : -1.0; /* pushes j along n, i against it */
    F[0] += sign * f * n[0];
    F[1] += sign * f * n[1];
}
