/* The formulas a Y measurement rests on (fuzz_theory.h). */
#include "fuzz_theory.h"

#include "fuzz_check.h"

#include <granular/granular.h>

#include <float.h>
#include <math.h>
#include <string.h>

static const double HALF_PI = 1.5707963267948966;

static void check_mass_factor(double alpha, unsigned n_branches, double mass_ratio)
{
    double beta = FUZZ_UNSET;
    int rc = grn_quasiparticle_mass_factor(alpha, n_branches, mass_ratio, &beta);
    FUZZ_EXPECT("grn_quasiparticle_mass_factor", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK) {
        if (beta != FUZZ_UNSET)
            fuzz_fail("grn_quasiparticle_mass_factor wrote its output on failure");
        return;
    }
    if (!(beta >= DBL_MIN && beta <= 1.0 / DBL_MIN))
        fuzz_fail("grn_quasiparticle_mass_factor = %g, outside [DBL_MIN, 1/DBL_MIN]", beta);
    if (!(alpha >= 0 && alpha < HALF_PI) || n_branches == 0 || !(mass_ratio > 0))
        fuzz_fail("grn_quasiparticle_mass_factor accepted alpha %g, n %u, mu %g", alpha,
                  n_branches, mass_ratio);
}

static void check_collision_transfer(double beta)
{
    double t = FUZZ_UNSET, t_inverse = FUZZ_UNSET;
    int rc = grn_quasiparticle_collision_transfer(beta, &t);
    FUZZ_EXPECT("grn_quasiparticle_collision_transfer", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != GRN_OK)
        return;
    if (!(t > 0 && t <= 1))
        fuzz_fail("grn_quasiparticle_collision_transfer(%.17g) = %.17g, not in (0, 1]", beta, t);
    if (grn_quasiparticle_collision_transfer(1.0 / beta, &t_inverse) == GRN_OK &&
        isfinite(1.0 / beta) && fabs(t_inverse - t) > 1e-12 * t)
        fuzz_fail("T(beta) = %.17g but T(1/beta) = %.17g (beta %.17g)", t, t_inverse, beta);
}

static void check_gammas(double beta)
{
    double gamma_t = FUZZ_UNSET, gamma_r = FUZZ_UNSET;
    int rc_t = grn_quasiparticle_gamma_t(beta, &gamma_t);
    int rc_r = grn_quasiparticle_gamma_r(beta, &gamma_r);
    FUZZ_EXPECT("grn_quasiparticle_gamma_t", rc_t, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc_t != rc_r)
        fuzz_fail("gamma_t and gamma_r of %.17g give different statuses", beta);
    if (rc_t != GRN_OK)
        return;
    if (!(gamma_t > 0 && gamma_t <= 1))
        fuzz_fail("gamma_t(%.17g) = %.17g, not in (0, 1]", beta, gamma_t);
    /* 1 is documented, by rounding, for beta below about 1e-16 */
    if (!(gamma_r >= 0 && (gamma_r < 1 || beta < 1e-15)))
        fuzz_fail("gamma_r(%.17g) = %.17g, not in [0, 1)", beta, gamma_r);
    if (fabs(gamma_t + gamma_r - 1.0) > 1e-12)
        fuzz_fail("gamma_t + gamma_r = %.17g (beta %.17g)", gamma_t + gamma_r, beta);
}

static void check_theory_result(const grn_quasiparticle_result *res, double alpha)
{
    const double fields[] = {res->beta_plus,     res->beta_minus,    res->gamma_t_plus,
                             res->gamma_t_minus, res->gamma_r_plus,  res->gamma_r_minus,
                             res->ratio,         res->eta};
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++)
        if (!isfinite(fields[k]))
            fuzz_fail("grn_quasiparticle_evaluate(%.17g): field %zu is %g", alpha, k, fields[k]);
    /* the ends of these ranges are reached by rounding when one transmission is tiny */
    if (!(res->eta >= -1 && res->eta <= 1))
        fuzz_fail("grn_quasiparticle_evaluate(%.17g): eta = %.17g", alpha, res->eta);
    if (!(res->gamma_r_plus >= 0 && res->gamma_r_plus <= 1) ||
        !(res->gamma_r_minus >= 0 && res->gamma_r_minus <= 1))
        fuzz_fail("grn_quasiparticle_evaluate(%.17g): gamma_r %.17g, %.17g", alpha,
                  res->gamma_r_plus, res->gamma_r_minus);
}

