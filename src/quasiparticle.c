/*
 * Quasi-particle theory of the Y junction (paper Eqs. 2-5; derivation in
 * docs/theory.md). Pure functions: validate, compute, write the output last.
 */
#include <float.h>
#include <math.h>

#include "granular/quasiparticle.h"
#include "internal.h"

/* pi and pi/2 as the nearest doubles (M_PI is not part of C11). */
static const double grn_qp_pi = 3.14159265358979323846;
static const double grn_qp_half_pi = 1.57079632679489661923;

int grn_quasiparticle_deg_to_rad(double degrees, double *radians)
{
    if (!radians || !isfinite(degrees))
        return GRN_EINVAL;
    *radians = degrees * (grn_qp_pi / 180.0);
    return GRN_OK;
}

/* beta+ and beta- = 1/beta+ must both be normal doubles. */
static int mass_factor_representable(double beta)
{
    return beta >= DBL_MIN && beta <= 1.0 / DBL_MIN;
}

int grn_quasiparticle_mass_factor(double alpha_rad, unsigned n_branches,
                                  double mass_ratio, double *beta_plus)
{
    if (!beta_plus || !isfinite(alpha_rad) || !isfinite(mass_ratio))
        return GRN_EINVAL;
    if (alpha_rad < 0.0 || alpha_rad >= grn_qp_half_pi || n_branches == 0 ||
        mass_ratio <= 0.0)
        return GRN_EDOMAIN;
    /* Eqs. 2-4 with n branch quasi-particles of mass mu m: M = n mu m cos^2. */
    const double c = cos(alpha_rad);
    const double beta = (double)n_branches * mass_ratio * c * c;
    if (!mass_factor_representable(beta))
        return GRN_EDOMAIN;
    *beta_plus = beta;
    return GRN_OK;
}

/* Common check of a mass factor argument. */
static int check_beta(double beta, const double *out)
{
    if (!out || !isfinite(beta))
        return GRN_EINVAL;
    return beta > 0.0 ? GRN_OK : GRN_EDOMAIN;
}

/* 1-D elastic collision, m1 on m2 at rest: T = 4 m1 m2 / (m1 + m2)^2. */
static double collision_transfer(double beta)
{
    /* T(beta) = T(1/beta): the form with b <= 1 cannot overflow (for beta
     * near DBL_MAX, (1 + beta)^2 would) */
    const double b = beta > 1.0 ? 1.0 / beta : beta, s = 1.0 + b;
    return 4.0 * b / (s * s);
}

/* Reflected share of the same collision: ((m1 - m2) / (m1 + m2))^2. */
static double collision_reflection(double beta)
{
    const double q = (1.0 - beta) / (1.0 + beta);
    return q * q;
}

/* Eq. 5: a heavy quasi-particle (beta >= 1) is assumed to pass everything. */
static double gamma_t_of(double beta)
{
    return beta >= 1.0 ? 1.0 : collision_transfer(beta);
}

static double gamma_r_of(double beta)
{
    return beta >= 1.0 ? 0.0 : collision_reflection(beta);
}

int grn_quasiparticle_collision_transfer(double beta, double *fraction)
{
    const int status = check_beta(beta, fraction);
    if (status != GRN_OK)
        return status;
    *fraction = collision_transfer(beta);
    return GRN_OK;
}

int grn_quasiparticle_gamma_t(double beta, double *gamma_t)
{
    const int status = check_beta(beta, gamma_t);
    if (status != GRN_OK)
        return status;
    *gamma_t = gamma_t_of(beta);
    return GRN_OK;
}

int grn_quasiparticle_gamma_r(double beta, double *gamma_r)
{
    const int status = check_beta(beta, gamma_r);
    if (status != GRN_OK)
        return status;
    *gamma_r = gamma_r_of(beta);
    return GRN_OK;
}

/* Fill every field from beta+ (already checked to be representable). */
static void fill_result(double beta_plus, grn_quasiparticle_result *r)
{
    r->beta_plus = beta_plus;
    r->beta_minus = 1.0 / beta_plus;
    r->gamma_t_plus = gamma_t_of(r->beta_plus);
    r->gamma_t_minus = gamma_t_of(r->beta_minus);
    r->gamma_r_plus = gamma_r_of(r->beta_plus);
    r->gamma_r_minus = gamma_r_of(r->beta_minus);
    r->ratio = r->gamma_t_minus / r->gamma_t_plus;
    r->eta = (r->gamma_t_minus - r->gamma_t_plus) /
             (r->gamma_t_minus + r->gamma_t_plus);
}

