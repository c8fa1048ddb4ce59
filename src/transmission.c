/*
 * The transmission measurement over any network (transmission.h,
 * docs/transmission.md): launch, t0 and E^I, then the partition checked in
 * chunks of check_tau until it is steady, a far end or the striker's tail
 * spoils it, or the cap. Written on the public API alone.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "granular/chain.h"
#include "granular/probe.h"
#include "granular/stepsize.h"
#include "granular/transmission.h"
#include "internal.h"

/* Time allowed per grain for the wave to reach the timing grain, in tau (a
 * solitary wave needs about one tau per grain; this only bounds a run in
 * which no maximum comes). */
#define PEAK_TAU_PER_GRAIN 10.0

static const char *const reason_names[] = {"drifting", "approaching", "junction-held",
                                           "far-end",  "tail",        "energy-error"};

const char *grn_transmission_reason_name(unsigned reason)
{
    for (unsigned k = 0; k < sizeof reason_names / sizeof reason_names[0]; k++)
        if (reason == 1u << k)
            return reason_names[k];
    return NULL;
}

/* ---- validation ------------------------------------------------------------------- */

static int repeated(const size_t *v, size_t n)
{
    for (size_t a = 0; a < n; a++)
        for (size_t b = a + 1; b < n; b++)
            if (v[a] == v[b])
                return 1;
    return 0;
}

static int check_counts(grn_sim *sim, const grn_transmission_options *o)
{
    if (o->n_incident < 1 || o->n_incident > GRN_TRANSMISSION_MAX_INCIDENT)
        return grn_sim_set_error(sim, GRN_EINVAL, "need 1 to %d incident chains (got %zu)",
                                 GRN_TRANSMISSION_MAX_INCIDENT, o->n_incident);
    if (o->n_ports < 1 || o->n_ports > GRN_TRANSMISSION_MAX_PORTS)
        return grn_sim_set_error(sim, GRN_EINVAL, "need 1 to %d ports (got %zu)",
                                 GRN_TRANSMISSION_MAX_PORTS, o->n_ports);
    if (repeated(o->incident, o->n_incident) || repeated(o->port, o->n_ports))
        return grn_sim_set_error(sim, GRN_EINVAL, "an incident chain or a port is listed twice");
    if (o->launch != GRN_TRANSMISSION_LAUNCH_STRIKER &&
        o->launch != GRN_TRANSMISSION_LAUNCH_CALLBACK)
        return grn_sim_set_error(sim, GRN_EINVAL, "unknown launch kind %d", (int)o->launch);
    if (o->launch == GRN_TRANSMISSION_LAUNCH_CALLBACK && !o->launch_fn)
        return grn_sim_set_error(sim, GRN_EINVAL, "a callback launch needs launch_fn");
    return GRN_OK;
}

static int check_times(grn_sim *sim, const grn_transmission_options *o)
{
    if (!grn__positive(o->vimp))
        return grn_sim_set_error(sim, GRN_EINVAL, "impact speed must be finite and > 0 (got %g)",
                                 o->vimp);
    if (!grn__positive(o->tolerance))
        return grn_sim_set_error(sim, GRN_EINVAL, "tolerance must be finite and > 0 (got %g)",
                                 o->tolerance);
    if (!grn__positive(o->window_tau) || !grn__positive(o->cap_tau) ||
        !(o->cap_tau > o->window_tau))
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "need 0 < window_tau < cap_tau, finite (got %g and %g)",
                                 o->window_tau, o->cap_tau);
    if (!grn__positive(o->check_tau) || o->check_tau > o->window_tau)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "need 0 < check_tau <= window_tau, finite (got %g)",
                                 o->check_tau);
    if (!(o->fixed_tau == 0.0 || (isfinite(o->fixed_tau) && o->fixed_tau > o->window_tau)))
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "fixed_tau must be 0 or finite and > window_tau (got %g)",
                                 o->fixed_tau);
    if (!(o->tau == 0.0 || grn__positive(o->tau)))
        return grn_sim_set_error(sim, GRN_EINVAL, "tau must be 0 or finite and > 0 (got %g)",
                                 o->tau);
    return GRN_OK;
}

