/* Straight chains of equal, barely touching grains (see chain.h). */
#include <stdlib.h>
#include <string.h>

#include "network_internal.h"

/* Validate s; on success *law is the chain's law and axis its unit axis. */
static int check_spec(grn_network *net, const grn_chain_spec *s, grn_force_law *law,
                      double axis[2])
{
    if (s->struct_size != sizeof(grn_chain_spec))
        return grn__fail(net->err, GRN_EVERSION, "grn_chain_spec size %zu, expected %zu",
                         s->struct_size, sizeof(grn_chain_spec));
    if (s->n < 1)
        return grn__fail(net->err, GRN_EINVAL, "a chain needs at least one grain");
    if (!grn__positive(s->mass) || !grn__positive(s->diameter))
        return grn__fail(net->err, GRN_EINVAL, "chain grain mass and diameter must be finite and > 0");
    if (!grn__finite2(s->origin))
        return grn__fail(net->err, GRN_EINVAL, "chain origin must be finite");
    if (!grn__unit_vector(s->axis, axis))
        return grn__fail(net->err, GRN_EINVAL, "chain axis must be finite and non-zero");
    if (s->attach_to != GRN_NONE && s->attach_to >= net->n_grains)
        return grn__fail(net->err, GRN_ERANGE, "attach_to grain %zu: the network has %zu grains",
                         s->attach_to, net->n_grains);
    if (s->region) {
        size_t existing;
        if (grn_network_find_region(net, s->region, &existing) == GRN_OK)
            return grn__fail(net->err, GRN_EINVAL, "a region named '%s' exists already", s->region);
    }
    *law = s->law;
    if (!law->type)
        law->type = grn_force_hertz;
    int rc = grn_force_law_validate(law);
    if (rc != GRN_OK)
        return grn__fail(net->err, rc, "invalid chain force law");
    return GRN_OK;
}

/* Add grains and contacts; on failure the caller rolls the network back. */
static int lay_grains(grn_network *net, const grn_chain_spec *s, const grn_force_law *law,
                      const double axis[2], size_t first)
{
    for (size_t k = 1; k <= s->n; k++) {
        double dist = (double)k * s->diameter;
        double pos[2] = {s->origin[0] + dist * axis[0], s->origin[1] + dist * axis[1]};
        int rc = grn_network_add_grain(net, s->mass, 0.5 * s->diameter, pos, axis, NULL);
        if (rc != GRN_OK)
            return rc;
    }
    if (s->attach_to != GRN_NONE) {
        int rc = grn_network_add_contact(net, s->attach_to, first, law, NULL);
        if (rc != GRN_OK)
            return rc;
    }
    for (size_t k = 1; k < s->n; k++) {
        int rc = grn_network_add_contact(net, first + k - 1, first + k, law, NULL);
        if (rc != GRN_OK)
            return rc;
    }
    return GRN_OK;
}

static int add_chain_region(grn_network *net, const char *name, size_t first, size_t n)
{
    size_t *ids = malloc(n * sizeof *ids);
    if (!ids)
        return grn__fail(net->err, GRN_ENOMEM, "out of memory for region '%s'", name);
    for (size_t k = 0; k < n; k++)
        ids[k] = first + k;
    int rc = grn_network_add_region(net, name, n, ids, NULL);
    free(ids);
    return rc;
}

int grn_chain_add(grn_network *net, const grn_chain_spec *spec, size_t *chain)
{
    if (!net)
        return GRN_EINVAL;
    if (!spec)
        return grn__fail(net->err, GRN_EINVAL, "NULL chain spec");
    grn_force_law law;
    double axis[2];
    int rc = check_spec(net, spec, &law, axis);
    if (rc != GRN_OK)
        return rc;
    const grn__network_mark mark = grn__network_mark_now(net);
    const size_t n_grains = mark.grains;
    rc = lay_grains(net, spec, &law, axis, n_grains);
    if (rc == GRN_OK && spec->region)
        rc = add_chain_region(net, spec->region, n_grains, spec->n);
    if (rc == GRN_OK &&
        grn__reserve((void **)&net->chains, &net->cap_chains, net->n_chains + 1,
                     sizeof(grn__chain)) != GRN_OK)
        rc = grn__fail(net->err, GRN_ENOMEM, "out of memory adding a chain");
    if (rc != GRN_OK) {
        grn__network_truncate(net, mark);
        return rc;
    }
    grn__chain c = {n_grains, spec->n, {axis[0], axis[1]}};
    net->chains[net->n_chains] = c;
    if (chain)
        *chain = net->n_chains;
    net->n_chains++;
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_chain_grain(const grn_network *net, size_t chain, size_t k, size_t *grain)
{
    if (!net || !grain)
        return GRN_EINVAL;
    if (chain >= net->n_chains || k < 1 || k > net->chains[chain].n)
        return GRN_ERANGE;
    *grain = net->chains[chain].first_grain + k - 1;
    return GRN_OK;
}

int grn_chain_layout(const grn_network *net, size_t chain, size_t *n, double axis[2])
{
    if (!net)
        return GRN_EINVAL;
    if (chain >= net->n_chains)
        return GRN_ERANGE;
    if (n)
        *n = net->chains[chain].n;
    if (axis) {
        axis[0] = net->chains[chain].axis[0];
        axis[1] = net->chains[chain].axis[1];
    }
    return GRN_OK;
}