static void check_evaluate(fuzz_input *in, double alpha, unsigned n_branches, double mass_ratio)
{
    grn_quasiparticle_params params = GRN_QUASIPARTICLE_PARAMS_INIT;
    params.n_branches = n_branches;
    params.mass_ratio = mass_ratio;
    if (fuzz_byte(in) == 3)
        params.struct_size = 4;
    grn_quasiparticle_result res, untouched;
    memset(&res, 0x5a, sizeof res);
    memcpy(&untouched, &res, sizeof untouched);
    const grn_quasiparticle_params *params_arg = (fuzz_byte(in) & 1) ? &params : NULL;
    int rc = grn_quasiparticle_evaluate(alpha, params_arg, &res);
    FUZZ_EXPECT("grn_quasiparticle_evaluate", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN,
                GRN_EVERSION);
    if (rc != GRN_OK && !fuzz_same_bytes(&res, &untouched, sizeof res))
        fuzz_fail("grn_quasiparticle_evaluate wrote *out on failure");
    if (rc == GRN_OK)
        check_theory_result(&res, alpha);
}


/* A fuzzed star: angles in and beyond (-180, 180), masses near 1 or anything. */
static void fuzz_star(fuzz_input *in, grn_quasiparticle_star *s)
{
    grn_quasiparticle_star d = GRN_QUASIPARTICLE_STAR_INIT;
    *s = d;
    s->n_branches = fuzz_byte(in) % (GRN_QUASIPARTICLE_MAX_BRANCHES + 2);
    for (unsigned k = 0; k < GRN_QUASIPARTICLE_MAX_BRANCHES; k++)
        s->angle_deg[k] = (fuzz_byte(in) & 3) ? -179.0 + 358.0 * fuzz_byte(in) / 255.0
                                              : fuzz_double(in, 90.0);
    for (unsigned c = 0; c <= GRN_QUASIPARTICLE_MAX_BRANCHES; c++)
        s->mass[c] = (fuzz_byte(in) & 3) ? fuzz_near(in, 1.0) : fuzz_double(in, 1.0);
    if (fuzz_byte(in) == 7)
        s->struct_size = 8;
}

/* Star partitions: documented statuses, nothing written on failure, shares
 * in [0, 1] summing to 1, and the mirror image (angles negated) the same. */
static void check_star_partition(fuzz_input *in)
{
    grn_quasiparticle_star s;
    fuzz_star(in, &s);
    const grn_quasiparticle_launch launch = (grn_quasiparticle_launch)(fuzz_byte(in) % 4);
    const unsigned branch = fuzz_byte(in) % (GRN_QUASIPARTICLE_MAX_BRANCHES + 2);
    grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT, untouched;
    memcpy(&untouched, &p, sizeof p);
    int rc = grn_quasiparticle_star_partition(&s, launch, branch, &p);
    FUZZ_EXPECT("grn_quasiparticle_star_partition", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN,
                GRN_EVERSION);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(&p, &untouched, sizeof p))
            fuzz_fail("grn_quasiparticle_star_partition wrote *out on failure");
        return;
    }
    double sum = 0.0;
    for (unsigned c = 0; c < p.n_chains; c++) {
        if (!(p.gamma[c] >= 0.0 && p.gamma[c] <= 1.0 + 1e-9))
            fuzz_fail("star partition: gamma[%u] = %.17g", c, p.gamma[c]);
        sum += p.gamma[c];
    }
    /* every share is formed from the same computed a_k, M_s and p, for which the
     * energy identity holds exactly: the sum is 1 to the rounding of O(1) terms */
    if (!(fabs(sum - 1.0) <= 1e-12) || !(fabs(p.gamma_t + p.gamma_r - 1.0) <= 1e-12))
        fuzz_fail("star partition: shares sum to %.17g, gamma_t + gamma_r = %.17g", sum,
                  p.gamma_t + p.gamma_r);
    if (!(p.beta > 0.0) || !(p.participating > 0.0 && p.participating <= 1.0 + 1e-9))
        fuzz_fail("star partition: beta %.17g, participating %.17g", p.beta, p.participating);
    grn_quasiparticle_star m = s;
    for (unsigned k = 0; k < s.n_branches; k++)
        m.angle_deg[k] = -s.angle_deg[k];
    grn_quasiparticle_partition q = GRN_QUASIPARTICLE_PARTITION_INIT;
    if (grn_quasiparticle_star_partition(&m, launch, branch, &q) != GRN_OK)
        fuzz_fail("star partition: the mirror image was refused");
    for (unsigned c = 0; c < p.n_chains; c++)
        if (!(q.gamma[c] == p.gamma[c]))
            fuzz_fail("star partition: mirror image gamma[%u] %.17g, not %.17g", c, q.gamma[c],
                      p.gamma[c]);
}