static int check_indices(grn_sim *sim, const grn_network *net, const grn_transmission_options *o)
{
    size_t chains, regions, grains_net, grains_sim;
    grn_sim_chain_count(sim, &chains);
    grn_network_region_count(net, &regions);
    grn_network_grain_count(net, &grains_net);
    grn_sim_grain_count(sim, &grains_sim);
    if (grains_net != grains_sim)
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "the network has %zu grains, the simulation %zu", grains_net,
                                 grains_sim);
    for (size_t k = 0; k < o->n_incident; k++) {
        size_t n = 0;
        if (o->incident[k] >= chains)
            return grn_sim_set_error(sim, GRN_ERANGE, "no chain %zu (the network has %zu)",
                                     o->incident[k], chains);
        grn_sim_chain(sim, o->incident[k], NULL, &n, NULL);
        if (!(o->timing_grain >= 1 && o->timing_grain < o->lead_grains && o->lead_grains <= n))
            return grn_sim_set_error(sim, GRN_EDOMAIN,
                                     "need 1 <= timing_grain (%zu) < lead_grains (%zu) <= %zu, "
                                     "the grains of incident chain %zu",
                                     o->timing_grain, o->lead_grains, n, o->incident[k]);
    }
    for (size_t k = 0; k < o->n_ports; k++)
        if (o->port[k] >= regions)
            return grn_sim_set_error(sim, GRN_ERANGE, "no region %zu (the network has %zu)",
                                     o->port[k], regions);
    if (o->junction_region != GRN_NONE && o->junction_region >= regions)
        return grn_sim_set_error(sim, GRN_ERANGE, "no junction region %zu (the network has %zu)",
                                 o->junction_region, regions);
    return GRN_OK;
}

static int check_args(grn_sim *sim, const grn_network *net, const grn_transmission_options *o,
                      const grn_transmission_result *out)
{
    if (!net || !o || !out)
        return grn_sim_set_error(sim, GRN_EINVAL, "NULL %s",
                                 !net ? "network" : !o ? "options" : "result");
    if (o->struct_size != sizeof *o)
        return grn_sim_set_error(sim, GRN_EVERSION, "grn_transmission_options size %zu, expected %zu",
                                 o->struct_size, sizeof *o);
    if (out->struct_size != sizeof *out)
        return grn_sim_set_error(sim, GRN_EVERSION, "grn_transmission_result size %zu, expected %zu",
                                 out->struct_size, sizeof *out);
    int rc = check_counts(sim, o);
    if (rc == GRN_OK)
        rc = check_times(sim, o);
    if (rc == GRN_OK)
        rc = check_indices(sim, net, o);
    return rc;
}

/* ---- the run's state ---------------------------------------------------------------- */

/* A contact with exactly one grain in the junction region. */
typedef struct edge {
    size_t i, j;
    double mu;         /* reduced mass, kg (one fixed grain: the other's mass) */
    double rsum;       /* r_i + r_j, m */
    double ri[2], rj[2]; /* reference positions, m */
} edge;

typedef struct run {
    grn_sim *sim;
    const grn_network *net;
    const grn_transmission_options *o;
    double tau;
    size_t n_grains;
    double *e;                 /* grain energies of the last snapshot */
    size_t inc_first[GRN_TRANSMISSION_MAX_INCIDENT], inc_n[GRN_TRANSMISSION_MAX_INCIDENT];
    size_t *far;               /* last grain of every chain that is not incident */
    size_t n_far;
    edge *edges;               /* contacts of the junction region with the rest */
    size_t n_edges;
    size_t n_shares;           /* ports, then reflection, junction, dissipated */
    double *hist;              /* ring of n_hist share vectors */
    double *inflow;            /* ring of n_hist (approaching, held junction energy) pairs */
    size_t n_hist, n_taken;
    double e_inc, e_rest, e_tail0, d0;
    double energy_error;
    int arrived;
    int tail_seen; /* the striker's tail came in past grain lead_grains */
    unsigned long long steps0; /* the integrator's steps after the reset */
    grn_ledger led;            /* of the last full check */
} run;

static void run_free(run *x)
{
    free(x->e);
    free(x->far);
    free(x->edges);
    free(x->hist);
    free(x->inflow);
}

static int is_incident(const run *x, size_t chain)
{
    for (size_t k = 0; k < x->o->n_incident; k++)
        if (x->o->incident[k] == chain)
            return 1;
    return 0;
}

