/*
 * The measurement protocol of a Y scene (see scene.h and docs/yjunction.md):
 * find t0, take the incident energy, settle, partition the energy, and
 * estimate how trustworthy the numbers are (energy drift, tail exchange,
 * far-end arrival, settling drift, axial linearisation error).
 */
#include <stdlib.h>
#include <string.h>

#include "granular/chain.h"
#include "granular/probe.h"
#include "granular/scene.h"
#include "granular/stepsize.h"
#include "internal.h"

/* Samples of the linearisation error per time unit tau. The junction grain
 * moves on the time scale of tau, so 20 samples resolve its largest
 * excursion to a fraction of a per cent. */
#define SAMPLES_PER_TAU 20.0
/* Time allowed per grain for the wave to reach the timing grain, in tau. A
 * solitary wave needs about 1.2 tau per grain; this bound only stops a run
 * in which no maximum ever comes. */
#define PEAK_TAU_PER_GRAIN 10.0

static const char *const model_names[] = {"auto", "axial", "planar"};

/* The chains' unit axes as the simulation holds them (grn_sim_chain()):
 * the directions grn_yjunction_add() laid the MC, TBC and BBC along. */
static void y_axes(const grn_sim *sim, const grn_yjunction_layout *y,
                   double axes[GRN_YJUNCTION_CHAINS][2])
{
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        grn_sim_chain(sim, y->chain[c], NULL, NULL, axes[c]);
}

/* Whether a layout holds what grn_yjunction_add() fills in, by the Y
 * builder's own check (grn_yjunction_grain() refuses any other layout). */
static int layout_ok(const grn_yjunction_layout *y)
{
    size_t junction;
    return grn_yjunction_grain(y, GRN_YJUNCTION_MC, 0, &junction) == GRN_OK;
}

const char *grn_scene_model_name(grn_scene_model model)
{
    return (unsigned)model < sizeof model_names / sizeof model_names[0] ? model_names[model]
                                                                         : NULL;
}

int grn_scene_model_find(const char *name, grn_scene_model *model)
{
    if (!name || !model)
        return GRN_EINVAL;
    for (size_t k = 0; k < sizeof model_names / sizeof model_names[0]; k++)
        if (strcmp(name, model_names[k]) == 0) {
            *model = (grn_scene_model)k;
            return GRN_OK;
        }
    return GRN_ENOTFOUND;
}

/* ---- time unit ---------------------------------------------------------------- */

int grn_scene_tau(const grn_yjunction_layout *y, double vimp, double *tau)
{
    if (!tau || !layout_ok(y) || !grn__positive(vimp))
        return GRN_EINVAL;
    /* the MC's grains set the time unit (docs/theory.md) */
    return grn_stepsize_tau(&y->law, y->mass[GRN_YJUNCTION_MC], vimp, tau);
}

/* ---- validation ------------------------------------------------------------------ */

static int check_numbers(const grn_scene_options *o, char *err)
{
    if ((unsigned)o->scene >= GRN_YJUNCTION_SCENES)
        return grn__fail(err, GRN_EINVAL, "unknown scene %d", (int)o->scene);
    if (!grn_scene_model_name(o->model))
        return grn__fail(err, GRN_EINVAL, "unknown model %d", (int)o->model);
    if (!grn__positive(o->vimp))
        return grn__fail(err, GRN_EINVAL, "impact speed must be finite and > 0 (got %g)", o->vimp);
    if (!grn__positive(o->dt))
        return grn__fail(err, GRN_EINVAL, "time step must be finite and > 0 (got %g)", o->dt);
    if (!grn__positive(o->settle_tau) || !grn__positive(o->drift_tau) ||
        !(o->drift_tau < o->settle_tau))
        return grn__fail(err, GRN_EINVAL,
                         "need 0 < drift_tau < settle_tau, both finite (got %g and %g)",
                         o->drift_tau, o->settle_tau);
    if (!grn__positive(o->auto_threshold))
        return grn__fail(err, GRN_EINVAL, "auto_threshold must be finite and > 0 (got %g)",
                         o->auto_threshold);
    if (o->sleep != 0 && o->sleep != 1)
        return grn__fail(err, GRN_EINVAL, "sleep must be 0 or 1 (got %d)", o->sleep);
    return GRN_OK;
}

