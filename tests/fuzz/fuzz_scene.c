/*
 * Fuzz target: the Y junction and its measurement. Optionally the theory and
 * step-size formulas first (fuzz_theory.c); then a fuzzed Y built by
 * grn_yjunction_build(), its layout read back and sometimes tampered with,
 * its time unit, and the paper's protocol run on it by grn_scene_measure()
 * and grn_scene_measure_sim() with fuzzed scene options, then the
 * transmission measurement (grn_transmission_measure()) on the same
 * simulation with fuzzed chains, ports and windows. Checked: documented
 * statuses only; a failed call writes neither its result nor its layout; the
 * failure message is non-empty, NUL-terminated and within its buffer, and
 * empty on success; an accepted measurement gives finite values in range.
 */
#include "fuzz_check.h"
#include "fuzz_input.h"
#include "fuzz_theory.h"

#include <granular/granular.h>

#include <math.h>
#include <string.h>

enum { MAX_PROTOCOL_STEPS = 20000, MESSAGE_SIZE = 64 };

static const double UNIT_MASS = 0.5e-3;

static void fuzz_y_law(fuzz_input *in, grn_force_law *law)
{
    uint8_t kind = fuzz_byte(in) % 4;
    double k = fuzz_near(in, GRN_PAPER_HERTZ_K);
    if (kind == 0) {
        grn_force_law_hertz(k, law);
    } else if (kind == 1) {
        grn_force_law_power(k, 1.0 + (double)(fuzz_byte(in) % 12) / 4.0, law);
    } else if (kind == 2) {
        grn_force_law_linear(1e7 * (0.5 + (double)fuzz_byte(in) / 64.0), law);
    } else {
        law->type = NULL; /* the default law with an unchecked constant */
        law->params[0] = fuzz_double(in, GRN_PAPER_HERTZ_K);
    }
}

static void read_y_options(fuzz_input *in, grn_yjunction_options *yo, uint8_t flags)
{
    yo->n_main = 1 + fuzz_byte(in) % 24;
    yo->n_branch = 1 + fuzz_byte(in) % 24;
    yo->alpha_deg = (flags & 1) ? fuzz_double(in, 45.0)
                                : 30.0 + (double)fuzz_byte(in) * (60.0 / 255.0);
    if (flags & 2)
        yo->mass = fuzz_double(in, UNIT_MASS);
    if (flags & 4)
        yo->branch_mass = fuzz_near(in, UNIT_MASS);
    if (flags & 8)
        yo->diameter = fuzz_double(in, 5e-3);
    if (flags & 16)
        fuzz_y_law(in, &yo->law);
    yo->branch_contact = (flags & 32) != 0;
}

/* @return the network, or NULL when the build failed or built the paper's Y (slow to measure) */
static grn_network *build_y(fuzz_input *in, grn_yjunction_options *yo,
                            grn_yjunction_layout *layout)
{
    uint8_t flags = fuzz_byte(in);
    read_y_options(in, yo, flags);
    int paper_y = (flags & 64) && (flags & 128); /* NULL options: the paper's 50-grain chains */
    *layout = (grn_yjunction_layout)GRN_YJUNCTION_LAYOUT_INIT;
    if (flags == 0xff)
        layout->struct_size = 1;
    grn_yjunction_layout untouched;
    memcpy(&untouched, layout, sizeof untouched);
    grn_network *net = FUZZ_NOT_NULL;
    int rc = grn_yjunction_build(&net, paper_y ? NULL : yo, layout);
    FUZZ_EXPECT("grn_yjunction_build", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_EVERSION,
                GRN_ENOMEM);
    if (rc != GRN_OK) {
        if (net != NULL)
            fuzz_fail("grn_yjunction_build failed but left *net not NULL");
        if (!fuzz_same_bytes(layout, &untouched, sizeof *layout))
            fuzz_fail("grn_yjunction_build wrote *layout on failure");
        return NULL;
    }
    if (paper_y) {
        grn_network_destroy(net);
        return NULL;
    }
    if (!(yo->alpha_deg >= 30 && yo->alpha_deg < 90))
        fuzz_fail("grn_yjunction_build accepted alpha_deg %g", yo->alpha_deg);
    return net;
}