static int setup_far_ends(run *x)
{
    size_t chains;
    grn_sim_chain_count(x->sim, &chains);
    x->far = malloc((chains ? chains : 1) * sizeof *x->far);
    if (!x->far)
        return GRN_ENOMEM;
    for (size_t c = 0; c < chains; c++) {
        size_t first, n;
        grn_sim_chain(x->sim, c, &first, &n, NULL);
        if (!is_incident(x, c) && n > 0)
            x->far[x->n_far++] = first + n - 1;
    }
    for (size_t k = 0; k < x->o->n_incident; k++)
        grn_sim_chain(x->sim, x->o->incident[k], &x->inc_first[k], &x->inc_n[k], NULL);
    return GRN_OK;
}

static int in_list(size_t g, size_t n, const size_t *v)
{
    for (size_t k = 0; k < n; k++)
        if (v[k] == g)
            return 1;
    return 0;
}

static void fill_edge(const run *x, size_t i, size_t j, edge *ed)
{
    double mi, mj, ri, rj;
    grn_sim_grain(x->sim, i, &mi, &ri, ed->ri);
    grn_sim_grain(x->sim, j, &mj, &rj, ed->rj);
    ed->i = i;
    ed->j = j;
    ed->rsum = ri + rj;
    ed->mu = isinf(mi) ? mj : isinf(mj) ? mi : mi * mj / (mi + mj);
}

/* The junction region's contacts with the rest of the network (walls
 * excluded: they take no part in the collisions at a junction). */
static int setup_edges(run *x)
{
    if (x->o->junction_region == GRN_NONE)
        return GRN_OK;
    size_t n_j, n_c;
    const size_t *jg;
    grn_network_region(x->net, x->o->junction_region, NULL, &n_j, &jg);
    grn_network_contact_count(x->net, &n_c);
    for (int pass = 0; pass < 2; pass++) {
        size_t n = 0;
        for (size_t c = 0; c < n_c; c++) {
            size_t i, j;
            grn_grain_kind ki, kj;
            grn_network_contact(x->net, c, &i, &j, NULL);
            grn_network_grain_kind(x->net, i, &ki);
            grn_network_grain_kind(x->net, j, &kj);
            if (in_list(i, n_j, jg) == in_list(j, n_j, jg) || ki == GRN_GRAIN_WALL ||
                kj == GRN_GRAIN_WALL)
                continue;
            if (pass == 1)
                fill_edge(x, i, j, &x->edges[n]);
            n++;
        }
        if (pass == 0 && !(x->edges = malloc((n ? n : 1) * sizeof *x->edges)))
            return GRN_ENOMEM;
        x->n_edges = n;
    }
    return GRN_OK;
}

static int setup(run *x)
{
    grn_sim_grain_count(x->sim, &x->n_grains);
    x->n_shares = x->o->n_ports + 3;
    double window_checks = ceil(x->o->window_tau / x->o->check_tau - 1e-9);
    x->n_hist = (size_t)window_checks + 1;
    x->e = malloc(x->n_grains * sizeof *x->e);
    x->hist = malloc(x->n_hist * x->n_shares * sizeof *x->hist);
    x->inflow = malloc(2 * x->n_hist * sizeof *x->inflow);
    if (!x->e || !x->hist || !x->inflow)
        return GRN_ENOMEM;
    int rc = setup_far_ends(x);
    return rc == GRN_OK ? setup_edges(x) : rc;
}

/* tau from the first incident chain's grain 1 and its first contact. */
static int find_tau(run *x)
{
    if (x->o->tau > 0.0) {
        x->tau = x->o->tau;
        return GRN_OK;
    }
    size_t n_c, a = x->inc_first[0], b = a + 1;
    grn_network_contact_count(x->net, &n_c);
    for (size_t c = 0; c < n_c; c++) {
        size_t i, j;
        grn_force_law law;
        grn_network_contact(x->net, c, &i, &j, &law);
        if ((i == a && j == b) || (i == b && j == a)) {
            double m;
            grn_sim_grain(x->sim, a, &m, NULL, NULL);
            int rc = grn_stepsize_tau(&law, m, x->o->vimp, &x->tau);
            return rc == GRN_OK ? GRN_OK
                                : grn_sim_set_error(x->sim, rc,
                                                    "no time unit for the incident chain's law "
                                                    "(%s): set tau", grn_strerror(rc));
        }
    }
    return grn_sim_set_error(x->sim, GRN_EINVAL,
                             "incident chain %zu has no contact between its grains 1 and 2",
                             x->o->incident[0]);
}