static int check_grains(const grn_scene_options *o, const grn_yjunction_layout *y, char *err)
{
    grn_yjunction_roles roles;
    grn_yjunction_scene_roles(o->scene, &roles);
    for (size_t k = 0; k < roles.n_incident; k++) {
        size_t n = y->n[roles.incident[k]];
        if (!(o->timing_grain >= 1 && o->timing_grain < o->lead_grains && o->lead_grains < n))
            return grn__fail(err, GRN_EDOMAIN,
                             "the protocol needs 1 <= timing grain (%zu) < lead grains (%zu) < N "
                             "of the incident chain %s (%zu)",
                             o->timing_grain, o->lead_grains,
                             grn_yjunction_chain_name(roles.incident[k]), n);
    }
    return GRN_OK;
}

static int check_options(const grn_scene_options *o, const grn_yjunction_layout *y, char *err)
{
    if (o->struct_size != sizeof(grn_scene_options))
        return grn__fail(err, GRN_EVERSION, "grn_scene_options size %zu, expected %zu",
                         o->struct_size, sizeof(grn_scene_options));
    if (!y || y->struct_size != sizeof *y)
        return grn__fail(err, y ? GRN_EVERSION : GRN_EINVAL,
                         "the layout is NULL or of another version");
    if (!layout_ok(y))
        return grn__fail(err, GRN_EINVAL, "the layout was not filled by grn_yjunction_add()");
    int rc = check_numbers(o, err);
    if (rc == GRN_OK)
        rc = check_grains(o, y, err);
    return rc;
}

static int check_result(const grn_scene_result *out, char *err)
{
    if (!out)
        return grn__fail(err, GRN_EINVAL, "NULL result");
    if (out->struct_size != sizeof *out)
        return grn__fail(err, GRN_EVERSION, "grn_scene_result size %zu, expected %zu",
                         out->struct_size, sizeof *out);
    return GRN_OK;
}

/* ---- one run ------------------------------------------------------------------------ */

/* A contact between grains that move along different axes (at rest
 * x_j - x_i = s): the ones the axial model linearises. */
typedef struct cross_contact {
    size_t i, j;
    double s[2];
    double mass_j; /* kg */
} cross_contact;

typedef struct run {
    grn_sim *sim;
    const grn_yjunction_layout *y;
    const grn_scene_options *o;
    grn_yjunction_roles roles;
    double tau;
    size_t n_grains;
    double *e; /* per-grain energies of the last snapshot */
    cross_contact cross[GRN_YJUNCTION_CHAINS + 1];
    size_t n_cross;
    double z_wave;
    double lin_max;
    /* auto's axial pass: stop once lin_max exceeds stop_above z_wave (0: never) */
    double stop_above;
    int adaptive;
} run;

/* Returned (never to callers) when auto's axial pass stops early. */
#define AXIAL_REJECTED 1

/* |s + du| - |s|, free of cancellation for small du. The lengths are far
 * from overflow (grain sizes), so plain square roots do (no hypot). */
static double stretch(const double s[2], const double du[2])
{
    const double dx = s[0] + du[0], dy = s[1] + du[1];
    const double L = sqrt(s[0] * s[0] + s[1] * s[1]), D = sqrt(dx * dx + dy * dy);
    return grn__stretch_numerator(s[0], s[1], du[0], du[1]) / (D + L);
}

/* What the axial model gets wrong in the overlap: the exact stretch minus
 * its linear part n.du; about |du_perp|^2 / (2 |s|). */
static double linearisation_defect(const double s[2], const double du[2])
{
    const double dx = s[0] + du[0], dy = s[1] + du[1];
    const double L = sqrt(s[0] * s[0] + s[1] * s[1]), D = sqrt(dx * dx + dy * dy);
    const double a = (s[0] * du[0] + s[1] * du[1]) / L, b2 = du[0] * du[0] + du[1] * du[1];
    const double st = (2.0 * L * a + b2) / (D + L);
    return (b2 - a * st) / (D + L);
}

/* The scene's grains are checked against the simulation at the start
 * (measure_on()), so the getters' only failure is a non-finite state,
 * which fails the stepping call; it reads here as zero. */
