/*
 * Hubs (see hubs.h): a union-find over the grains, then each hub's dofs
 * outside runs, general contacts (in the order of the general list, so
 * sorted by law) and pins, stored contiguously hub by hub.
 */
#include <stdlib.h>

#include "hubs.h"

/* Root of grain g's set, halving the path on the way. */
static size_t find_root(size_t *parent, size_t g)
{
    while (parent[g] != g) {
        parent[g] = parent[parent[g]];
        g = parent[g];
    }
    return g;
}

static void join(size_t *parent, size_t a, size_t b)
{
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a != b)
        parent[a > b ? a : b] = a < b ? a : b;
}

/* The grain of every dof. */
static void fill_grain_of(const grn_sim *s, size_t *grain_of)
{
    for (size_t g = 0; g < s->n_grains; g++)
        for (unsigned k = 0; k < s->ndof[g]; k++)
            grain_of[s->dof0[g] + k] = g;
}

static size_t pin_grain(const grn_sim *s, const size_t *grain_of, size_t r, size_t k)
{
    const grn__run *run = &s->plan.runs[r];
    return grain_of[run->d0 + run->stride * k];
}

/* Join the grains of every pin and of every general contact. */
static void join_hub_grains(const grn_sim *s, const size_t *grain_of, size_t *parent)
{
    for (size_t r = 0; r < s->plan.n_runs; r++)
        for (size_t p = 0; p < s->plan.runs[r].n_pins; p++) {
            const grn__pin *pin = &s->plan.runs[r].pins[p];
            for (size_t k = pin->lo + 1; k <= pin->hi; k++)
                join(parent, pin_grain(s, grain_of, r, pin->lo), pin_grain(s, grain_of, r, k));
        }
    for (size_t g = 0; g < s->plan.n_general; g++)
        join(parent, s->ci[s->plan.general[g]], s->cj[s->plan.general[g]]);
}

/* Number the hubs (hub_of[root], in order of first appearance) and count
 * what each holds. */
static void number_hubs(grn_sim *s, const size_t *grain_of, size_t *parent, size_t *hub_of)
{
    for (size_t g = 0; g < s->n_grains; g++)
        hub_of[g] = (size_t)-1;
    s->sleep.n_hubs = 0;
    for (size_t d = 0; d < s->plan.n_zero_dofs; d++) {
        const size_t root = find_root(parent, grain_of[s->plan.zero_dofs[d]]);
        if (hub_of[root] == (size_t)-1)
            hub_of[root] = s->sleep.n_hubs++;
    }
    for (size_t r = 0; r < s->plan.n_runs; r++)
        for (size_t p = 0; p < s->plan.runs[r].n_pins; p++) {
            const size_t root = find_root(parent, pin_grain(s, grain_of, r, s->plan.runs[r].pins[p].lo));
            if (hub_of[root] == (size_t)-1)
                hub_of[root] = s->sleep.n_hubs++;
        }
}

/* The hub of hub grain g. */
static size_t grain_hub(size_t *parent, const size_t *hub_of, size_t g)
{
    return hub_of[find_root(parent, g)];
}

static void fill_hubs(grn_sim *s, const size_t *grain_of, size_t *parent, const size_t *hub_of)
{
    for (size_t d = 0; d < s->plan.n_zero_dofs; d++)
        s->sleep.hubs[grain_hub(parent, hub_of, grain_of[s->plan.zero_dofs[d]])].n_dofs++;
    for (size_t g = 0; g < s->plan.n_general; g++)
        s->sleep.hubs[grain_hub(parent, hub_of, s->ci[s->plan.general[g]])].n_general++;
    for (size_t r = 0; r < s->plan.n_runs; r++)
        for (size_t p = 0; p < s->plan.runs[r].n_pins; p++) {
            grn__pin *pin = &s->plan.runs[r].pins[p];
            pin->hub = grain_hub(parent, hub_of, pin_grain(s, grain_of, r, pin->lo));
            pin->awake = 1;
            s->sleep.hubs[pin->hub].n_pins++;
        }
    size_t dof0 = 0, gen0 = 0, pin0 = 0;
    for (size_t h = 0; h < s->sleep.n_hubs; h++) {
        grn__hub *hub = &s->sleep.hubs[h];
        hub->dof0 = dof0, hub->gen0 = gen0, hub->pin0 = pin0;
        dof0 += hub->n_dofs, gen0 += hub->n_general, pin0 += hub->n_pins;
        hub->n_dofs = hub->n_general = hub->n_pins = 0;
        hub->awake = 1;
    }
    for (size_t d = 0; d < s->plan.n_zero_dofs; d++) {
        grn__hub *hub = &s->sleep.hubs[grain_hub(parent, hub_of, grain_of[s->plan.zero_dofs[d]])];
        s->sleep.hub_dofs[hub->dof0 + hub->n_dofs++] = s->plan.zero_dofs[d];
    }
    for (size_t g = 0; g < s->plan.n_general; g++) {
        grn__hub *hub = &s->sleep.hubs[grain_hub(parent, hub_of, s->ci[s->plan.general[g]])];
        s->sleep.hub_general[hub->gen0 + hub->n_general++] = s->plan.general[g];
    }
    for (size_t r = 0; r < s->plan.n_runs; r++)
        for (size_t p = 0; p < s->plan.runs[r].n_pins; p++) {
            grn__hub *hub = &s->sleep.hubs[s->plan.runs[r].pins[p].hub];
            s->sleep.hub_pins[2 * (hub->pin0 + hub->n_pins)] = r;
            s->sleep.hub_pins[2 * (hub->pin0 + hub->n_pins) + 1] = p;
            hub->n_pins++;
        }
}

int grn__hubs_setup(grn_sim *s)
{
    size_t n_pins = 0;
    for (size_t r = 0; r < s->plan.n_runs; r++)
        n_pins += s->plan.runs[r].n_pins;
    size_t *grain_of = malloc((s->n_dof ? s->n_dof : 1) * sizeof(size_t));
    size_t *parent = malloc((s->n_grains ? s->n_grains : 1) * sizeof(size_t));
    size_t *hub_of = malloc((s->n_grains ? s->n_grains : 1) * sizeof(size_t));
    int rc = grain_of && parent && hub_of ? GRN_OK : GRN_ENOMEM;
    if (rc == GRN_OK) {
        fill_grain_of(s, grain_of);
        for (size_t g = 0; g < s->n_grains; g++)
            parent[g] = g;
        join_hub_grains(s, grain_of, parent);
        number_hubs(s, grain_of, parent, hub_of);
        s->sleep.hubs = calloc(s->sleep.n_hubs ? s->sleep.n_hubs : 1, sizeof *s->sleep.hubs);
        s->sleep.hub_dofs = malloc((s->plan.n_zero_dofs ? s->plan.n_zero_dofs : 1) * sizeof(size_t));
        s->sleep.hub_general = malloc((s->plan.n_general ? s->plan.n_general : 1) * sizeof(size_t));
        s->sleep.hub_pins = malloc((n_pins ? 2 * n_pins : 1) * sizeof(size_t));
        rc = s->sleep.hubs && s->sleep.hub_dofs && s->sleep.hub_general && s->sleep.hub_pins ? GRN_OK : GRN_ENOMEM;
    }
    if (rc == GRN_OK)
        fill_hubs(s, grain_of, parent, hub_of);
    s->sleep.n_hubs_asleep = 0;
    free(grain_of);
    free(parent);
    free(hub_of);
    return rc;
}