int grn_quasiparticle_evaluate(double alpha_rad,
                               const grn_quasiparticle_params *params,
                               grn_quasiparticle_result *out)
{
    static const grn_quasiparticle_params paper = GRN_QUASIPARTICLE_PARAMS_INIT;
    if (!out)
        return GRN_EINVAL;
    if (params && params->struct_size != sizeof(grn_quasiparticle_params))
        return GRN_EVERSION;
    const grn_quasiparticle_params *p = params ? params : &paper;
    double beta_plus;
    const int status =
        grn_quasiparticle_mass_factor(alpha_rad, p->n_branches, p->mass_ratio, &beta_plus);
    if (status != GRN_OK)
        return status;
    grn_quasiparticle_result r;
    fill_result(beta_plus, &r);
    *out = r;
    return GRN_OK;
}

/* ---- stars and asymmetric Ys (docs/theory.md, "Stars and asymmetric Ys") ---- */

#define QP_CHAINS (GRN_QUASIPARTICLE_MAX_BRANCHES + 1)

/* A star read and checked: outward unit axes and masses of its chains. */
typedef struct qp_star {
    unsigned n; /* chains, 1 + branches */
    double e[QP_CHAINS][2];
    double m[QP_CHAINS];
} qp_star;

static int read_star(const grn_quasiparticle_star *s, qp_star *q)
{
    if (s->struct_size != sizeof(grn_quasiparticle_star))
        return GRN_EVERSION;
    if (s->n_branches < 1 || s->n_branches > GRN_QUASIPARTICLE_MAX_BRANCHES)
        return GRN_EINVAL;
    q->n = s->n_branches + 1;
    double largest = 0.0;
    for (unsigned c = 0; c < q->n; c++) {
        if (!isfinite(s->mass[c]))
            return GRN_EINVAL;
        if (!(s->mass[c] > 0.0))
            return GRN_EDOMAIN;
        largest = fmax(largest, s->mass[c]);
    }
    /* only mass ratios enter: scale to at most 1, so that no sum overflows */
    for (unsigned c = 0; c < q->n; c++)
        q->m[c] = s->mass[c] / largest;
    /* the MC runs into the junction along +x: its outward axis is -x */
    q->e[0][0] = -1.0;
    q->e[0][1] = 0.0;
    for (unsigned k = 1; k < q->n; k++) {
        const double a = s->angle_deg[k - 1];
        if (!isfinite(a))
            return GRN_EINVAL;
        if (!(a > -180.0 && a < 180.0))
            return GRN_EDOMAIN;
        const double r = a * (grn_qp_pi / 180.0);
        q->e[k][0] = cos(r);
        q->e[k][1] = sin(r);
    }
    return GRN_OK;
}

/* u = M^+ e_s for the body M = sum_{k in members} m_k e_k e_k^T; 0 when
 * e_s is not in M's range (the body cannot take momentum along e_s). */
static int body_response(const qp_star *q, unsigned members, const double es[2], double u[2])
{
    double a = 0.0, b = 0.0, c = 0.0; /* M = [[a, b], [b, c]] */
    for (unsigned k = 0; k < q->n; k++)
        if (members & (1u << k)) {
            a += q->m[k] * q->e[k][0] * q->e[k][0];
            b += q->m[k] * q->e[k][0] * q->e[k][1];
            c += q->m[k] * q->e[k][1] * q->e[k][1];
        }
    const double tr = a + c, det = a * c - b * b;
    if (!(tr > 0.0))
        return 0;
    if (det > 1e-12 * tr * tr) {
        u[0] = (c * es[0] - b * es[1]) / det;
        u[1] = (a * es[1] - b * es[0]) / det;
        return 1;
    }
    /* rank one (all members on one line n): M = tr n n^T, M^+ = n n^T / tr */
    const double n0 = a >= c ? a : b, n1 = a >= c ? b : c, len = hypot(n0, n1);
    const double nx = n0 / len, ny = n1 / len;
    if (fabs(es[0] * ny - es[1] * nx) > 1e-9)
        return 0;
    const double along = (es[0] * nx + es[1] * ny) / tr;
    u[0] = along * nx;
    u[1] = along * ny;
    return 1;
}

/* The body's response to an impulse along e_s, with every chain whose
 * impulse m_k e_k.U (U = -J u, J > 0) would pull dropped; a[k] = e_k . u. */
static int settle_body(const qp_star *q, unsigned *members, const double es[2], double a[QP_CHAINS])
{
    for (;;) {
        double u[2];
        if (*members == 0 || !body_response(q, *members, es, u))
            return GRN_EDOMAIN;
        double scale = 0.0, worst = 0.0;
        unsigned drop = QP_CHAINS;
        for (unsigned k = 0; k < q->n; k++) {
            a[k] = (*members & (1u << k)) ? q->e[k][0] * u[0] + q->e[k][1] * u[1] : 0.0;
            scale = fmax(scale, fabs(a[k]));
        }
        for (unsigned k = 0; k < q->n; k++)
            if (a[k] > 1e-12 * scale && a[k] > worst) {
                worst = a[k];
                drop = k;
            }
        if (drop == QP_CHAINS)
            return GRN_OK;
        *members &= ~(1u << drop);
    }
}

