/*
 * Trace and gap probes (see probe.h): observers of a simulation, written on
 * the public API (sim.h) as a user's own would be. A trace records chosen
 * grains every `stride` steps; a gap probe records when watched contacts
 * open and close.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "granular/probe.h"
#include "granular/sim.h"

/* ---- traces ------------------------------------------------------------------ */

enum probe_kind { PROBE_TRACE, PROBE_GAPS };

struct grn_probe {
    enum probe_kind kind;
    grn_sim *sim;
    size_t observer; /* its id on the simulation */
    /* traces */
    size_t n_grains, *grains;
    size_t stride;
    size_t n_samples, cap_samples;
    double *t, *vel, *disp; /* cap_samples, cap * n * 2, cap * n * 2 */
    /* gaps: the watched contacts, their last overlap and its time, events */
    size_t n_contacts, *contacts;
    double *z_last, t_last;
    size_t n_events, cap_events;
    double *event_t;
    size_t *event_contact;
    int *event_closed;
};

static int grow(grn_probe *p)
{
    if (p->n_samples < p->cap_samples)
        return GRN_OK;
    size_t cap = p->cap_samples ? 2 * p->cap_samples : 64;
    size_t row = 2 * p->n_grains;
    if (cap > ((size_t)-1) / sizeof(double) / row)
        return GRN_ENOMEM;
    double *t = realloc(p->t, cap * sizeof(double));
    if (!t)
        return GRN_ENOMEM;
    p->t = t;
    double *vel = realloc(p->vel, cap * row * sizeof(double));
    if (!vel)
        return GRN_ENOMEM;
    p->vel = vel;
    double *disp = realloc(p->disp, cap * row * sizeof(double));
    if (!disp)
        return GRN_ENOMEM;
    p->disp = disp;
    p->cap_samples = cap;
    return GRN_OK;
}

/* Record one sample; a non-finite value is not stored. */
static int record(void *ctx, const grn_sim *s)
{
    grn_probe *p = ctx;
    int rc = grow(p);
    if (rc != GRN_OK)
        return rc;
    size_t row = 2 * p->n_grains;
    double *vel = p->vel + p->n_samples * row, *disp = p->disp + p->n_samples * row;
    double t;
    grn_sim_time(s, &t);
    int finite = isfinite(t);
    for (size_t k = 0; k < p->n_grains; k++) {
        finite &= grn_sim_velocity(s, p->grains[k], vel + 2 * k) == GRN_OK &&
                  grn_sim_displacement(s, p->grains[k], disp + 2 * k) == GRN_OK;
    }
    if (!finite)
        return GRN_EUNSTABLE;
    p->t[p->n_samples++] = t;
    return GRN_OK;
}

static void free_probe(grn_probe *p)
{
    free(p->grains);
    free(p->t);
    free(p->vel);
    free(p->disp);
    free(p->contacts);
    free(p->z_last);
    free(p->event_t);
    free(p->event_contact);
    free(p->event_closed);
    free(p);
}

static void destroy_from_sim(void *ctx) { free_probe(ctx); }

/* Attach probe p to its simulation as an observer that the simulation
 * frees with itself. */
static int attach(grn_probe *p, int (*step)(void *, const grn_sim *),
                  void (*restart)(void *, const grn_sim *), size_t stride)
{
    grn_observer o = GRN_OBSERVER_INIT;
    o.step = step;
    o.restart = restart;
    o.destroy = destroy_from_sim;
    o.ctx = p;
    o.stride = stride;
    return grn_sim_add_observer(p->sim, &o, &p->observer);
}

int grn_probe_trace_create(grn_probe **out, grn_sim *sim, size_t n, const size_t *grains,
                           size_t stride)
{
    if (out)
        *out = NULL;
    if (!sim)
        return GRN_EINVAL;
    if (!out)
        return grn_sim_set_error(sim, GRN_EINVAL, "NULL probe pointer");
    if (n == 0 || !grains || stride < 1)
        return grn_sim_set_error(sim, GRN_EINVAL, "a trace needs n >= 1 grains and a stride >= 1");
    size_t n_grains = 0;
    grn_sim_grain_count(sim, &n_grains);
    for (size_t k = 0; k < n; k++)
        if (grains[k] >= n_grains)
            return grn_sim_set_error(sim, GRN_ERANGE,
                                     "trace grain %zu: the simulation has %zu grains", grains[k],
                                     n_grains);
    grn_probe *p = calloc(1, sizeof *p);
    if (!p)
        return grn_sim_set_error(sim, GRN_ENOMEM, "out of memory for a trace probe");
    p->kind = PROBE_TRACE;
    p->grains = malloc(n * sizeof(size_t));
    if (!p->grains) {
        free_probe(p);
        return grn_sim_set_error(sim, GRN_ENOMEM, "out of memory for a trace probe");
    }
    memcpy(p->grains, grains, n * sizeof(size_t));
    p->sim = sim;
    p->n_grains = n;
    p->stride = stride;
    int rc = record(p, sim);
    if (rc == GRN_OK)
        rc = attach(p, record, NULL, stride);
    if (rc != GRN_OK) {
        free_probe(p);
        return grn_sim_set_error(sim, rc, "creating a trace probe: %s", grn_strerror(rc));
    }
    *out = p;
    return GRN_OK;
}

void grn_probe_destroy(grn_probe *p)
{
    if (!p)
        return;
    grn_sim_remove_observer(p->sim, p->observer);
    free_probe(p);
}

int grn_probe_trace_size(const grn_probe *p, size_t *n_samples, size_t *n_grains)
{
    if (!p || p->kind != PROBE_TRACE)
        return GRN_EINVAL;
    if (n_samples)
        *n_samples = p->n_samples;
    if (n_grains)
        *n_grains = p->n_grains;
    return GRN_OK;
}