static void relative_displacement(const grn_sim *sim, size_t i, size_t j, double du[2])
{
    double ui[2] = {0.0, 0.0}, uj[2] = {0.0, 0.0};
    grn_sim_displacement(sim, i, ui);
    grn_sim_displacement(sim, j, uj);
    du[0] = uj[0] - ui[0];
    du[1] = uj[1] - ui[1];
}

static void setup_cross_contacts(run *x)
{
    const grn_yjunction_layout *y = x->y;
    double axes[GRN_YJUNCTION_CHAINS][2];
    y_axes(x->sim, y, axes);
    x->n_cross = 0;
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++) {
        cross_contact cc = {y->junction, y->first[c],
                            {y->diameter * axes[c][0], y->diameter * axes[c][1]}, 0.0};
        grn_sim_grain(x->sim, cc.j, &cc.mass_j, NULL, NULL);
        x->cross[x->n_cross++] = cc;
    }
    if (y->branch_contact != GRN_NONE) {
        const double *t = axes[GRN_YJUNCTION_TBC], *b = axes[GRN_YJUNCTION_BBC];
        cross_contact cc = {y->first[GRN_YJUNCTION_TBC], y->first[GRN_YJUNCTION_BBC],
                            {y->diameter * (b[0] - t[0]), y->diameter * (b[1] - t[1])}, 0.0};
        grn_sim_grain(x->sim, cc.j, &cc.mass_j, NULL, NULL);
        x->cross[x->n_cross++] = cc;
    }
}

static void sample_linearisation(run *x)
{
    for (size_t k = 0; k < x->n_cross; k++) {
        const cross_contact *cc = &x->cross[k];
        double du[2];
        relative_displacement(x->sim, cc->i, cc->j, du);
        double dz = linearisation_defect(cc->s, du);
        if (fabs(dz) > x->lin_max)
            x->lin_max = fabs(dz);
    }
}

/* Whether auto's axial pass has seen enough: its linearisation error
 * already exceeds the threshold, so auto will take the planar model. */
static int axial_rejected(const run *x)
{
    return x->stop_above > 0.0 && x->lin_max > x->stop_above * x->z_wave;
}

/* Largest overlap between consecutive grains 1..lead of the incident chains. */
static double wave_overlap(const run *x)
{
    const grn_yjunction_layout *y = x->y;
    double axes[GRN_YJUNCTION_CHAINS][2], zmax = 0.0;
    y_axes(x->sim, y, axes);
    for (size_t k = 0; k < x->roles.n_incident; k++) {
        grn_yjunction_chain c = x->roles.incident[k];
        const double s[2] = {y->diameter * axes[c][0], y->diameter * axes[c][1]};
        for (size_t i = 1; i < x->o->lead_grains; i++) {
            double du[2];
            relative_displacement(x->sim, y->first[c] + i - 1, y->first[c] + i, du);
            double z = -stretch(s, du);
            zmax = z > zmax ? z : zmax;
        }
    }
    return zmax;
}

/* Kinetic energy of grain j of each junction contact that is open but
 * closing (its exact overlap z <= 0 and dz/dt > 0). */
static double approaching_energy(const run *x)
{
    double e = 0.0;
    for (size_t k = 0; k < x->n_cross; k++) {
        const cross_contact *cc = &x->cross[k];
        double du[2], vi[2] = {0.0, 0.0}, vj[2] = {0.0, 0.0};
        relative_displacement(x->sim, cc->i, cc->j, du);
        grn_sim_velocity(x->sim, cc->i, vi);
        grn_sim_velocity(x->sim, cc->j, vj);
        const double r[2] = {cc->s[0] + du[0], cc->s[1] + du[1]};
        /* dz/dt = -d|r|/dt = -(r / |r|).(v_j - v_i) */
        const double closing = -(r[0] * (vj[0] - vi[0]) + r[1] * (vj[1] - vi[1]));
        if (-stretch(cc->s, du) <= 0.0 && closing > 0.0)
            e += 0.5 * cc->mass_j * (vj[0] * vj[0] + vj[1] * vj[1]);
    }
    return e;
}

static int snapshot(run *x) { return grn_probe_grain_energies(x->sim, x->e); }

