/*
 * Energy probes (see probe.h): energy accounting over grains and regions.
 * The trace and gap probes, observers on the public API, are in trace.c.
 */
#include <stdlib.h>
#include <string.h>

#include "granular/probe.h"
#include "kernel.h"
#include "loads.h"
#include "sim_internal.h"

/* ---- energy ------------------------------------------------------------------ */

static double grain_kinetic(const grn_sim *s, size_t g)
{
    if (s->kinematic[g]) /* fixed grains and walls: moved, if at all, from outside */
        return 0.0;
    double v[2];
    grn__sim_grain_velocity(s, g, v);
    return 0.5 * s->mass[g] * (v[0] * v[0] + v[1] * v[1]);
}

/* Per-grain energies into e (n_grains values): kinetic + half of each contact. */
static int fill_grain_energies(const grn_sim *s, double *e)
{
    double *U = malloc((s->n_contacts ? s->n_contacts : 1) * sizeof(double));
    if (!U)
        return GRN_ENOMEM;
    grn__sim_contact_energies(s, U);
    for (size_t g = 0; g < s->n_grains; g++)
        e[g] = grain_kinetic(s, g);
    for (size_t c = 0; c < s->n_contacts; c++) {
        e[s->ci[c]] += 0.5 * U[c];
        e[s->cj[c]] += 0.5 * U[c];
    }
    free(U);
    for (size_t g = 0; g < s->n_grains; g++)
        if (!isfinite(e[g]))
            return GRN_EUNSTABLE;
    return GRN_OK;
}

int grn_probe_grain_energies(const grn_sim *s, double *energies)
{
    if (!s || !energies)
        return GRN_EINVAL;
    double *e = malloc(s->n_grains * sizeof(double));
    if (!e)
        return GRN_ENOMEM;
    int rc = fill_grain_energies(s, e);
    if (rc == GRN_OK)
        memcpy(energies, e, s->n_grains * sizeof(double));
    free(e);
    return rc;
}

int grn_probe_energy(const grn_sim *s, double *kinetic, double *potential)
{
    if (!s)
        return GRN_EINVAL;
    double *U = malloc((s->n_contacts ? s->n_contacts : 1) * sizeof(double));
    if (!U)
        return GRN_ENOMEM;
    grn__sim_contact_energies(s, U);
    double ek = 0.0, ep = 0.0;
    for (size_t g = 0; g < s->n_grains; g++)
        ek += grain_kinetic(s, g);
    for (size_t c = 0; c < s->n_contacts; c++)
        ep += U[c];
    free(U);
    if (!isfinite(ek) || !isfinite(ep))
        return GRN_EUNSTABLE;
    if (kinetic)
        *kinetic = ek;
    if (potential)
        *potential = ep;
    return GRN_OK;
}

/* GRN_OK if every listed grain exists and none repeats. */
static int check_listed(const grn_sim *s, size_t n, const size_t *grains)
{
    for (size_t k = 0; k < n; k++)
        if (grains[k] >= s->n_grains)
            return GRN_ERANGE;
    unsigned char *seen = calloc(s->n_grains, 1);
    if (!seen)
        return GRN_ENOMEM;
    int rc = GRN_OK;
    for (size_t k = 0; k < n && rc == GRN_OK; k++)
        if (seen[grains[k]]++)
            rc = GRN_EINVAL;
    free(seen);
    return rc;
}

/* Sum of per-grain energies over a list of distinct grains. */
static int sum_listed(const grn_sim *s, size_t n, const size_t *grains, double *energy)
{
    int rc = check_listed(s, n, grains);
    if (rc != GRN_OK)
        return rc;
    double *e = malloc(s->n_grains * sizeof(double));
    if (!e)
        return GRN_ENOMEM;
    rc = fill_grain_energies(s, e);
    double sum = 0.0;
    for (size_t k = 0; k < n && rc == GRN_OK; k++)
        sum += e[grains[k]];
    free(e);
    if (rc == GRN_OK)
        *energy = sum;
    return rc;
}

int grn_probe_region_energy(const grn_sim *s, size_t region, double *energy)
{
    if (!s || !energy)
        return GRN_EINVAL;
    if (region >= s->n_regions)
        return GRN_ERANGE;
    return sum_listed(s, s->region_n[region], s->region_grains[region], energy);
}

/* The region's share of the ledger: kinetic energy of its grains, half of
 * each contact's elastic and dissipated energy per grain of the region, and
 * the work done on its grains from outside. */
static int region_shares(const grn_sim *s, const unsigned char *in, const unsigned char *dof_in,
                         grn_ledger *l)
{
    double *U = malloc((s->n_contacts ? s->n_contacts : 1) * sizeof(double));
    if (!U)
        return GRN_ENOMEM;
    grn__sim_contact_energies(s, U);
    for (size_t g = 0; g < s->n_grains; g++)
        if (in[g])
            l->kinetic += grain_kinetic(s, g);
    for (size_t c = 0; c < s->n_contacts; c++) {
        const double share = 0.5 * ((double)in[s->ci[c]] + (double)in[s->cj[c]]);
        l->elastic += share * U[c];
        if (s->ledger.dissipative && s->ready)
            l->dissipated += share * s->ledger.contact_dissipated[c];
    }
    free(U);
    l->work = s->ready ? grn__loads_work(s, dof_in) : 0.0;
    return GRN_OK;
}

int grn_probe_region_ledger(const grn_sim *s, size_t region, grn_ledger *out)
{
    if (!s || !out)
        return GRN_EINVAL;
    if (!(region < s->n_regions))
        return GRN_ERANGE;
    unsigned char *in = calloc(s->n_grains, 1), *dof_in = calloc(s->n_dof ? s->n_dof : 1, 1);
    if (!in || !dof_in) {
        free(in);
        free(dof_in);
        return GRN_ENOMEM;
    }
    for (size_t k = 0; k < s->region_n[region]; k++) {
        const size_t g = s->region_grains[region][k];
        in[g] = 1;
        for (unsigned c = 0; c < s->ndof[g]; c++)
            dof_in[s->dof0[g] + c] = 1;
    }
    grn_ledger l = {NAN, 0.0, 0.0, 0.0, 0.0, NAN};
    int rc = region_shares(s, in, dof_in, &l);
    free(in);
    free(dof_in);
    if (rc != GRN_OK)
        return rc;
    if (!(isfinite(l.kinetic) && isfinite(l.elastic) && isfinite(l.dissipated) && isfinite(l.work)))
        return GRN_EUNSTABLE;
    *out = l;
    return GRN_OK;
}

int grn_probe_grains_energy(const grn_sim *s, size_t n, const size_t *grains, double *energy)
{
    if (!s || !energy || (n > 0 && !grains))
        return GRN_EINVAL;
    return sum_listed(s, n, grains, energy);
}

int grn_probe_energy_error(const grn_sim *s, double *error)
{
    if (!s || !error)
        return GRN_EINVAL;
    double ek, ep;
    int rc = grn_probe_energy(s, &ek, &ep);
    if (rc != GRN_OK)
        return rc;
    /* the ledger's balance (dissipation and outside work counted), relative
     * to the energy that entered it; before the first step the reference is
     * the current energy */
    const double e = ek + ep;
    const double d = s->ready ? s->ledger.dissipated : 0.0, w = s->ready ? grn__loads_work(s, NULL) : 0.0;
    const double ref = s->ready ? s->e_ref : e;
    const double scale = fmax(ref, fmax(d, fabs(w))), residual = fabs(e + d - w - ref);
    *error = scale > 0.0 ? residual / scale : residual;
    return GRN_OK;
}
