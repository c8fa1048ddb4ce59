/*
 * Fuzz target: simulation call sequences. A fuzzed network and fuzzed
 * simulation options (any model, integrator, step, tolerances, sleeping),
 * then up to 40 calls in any order: set velocities and displacements,
 * step, advance to a time or to a velocity peak, change the step, reset,
 * strike, read energies, attach and read trace and gap probes, read the
 * state. Checked: documented statuses only; invalid options and arguments
 * are refused; a failed call writes no output; an accepted state reads back;
 * a successful call leaves a finite state and a time that did not go back;
 * after GRN_EUNSTABLE nothing but a reset succeeds; energies are finite,
 * non-negative and add up; advance_to lands exactly on its target; an
 * event search's hit lies in the step that ends now; an observer is called
 * once per stride steps or up to its stop.
 */
#include "fuzz_check.h"
#include "fuzz_input.h"
#include "fuzz_networks.h"

#include <granular/granular.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_CALLS = 40, MAX_TRACES = 4 };

typedef struct sim_run {
    fuzz_network network;
    grn_sim_options opts;
    grn_sim *sim;
    size_t n_grains, n_dof;
    int unstable;               /* GRN_EUNSTABLE since the last reset */
    unsigned long long budget;  /* steps left for this input */
    grn_probe *traces[MAX_TRACES];
    int n_traces;
    grn_probe *gaps;
    double t0, dt;              /* time and step before the current call */
} sim_run;

static void spend(sim_run *run, unsigned long long steps)
{
    run->budget = run->budget > steps ? run->budget - steps : 0;
}

static int is_adaptive(const grn_sim *sim)
{
    const grn_integrator_type *type;
    grn_sim_integrator(sim, &type);
    return (type->flags & GRN_INTEGRATOR_ADAPTIVE) != 0;
}

static void check_finite_state(const sim_run *run, const char *after)
{
    for (size_t g = 0; g < run->n_grains; g++) {
        double v[2] = {FUZZ_UNSET, FUZZ_UNSET}, u[2] = {FUZZ_UNSET, FUZZ_UNSET};
        int rc = grn_sim_velocity(run->sim, g, v);
        FUZZ_EXPECT("grn_sim_velocity", rc, GRN_OK, GRN_EUNSTABLE);
        if (rc == GRN_OK && !(isfinite(v[0]) && isfinite(v[1])))
            fuzz_fail("after %s: velocity of grain %zu = GRN_OK but not finite", after, g);
        if (rc != GRN_OK && (v[0] != FUZZ_UNSET || v[1] != FUZZ_UNSET))
            fuzz_fail("after %s: grn_sim_velocity wrote *v on failure", after);
        rc = grn_sim_displacement(run->sim, g, u);
        FUZZ_EXPECT("grn_sim_displacement", rc, GRN_OK, GRN_EUNSTABLE);
        if (rc == GRN_OK && !(isfinite(u[0]) && isfinite(u[1])))
            fuzz_fail("after %s: displacement of grain %zu = GRN_OK but not finite", after, g);
    }
}

static void read_options(fuzz_input *in, grn_sim_options *o)
{
    uint8_t flags = fuzz_byte(in);
    o->model = (flags & 1) ? GRN_MODEL_PLANAR : GRN_MODEL_AXIAL;
    if (flags == 0xff)
        o->model = (grn_model)7;
    size_t n_types = grn_integrator_type_count();
    uint8_t type_index = fuzz_byte(in) % (n_types + 1);
    o->integrator = NULL; /* the default, when type_index == n_types */
    if (type_index < n_types)
        grn_integrator_type_at(type_index, &o->integrator);
    o->dt = (flags & 2) ? fuzz_double(in, 1e-8) : fuzz_near(in, 1e-8);
    o->sleep = (flags & 4) ? 1 : 0;
    if (flags == 0xfe)
        o->sleep = 2;
    if (flags & 8) {
        o->rtol = fuzz_double(in, 1e-9);
        o->atol = fuzz_double(in, 1e-12);
    }
    if (flags & 16)
        o->check_interval = fuzz_byte(in) % 70;
    if (flags & 32)
        o->max_energy_error = fuzz_double(in, 1.0);
}

static void check_accepted_options(const grn_sim_options *o)
{
    if (!(isfinite(o->dt) && o->dt > 0))
        fuzz_fail("grn_sim_create accepted dt %g", o->dt);
    if (!(o->max_energy_error > 0))
        fuzz_fail("grn_sim_create accepted max_energy_error %g", o->max_energy_error);
    if (o->check_interval < 1)
        fuzz_fail("grn_sim_create accepted check_interval 0");
    if (!(isfinite(o->rtol) && o->rtol >= 0 && isfinite(o->atol) && o->atol >= 0))
        fuzz_fail("grn_sim_create accepted rtol %g, atol %g", o->rtol, o->atol);
}