/* ---- energies ------------------------------------------------------------------------ */

static double sum_grains(const run *x, size_t first, size_t n)
{
    double s = 0.0;
    for (size_t g = first; g < first + n; g++)
        s += x->e[g];
    return s;
}

static double region_energy(const run *x, size_t region)
{
    size_t n;
    const size_t *g;
    grn_network_region(x->net, region, NULL, &n, &g);
    double s = 0.0;
    for (size_t k = 0; k < n; k++)
        s += x->e[g[k]];
    return s;
}

/* Energy of grains from..to (1-based, inclusive) of every incident chain. */
static double incident_energy(const run *x, size_t from, size_t to_or_zero)
{
    double s = 0.0;
    for (size_t k = 0; k < x->o->n_incident; k++) {
        size_t to = to_or_zero ? to_or_zero : x->inc_n[k];
        if (to >= from)
            s += sum_grains(x, x->inc_first[k] + from - 1, to - from + 1);
    }
    return s;
}

/* Closing junction contacts, open or closed: sum of 1/2 mu w^2 (w = dz/dt
 * > 0 of the exact overlap z: energy still going into the junction), and
 * whether any contact is closed (z > 0). */
static int junction_contacts(const run *x, double *approaching, int *any_closed)
{
    *approaching = 0.0;
    *any_closed = 0;
    for (size_t k = 0; k < x->n_edges; k++) {
        const edge *ed = &x->edges[k];
        double ui[2], uj[2], vi[2], vj[2];
        int rc = grn_sim_displacement(x->sim, ed->i, ui);
        if (rc == GRN_OK)
            rc = grn_sim_displacement(x->sim, ed->j, uj);
        if (rc == GRN_OK)
            rc = grn_sim_velocity(x->sim, ed->i, vi);
        if (rc == GRN_OK)
            rc = grn_sim_velocity(x->sim, ed->j, vj);
        if (rc != GRN_OK)
            return rc;
        const double r[2] = {ed->rj[0] + uj[0] - ed->ri[0] - ui[0],
                             ed->rj[1] + uj[1] - ed->ri[1] - ui[1]};
        const double dist = hypot(r[0], r[1]);
        /* dz/dt = -d|r|/dt = -(r / |r|).(v_j - v_i) */
        const double w = -(r[0] * (vj[0] - vi[0]) + r[1] * (vj[1] - vi[1])) / dist;
        if (ed->rsum - dist > 0.0)
            *any_closed = 1;
        if (w > 0.0)
            *approaching += 0.5 * ed->mu * w * w;
    }
    return GRN_OK;
}

/* Kinetic energy of grain lead_grains of the incident chains while it moves
 * toward the junction (v . axis < 0, the axis pointing from grain 1 to grain
 * n), J. The leading wave has passed it by t0 and a reflected wave moves it
 * away from the junction, so this is the striker's tail coming in. */
static int tail_inflow(const run *x, double *e)
{
    *e = 0.0;
    for (size_t k = 0; k < x->o->n_incident; k++) {
        const size_t g = x->inc_first[k] + x->o->lead_grains - 1;
        double v[2], axis[2], m;
        grn_sim_chain(x->sim, x->o->incident[k], NULL, NULL, axis);
        grn_sim_grain(x->sim, g, &m, NULL, NULL);
        int rc = grn_sim_velocity(x->sim, g, v);
        if (rc != GRN_OK)
            return rc;
        if (v[0] * axis[0] + v[1] * axis[1] < 0.0)
            *e += 0.5 * m * (v[0] * v[0] + v[1] * v[1]);
    }
    *e /= x->e_inc;
    return GRN_OK;
}

/* Energy on its way into the junction along the chains: for grains 2 ..
 * lead_grains of every chain that move toward the chain's start (v . axis
 * < 0) faster than their neighbour nearer the start, 1/2 mu w^2 with w
 * that closing speed, J. A wave running out of the junction moves its
 * grains away from it, and a chain drifting as a whole closes no gap; grain
 * 1 and the junction are junction_contacts()' part. */