void fuzz_quasiparticle(fuzz_input *in)
{
    double alpha = (fuzz_byte(in) & 1) ? fuzz_double(in, 0.8) : fuzz_near(in, 0.8);
    double radians = FUZZ_UNSET;
    int rc = grn_quasiparticle_deg_to_rad(fuzz_double(in, 45.0), &radians);
    FUZZ_EXPECT("grn_quasiparticle_deg_to_rad", rc, GRN_OK, GRN_EINVAL);
    if (rc == GRN_OK && !isfinite(radians))
        fuzz_fail("grn_quasiparticle_deg_to_rad = GRN_OK with %g", radians);
    unsigned n_branches = fuzz_byte(in) % 5;
    double mass_ratio = (fuzz_byte(in) & 1) ? fuzz_double(in, 1.0) : fuzz_near(in, 1.0);
    check_mass_factor(alpha, n_branches, mass_ratio);
    double beta = (fuzz_byte(in) & 1) ? fuzz_double(in, 1.0) : fuzz_near(in, 1.0);
    check_collision_transfer(beta);
    check_gammas(beta);
    check_evaluate(in, alpha, n_branches, mass_ratio);
    check_star_partition(in);
}

static void check_model(const grn_stepsize_model *m)
{
    if (!(m->c > 0 && m->p > 0 && m->dt_tau_min > 0 && m->dt_tau_max >= m->dt_tau_min &&
          m->error_min > 0 && m->dt_tau_stable > 0 && isfinite(m->c) && isfinite(m->error_min)))
        fuzz_fail("step-size model: c %g, p %g, dt/tau in [%g, %g], stable %g, error_min %g",
                  m->c, m->p, m->dt_tau_min, m->dt_tau_max, m->dt_tau_stable, m->error_min);
}

static void check_model_get(fuzz_input *in, const grn_integrator_type *type,
                            grn_stepsize_measure measure)
{
    grn_stepsize_model model = GRN_STEPSIZE_MODEL_INIT;
    if (fuzz_byte(in) == 1)
        model.struct_size = 3;
    grn_stepsize_model untouched;
    memcpy(&untouched, &model, sizeof untouched);
    int rc = grn_stepsize_model_get(type, measure, &model);
    FUZZ_EXPECT("grn_stepsize_model_get", rc, GRN_OK, GRN_EINVAL, GRN_EUNSUPPORTED,
                GRN_EVERSION);
    if (rc != GRN_OK && !fuzz_same_bytes(&model, &untouched, sizeof model))
        fuzz_fail("grn_stepsize_model_get wrote *model on failure");
    if (rc == GRN_OK)
        check_model(&model);
}

/* The advised step stays within the model's range and meets the target by the model. */
static void check_advice(const grn_integrator_type *type, grn_stepsize_measure measure,
                         double tau, double target, double dt)
{
    if (!(isfinite(dt) && dt > 0))
        fuzz_fail("grn_stepsize_advise = GRN_OK with dt %g", dt);
    grn_stepsize_model model = GRN_STEPSIZE_MODEL_INIT;
    if (grn_stepsize_model_get(type, measure, &model) != GRN_OK || !(tau > 1e-290))
        return; /* dt / tau loses its digits for subnormal tau */
    double x = dt / tau;
    if (x > fmin(model.dt_tau_max, model.dt_tau_stable) * (1 + 1e-12))
        fuzz_fail("grn_stepsize_advise(%s, measure %d, tau %.17g, target %.17g): dt/tau %.17g "
                  "beyond dt_tau_max %.17g or dt_tau_stable %.17g",
                  type ? type->name : "default", (int)measure, tau, target, x, model.dt_tau_max,
                  model.dt_tau_stable);
    double error = model.c * pow(x, model.p);
    if (error > target * (1 + 1e-9))
        fuzz_fail("grn_stepsize_advise: the advised step's model error %g > target %g", error,
                  target);
}