static void check_read_back(const sim_run *run, size_t g, const double set[2], int displacement)
{
    const char *what = displacement ? "displacement" : "velocity";
    double got[2];
    int rc = displacement ? grn_sim_displacement(run->sim, g, got)
                          : grn_sim_velocity(run->sim, g, got);
    if (rc != GRN_OK)
        fuzz_fail("set_%s(%zu, {%.17g, %.17g}) = GRN_OK but the getter gives %s", what, g,
                  set[0], set[1], grn_status_name(rc));
    double scale = fmax(fabs(set[0]), fabs(set[1]));
    if (scale < 1e-290)
        return; /* subnormal values lose their digits to rounding */
    if (fabs(got[0] - set[0]) > 1e-9 * scale || fabs(got[1] - set[1]) > 1e-9 * scale)
        fuzz_fail("set_%s(%zu, {%.17g, %.17g}) = GRN_OK but reads back {%.17g, %.17g}", what,
                  g, set[0], set[1], got[0], got[1]);
}

static void fuzz_vector(fuzz_input *in, const sim_run *run, size_t g, double v[2])
{
    uint8_t flags = fuzz_byte(in);
    if (flags & 1) {
        v[0] = fuzz_double(in, 1.0);
        v[1] = fuzz_double(in, 1.0);
    } else {
        v[0] = fuzz_near(in, 1.0) * ((flags & 2) ? -1 : 1);
        v[1] = (flags & 4) ? fuzz_near(in, 1.0) : 0.0;
    }
    if (flags & 8) {
        /* along the grain's axis, which the axial model requires */
        double axis[2] = {0, 0};
        if (g < run->n_grains)
            grn_network_grain(run->network.net, g, NULL, NULL, NULL, axis);
        if (axis[0] != 0 || axis[1] != 0) {
            double speed = v[0];
            v[0] = speed * axis[0];
            v[1] = speed * axis[1];
        }
    }
}

static void op_set_state(fuzz_input *in, sim_run *run, int displacement)
{
    size_t g = fuzz_index(in, run->n_grains);
    double v[2];
    fuzz_vector(in, run, g, v);
    if (displacement) {
        v[0] *= 1e-6;
        v[1] *= 1e-6;
    }
    int rc = displacement ? grn_sim_set_displacement(run->sim, g, v)
                          : grn_sim_set_velocity(run->sim, g, v);
    FUZZ_EXPECT("grn_sim_set_velocity/displacement", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE,
                GRN_ESTATE);
    if (rc != GRN_OK)
        return;
    if (!isfinite(v[0]) || !isfinite(v[1]))
        fuzz_fail("grn_sim_set_velocity/displacement accepted {%g, %g}", v[0], v[1]);
    if (g >= run->n_grains)
        fuzz_fail("grn_sim_set_velocity/displacement accepted grain %zu of %zu", g,
                  run->n_grains);
    if (run->unstable)
        fuzz_fail("grn_sim_set_velocity/displacement accepted on an unstable simulation");
    check_read_back(run, g, v, displacement);
}

static void check_energy_bound(const sim_run *run)
{
    double error;
    if (!isfinite(run->opts.max_energy_error) ||
        grn_probe_energy_error(run->sim, &error) != GRN_OK)
        return;
    /* the probe recomputes the energy: allow for its rounding */
    if (error > run->opts.max_energy_error * (1 + 1e-6) + 1e-12)
        fuzz_fail("grn_sim_step = GRN_OK but the energy error %.6g > max_energy_error %.6g",
                  error, run->opts.max_energy_error);
}

/* grn_sim_step(n) within the budget; its status, checked */
static int step_within_budget(sim_run *run, unsigned n)
{
    if (n > run->budget)
        n = (unsigned)run->budget;
    spend(run, n);
    int rc = grn_sim_step(run->sim, n);
    FUZZ_EXPECT("grn_sim_step", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_EUNSTABLE)
        run->unstable = 1;
    return rc;
}

static void op_step(fuzz_input *in, sim_run *run)
{
    if (step_within_budget(run, fuzz_byte(in) % 200) != GRN_OK)
        return;
    check_energy_bound(run);
    if (run->unstable)
        fuzz_fail("grn_sim_step = GRN_OK on an unstable simulation");
    check_finite_state(run, "grn_sim_step");
    double t1;
    grn_sim_time(run->sim, &t1);
    if (!(t1 >= run->t0) || !isfinite(t1))
        fuzz_fail("grn_sim_step: time went from %.17g to %.17g", run->t0, t1);
}