static int inbound_energy(const run *x, double *e)
{
    size_t chains;
    grn_sim_chain_count(x->sim, &chains);
    *e = 0.0;
    for (size_t c = 0; c < chains; c++) {
        size_t first, n;
        double axis[2], v_near[2], m_near;
        grn_sim_chain(x->sim, c, &first, &n, axis);
        const size_t end = first + (n < x->o->lead_grains ? n : x->o->lead_grains);
        int rc = grn_sim_velocity(x->sim, first, v_near);
        grn_sim_grain(x->sim, first, &m_near, NULL, NULL);
        for (size_t g = first + 1; g < end && rc == GRN_OK; g++) {
            double v[2], m;
            rc = grn_sim_velocity(x->sim, g, v);
            grn_sim_grain(x->sim, g, &m, NULL, NULL);
            const double along = v[0] * axis[0] + v[1] * axis[1];
            const double w = (v_near[0] - v[0]) * axis[0] + (v_near[1] - v[1]) * axis[1];
            if (along < 0.0 && w > 0.0)
                *e += 0.5 * m * m_near / (m + m_near) * w * w;
            v_near[0] = v[0];
            v_near[1] = v[1];
            m_near = m;
        }
        if (rc != GRN_OK)
            return rc;
    }
    return GRN_OK;
}

/* What one check sees. */
typedef struct check {
    double *shares; /* into the history ring */
    double approaching, far_end, tail, junction;
    double tail_inflow; /* tail_inflow() over E^I */
    int junction_closed;
} check;

/* Grain energies and, when `full`, the ledger: its dissipation and its
 * closure, the energy error grn_probe_energy_error() reports (both cost a
 * pass over the network, so checks between full ones keep the last D). */
static int take_snapshot(run *x, int full)
{
    int rc = grn_probe_grain_energies(x->sim, x->e);
    if (rc == GRN_OK && full)
        rc = grn_sim_ledger(x->sim, &x->led);
    if (rc == GRN_OK && full && fabs(x->led.closure) > x->energy_error)
        x->energy_error = fabs(x->led.closure);
    return rc;
}

static int measure_check(run *x, check *c, int full)
{
    int rc = take_snapshot(x, full);
    if (rc == GRN_OK)
        rc = junction_contacts(x, &c->approaching, &c->junction_closed);
    if (rc != GRN_OK)
        return rc;
    const grn_transmission_options *o = x->o;
    double *s = c->shares = x->hist + (x->n_taken % x->n_hist) * x->n_shares;
    double *flow = x->inflow + 2 * (x->n_taken % x->n_hist);
    x->n_taken++;
    double into = 0.0;
    for (size_t k = 0; k < o->n_ports; k++)
        into += s[k] = region_energy(x, o->port[k]) / x->e_inc;
    s[o->n_ports] = (incident_energy(x, 1, 0) - x->e_rest) / x->e_inc;
    c->junction = s[o->n_ports + 1] =
        o->junction_region == GRN_NONE ? 0.0 : region_energy(x, o->junction_region) / x->e_inc;
    s[o->n_ports + 2] = (x->led.dissipated - x->d0) / x->e_inc;
    double far = 0.0;
    for (size_t k = 0; k < x->n_far; k++)
        far += x->e[x->far[k]];
    c->far_end = far / x->e_inc;
    c->tail = (incident_energy(x, o->lead_grains + 1, 0) - x->e_tail0) / x->e_inc;
    rc = tail_inflow(x, &c->tail_inflow);
    if (rc != GRN_OK)
        return rc;
    double inbound;
    rc = inbound_energy(x, &inbound);
    if (rc != GRN_OK)
        return rc;
    c->approaching = (c->approaching + inbound) / x->e_inc;
    flow[0] = c->approaching;
    flow[1] = c->junction_closed ? c->junction : 0.0;
    /* the wave has reached the junction or a port: before that the partition
     * is steady without meaning anything */
    if (into + c->junction > o->tolerance)
        x->arrived = 1;
    if (c->tail_inflow > o->tolerance)
        x->tail_seen = 1;
    return GRN_OK;
}

/* Largest range of any share over the samples of the last window; INFINITY
 * while the ring does not yet span a window. */