/* Energy of grains from..to of chain c in the last snapshot. */
static double chain_energy(const run *x, grn_yjunction_chain c, size_t from, size_t to)
{
    double sum = 0.0;
    for (size_t i = from; i <= to; i++)
        sum += x->e[x->y->first[c] + i - 1];
    return sum;
}

static double roles_energy(const run *x, const grn_yjunction_chain *chains, size_t n,
                           size_t from, size_t to_or_zero)
{
    double sum = 0.0;
    for (size_t k = 0; k < n; k++)
        sum += chain_energy(x, chains[k], from, to_or_zero ? to_or_zero : x->y->n[chains[k]]);
    return sum;
}

static double total_energy(const run *x)
{
    double sum = 0.0;
    for (size_t g = 0; g < x->n_grains; g++)
        sum += x->e[g];
    return sum;
}

/* Observer of a fixed-step segment: sample the linearisation error; stop
 * the stepping once auto's axial pass is rejected. */
static int observe_linearisation(void *ctx, const grn_sim *sim)
{
    (void)sim;
    run *x = ctx;
    sample_linearisation(x);
    return axial_rejected(x) ? GRN_OBSERVER_STOP : GRN_OK;
}

/* Whole steps of dt toward t_target in one stepping call, sampling the
 * linearisation error every `stride` steps from inside it (a public
 * observer, so that the call's end-of-call checks run once, not once per
 * sample). */
static int step_sampled(run *x, unsigned long long n, unsigned long long stride)
{
    if (n == 0)
        return GRN_OK;
    grn_observer ob = GRN_OBSERVER_INIT;
    ob.step = observe_linearisation;
    ob.ctx = x;
    ob.stride = (size_t)stride;
    size_t id;
    int rc = grn_sim_add_observer(x->sim, &ob, &id);
    if (rc != GRN_OK)
        return grn_sim_set_error(x->sim, rc, "out of memory for the linearisation sampler");
    rc = grn_sim_step(x->sim, n);
    grn_sim_remove_observer(x->sim, id);
    return rc == GRN_OK && axial_rejected(x) ? AXIAL_REJECTED : rc;
}

/* Step to time t_target, sampling the linearisation error about
 * SAMPLES_PER_TAU times per tau, and land on t_target exactly: fixed-step
 * methods take whole steps of dt and a last shorter one (grn_sim_advance_to).
 * Landing matters where the partition still moves: rounding t_end to the
 * step grid would shift gamma_T by its rate times up to dt/2. */
static int advance_sampled(run *x, double t_target)
{
    double t, dt;
    grn_sim_time(x->sim, &t);
    grn_sim_dt(x->sim, &dt);
    const double chunk = x->tau / SAMPLES_PER_TAU;
    if (x->adaptive) {
        while (t < t_target) {
            double next = t + chunk < t_target ? t + chunk : t_target;
            int rc = grn_sim_advance_to(x->sim, next);
            if (rc != GRN_OK)
                return rc;
            sample_linearisation(x);
            if (axial_rejected(x))
                return AXIAL_REJECTED;
            t = next;
        }
        return GRN_OK;
    }
    double left = (t_target - t) / dt;
    if (!(left < 0x1p63)) /* (the sampling stride, chunk / dt, is smaller) */
        return grn_sim_set_error(x->sim, GRN_EDOMAIN,
                         "%.3g steps of dt = %g s to t = %g s are too many to count", left, dt,
                         t_target);
    unsigned long long n = left > 0.0 ? (unsigned long long)floor(left) : 0;
    unsigned long long stride = (unsigned long long)llround(chunk / dt);
    int rc = step_sampled(x, n, stride ? stride : 1);
    if (rc == GRN_OK)
        rc = grn_sim_advance_to(x->sim, t_target);
    if (rc == GRN_OK) {
        sample_linearisation(x);
        if (axial_rejected(x))
            return AXIAL_REJECTED;
    }
    return rc;
}

/* Step 1: strike and wait for the maximum at the timing grain. */
static int find_t0(run *x, double *t0)
{
    int rc = grn_yjunction_strike(x->sim, x->y, x->o->scene, x->o->vimp);
    if (rc != GRN_OK)
        return rc;
    size_t g = x->y->first[x->roles.incident[0]] + x->o->timing_grain - 1;
    size_t n = x->y->n[x->roles.incident[0]];
    double limit = PEAK_TAU_PER_GRAIN * (double)(n + 1) * x->tau;
    return grn_sim_advance_to_peak(x->sim, g, limit, t0, NULL);
}