static void check_advise(fuzz_input *in, const grn_integrator_type *type,
                         grn_stepsize_measure measure)
{
    double tau = (fuzz_byte(in) & 1) ? fuzz_double(in, 1e-6) : fuzz_near(in, 1e-6);
    double target = (fuzz_byte(in) & 1) ? fuzz_double(in, 1e-3) : fuzz_near(in, 1e-3);
    double dt = FUZZ_UNSET;
    int rc = grn_stepsize_advise(type, measure, tau, target, &dt);
    FUZZ_EXPECT("grn_stepsize_advise", rc, GRN_OK, GRN_EINVAL, GRN_EUNSUPPORTED, GRN_EDOMAIN);
    if (rc == GRN_OK)
        check_advice(type, measure, tau, target, dt);
    else if (dt != FUZZ_UNSET)
        fuzz_fail("grn_stepsize_advise wrote *dt on failure");
}

static void check_stable_limit(const grn_integrator_type *type)
{
    double x = FUZZ_UNSET;
    int rc = grn_stepsize_stable_limit(type, &x);
    FUZZ_EXPECT("grn_stepsize_stable_limit", rc, GRN_OK, GRN_EINVAL, GRN_EUNSUPPORTED);
    if (rc == GRN_OK && !(isfinite(x) && x > 0))
        fuzz_fail("grn_stepsize_stable_limit = GRN_OK with %g", x);
}

static void fuzz_tau_law(fuzz_input *in, grn_force_law *law)
{
    uint8_t kind = fuzz_byte(in) % 4;
    memset(law, 0, sizeof *law);
    double k = fuzz_near(in, GRN_PAPER_HERTZ_K);
    if (kind == 0) {
        grn_force_law_hertz(k, law);
    } else if (kind == 1) {
        grn_force_law_power(k, fuzz_near(in, 2.0), law);
    } else if (kind == 2) {
        grn_force_law_linear(k, law);
    } else {
        law->type = grn_force_power; /* unchecked exponent */
        law->params[0] = k;
        law->params[1] = fuzz_double(in, 2.0);
    }
}

static void check_tau(fuzz_input *in)
{
    grn_force_law law;
    fuzz_tau_law(in, &law);
    double mass = (fuzz_byte(in) & 1) ? fuzz_double(in, 1e-3) : fuzz_near(in, 1e-3);
    double vimp = (fuzz_byte(in) & 1) ? fuzz_double(in, 1.0) : fuzz_near(in, 1.0);
    double tau = FUZZ_UNSET;
    int rc = grn_stepsize_tau(&law, mass, vimp, &tau);
    FUZZ_EXPECT("grn_stepsize_tau", rc, GRN_OK, GRN_EINVAL, GRN_EUNSUPPORTED);
    if (rc == GRN_OK && !(isfinite(tau) && tau > 0))
        fuzz_fail("grn_stepsize_tau = GRN_OK with %g", tau);
    if (rc != GRN_OK && tau != FUZZ_UNSET)
        fuzz_fail("grn_stepsize_tau wrote *tau on failure");
}

void fuzz_stepsize(fuzz_input *in)
{
    size_t n_types = grn_integrator_type_count();
    const grn_integrator_type *type = NULL;
    uint8_t type_index = fuzz_byte(in) % (n_types + 1);
    if (type_index < n_types)
        grn_integrator_type_at(type_index, &type);
    grn_stepsize_measure measure = (grn_stepsize_measure)(fuzz_byte(in) % 6);
    check_model_get(in, type, measure);
    check_advise(in, type, measure);
    check_stable_limit(type);
    check_tau(in);
    const char *name = grn_stepsize_measure_name(measure);
    if ((measure < 4) != (name != NULL))
        fuzz_fail("grn_stepsize_measure_name(%d) = %s", (int)measure, name ? name : "NULL");
}