static void check_layout_grains(fuzz_input *in, const grn_network *net,
                                const grn_yjunction_layout *layout)
{
    size_t n_grains;
    grn_network_grain_count(net, &n_grains);
    for (int c = 0; c < GRN_YJUNCTION_CHAINS + 1; c++) { /* and one chain that is not there */
        size_t g = SIZE_MAX;
        size_t i = fuzz_index(in, c < GRN_YJUNCTION_CHAINS ? layout->n[c] : 3);
        int rc = grn_yjunction_grain(layout, (grn_yjunction_chain)c, i, &g);
        FUZZ_EXPECT("grn_yjunction_grain", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE);
        if (rc == GRN_OK && g >= n_grains)
            fuzz_fail("grn_yjunction_grain gave grain %zu of %zu", g, n_grains);
        if (rc != GRN_OK && g != SIZE_MAX)
            fuzz_fail("grn_yjunction_grain wrote *grain on failure");
    }
}

/* Sometimes break the layout, so that it no longer describes the network. */
static void tamper_layout(fuzz_input *in, grn_yjunction_layout *layout)
{
    uint8_t how = fuzz_byte(in);
    if (how >= 24)
        return;
    /* each value is read before the chain it goes to */
    switch (how % 8) {
    case 0: {
        uint8_t shift = fuzz_byte(in);
        layout->first[fuzz_byte(in) % 3] += shift;
        break;
    }
    case 1: {
        uint8_t more = fuzz_byte(in);
        layout->n[fuzz_byte(in) % 3] += more;
        break;
    }
    case 2: {
        size_t chain = fuzz_index(in, 3);
        layout->chain[fuzz_byte(in) % 3] = chain;
        break;
    }
    case 3: layout->junction = fuzz_index(in, 3); break;
    case 4: {
        double mass = fuzz_double(in, 1e-3);
        layout->mass[fuzz_byte(in) % 3] = mass;
        break;
    }
    case 5: layout->law.params[0] = fuzz_double(in, 1e11); break;
    case 6: layout->diameter = fuzz_double(in, 5e-3); break;
    default: layout->n[fuzz_byte(in) % 3] = 0; break;
    }
}

static int scene_tau(const grn_yjunction_layout *layout, double vimp, double *tau)
{
    *tau = FUZZ_UNSET;
    int rc = grn_scene_tau(layout, vimp, tau);
    FUZZ_EXPECT("grn_scene_tau", rc, GRN_OK, GRN_EINVAL, GRN_EUNSUPPORTED);
    if (rc == GRN_OK && !(isfinite(*tau) && *tau > 0))
        fuzz_fail("grn_scene_tau = GRN_OK with %g", *tau);
    return rc;
}

static void read_scene_options(fuzz_input *in, grn_scene_options *so,
                               const grn_yjunction_options *yo, double vimp, int tau_rc,
                               double tau)
{
    uint8_t flags = fuzz_byte(in);
    so->scene = (grn_yjunction_scene)(fuzz_byte(in) % 4);
    so->vimp = vimp;
    so->model = (grn_scene_model)(fuzz_byte(in) % 4);
    size_t n_types = grn_integrator_type_count();
    uint8_t type_index = fuzz_byte(in) % (n_types + 2);
    so->integrator = NULL;
    if (type_index < n_types)
        grn_integrator_type_at(type_index, &so->integrator);
    double dt_over_tau = 0.02 + (double)fuzz_byte(in) / 255.0 * 0.3;
    so->dt = tau_rc == GRN_OK ? dt_over_tau * tau : 1e-9;
    if (flags & 1)
        so->dt = fuzz_double(in, so->dt);
    size_t n_min = yo->n_main < yo->n_branch ? yo->n_main : yo->n_branch;
    so->timing_grain = (flags & 2) ? fuzz_index(in, n_min)
                                   : 1 + fuzz_byte(in) % (n_min > 2 ? n_min - 2 : 1);
    so->lead_grains = (flags & 4) ? fuzz_index(in, n_min)
                                  : so->timing_grain + 1 + fuzz_byte(in) % 3;
    so->settle_tau = (flags & 8) ? fuzz_double(in, 20.0) : 5.0 + (double)(fuzz_byte(in) % 40);
    so->drift_tau = (flags & 16) ? fuzz_double(in, 2.0) : 1.0 + (double)(fuzz_byte(in) % 4);
    so->auto_threshold = (flags & 32) ? fuzz_double(in, 1e-3) : fuzz_near(in, 1e-3);
    so->sleep = fuzz_byte(in) % 2;
    if (flags == 0xff)
        so->sleep = 3;
    if (flags == 0xfe)
        so->struct_size = 9;
}