/* Auto's axial pass stopped early: only its error and cost are kept. */
static int axial_pass_stopped(const run *x, const grn_integrator_stats *before, double c_start,
                              grn_scene_result *r)
{
    grn_integrator_stats after;
    grn_sim_stats(x->sim, &after);
    r->linearisation_error = x->lin_max / x->z_wave;
    r->steps = after.steps - before->steps;
    r->cpu_s = grn__cpu_seconds() - c_start;
    return AXIAL_REJECTED;
}

/* The energies the protocol takes at t0 (step 1). */
typedef struct at_t0 {
    double t0, energy_error;
    double e_inc;   /* the leading lead_grains grains of the incident chains */
    double e_tail0; /* the incident chains behind them */
    double e_rest;  /* everything but the incident pulse */
} at_t0;

/* Step 1: reset, strike, wait for the maximum at the timing grain, and take
 * the incident energies there. */
static int start_at_t0(run *x, at_t0 *st)
{
    const grn_scene_options *o = x->o;
    const grn_yjunction_roles *ro = &x->roles;
    int rc = grn_sim_reset(x->sim);
    if (rc == GRN_OK)
        rc = find_t0(x, &st->t0);
    if (rc == GRN_OK)
        rc = snapshot(x);
    if (rc == GRN_OK)
        rc = grn_probe_energy_error(x->sim, &st->energy_error);
    if (rc != GRN_OK)
        return rc;
    st->e_inc = roles_energy(x, ro->incident, ro->n_incident, 1, o->lead_grains);
    st->e_tail0 = roles_energy(x, ro->incident, ro->n_incident, o->lead_grains + 1, 0);
    st->e_rest = total_energy(x) - st->e_inc;
    if (!(st->e_inc > 0.0))
        return grn_sim_set_error(x->sim, GRN_EUNSTABLE, "no incident energy at t0");
    return GRN_OK;
}

/* Steps 2-3: advance to t_drift and then to t_end, sampling the
 * linearisation error, with a snapshot at each; *e_out_drift is the output
 * chains' energy at t_drift. AXIAL_REJECTED stops auto's axial pass. */
static int advance_to_t_end(run *x, double t0, double *e_out_drift)
{
    const grn_scene_options *o = x->o;
    const double t_end = t0 + o->settle_tau * x->tau, t_drift = t_end - o->drift_tau * x->tau;
    int rc = advance_sampled(x, t_drift);
    if (rc == GRN_OK)
        rc = snapshot(x);
    if (rc != GRN_OK)
        return rc;
    *e_out_drift = roles_energy(x, x->roles.output, x->roles.n_output, 1, 0);
    rc = advance_sampled(x, t_end);
    return rc == GRN_OK ? snapshot(x) : rc;
}

/* The partition of the result from the snapshot at t_end (step 4). */
static void partition(const run *x, const at_t0 *st, double e_out_drift, grn_scene_result *r)
{
    const grn_scene_options *o = x->o;
    const grn_yjunction_roles *ro = &x->roles;
    const double e_inc = st->e_inc;
    const double e_out = roles_energy(x, ro->output, ro->n_output, 1, 0);
    const double e_back = roles_energy(x, ro->incident, ro->n_incident, 1, 0);
    double far = 0.0;
    for (size_t k = 0; k < ro->n_output; k++)
        far += chain_energy(x, ro->output[k], x->y->n[ro->output[k]], x->y->n[ro->output[k]]);
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        r->e_chain[c] = chain_energy(x, (grn_yjunction_chain)c, 1, x->y->n[c]);
    r->e_junction = x->e[x->y->junction];
    r->e_incident = e_inc;
    r->gamma_t = e_out / e_inc;
    r->gamma_r = (e_back - st->e_rest) / e_inc;
    r->gamma_j = r->e_junction / e_inc;
    r->gamma_r_direct = roles_energy(x, ro->incident, ro->n_incident, 1, o->lead_grains) / e_inc;
    r->tail_exchange =
        (roles_energy(x, ro->incident, ro->n_incident, o->lead_grains + 1, 0) - st->e_tail0) /
        e_inc;
    r->far_end_fraction = far / e_inc;
    r->gamma_t_drift = (e_out - e_out_drift) / e_inc;
    r->approaching_fraction = approaching_energy(x) / e_inc;
    r->e_striker = 0.0;
    for (size_t k = 0; k < ro->n_incident; k++)
        r->e_striker += 0.5 * x->y->mass[ro->incident[k]] * o->vimp * o->vimp;
    r->leading_fraction = e_inc / r->e_striker;
}