static void op_long_step(fuzz_input *in, sim_run *run)
{
    /* long runs of a small disturbance let grains fall asleep */
    if (step_within_budget(run, 100 + fuzz_byte(in) % 400) == GRN_OK)
        check_finite_state(run, "grn_sim_step");
}

static void op_advance_to(fuzz_input *in, sim_run *run)
{
    uint8_t flags = fuzz_byte(in);
    double t_end;
    if (flags < 8)
        t_end = fuzz_double(in, 1e-6);
    else
        t_end = run->t0 + run->dt * (double)(fuzz_byte(in) % 150) *
                              (0.3 + (double)(flags & 7) / 4.0);
    if (isfinite(t_end) && t_end > run->t0 && (t_end - run->t0) / run->dt > (double)run->budget)
        t_end = run->t0;
    int rc = grn_sim_advance_to(run->sim, t_end);
    FUZZ_EXPECT("grn_sim_advance_to", rc, GRN_OK, GRN_EINVAL, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK) {
        double t1;
        grn_sim_time(run->sim, &t1);
        if (run->unstable)
            fuzz_fail("grn_sim_advance_to = GRN_OK on an unstable simulation");
        if (t1 != t_end)
            fuzz_fail("grn_sim_advance_to(%.17g) from %.17g landed on %.17g", t_end, run->t0, t1);
        check_finite_state(run, "grn_sim_advance_to");
    }
    if (rc == GRN_EUNSTABLE)
        run->unstable = 1;
    spend(run, 150);
}

/* With a fixed step, the peak lies within the last samples and ENOEVENT stops by t_limit. */
static void check_peak_timing(const sim_run *run, int rc, double t_limit, double t_peak)
{
    if (is_adaptive(run->sim))
        return;
    double t1, dt = run->dt;
    grn_sim_time(run->sim, &t1);
    if (rc == GRN_ENOEVENT && t1 > t_limit + dt * (1 + 1e-9))
        fuzz_fail("grn_sim_advance_to_peak = GRN_ENOEVENT at t = %.17g, more than one step past "
                  "t_limit %.17g (dt %g)",
                  t1, t_limit, dt);
    if (rc == GRN_OK && (t_peak > t1 + 1e-9 * dt || t_peak < t1 - 3.0 * dt * (1 + 1e-9)))
        fuzz_fail("grn_sim_advance_to_peak: t_peak %.17g outside the last samples (t %.17g, "
                  "dt %g)",
                  t_peak, t1, dt);
}

static void op_advance_to_peak(fuzz_input *in, sim_run *run)
{
    size_t g = fuzz_index(in, run->n_grains);
    uint8_t flags = fuzz_byte(in);
    double t_limit = flags < 8 ? fuzz_double(in, 1e-6)
                               : run->t0 + run->dt * (double)(1 + fuzz_byte(in) % 200);
    if (isfinite(t_limit) && (t_limit - run->t0) / run->dt > (double)run->budget)
        t_limit = run->t0 + run->dt;
    double t_peak = FUZZ_UNSET, v_peak = FUZZ_UNSET;
    int rc = grn_sim_advance_to_peak(run->sim, g, t_limit, &t_peak, &v_peak);
    FUZZ_EXPECT("grn_sim_advance_to_peak", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOEVENT,
                GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK && !(isfinite(t_peak) && isfinite(v_peak)))
        fuzz_fail("grn_sim_advance_to_peak = GRN_OK with peak (%g, %g)", t_peak, v_peak);
    check_peak_timing(run, rc, t_limit, t_peak);
    if (rc != GRN_OK && (t_peak != FUZZ_UNSET || v_peak != FUZZ_UNSET))
        fuzz_fail("grn_sim_advance_to_peak wrote its outputs on failure");
    if (rc == GRN_EUNSTABLE)
        run->unstable = 1;
    spend(run, 200);
}

/* A user event function: grain 0's displacement along x minus a level. */
static double fuzz_user_g(void *ctx, const grn_sim *sim)
{
    double u[2] = {0.0, 0.0};
    grn_sim_displacement(sim, 0, u);
    return u[0] - *(const double *)ctx;
}

/* An event search of one or two fuzzed events: documented statuses; on
 * success the hit lies in its step, which ends now, and after the call's
 * start; on failure the hit is untouched. */