/* sum_k m_k a_k^2 = e_s^T M^+ e_s = 1 / M_s */
static double inverse_effective_mass(const qp_star *q, unsigned members, const double a[QP_CHAINS])
{
    double s = 0.0;
    for (unsigned k = 0; k < q->n; k++)
        if (members & (1u << k))
            s += q->m[k] * a[k] * a[k];
    return s;
}

/* One chain s struck, the body at rest: a 1-D collision of m_s with M_s. */
static void single_incident(const qp_star *q, unsigned s, unsigned members,
                            const double a[QP_CHAINS], grn_quasiparticle_partition *r)
{
    const double Ms = 1.0 / inverse_effective_mass(q, members, a);
    const double beta = q->m[s] / Ms;
    const double passed = gamma_t_of(beta);
    for (unsigned k = 0; k < q->n; k++)
        r->gamma[k] = (members & (1u << k)) ? passed * q->m[k] * a[k] * a[k] * Ms : 0.0;
    r->gamma[s] = gamma_r_of(beta);
    r->beta = beta;
    r->participating = 1.0;
}

/* Every branch struck (outward velocity -1 each), the MC (s = 0) at rest.
 * The branches' velocities w split into w_par = p M_s a (p = <w, a>, in
 * the mass-weighted product) and a part the MC cannot take; w_par collides
 * with the MC as one particle of mass M_s. */
static void all_branches_incident(const qp_star *q, unsigned members, const double a[QP_CHAINS],
                                  grn_quasiparticle_partition *r)
{
    double e_in = 0.0, p = 0.0;
    for (unsigned k = 1; k < q->n; k++) {
        e_in += 0.5 * q->m[k];
        if (members & (1u << k))
            p -= q->m[k] * a[k];
    }
    const double Ms = 1.0 / inverse_effective_mass(q, members, a);
    const double beta = Ms / q->m[0], e_par = 0.5 * Ms * p * p;
    /* velocity factor of the colliding part after the collision: gone
     * (heavy, repeated collisions) or bounced back (light) */
    const double kept = beta >= 1.0 ? 0.0 : (beta - 1.0) / (beta + 1.0);
    r->gamma[0] = gamma_t_of(beta) * e_par / e_in;
    for (unsigned k = 1; k < q->n; k++) {
        const double w = (members & (1u << k)) ? -1.0 - (1.0 - kept) * p * Ms * a[k] : -1.0;
        r->gamma[k] = 0.5 * q->m[k] * w * w / e_in;
    }
    r->beta = beta;
    r->participating = e_par / e_in;
}

int grn_quasiparticle_star_partition(const grn_quasiparticle_star *star,
                                     grn_quasiparticle_launch launch, unsigned branch,
                                     grn_quasiparticle_partition *out)
{
    if (!star || !out)
        return GRN_EINVAL;
    if (out->struct_size != sizeof(grn_quasiparticle_partition))
        return GRN_EVERSION;
    qp_star q;
    int rc = read_star(star, &q);
    if (rc != GRN_OK)
        return rc;
    if (launch != GRN_QUASIPARTICLE_PLUS && launch != GRN_QUASIPARTICLE_MINUS &&
        launch != GRN_QUASIPARTICLE_BRANCH)
        return GRN_EINVAL;
    if (launch == GRN_QUASIPARTICLE_BRANCH && (branch < 1 || branch > star->n_branches))
        return GRN_EINVAL;
    /* the single chain s and the body: every other chain */
    const unsigned s = launch == GRN_QUASIPARTICLE_BRANCH ? branch : 0u;
    const unsigned all = (1u << q.n) - 1u;
    unsigned members = all & ~(1u << s);
    double a[QP_CHAINS];
    rc = settle_body(&q, &members, q.e[s], a);
    if (rc != GRN_OK)
        return rc;
    grn_quasiparticle_partition r = GRN_QUASIPARTICLE_PARTITION_INIT;
    r.n_chains = q.n;
    if (launch == GRN_QUASIPARTICLE_PLUS)
        all_branches_incident(&q, members, a, &r);
    else
        single_incident(&q, s, members, a, &r);
    for (unsigned k = 0; k < q.n; k++) {
        const int incident = launch == GRN_QUASIPARTICLE_PLUS ? k != 0 : k == s;
        if (incident)
            r.gamma_r += r.gamma[k];
        else
            r.gamma_t += r.gamma[k];
    }
    r.inactive = all & ~members & ~(1u << s);
    *out = r;
    return GRN_OK;
}