/* Roughly the steps of the protocol: the wave's way to the timing grain, then settling. */
static double protocol_steps(const grn_scene_options *so, double tau, double dt)
{
    double settle = isfinite(so->settle_tau) ? so->settle_tau : 0;
    return (10.0 * (double)(so->timing_grain + 1) + settle) * tau / dt;
}

/* @return 0 if the measurement is cheap enough to run (perhaps after making dt cheap) */
static int bound_work(grn_scene_options *so, int tau_rc, double tau)
{
    int dt_valid = isfinite(so->dt) && so->dt > 0;
    if (tau_rc == GRN_OK && dt_valid) {
        if (protocol_steps(so, tau, so->dt) > MAX_PROTOCOL_STEPS || !(so->settle_tau < 200))
            return -1;
    } else if (tau_rc != GRN_OK && dt_valid && (so->dt < 1e-8 || !(so->settle_tau < 200))) {
        so->dt = 1e-6; /* the measurement fails on the layout's tau: keep it cheap */
    }
    return 0;
}

static void check_message(int rc, const char *message, size_t size, size_t buffer_size)
{
    if (rc != GRN_OK && size > 1 && message[0] == '\0')
        fuzz_fail("grn_scene_measure failed (%s) with an empty message", grn_status_name(rc));
    if (size > 0) {
        if (memchr(message, '\0', size) == NULL)
            fuzz_fail("grn_scene_measure: message not NUL-terminated within %zu bytes", size);
        if (rc == GRN_OK && message[0] != '\0')
            fuzz_fail("grn_scene_measure succeeded with message \"%s\"", message);
    }
    for (size_t k = size; k < buffer_size; k++)
        if (message[k] != 'X')
            fuzz_fail("grn_scene_measure wrote past message_size %zu", size);
}

static void check_result(const grn_scene_result *res, const grn_scene_options *so)
{
    const double fields[] = {
        res->gamma_t,        res->gamma_r,        res->gamma_j,
        res->gamma_r_direct, res->e_incident,     res->e_striker,
        res->leading_fraction,
        res->e_chain[0],     res->e_chain[1],     res->e_chain[2],
        res->e_junction,     res->energy_error,   res->junction_disp_over_d,
        res->linearisation_error,
        res->z_wave,         res->gamma_t_drift,  res->tail_exchange,
        res->far_end_fraction,
        res->tau,            res->t0,             res->t_end,
        res->auto_axial_error,
        res->approaching_fraction,
    };
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++)
        if (!isfinite(fields[k]))
            fuzz_fail("grn_scene_measure: result field %zu is %g", k, fields[k]);
    if (!(so->scene <= 2))
        fuzz_fail("grn_scene_measure accepted scene %d", (int)so->scene);
    if (res->runs < 1 || res->runs > 2)
        fuzz_fail("grn_scene_measure: %u runs", res->runs);
    if (!(res->e_incident > 0))
        fuzz_fail("grn_scene_measure: incident energy %g", res->e_incident);
    if (!(res->t_end > res->t0))
        fuzz_fail("grn_scene_measure: t_end %g <= t0 %g", res->t_end, res->t0);
}