static void op_advance_to_event(fuzz_input *in, sim_run *run)
{
    grn_event ev[2] = {GRN_EVENT_INIT, GRN_EVENT_INIT};
    double levels[2];
    const size_t n = 1 + (fuzz_byte(in) & 1);
    for (size_t k = 0; k < n; k++) {
        const uint8_t b = fuzz_byte(in);
        ev[k].kind = (grn_event_kind)(b % 6); /* 5: an unknown kind */
        const size_t count = ev[k].kind == GRN_EVENT_SPEED_MAX ? run->n_grains
                             : ev[k].kind == GRN_EVENT_REGION_ENERGY ? run->network.n_regions
                                                                     : run->network.n_contacts;
        ev[k].index = fuzz_index(in, count + 1);
        levels[k] = (b & 0x40) ? fuzz_double(in, 1e-6) : 0.0;
        ev[k].level = levels[k];
        ev[k].direction = (int)(fuzz_byte(in) % 4) - 1; /* 2: refused */
        if (ev[k].kind == GRN_EVENT_USER && !(b & 0x80)) {
            ev[k].g = fuzz_user_g;
            ev[k].ctx = &levels[k];
        }
        if ((b & 0x38) == 0x38)
            ev[k].struct_size = 1;
    }
    const uint8_t flags = fuzz_byte(in);
    double t_limit = flags < 8 ? fuzz_double(in, 1e-6)
                               : run->t0 + run->dt * (double)(1 + fuzz_byte(in) % 100);
    if (isfinite(t_limit) && (t_limit - run->t0) / run->dt > (double)run->budget)
        t_limit = run->t0 + run->dt;
    grn_event_hit hit = {0, FUZZ_UNSET, FUZZ_UNSET, {FUZZ_UNSET, FUZZ_UNSET}};
    const int rc = grn_sim_advance_to_event(run->sim, n, ev, t_limit, &hit);
    FUZZ_EXPECT("grn_sim_advance_to_event", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_ERANGE,
                GRN_ENOEVENT, GRN_EUNSTABLE, GRN_ENOMEM);
    double t1;
    grn_sim_time(run->sim, &t1);
    if (rc == GRN_OK) {
        if (run->unstable)
            fuzz_fail("grn_sim_advance_to_event = GRN_OK on an unstable simulation");
        if (hit.event >= n || !(hit.t_step[0] <= hit.t && hit.t <= hit.t_step[1]) ||
            hit.t_step[1] != t1 || hit.t_step[0] < run->t0 || !isfinite(hit.value))
            fuzz_fail("grn_sim_advance_to_event: hit %zu at %.17g in [%.17g, %.17g], now %.17g, "
                      "value %g",
                      hit.event, hit.t, hit.t_step[0], hit.t_step[1], t1, hit.value);
        check_finite_state(run, "grn_sim_advance_to_event");
    } else if (hit.t != FUZZ_UNSET || hit.value != FUZZ_UNSET) {
        fuzz_fail("grn_sim_advance_to_event wrote its hit on failure");
    }
    if (rc == GRN_ENOEVENT && t1 != t_limit)
        fuzz_fail("grn_sim_advance_to_event = GRN_ENOEVENT at %.17g, not at t_limit %.17g", t1,
                  t_limit);
    if (rc == GRN_EUNSTABLE)
        run->unstable = 1;
    spend(run, 100);
}

/* An observer of a stepping call: called once per stride steps, or up to
 * its stop. */
typedef struct fuzz_observer {
    unsigned long long calls, stop_at;
} fuzz_observer;

static int fuzz_observe(void *ctx, const grn_sim *sim)
{
    (void)sim;
    fuzz_observer *o = ctx;
    return ++o->calls == o->stop_at ? GRN_OBSERVER_STOP : GRN_OK;
}

static void op_observe(fuzz_input *in, sim_run *run)
{
    fuzz_observer o = {0, fuzz_byte(in) % 8};
    grn_observer spec = GRN_OBSERVER_INIT;
    spec.step = fuzz_observe;
    spec.ctx = &o;
    spec.stride = fuzz_byte(in) % 5; /* 0: refused */
    size_t id;
    int rc = grn_sim_add_observer(run->sim, &spec, &id);
    FUZZ_EXPECT("grn_sim_add_observer", rc, GRN_OK, GRN_EINVAL, GRN_ENOMEM);
    if (rc != GRN_OK)
        return;
    const unsigned long long steps = 1 + fuzz_byte(in) % 40;
    rc = grn_sim_step(run->sim, steps);
    FUZZ_EXPECT("grn_sim_step", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK) {
        const unsigned long long due = steps / spec.stride;
        const unsigned long long want = o.stop_at && o.stop_at <= due ? o.stop_at : due;
        if (o.calls != want)
            fuzz_fail("an observer of stride %zu, stop at %llu, was called %llu times in %llu steps",
                      spec.stride, o.stop_at, o.calls, steps);
    }
    if (rc == GRN_EUNSTABLE)
        run->unstable = 1;
    if (grn_sim_remove_observer(run->sim, id) != GRN_OK)
        fuzz_fail("grn_sim_remove_observer failed on an attached observer");
    spend(run, steps);
}