static double window_drift(const run *x)
{
    if (x->n_taken < x->n_hist)
        return INFINITY;
    double drift = 0.0;
    for (size_t s = 0; s < x->n_shares; s++) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t h = 0; h < x->n_hist; h++) {
            double v = x->hist[h * x->n_shares + s];
            lo = v < lo ? v : lo;
            hi = v > hi ? v : hi;
        }
        drift = hi - lo > drift ? hi - lo : drift;
    }
    return drift;
}

/* Largest value of entry k of the inflow ring over the checks taken. */
static double window_max(const run *x, size_t k)
{
    const size_t n = x->n_taken < x->n_hist ? x->n_taken : x->n_hist;
    double m = 0.0;
    for (size_t h = 0; h < n; h++)
        m = x->inflow[2 * h + k] > m ? x->inflow[2 * h + k] : m;
    return m;
}

/* Reason bits that keep the run from being settled now: the partition moved
 * over the window, or at some check of the window energy was on its way
 * into the junction or held there in a closed contact. */
static unsigned open_reasons(const run *x, const check *c, double drift)
{
    const double tol = x->o->tolerance;
    unsigned r = 0;
    if (!(drift <= tol) || !x->arrived)
        r |= GRN_TRANSMISSION_DRIFTING;
    if (window_max(x, 0) > tol)
        r |= GRN_TRANSMISSION_APPROACHING;
    if (window_max(x, 1) > tol)
        r |= GRN_TRANSMISSION_JUNCTION_HELD;
    if (c->far_end > tol)
        r |= GRN_TRANSMISSION_FAR_END;
    if (x->tail_seen)
        r |= GRN_TRANSMISSION_TAIL;
    return r;
}

/* ---- stepping ------------------------------------------------------------------------ */

static int launch(run *x)
{
    const grn_transmission_options *o = x->o;
    if (o->launch == GRN_TRANSMISSION_LAUNCH_CALLBACK)
        return o->launch_fn(o->launch_ctx, x->sim);
    for (size_t k = 0; k < o->n_incident; k++) {
        int rc = grn_sim_strike_chain(x->sim, o->incident[k], o->vimp);
        if (rc != GRN_OK)
            return rc;
    }
    return GRN_OK;
}

/* Launch, find t0 and take E^I, E_rest, the tail's energy and D there. */
static int start(run *x, double *t0)
{
    int rc = grn_sim_reset(x->sim);
    grn_integrator_stats st;
    grn_sim_stats(x->sim, &st);
    x->steps0 = st.steps;
    if (rc == GRN_OK)
        rc = launch(x);
    if (rc != GRN_OK)
        return rc;
    const double limit = PEAK_TAU_PER_GRAIN * (double)(x->inc_n[0] + 1) * x->tau;
    rc = grn_sim_advance_to_peak(x->sim, x->inc_first[0] + x->o->timing_grain - 1, limit, t0,
                                 NULL);
    if (rc == GRN_OK)
        rc = take_snapshot(x, 1);
    if (rc != GRN_OK)
        return rc;
    x->e_inc = incident_energy(x, 1, x->o->lead_grains);
    x->e_tail0 = incident_energy(x, x->o->lead_grains + 1, 0);
    x->e_rest = sum_grains(x, 0, x->n_grains) - x->e_inc;
    x->d0 = x->led.dissipated;
    if (!(x->e_inc > 0.0))
        return grn_sim_set_error(x->sim, GRN_EUNSTABLE, "no incident energy at t0");
    return GRN_OK;
}

/* One chunk toward t_target: whole steps of dt for a fixed-step method
 * (so the step grid is the run's own), landing on t_target when `land`. */
static int advance(run *x, double t_target, int adaptive, int land)
{
    if (adaptive)
        return grn_sim_advance_to(x->sim, t_target);
    double t, dt;
    grn_sim_time(x->sim, &t);
    grn_sim_dt(x->sim, &dt);
    double left = (t_target - t) / dt;
    if (!(left < 0x1p63))
        return grn_sim_set_error(x->sim, GRN_EDOMAIN,
                                 "%.3g steps of dt = %g s to t = %g s are too many to count", left,
                                 dt, t_target);
    unsigned long long n = left > 0.0 ? (unsigned long long)(land ? floor(left) : llround(left))
                                      : 0;
    int rc = n ? grn_sim_step(x->sim, n) : GRN_OK;
    return rc == GRN_OK && land ? grn_sim_advance_to(x->sim, t_target) : rc;
}