int grn_probe_trace_data(const grn_probe *p, const double **t, const double **velocity,
                         const double **displacement)
{
    if (!p || p->kind != PROBE_TRACE)
        return GRN_EINVAL;
    if (t)
        *t = p->t;
    if (velocity)
        *velocity = p->vel;
    if (displacement)
        *displacement = p->disp;
    return GRN_OK;
}

int grn_probe_trace_clear(grn_probe *p)
{
    if (!p || p->kind != PROBE_TRACE)
        return GRN_EINVAL;
    p->n_samples = 0;
    return GRN_OK;
}

/* ---- gap events ---------------------------------------------------------------- */

/* Contact c's overlap; NaN when it is not finite (the caller checks). */
static double contact_overlap(const grn_sim *s, size_t c)
{
    double z;
    return grn_sim_contact_overlap(s, c, &z) == GRN_OK ? z : NAN;
}

static int grow_events(grn_probe *p)
{
    if (p->n_events < p->cap_events)
        return GRN_OK;
    size_t cap = p->cap_events ? 2 * p->cap_events : 16;
    double *t = realloc(p->event_t, cap * sizeof *t);
    if (!t)
        return GRN_ENOMEM;
    p->event_t = t;
    size_t *c = realloc(p->event_contact, cap * sizeof *c);
    if (!c)
        return GRN_ENOMEM;
    p->event_contact = c;
    int *closed = realloc(p->event_closed, cap * sizeof *closed);
    if (!closed)
        return GRN_ENOMEM;
    p->event_closed = closed;
    p->cap_events = cap;
    return GRN_OK;
}

/* After a step: a contact whose overlap changed sign (closed: z > 0) gives
 * an event at the time where the straight line between the two overlaps
 * crosses zero. */
static int watch_gaps(void *ctx, const grn_sim *s)
{
    grn_probe *p = ctx;
    double t;
    grn_sim_time(s, &t);
    for (size_t k = 0; k < p->n_contacts; k++) {
        double z = contact_overlap(s, p->contacts[k]), z0 = p->z_last[k];
        if (!isfinite(z))
            return GRN_EUNSTABLE;
        if ((z > 0.0) != (z0 > 0.0)) {
            if (grow_events(p) != GRN_OK)
                return GRN_ENOMEM;
            double f = z0 / (z0 - z);
            p->event_t[p->n_events] = p->t_last + f * (t - p->t_last);
            p->event_contact[p->n_events] = p->contacts[k];
            p->event_closed[p->n_events] = z > 0.0;
            p->n_events++;
        }
        p->z_last[k] = z;
    }
    p->t_last = t;
    return GRN_OK;
}

/* A state set from outside (and the state at creation) is a new starting
 * point: the overlaps are taken afresh, with no event for the change. */
static void restart_gaps(void *ctx, const grn_sim *s)
{
    grn_probe *p = ctx;
    for (size_t k = 0; k < p->n_contacts; k++)
        p->z_last[k] = contact_overlap(s, p->contacts[k]);
    grn_sim_time(s, &p->t_last);
}

static int check_contacts(grn_sim *sim, size_t n, const size_t *contacts)
{
    size_t n_contacts = 0;
    grn_sim_contact_count(sim, &n_contacts);
    for (size_t k = 0; k < n; k++)
        if (contacts[k] >= n_contacts)
            return grn_sim_set_error(sim, GRN_ERANGE,
                                     "gap contact %zu: the simulation has %zu contacts",
                                     contacts[k], n_contacts);
    for (size_t k = 0; k < n; k++)
        for (size_t j = 0; j < k; j++)
            if (contacts[j] == contacts[k])
                return grn_sim_set_error(sim, GRN_EINVAL, "contact %zu is listed twice", contacts[k]);
    return GRN_OK;
}

int grn_probe_gaps_create(grn_probe **out, grn_sim *sim, size_t n, const size_t *contacts)
{
    if (out)
        *out = NULL;
    if (!sim)
        return GRN_EINVAL;
    if (!out)
        return grn_sim_set_error(sim, GRN_EINVAL, "NULL probe pointer");
    if (n == 0 || !contacts)
        return grn_sim_set_error(sim, GRN_EINVAL, "a gap probe needs n >= 1 contacts");
    int rc = check_contacts(sim, n, contacts);
    if (rc != GRN_OK)
        return rc;
    grn_probe *p = calloc(1, sizeof *p);
    if (!p)
        return grn_sim_set_error(sim, GRN_ENOMEM, "out of memory for a gap probe");
    p->kind = PROBE_GAPS;
    p->sim = sim;
    p->contacts = malloc(n * sizeof *p->contacts);
    p->z_last = malloc(n * sizeof *p->z_last);
    if (!p->contacts || !p->z_last) {
        free_probe(p);
        return grn_sim_set_error(sim, GRN_ENOMEM, "out of memory for a gap probe");
    }
    p->n_contacts = n;
    memcpy(p->contacts, contacts, n * sizeof *contacts);
    restart_gaps(p, sim);
    rc = attach(p, watch_gaps, restart_gaps, 1);
    if (rc != GRN_OK) {
        free_probe(p);
        return grn_sim_set_error(sim, rc, "out of memory for a gap probe");
    }
    *out = p;
    return GRN_OK;
}

int grn_probe_gap_events(const grn_probe *p, size_t *n_events, const double **t,
                         const size_t **contact, const int **closed)
{
    if (!p || p->kind != PROBE_GAPS)
        return GRN_EINVAL;
    if (n_events)
        *n_events = p->n_events;
    if (t)
        *t = p->event_t;
    if (contact)
        *contact = p->event_contact;
    if (closed)
        *closed = p->event_closed;
    return GRN_OK;
}