static void op_set_dt(fuzz_input *in, sim_run *run)
{
    double dt = (fuzz_byte(in) & 1) ? fuzz_double(in, run->dt) : fuzz_near(in, run->dt);
    int rc = grn_sim_set_dt(run->sim, dt);
    FUZZ_EXPECT("grn_sim_set_dt", rc, GRN_OK, GRN_EINVAL);
    if (rc != GRN_OK)
        return;
    if (!(isfinite(dt) && dt > 0))
        fuzz_fail("grn_sim_set_dt accepted %g", dt);
    double got;
    grn_sim_dt(run->sim, &got);
    if (got != dt)
        fuzz_fail("grn_sim_set_dt(%.17g) reads back %.17g", dt, got);
}

static void op_reset(fuzz_input *in, sim_run *run)
{
    if (fuzz_byte(in) >= 40)
        return; /* resets are rare, so that state builds up */
    if (grn_sim_reset(run->sim) != GRN_OK)
        fuzz_fail("grn_sim_reset failed");
    run->unstable = 0;
}

static void check_grain_energies(const sim_run *run, double total)
{
    double *energies = malloc(run->n_grains * sizeof *energies);
    if (energies == NULL)
        return;
    int rc = grn_probe_grain_energies(run->sim, energies);
    if (rc != GRN_OK)
        fuzz_fail("grn_probe_grain_energies = %s where grn_probe_energy succeeded",
                  grn_status_name(rc));
    double sum = 0;
    for (size_t g = 0; g < run->n_grains; g++)
        sum += energies[g];
    free(energies);
    if (fabs(sum - total) > 1e-9 * total + 1e-300)
        fuzz_fail("grain energies add up to %.17g, the total is %.17g", sum, total);
}

static void op_energy(sim_run *run)
{
    double kinetic = FUZZ_UNSET, potential = FUZZ_UNSET;
    int rc = grn_probe_energy(run->sim, &kinetic, &potential);
    FUZZ_EXPECT("grn_probe_energy", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc != GRN_OK) {
        if (kinetic != FUZZ_UNSET || potential != FUZZ_UNSET)
            fuzz_fail("grn_probe_energy wrote its outputs on failure");
        return;
    }
    if (!isfinite(kinetic) || !isfinite(potential) || kinetic < 0 || potential < 0)
        fuzz_fail("grn_probe_energy: kinetic %g, potential %g", kinetic, potential);
    check_grain_energies(run, kinetic + potential);
    double error = FUZZ_UNSET;
    rc = grn_probe_energy_error(run->sim, &error);
    FUZZ_EXPECT("grn_probe_energy_error", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK && !(isfinite(error) && error >= 0))
        fuzz_fail("grn_probe_energy_error = %g", error);
}

static void op_partial_energies(fuzz_input *in, sim_run *run)
{
    double energy = FUZZ_UNSET;
    int rc = grn_probe_region_energy(run->sim, fuzz_index(in, run->network.n_regions), &energy);
    FUZZ_EXPECT("grn_probe_region_energy", rc, GRN_OK, GRN_ERANGE, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK && !(isfinite(energy) && energy >= 0))
        fuzz_fail("grn_probe_region_energy = %g", energy);
    size_t n = fuzz_byte(in) % 6, grains[6];
    for (size_t k = 0; k < n; k++)
        grains[k] = fuzz_index(in, run->n_grains);
    const size_t *grains_arg = fuzz_byte(in) == 9 ? NULL : grains;
    energy = FUZZ_UNSET;
    rc = grn_probe_grains_energy(run->sim, n, grains_arg, &energy);
    FUZZ_EXPECT("grn_probe_grains_energy", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_EUNSTABLE,
                GRN_ENOMEM);
    if (rc == GRN_OK && !(isfinite(energy) && energy >= 0))
        fuzz_fail("grn_probe_grains_energy = %g", energy);
    if (rc != GRN_OK && energy != FUZZ_UNSET)
        fuzz_fail("grn_probe_grains_energy wrote *energy on failure");
}

static void create_trace(fuzz_input *in, sim_run *run, uint8_t flags)
{
    size_t n = 1 + fuzz_byte(in) % 4, grains[4];
    for (size_t k = 0; k < n; k++)
        grains[k] = fuzz_index(in, run->n_grains);
    size_t n_arg = (flags & 2) ? 0 : n;
    unsigned every = (flags & 4) ? 0 : 1 + fuzz_byte(in) % 10;
    grn_probe *probe = FUZZ_NOT_NULL;
    int rc = grn_probe_trace_create(&probe, run->sim, n_arg, grains, every);
    FUZZ_EXPECT("grn_probe_trace_create", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOMEM,
                GRN_EUNSTABLE);
    if (rc != GRN_OK && probe != NULL)
        fuzz_fail("grn_probe_trace_create failed but left *probe not NULL");
    if (rc == GRN_OK)
        run->traces[run->n_traces++] = probe;
}