static void fill_result(const run *x, const check *c, double t0, double drift, unsigned reasons,
                        grn_transmission_result *r)
{
    const grn_transmission_options *o = x->o;
    r->n_ports = o->n_ports;
    r->gamma_t = 0.0;
    for (size_t k = 0; k < GRN_TRANSMISSION_MAX_PORTS; k++)
        r->gamma_port[k] = k < o->n_ports ? c->shares[k] : 0.0;
    for (size_t k = 0; k < o->n_ports; k++)
        r->gamma_t += c->shares[k];
    r->gamma_r = c->shares[o->n_ports];
    r->gamma_j = c->shares[o->n_ports + 1];
    r->gamma_d = c->shares[o->n_ports + 2];
    r->energy_error = x->energy_error;
    if (x->energy_error > o->tolerance)
        reasons |= GRN_TRANSMISSION_ENERGY_ERROR;
    r->reasons = reasons;
    r->settled = reasons == 0;
    r->drift = isfinite(drift) ? drift : 0.0;
    r->approaching_fraction = c->approaching;
    r->far_end_fraction = c->far_end;
    r->tail_exchange = c->tail;
    r->e_incident = x->e_inc;
    r->e_rest = x->e_rest;
    r->tau = x->tau;
    r->t0 = t0;
    grn_sim_time(x->sim, &r->t_end);
    r->t_end_tau = (r->t_end - t0) / x->tau;
}

/* Checks every check_tau until settled, spoiled or capped (or the fixed end). */
static int settle(run *x, double t0, grn_transmission_result *r)
{
    const grn_transmission_options *o = x->o;
    const grn_integrator_type *type;
    grn_sim_integrator(x->sim, &type);
    const int adaptive = (type->flags & GRN_INTEGRATOR_ADAPTIVE) != 0;
    const double t_stop = t0 + (o->fixed_tau > 0.0 ? o->fixed_tau : o->cap_tau) * x->tau;
    const double chunk = o->check_tau * x->tau;
    const unsigned spoilers = GRN_TRANSMISSION_FAR_END | GRN_TRANSMISSION_TAIL;
    double t;
    grn_sim_time(x->sim, &t);
    for (;;) {
        const int last = t + chunk >= t_stop;
        int rc = advance(x, last ? t_stop : t + chunk, adaptive, last);
        check c;
        int full = last || x->n_taken % x->n_hist == 0;
        if (rc == GRN_OK)
            rc = measure_check(x, &c, full);
        if (rc != GRN_OK)
            return rc;
        grn_sim_time(x->sim, &t);
        double drift = window_drift(x);
        unsigned reasons = open_reasons(x, &c, drift);
        int done = o->fixed_tau > 0.0 ? last : last || !reasons || (reasons & spoilers);
        if (done && !full) { /* the same state again, with the ledger */
            x->n_taken--;
            rc = measure_check(x, &c, 1);
            if (rc != GRN_OK)
                return rc;
            drift = window_drift(x);
            reasons = open_reasons(x, &c, drift);
            done = !reasons || (reasons & spoilers);
        }
        if (done) {
            fill_result(x, &c, t0, drift, reasons, r);
            return GRN_OK;
        }
    }
}

int grn_transmission_measure(grn_sim *sim, const grn_network *net,
                             const grn_transmission_options *opts, grn_transmission_result *out)
{
    if (!sim)
        return GRN_EINVAL;
    int rc = check_args(sim, net, opts, out);
    if (rc != GRN_OK)
        return rc;
    run x;
    memset(&x, 0, sizeof x);
    x.sim = sim;
    x.net = net;
    x.o = opts;
    const double c_start = grn__cpu_seconds();
    rc = setup(&x);
    if (rc == GRN_ENOMEM)
        grn_sim_set_error(sim, rc, "out of memory for the measurement");
    if (rc == GRN_OK)
        rc = find_tau(&x);
    double t0 = 0.0;
    if (rc == GRN_OK)
        rc = start(&x, &t0);
    grn_transmission_result res = *out;
    if (rc == GRN_OK)
        rc = settle(&x, t0, &res);
    run_free(&x);
    if (rc != GRN_OK)
        return rc;
    grn_integrator_stats after;
    grn_sim_stats(sim, &after);
    res.steps = after.steps - x.steps0;
    res.cpu_s = grn__cpu_seconds() - c_start;
    *out = res;
    return GRN_OK;
}