static void measure(fuzz_input *in, const grn_network *net, const grn_yjunction_layout *layout,
                    const grn_scene_options *so)
{
    grn_scene_result res = GRN_SCENE_RESULT_INIT;
    if (fuzz_byte(in) == 5)
        res.struct_size = 7;
    grn_scene_result untouched;
    memcpy(&untouched, &res, sizeof untouched);
    char message[MESSAGE_SIZE];
    size_t message_size = fuzz_byte(in) % 3 == 0 ? (size_t)(fuzz_byte(in) % 8) : sizeof message;
    memset(message, 'X', sizeof message);
    int rc = grn_scene_measure(net, layout, so, &res, message, message_size);
    FUZZ_EXPECT("grn_scene_measure", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_EDOMAIN,
                GRN_EUNSTABLE, GRN_ENOEVENT, GRN_EUNSUPPORTED, GRN_ENOMEM, GRN_ERANGE);
    check_message(rc, message, message_size, sizeof message);
    if (rc != GRN_OK && !fuzz_same_bytes(&res, &untouched, sizeof res))
        fuzz_fail("grn_scene_measure wrote *out on failure (%s)", grn_status_name(rc));
    if (rc == GRN_OK)
        check_result(&res, so);
}

/* The transmission measurement (transmission.h) on the same simulation, with
 * fuzzed chains, ports, tolerances and windows; a cap of at most 20 tau keeps
 * it cheap. */
static void transmission_on(fuzz_input *in, grn_sim *sim, const grn_network *net,
                            const grn_yjunction_layout *layout, double vimp)
{
    grn_transmission_options o = GRN_TRANSMISSION_OPTIONS_INIT;
    uint8_t flags = fuzz_byte(in);
    o.n_incident = 1 + fuzz_byte(in) % 2;
    for (size_t k = 0; k < o.n_incident; k++)
        o.incident[k] = (flags & 1) ? fuzz_index(in, 4) : layout->chain[fuzz_byte(in) % 3];
    o.n_ports = (flags & 2) ? fuzz_byte(in) % 18 : 1 + fuzz_byte(in) % 2;
    for (size_t k = 0; k < o.n_ports && k < GRN_TRANSMISSION_MAX_PORTS; k++)
        o.port[k] = (flags & 4) ? fuzz_index(in, 5) : layout->region[fuzz_byte(in) % 3];
    o.junction_region = (flags & 8) ? layout->junction_region : fuzz_index(in, 5);
    o.vimp = vimp;
    o.timing_grain = 1 + fuzz_byte(in) % 4;
    o.lead_grains = o.timing_grain + 1 + fuzz_byte(in) % 3;
    o.tolerance = (flags & 16) ? fuzz_double(in, 1e-5) : fuzz_near(in, 1e-3);
    o.window_tau = 1.0 + (double)(fuzz_byte(in) % 4);
    o.cap_tau = (flags & 32) ? fuzz_double(in, 10.0) : o.window_tau + (double)(fuzz_byte(in) % 12);
    o.check_tau = 0.25 + (double)(fuzz_byte(in) % 4) * 0.25;
    o.fixed_tau = (flags & 64) ? o.cap_tau : 0.0;
    if (flags == 0xff)
        o.launch = (grn_transmission_launch_kind)2;
    if (!(o.cap_tau <= 20.0) && isfinite(o.cap_tau))
        return; /* too long for a fuzz input */
    grn_transmission_result r = GRN_TRANSMISSION_RESULT_INIT;
    grn_transmission_result untouched;
    memcpy(&untouched, &r, sizeof r);
    int rc = grn_transmission_measure(sim, net, &o, &r);
    FUZZ_EXPECT("grn_transmission_measure", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_ERANGE,
                GRN_EDOMAIN, GRN_ENOEVENT, GRN_EUNSUPPORTED, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc != GRN_OK) {
        if (!fuzz_same_bytes(&r, &untouched, sizeof r))
            fuzz_fail("grn_transmission_measure wrote *out on failure (%s)", grn_status_name(rc));
        if (grn_sim_last_error(sim)[0] == '\0')
            fuzz_fail("grn_transmission_measure failed (%s) without a message",
                      grn_status_name(rc));
        return;
    }
    const double fields[] = {r.gamma_t, r.gamma_r, r.gamma_j, r.gamma_d, r.energy_error,
                             r.drift, r.approaching_fraction, r.far_end_fraction,
                             r.tail_exchange, r.e_incident, r.tau, r.t0, r.t_end, r.t_end_tau};
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++)
        if (!isfinite(fields[k]))
            fuzz_fail("grn_transmission_measure: result field %zu is %g", k, fields[k]);
    if (r.settled != (r.reasons == 0) || r.n_ports != o.n_ports || !(r.e_incident > 0.0))
        fuzz_fail("grn_transmission_measure: settled %d, reasons %u, %zu ports, E^I %g",
                  r.settled, r.reasons, r.n_ports, r.e_incident);
    if (!(r.t_end_tau <= o.cap_tau * (1.0 + 1e-9) + o.check_tau))
        fuzz_fail("grn_transmission_measure ran to %g tau past a cap of %g", r.t_end_tau,
                  o.cap_tau);
}