static void check_trace(const grn_probe *trace)
{
    size_t n_samples = 0, n_grains = 0;
    const double *t, *v, *u;
    if (grn_probe_trace_size(trace, &n_samples, &n_grains) != GRN_OK)
        fuzz_fail("grn_probe_trace_size of a trace failed");
    if (grn_probe_trace_data(trace, &t, &v, &u) != GRN_OK)
        fuzz_fail("grn_probe_trace_data of a trace failed");
    for (size_t s = 0; s < n_samples; s++) {
        if (!isfinite(t[s]))
            fuzz_fail("trace sample %zu at time %g", s, t[s]);
        for (size_t k = 0; k < 2 * n_grains; k++)
            if (!isfinite(v[s * 2 * n_grains + k]) || !isfinite(u[s * 2 * n_grains + k]))
                fuzz_fail("trace sample %zu is not finite", s);
    }
    if (grn_probe_gap_events(trace, NULL, NULL, NULL, NULL) != GRN_EINVAL)
        fuzz_fail("grn_probe_gap_events accepted a trace probe");
}

static void op_trace(fuzz_input *in, sim_run *run)
{
    uint8_t flags = fuzz_byte(in);
    if (run->n_traces < MAX_TRACES && (flags & 1)) {
        create_trace(in, run, flags);
        return;
    }
    if (run->n_traces == 0)
        return;
    grn_probe *trace = run->traces[fuzz_byte(in) % run->n_traces];
    check_trace(trace);
    if (flags & 2)
        grn_probe_trace_clear(trace);
    if ((flags & 12) == 12) {
        int k = fuzz_byte(in) % run->n_traces;
        grn_probe_destroy(run->traces[k]);
        run->traces[k] = run->traces[--run->n_traces];
    }
}

static void create_gaps(fuzz_input *in, sim_run *run)
{
    size_t n = 1 + fuzz_byte(in) % 4, contacts[4];
    for (size_t k = 0; k < n; k++)
        contacts[k] = fuzz_index(in, run->network.n_contacts);
    grn_probe *probe = FUZZ_NOT_NULL;
    int rc = grn_probe_gaps_create(&probe, run->sim, n, contacts);
    FUZZ_EXPECT("grn_probe_gaps_create", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOMEM);
    if (rc != GRN_OK && probe != NULL)
        fuzz_fail("grn_probe_gaps_create failed but left *probe not NULL");
    if (rc == GRN_OK)
        run->gaps = probe;
}

static void op_gaps(fuzz_input *in, sim_run *run)
{
    if (run->gaps == NULL) {
        create_gaps(in, run);
        return;
    }
    size_t n_events;
    const double *t;
    const size_t *contacts;
    const int *closing;
    if (grn_probe_gap_events(run->gaps, &n_events, &t, &contacts, &closing) != GRN_OK)
        fuzz_fail("grn_probe_gap_events of a gap probe failed");
    for (size_t k = 0; k < n_events; k++) {
        if (!isfinite(t[k]))
            fuzz_fail("gap event %zu at time %g", k, t[k]);
        if (contacts[k] >= run->network.n_contacts)
            fuzz_fail("gap event %zu on contact %zu of %zu", k, contacts[k],
                      run->network.n_contacts);
    }
    if (grn_probe_trace_size(run->gaps, NULL, NULL) != GRN_EINVAL)
        fuzz_fail("grn_probe_trace_size accepted a gap probe");
    if (fuzz_byte(in) & 1) {
        grn_probe_destroy(run->gaps);
        run->gaps = NULL;
    }
}