static int run_protocol(run *x, grn_scene_result *r)
{
    grn_integrator_stats before;
    grn_sim_stats(x->sim, &before);
    const double c_start = grn__cpu_seconds();
    at_t0 st;
    int rc = start_at_t0(x, &st);
    if (rc != GRN_OK)
        return rc;
    r->z_wave = x->z_wave = wave_overlap(x);
    if (!(x->z_wave > 0.0)) /* the linearisation error is relative to it */
        return grn_sim_set_error(x->sim, GRN_EDOMAIN,
                         "the incident wave has no overlap at t0 (a time step too long for the "
                         "scene?)");
    x->lin_max = 0.0;
    sample_linearisation(x);
    double e_out_drift, err1;
    rc = advance_to_t_end(x, st.t0, &e_out_drift);
    if (rc == AXIAL_REJECTED)
        return axial_pass_stopped(x, &before, c_start, r);
    if (rc == GRN_OK)
        rc = grn_probe_energy_error(x->sim, &err1);
    if (rc == GRN_OK)
        rc = grn_sim_junction_displacement(x->sim, &r->junction_disp_over_d);
    if (rc != GRN_OK)
        return rc;
    partition(x, &st, e_out_drift, r);
    r->energy_error = st.energy_error > err1 ? st.energy_error : err1;
    r->linearisation_error = x->lin_max / r->z_wave; /* z_wave > 0: checked at t0 */
    r->tau = x->tau;
    r->t0 = st.t0;
    grn_sim_time(x->sim, &r->t_end);
    grn_integrator_stats after;
    grn_sim_stats(x->sim, &after);
    r->steps = after.steps - before.steps;
    r->cpu_s = grn__cpu_seconds() - c_start;
    grn_sim_model(x->sim, &r->model);
    r->scene = x->o->scene;
    r->runs = 1;
    r->auto_axial_error = 0.0;
    return GRN_OK;
}

/* Check the simulation against the layout and run the protocol; messages go
 * to the simulation's last error. */
static int measure_on(grn_sim *sim, const grn_yjunction_layout *y, const grn_scene_options *o,
                      double stop_above, grn_scene_result *r)
{
    run x;
    memset(&x, 0, sizeof x);
    x.sim = sim;
    x.stop_above = stop_above;
    x.y = y;
    x.o = o;
    grn_yjunction_scene_roles(o->scene, &x.roles);
    int rc = grn_scene_tau(y, o->vimp, &x.tau);
    if (rc != GRN_OK)
        return grn_sim_set_error(sim, rc, "no time unit for the contact law (%s)", grn_strerror(rc));
    grn_sim_grain_count(sim, &x.n_grains);
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        if (y->first[c] >= x.n_grains || y->n[c] > x.n_grains - y->first[c] ||
            y->junction >= x.n_grains)
            return grn_sim_set_error(sim, GRN_EINVAL,
                             "the simulation (%zu grains) does not hold the layout's Y",
                             x.n_grains);
    const grn_integrator_type *type;
    grn_sim_integrator(sim, &type);
    x.adaptive = (type->flags & GRN_INTEGRATOR_ADAPTIVE) != 0;
    x.e = malloc(x.n_grains * sizeof *x.e);
    if (!x.e)
        return grn_sim_set_error(sim, GRN_ENOMEM, "out of memory for grain energies");
    setup_cross_contacts(&x);
    grn_scene_result res = *r;
    rc = run_protocol(&x, &res);
    free(x.e);
    if (rc == GRN_OK || rc == AXIAL_REJECTED)
        *r = res;
    return rc;
}