static void measure_on(fuzz_input *in, grn_sim *sim, const grn_yjunction_layout *layout,
                       const grn_scene_options *so)
{
    if (fuzz_byte(in) & 1)
        grn_sim_step(sim, 10); /* measure_sim resets the simulation first */
    grn_scene_result res = GRN_SCENE_RESULT_INIT;
    int rc = grn_scene_measure_sim(sim, layout, so, &res);
    FUZZ_EXPECT("grn_scene_measure_sim", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_EDOMAIN,
                GRN_EUNSTABLE, GRN_ENOEVENT, GRN_EUNSUPPORTED, GRN_ENOMEM, GRN_ERANGE);
    if (rc == GRN_OK && !(isfinite(res.gamma_t) && isfinite(res.gamma_r)))
        fuzz_fail("grn_scene_measure_sim: gamma_t %g, gamma_r %g", res.gamma_t, res.gamma_r);
    grn_yjunction_scene scene = (grn_yjunction_scene)(fuzz_byte(in) % 4);
    rc = grn_yjunction_strike(sim, layout, scene, fuzz_near(in, 1.0));
    FUZZ_EXPECT("grn_yjunction_strike", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ESTATE,
                GRN_EUNSTABLE);
}

static void measure_sim(fuzz_input *in, const grn_network *net,
                        const grn_yjunction_layout *layout, const grn_scene_options *so,
                        int tau_rc, double tau)
{
    if (!(fuzz_byte(in) & 1))
        return;
    grn_sim_options opts = GRN_SIM_OPTIONS_INIT;
    opts.model = (grn_model)(fuzz_byte(in) % 2);
    if (isfinite(so->dt) && so->dt > 0)
        opts.dt = so->dt;
    if (tau_rc != GRN_OK || !(protocol_steps(so, tau, opts.dt) < MAX_PROTOCOL_STEPS))
        return;
    grn_sim *sim;
    if (grn_sim_create(&sim, net, &opts) != GRN_OK)
        return;
    measure_on(in, sim, layout, so);
    transmission_on(in, sim, net, layout, so->vimp);
    grn_sim_destroy(sim);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_input in = {data, size, 0};
    uint8_t formulas = fuzz_byte(&in);
    if (formulas & 1)
        fuzz_quasiparticle(&in);
    if (formulas & 2)
        fuzz_stepsize(&in);

    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    grn_yjunction_layout layout;
    grn_network *net = build_y(&in, &yo, &layout);
    if (net == NULL)
        return 0;
    check_layout_grains(&in, net, &layout);
    tamper_layout(&in, &layout);
    double vimp = (fuzz_byte(&in) & 1) ? fuzz_double(&in, 1.0) : fuzz_near(&in, 1.0);
    double tau;
    int tau_rc = scene_tau(&layout, vimp, &tau);

    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    read_scene_options(&in, &so, &yo, vimp, tau_rc, tau);
    if (bound_work(&so, tau_rc, tau) == 0) {
        measure(&in, net, &layout, &so);
        measure_sim(&in, net, &layout, &so, tau_rc, tau);
    }
    grn_network_destroy(net);
    return 0;
}