static void op_getters(fuzz_input *in, sim_run *run)
{
    size_t awake = 0;
    if (grn_sim_awake_count(run->sim, &awake) != GRN_OK || awake > run->n_dof)
        fuzz_fail("grn_sim_awake_count: %zu awake of %zu degrees of freedom", awake, run->n_dof);
    double junction = FUZZ_UNSET;
    int rc = grn_sim_junction_displacement(run->sim, &junction);
    FUZZ_EXPECT("grn_sim_junction_displacement", rc, GRN_OK, GRN_EUNSTABLE);
    if (rc == GRN_OK && !(isfinite(junction) && junction >= 0))
        fuzz_fail("grn_sim_junction_displacement = %g", junction);
    int is_junction = 5;
    rc = grn_sim_is_junction(run->sim, fuzz_index(in, run->n_grains), &is_junction);
    FUZZ_EXPECT("grn_sim_is_junction", rc, GRN_OK, GRN_ERANGE);
    if (rc != GRN_OK && is_junction != 5)
        fuzz_fail("grn_sim_is_junction wrote its output on failure");
    grn_integrator_stats stats;
    grn_sim_stats(run->sim, &stats);
    const grn_integrator_type *type = NULL;
    grn_sim_integrator(run->sim, &type);
    if (type == NULL)
        fuzz_fail("grn_sim_integrator gave NULL");
    grn_model model;
    grn_sim_model(run->sim, &model);
    if (model != run->opts.model)
        fuzz_fail("grn_sim_model gives %d, created with %d", (int)model, (int)run->opts.model);
    check_finite_state(run, "getters");
    const char *message = grn_sim_last_error(run->sim);
    if (message == NULL || strlen(message) > 255)
        fuzz_fail("grn_sim_last_error: NULL or longer than 255 characters");
}

static void op_strike_chain(fuzz_input *in, sim_run *run)
{
    size_t chain = fuzz_index(in, run->network.n_chains);
    double vimp = (fuzz_byte(in) & 1) ? fuzz_double(in, 1.0) : fuzz_near(in, 1.0);
    int rc = grn_sim_strike_chain(run->sim, chain, vimp);
    FUZZ_EXPECT("grn_sim_strike_chain", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ESTATE);
    if (rc == GRN_OK && !(isfinite(vimp) && vimp > 0))
        fuzz_fail("grn_sim_strike_chain accepted vimp %g", vimp);
    if (rc == GRN_OK && run->unstable)
        fuzz_fail("grn_sim_strike_chain accepted on an unstable simulation");
}

static void op_strike_yjunction(fuzz_input *in, sim_run *run)
{
    if (!run->network.has_y)
        return;
    grn_yjunction_scene scene = (grn_yjunction_scene)(fuzz_byte(in) % 4); /* 3 is no scene */
    double vimp = fuzz_near(in, 1.0);
    int rc = grn_yjunction_strike(run->sim, &run->network.layout, scene, vimp);
    FUZZ_EXPECT("grn_yjunction_strike", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ESTATE,
                GRN_EUNSTABLE);
    if (rc == GRN_OK && (run->unstable || scene > 2))
        fuzz_fail("grn_yjunction_strike accepted scene %d (unstable %d)", (int)scene,
                  run->unstable);
}

/* A load on a grain, or a body force. */
static void op_load(fuzz_input *in, sim_run *run)
{
    size_t g = fuzz_index(in, run->n_grains);
    double f[2];
    fuzz_vector(in, run, g, f);
    const int body = fuzz_byte(in) & 1;
    int rc = body ? grn_sim_set_body_force(run->sim, f) : grn_sim_set_force(run->sim, g, f);
    FUZZ_EXPECT("grn_sim_set_force/body_force", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ESTATE);
    if (rc == GRN_OK && !(isfinite(f[0]) && isfinite(f[1])))
        fuzz_fail("grn_sim_set_force accepted {%g, %g}", f[0], f[1]);
    if (rc == GRN_OK && run->unstable)
        fuzz_fail("grn_sim_set_force accepted on an unstable simulation");
}

/* A drive of a grain (only fixed grains and walls take one). */
static void op_drive(fuzz_input *in, sim_run *run)
{
    size_t g = fuzz_index(in, run->n_grains);
    grn_drive d = GRN_DRIVE_INIT;
    uint8_t flags = fuzz_byte(in);
    d.kind = (grn_drive_kind)(1 + flags % 2);
    d.amplitude = (flags & 4) ? fuzz_double(in, 1e-7) : fuzz_near(in, 1e-7);
    d.omega = (flags & 8) ? fuzz_double(in, 1e5) : fuzz_near(in, 1e5);
    d.duration = (flags & 8) ? fuzz_double(in, 1e-5) : fuzz_near(in, 1e-5);
    if (flags & 16)
        fuzz_vector(in, run, g, d.direction);
    grn_grain_kind kind = GRN_GRAIN_FREE;
    grn_network_grain_kind(run->network.net, g, &kind);
    int rc = grn_sim_drive(run->sim, g, (flags & 32) ? NULL : &d);
    FUZZ_EXPECT("grn_sim_drive", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOMEM, GRN_ESTATE);
    if (rc == GRN_OK && kind == GRN_GRAIN_FREE)
        fuzz_fail("grn_sim_drive accepted free grain %zu", g);
}