int grn_scene_measure_sim(grn_sim *sim, const grn_yjunction_layout *y,
                          const grn_scene_options *opts, grn_scene_result *out)
{
    if (!sim)
        return GRN_EINVAL;
    if (!opts)
        return grn_sim_set_error(sim, GRN_EINVAL, "NULL options");
    char err[GRN_ERRMSG_SIZE] = "";
    int rc = check_options(opts, y, err);
    if (rc == GRN_OK)
        rc = check_result(out, err);
    if (rc != GRN_OK)
        return grn_sim_set_error(sim, rc, "%s", err);
    grn_model model;
    grn_sim_model(sim, &model);
    if ((opts->model == GRN_SCENE_MODEL_AXIAL && model != GRN_MODEL_AXIAL) ||
        (opts->model == GRN_SCENE_MODEL_PLANAR && model != GRN_MODEL_PLANAR))
        return grn_sim_set_error(sim, GRN_EINVAL, "options ask for the %s model, the simulation runs "
                                               "the other one", grn_scene_model_name(opts->model));
    return measure_on(sim, y, opts, 0.0, out);
}

/* One run in a fresh simulation of the given model; with stop_above > 0 it
 * may end early with AXIAL_REJECTED (measure_on()). */
static int measure_model(const grn_network *net, const grn_yjunction_layout *y,
                         const grn_scene_options *o, grn_model model, double stop_above,
                         grn_scene_result *r, char *err)
{
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = model;
    so.integrator = o->integrator;
    so.dt = o->dt;
    so.sleep = o->sleep;
    grn_sim *sim = NULL;
    int rc = grn_sim_create(&sim, net, &so);
    if (rc != GRN_OK)
        return grn__fail(err, rc, "creating the %s simulation failed (%s)",
                         model == GRN_MODEL_AXIAL ? "axial" : "planar", grn_strerror(rc));
    rc = measure_on(sim, y, o, stop_above, r);
    if (rc != GRN_OK && rc != AXIAL_REJECTED)
        grn__fail(err, rc, "%s", grn_sim_last_error(sim));
    grn_sim_destroy(sim);
    return rc;
}

static int measure_auto(const grn_network *net, const grn_yjunction_layout *y,
                        const grn_scene_options *o, grn_scene_result *out, char *err)
{
    if (o->model != GRN_SCENE_MODEL_AUTO)
        return measure_model(net, y, o,
                             o->model == GRN_SCENE_MODEL_AXIAL ? GRN_MODEL_AXIAL : GRN_MODEL_PLANAR,
                             0.0, out, err);
    grn_scene_result axial = *out;
    int rc = measure_model(net, y, o, GRN_MODEL_AXIAL, o->auto_threshold, &axial, err);
    if (rc != GRN_OK && rc != AXIAL_REJECTED)
        return rc;
    axial.auto_axial_error = axial.linearisation_error;
    if (rc == GRN_OK) {
        *out = axial;
        return GRN_OK;
    }
    grn_scene_result planar = *out;
    rc = measure_model(net, y, o, GRN_MODEL_PLANAR, 0.0, &planar, err);
    if (rc != GRN_OK)
        return rc;
    planar.auto_axial_error = axial.linearisation_error;
    planar.steps += axial.steps;
    planar.cpu_s += axial.cpu_s;
    planar.runs = 2;
    *out = planar;
    return GRN_OK;
}

int grn_scene_measure(const grn_network *net, const grn_yjunction_layout *y,
                      const grn_scene_options *opts, grn_scene_result *out, char *message,
                      size_t message_size)
{
    char err[GRN_ERRMSG_SIZE] = "";
    int rc = GRN_OK;
    if (!net || !opts) {
        grn__fail(err, GRN_EINVAL, "NULL %s", net ? "options" : "network");
        rc = GRN_EINVAL;
    }
    if (rc == GRN_OK)
        rc = check_options(opts, y, err);
    if (rc == GRN_OK)
        rc = check_result(out, err);
    if (rc == GRN_OK)
        rc = measure_auto(net, y, opts, out, err);
    if (message && message_size > 0) {
        size_t n = strlen(err);
        n = n < message_size - 1 ? n : message_size - 1;
        memcpy(message, err, n);
        message[n] = '\0';
    }
    return rc;
}
