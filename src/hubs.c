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
    const grn__run *run = &s->runs[r];
    return grain_of[run->d0 + run->stride * k];
}

/* Join the grains of every pin and of every general contact. */
static void join_hub_grains(const grn_sim *s, const size_t *grain_of, size_t *parent)
{
    for (size_t r = 0; r < s->n_runs; r++)
        for (size_t p = 0; p < s->runs[r].n_pins; p++) {
            const grn__pin *pin = &s->runs[r].pins[p];
            for (size_t k = pin->lo + 1; k <= pin->hi; k++)
                join(parent, pin_grain(s, grain_of, r, pin->lo), pin_grain(s, grain_of, r, k));
        }
    for (size_t g = 0; g < s->n_general; g++)
        join(parent, s->ci[s->general[g]], s->cj[s->general[g]]);
}

/* Number the hubs (hub_of[root], in order of first appearance) and count
 * what each holds. */
static void number_hubs(grn_sim *s, const size_t *grain_of, size_t *parent, size_t *hub_of)
{
    for (size_t g = 0; g < s->n_grains; g++)
        hub_of[g] = (size_t)-1;
    s->n_hubs = 0;
    for (size_t d = 0; d < s->n_zero_dofs; d++) {
        const size_t root = find_root(parent, grain_of[s->zero_dofs[d]]);
        if (hub_of[root] == (size_t)-1)
            hub_of[root] = s->n_hubs++;
    }
    for (size_t r = 0; r < s->n_runs; r++)
        for (size_t p = 0; p < s->runs[r].n_pins; p++) {
            const size_t root = find_root(parent, pin_grain(s, grain_of, r, s->runs[r].pins[p].lo));
            if (hub_of[root] == (size_t)-1)
                hub_of[root] = s->n_hubs++;
        }
}

/* The hub of hub grain g. */
static size_t grain_hub(size_t *parent, const size_t *hub_of, size_t g)
{
    return hub_of[find_root(parent, g)];
}

static void fill_hubs(grn_sim *s, const size_t *grain_of, size_t *parent, const size_t *hub_of)
{
    for (size_t d = 0; d < s->n_zero_dofs; d++)
        s->hubs[grain_hub(parent, hub_of, grain_of[s->zero_dofs[d]])].n_dofs++;
    for (size_t g = 0; g < s->n_general; g++)
        s->hubs[grain_hub(parent, hub_of, s->ci[s->general[g]])].n_general++;
    for (size_t r = 0; r < s->n_runs; r++)
        for (size_t p = 0; p < s->runs[r].n_pins; p++) {
            grn__pin *pin = &s->runs[r].pins[p];
            pin->hub = grain_hub(parent, hub_of, pin_grain(s, grain_of, r, pin->lo));
            pin->awake = 1;
            s->hubs[pin->hub].n_pins++;
        }
    size_t dof0 = 0, gen0 = 0, pin0 = 0;
    for (size_t h = 0; h < s->n_hubs; h++) {
        grn__hub *hub = &s->hubs[h];
        hub->dof0 = dof0, hub->gen0 = gen0, hub->pin0 = pin0;
        dof0 += hub->n_dofs, gen0 += hub->n_general, pin0 += hub->n_pins;
        hub->n_dofs = hub->n_general = hub->n_pins = 0;
        hub->awake = 1;
    }
    for (size_t d = 0; d < s->n_zero_dofs; d++) {
        grn__hub *hub = &s->hubs[grain_hub(parent, hub_of, grain_of[s->zero_dofs[d]])];
        s->hub_dofs[hub->dof0 + hub->n_dofs++] = s->zero_dofs[d];
    }
    for (size_t g = 0; g < s->n_general; g++) {
        grn__hub *hub = &s->hubs[grain_hub(parent, hub_of, s->ci[s->general[g]])];
        s->hub_general[hub->gen0 + hub->n_general++] = s->general[g];
    }
    for (size_t r = 0; r < s->n_runs; r++)
        for (size_t p = 0; p < s->runs[r].n_pins; p++) {
            grn__hub *hub = &s->hubs[s->runs[r].pins[p].hub];
            s->hub_pins[2 * (hub->pin0 + hub->n_pins)] = r;
            s->hub_pins[2 * (hub->pin0 + hub->n_pins) + 1] = p;
            hub->n_pins++;
        }
}

int grn__hubs_setup(grn_sim *s)
{
    size_t n_pins = 0;
    for (size_t r = 0; r < s->n_runs; r++)
        n_pins += s->runs[r].n_pins;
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
        s->hubs = calloc(s->n_hubs ? s->n_hubs : 1, sizeof *s->hubs);
        s->hub_dofs = malloc((s->n_zero_dofs ? s->n_zero_dofs : 1) * sizeof(size_t));
        s->hub_general = malloc((s->n_general ? s->n_general : 1) * sizeof(size_t));
        s->hub_pins = malloc((n_pins ? 2 * n_pins : 1) * sizeof(size_t));
        rc = s->hubs && s->hub_dofs && s->hub_general && s->hub_pins ? GRN_OK : GRN_ENOMEM;
    }
    if (rc == GRN_OK)
        fill_hubs(s, grain_of, parent, hub_of);
    s->n_hubs_asleep = 0;
    free(grain_of);
    free(parent);
    free(hub_of);
    return rc;
}