/* The ledger and the force on a grain: finite, and the ledger's parts add up. */
static void op_ledger(fuzz_input *in, sim_run *run)
{
    grn_ledger l;
    int rc = grn_sim_ledger(run->sim, &l);
    FUZZ_EXPECT("grn_sim_ledger", rc, GRN_OK, GRN_ENOMEM, GRN_EUNSTABLE);
    if (rc == GRN_OK &&
        !(isfinite(l.kinetic) && isfinite(l.elastic) && isfinite(l.dissipated) &&
          isfinite(l.work) && l.kinetic >= 0 && l.elastic >= 0 && l.dissipated >= -1e-300))
        fuzz_fail("grn_sim_ledger: kinetic %g elastic %g dissipated %g work %g", l.kinetic,
                  l.elastic, l.dissipated, l.work);
    double F[2] = {FUZZ_UNSET, FUZZ_UNSET};
    size_t g = fuzz_index(in, run->n_grains);
    rc = grn_sim_body_force(run->sim, g, F);
    FUZZ_EXPECT("grn_sim_body_force", rc, GRN_OK, GRN_ERANGE, GRN_EUNSTABLE);
    if (rc != GRN_OK && (F[0] != FUZZ_UNSET || F[1] != FUZZ_UNSET))
        fuzz_fail("grn_sim_body_force wrote its output on failure");
}

static void run_call(fuzz_input *in, sim_run *run)
{
    const uint8_t byte = fuzz_byte(in);
    /* the top 16 byte values reach the loads, drives and ledger */
    uint8_t op = byte >= 240 ? (uint8_t)(16 + byte % 3) : byte % 16;
    grn_sim_time(run->sim, &run->t0);
    grn_sim_dt(run->sim, &run->dt);
    /* an adaptive step may grow without bound while nothing moves:
       time budgets are counted in steps of the first one */
    if (is_adaptive(run->sim) && run->dt > run->opts.dt)
        run->dt = run->opts.dt;
    switch (op) {
    case 0: op_set_state(in, run, 0); break;
    case 1: op_set_state(in, run, 1); break;
    case 2:
    case 3: op_step(in, run); break;
    case 4: op_advance_to(in, run); break;
    case 5: op_advance_to_peak(in, run); break;
    case 6: op_set_dt(in, run); break;
    case 7: op_reset(in, run); break;
    case 8: op_energy(run); break;
    case 9: op_partial_energies(in, run); break;
    case 10: op_trace(in, run); break;
    case 11: op_gaps(in, run); break;
    case 12: op_getters(in, run); break;
    case 13: op_strike_chain(in, run); break;
    case 14: op_strike_yjunction(in, run); break;
    case 15: (fuzz_byte(in) & 1) ? op_advance_to_event(in, run) : op_observe(in, run); break;
    case 16: op_load(in, run); break;
    case 17: op_drive(in, run); break;
    case 18: op_ledger(in, run); break;
    default: op_long_step(in, run); break;
    }
}

static int create_sim(fuzz_input *in, sim_run *run)
{
    run->opts = (grn_sim_options)GRN_SIM_OPTIONS_INIT;
    read_options(in, &run->opts);
    run->sim = FUZZ_NOT_NULL;
    int rc = grn_sim_create(&run->sim, run->network.net, &run->opts);
    FUZZ_EXPECT("grn_sim_create", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_ENOMEM,
                GRN_EUNSUPPORTED);
    if (rc != GRN_OK) {
        if (run->sim != NULL)
            fuzz_fail("grn_sim_create failed but left *sim not NULL");
        return -1;
    }
    check_accepted_options(&run->opts);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_input in = {data, size, 0};
    sim_run run;
    memset(&run, 0, sizeof run);
    int sane = fuzz_byte(&in) & 1;
    if (fuzz_build_network(&in, &run.network, sane) != 0)
        return 0;
    if (create_sim(&in, &run) != 0) {
        grn_network_destroy(run.network.net);
        return 0;
    }
    /* the simulation holds a copy: changing the network must not matter */
    const double far[2] = {1, 1};
    grn_network_add_grain(run.network.net, 1.0, 1.0, far, NULL, NULL);

    grn_sim_grain_count(run.sim, &run.n_grains);
    grn_sim_dof_count(run.sim, &run.n_dof);
    if (run.n_grains != run.network.n_grains)
        fuzz_fail("the simulation has %zu grains, its network %zu", run.n_grains,
                  run.network.n_grains);
    run.budget = run.n_grains > 60 ? 800 : 3000;
    for (int calls = 0; fuzz_has_more(&in) && calls < MAX_CALLS; calls++)
        run_call(&in, &run);
    grn_sim_destroy(run.sim); /* and the probes still attached */
    grn_network_destroy(run.network.net);
    return 0;
}
