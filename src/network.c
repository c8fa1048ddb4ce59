#include <stdarg.h>
#include <stdio.h>
/* Networks: grains, contacts, named regions (see network.h). */
#include <stdlib.h>
#include <string.h>

#include "network_internal.h"

int grn_network_create(grn_network **out)
{
    if (!out)
        return GRN_EINVAL;
    *out = calloc(1, sizeof **out);
    return *out ? GRN_OK : GRN_ENOMEM;
}

static void free_region(grn__region *r) { free(r->grains); }

void grn_network_destroy(grn_network *net)
{
    if (!net)
        return;
    for (size_t r = 0; r < net->n_regions; r++)
        free_region(&net->regions[r]);
    free(net->regions);
    free(net->grains);
    free(net->contacts);
    free(net->chains);
    free(net);
}

const char *grn_network_last_error(const grn_network *net)
{
    return net ? net->err : "NULL network";
}

int grn_network_add_grain(grn_network *net, double mass, double radius,
                          const double position[2], const double axis[2],
                          size_t *index)
{
    if (!net)
        return GRN_EINVAL;
    if (!grn__positive(mass))
        return grn__fail(net->err, GRN_EINVAL, "grain mass must be finite and > 0 (got %g)", mass);
    if (!grn__positive(radius))
        return grn__fail(net->err, GRN_EINVAL, "grain radius must be finite and > 0 (got %g)", radius);
    if (!position || !grn__finite2(position))
        return grn__fail(net->err, GRN_EINVAL, "grain position must be two finite numbers");
    grn__grain g = {mass, radius, {position[0], position[1]}, {0.0, 0.0}, 0, 0, {0.0, 0.0, 0.0},
                    0, 0};
    if (axis) {
        if (!grn__unit_vector(axis, g.axis))
            return grn__fail(net->err, GRN_EINVAL, "grain axis must be finite and non-zero");
        g.has_axis = 1;
    }
    if (grn__reserve((void **)&net->grains, &net->cap_grains, net->n_grains + 1,
                     sizeof g) != GRN_OK)
        return grn__fail(net->err, GRN_ENOMEM, "out of memory adding grain %zu", net->n_grains);
    net->grains[net->n_grains] = g;
    if (index)
        *index = net->n_grains;
    net->n_grains++;
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_network_add_contact(grn_network *net, size_t i, size_t j,
                            const grn_force_law *law, size_t *index)
{
    if (!net)
        return GRN_EINVAL;
    if (i >= net->n_grains || j >= net->n_grains)
        return grn__fail(net->err, GRN_ERANGE, "contact (%zu, %zu): the network has %zu grains",
                         i, j, net->n_grains);
    if (i == j)
        return grn__fail(net->err, GRN_EINVAL, "a grain cannot touch itself (%zu)", i);
    int rc = grn_force_law_validate(law);
    if (rc != GRN_OK)
        return grn__fail(net->err, rc, "contact (%zu, %zu): invalid force law", i, j);
    if (grn__reserve((void **)&net->contacts, &net->cap_contacts, net->n_contacts + 1,
                     sizeof(grn__contact)) != GRN_OK)
        return grn__fail(net->err, GRN_ENOMEM, "out of memory adding a contact");
    grn__contact c = {i, j, *law};
    net->contacts[net->n_contacts] = c;
    if (index)
        *index = net->n_contacts;
    net->n_contacts++;
    grn__clear_error(net->err);
    return GRN_OK;
}

static int region_name_ok(const char *name)
{
    size_t len = strlen(name);
    return len > 0 && len <= GRN_REGION_NAME_MAX;
}

/* 0 if every listed grain exists and none repeats; else an error status. */
static int check_region_grains(grn_network *net, size_t n, const size_t *grains)
{
    unsigned char *seen = calloc(net->n_grains ? net->n_grains : 1, 1);
    if (!seen)
        return grn__fail(net->err, GRN_ENOMEM, "out of memory checking a region");
    int rc = GRN_OK;
    for (size_t k = 0; k < n && rc == GRN_OK; k++) {
        if (grains[k] >= net->n_grains)
            rc = grn__fail(net->err, GRN_ERANGE, "region grain %zu: the network has %zu grains",
                           grains[k], net->n_grains);
        else if (seen[grains[k]]++)
            rc = grn__fail(net->err, GRN_EINVAL, "grain %zu is listed twice in the region", grains[k]);
    }
    free(seen);
    return rc;
}

int grn_network_add_region(grn_network *net, const char *name, size_t n_grains,
                           const size_t *grains, size_t *index)
{
    if (!net)
        return GRN_EINVAL;
    if (!name || !region_name_ok(name))
        return grn__fail(net->err, GRN_EINVAL, "region name must be 1 to %d bytes",
                         GRN_REGION_NAME_MAX);
    if (n_grains > 0 && !grains)
        return grn__fail(net->err, GRN_EINVAL, "NULL grain list for region '%s'", name);
    size_t existing;
    if (grn_network_find_region(net, name, &existing) == GRN_OK)
        return grn__fail(net->err, GRN_EINVAL, "a region named '%s' exists already", name);
    int rc = check_region_grains(net, n_grains, grains);
    if (rc != GRN_OK)
        return rc;
    grn__region r;
    memset(&r, 0, sizeof r);
    memcpy(r.name, name, strlen(name) + 1);
    r.n = n_grains;
    r.grains = malloc((n_grains ? n_grains : 1) * sizeof(size_t));
    if (!r.grains ||
        grn__reserve((void **)&net->regions, &net->cap_regions, net->n_regions + 1,
                     sizeof r) != GRN_OK) {
        free(r.grains);
        return grn__fail(net->err, GRN_ENOMEM, "out of memory adding region '%s'", name);
    }
    if (n_grains)
        memcpy(r.grains, grains, n_grains * sizeof(size_t));
    net->regions[net->n_regions] = r;
    if (index)
        *index = net->n_regions;
    net->n_regions++;
    grn__clear_error(net->err);
    return GRN_OK;
}

static int get_count(const grn_network *net, size_t value, size_t *count)
{
    if (!net || !count)
        return GRN_EINVAL;
    *count = value;
    return GRN_OK;
}

int grn_network_grain_count(const grn_network *net, size_t *count)
{
    return get_count(net, net ? net->n_grains : 0, count);
}

int grn_network_contact_count(const grn_network *net, size_t *count)
{
    return get_count(net, net ? net->n_contacts : 0, count);
}

int grn_network_region_count(const grn_network *net, size_t *count)
{
    return get_count(net, net ? net->n_regions : 0, count);
}

int grn_network_chain_count(const grn_network *net, size_t *count)
{
    return get_count(net, net ? net->n_chains : 0, count);
}

int grn_network_grain(const grn_network *net, size_t g, double *mass, double *radius,
                      double position[2], double axis[2])
{
    if (!net)
        return GRN_EINVAL;
    if (g >= net->n_grains)
        return GRN_ERANGE;
    const grn__grain *gr = &net->grains[g];
    if (mass)
        *mass = gr->mass;
    if (radius)
        *radius = gr->radius;
    if (position) {
        position[0] = gr->pos[0];
        position[1] = gr->pos[1];
    }
    if (axis) {
        axis[0] = gr->axis[0];
        axis[1] = gr->axis[1];
    }
    return GRN_OK;
}

int grn_network_contact(const grn_network *net, size_t c, size_t *i, size_t *j,
                        grn_force_law *law)
{
    if (!net)
        return GRN_EINVAL;
    if (c >= net->n_contacts)
        return GRN_ERANGE;
    if (i)
        *i = net->contacts[c].i;
    if (j)
        *j = net->contacts[c].j;
    if (law)
        *law = net->contacts[c].law;
    return GRN_OK;
}

int grn_network_find_region(const grn_network *net, const char *name, size_t *index)
{
    if (!net || !name || !index)
        return GRN_EINVAL;
    for (size_t r = 0; r < net->n_regions; r++)
        if (strcmp(net->regions[r].name, name) == 0) {
            *index = r;
            return GRN_OK;
        }
    return GRN_ENOTFOUND;
}

int grn_network_region(const grn_network *net, size_t r, const char **name,
                       size_t *n_grains, const size_t **grains)
{
    if (!net)
        return GRN_EINVAL;
    if (r >= net->n_regions)
        return GRN_ERANGE;
    if (name)
        *name = net->regions[r].name;
    if (n_grains)
        *n_grains = net->regions[r].n;
    if (grains)
        *grains = net->regions[r].grains;
    return GRN_OK;
}

grn__network_mark grn__network_mark_now(const grn_network *net)
{
    grn__network_mark m = {net->n_grains, net->n_contacts, net->n_regions, net->n_chains};
    return m;
}

void grn__network_truncate(grn_network *net, grn__network_mark mark)
{
    while (net->n_regions > mark.regions)
        free_region(&net->regions[--net->n_regions]);
    if (net->n_contacts > mark.contacts)
        net->n_contacts = mark.contacts;
    if (net->n_grains > mark.grains)
        net->n_grains = mark.grains;
    if (net->n_chains > mark.chains)
        net->n_chains = mark.chains;
}

int grn_network_mark_take(const grn_network *net, grn_network_mark *mark)
{
    if (!net || !mark)
        return GRN_EINVAL;
    const grn__network_mark m = grn__network_mark_now(net);
    mark->grains = m.grains;
    mark->contacts = m.contacts;
    mark->regions = m.regions;
    mark->chains = m.chains;
    return GRN_OK;
}

int grn_network_rollback(grn_network *net, const grn_network_mark *mark)
{
    if (!net)
        return GRN_EINVAL;
    if (!mark)
        return grn__fail(net->err, GRN_EINVAL, "NULL mark");
    if (mark->grains > net->n_grains || mark->contacts > net->n_contacts ||
        mark->regions > net->n_regions || mark->chains > net->n_chains)
        return grn__fail(net->err, GRN_EINVAL,
                         "the mark (%zu grains, %zu contacts, %zu regions, %zu chains) is larger "
                         "than the network (%zu, %zu, %zu, %zu)",
                         mark->grains, mark->contacts, mark->regions, mark->chains, net->n_grains,
                         net->n_contacts, net->n_regions, net->n_chains);
    const grn__network_mark m = {mark->grains, mark->contacts, mark->regions, mark->chains};
    grn__network_truncate(net, m);
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_network_set_error(grn_network *net, int status, const char *fmt, ...)
{
    if (!net || !fmt)
        return status;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(net->err, GRN_ERRMSG_SIZE, fmt, ap);
    va_end(ap);
    return status;
}

int grn_network_set_material(grn_network *net, size_t g, const grn_material *material)
{
    if (!net)
        return GRN_EINVAL;
    if (g >= net->n_grains)
        return grn__fail(net->err, GRN_ERANGE, "grain %zu: the network has %zu grains", g,
                         net->n_grains);
    if (grn_material_validate(material) != GRN_OK)
        return grn__fail(net->err, GRN_EINVAL,
                         "a material needs finite E > 0, -1 < nu < 0.5 and density > 0");
    net->grains[g].material = *material;
    net->grains[g].has_material = 1;
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_network_material(const grn_network *net, size_t g, grn_material *material)
{
    if (!net || !material)
        return GRN_EINVAL;
    if (g >= net->n_grains)
        return GRN_ERANGE;
    if (!net->grains[g].has_material)
        return GRN_ENOTFOUND;
    *material = net->grains[g].material;
    return GRN_OK;
}

int grn_network_hertz_law(const grn_network *net, size_t i, size_t j, grn_force_law *law)
{
    if (!net || !law)
        return GRN_EINVAL;
    if (i >= net->n_grains || j >= net->n_grains)
        return GRN_ERANGE;
    const grn__grain *gi = &net->grains[i], *gj = &net->grains[j];
    if (!gi->has_material || !gj->has_material)
        return GRN_ENOTFOUND;
    if (gi->wall && gj->wall)
        return GRN_EINVAL;
    /* a wall is a plane: R* is the sphere's radius (material.h) */
    const double ri = gi->wall ? INFINITY : gi->radius, rj = gj->wall ? INFINITY : gj->radius;
    double k;
    int rc = gi->wall ? grn_material_hertz_k(&gj->material, rj, &gi->material, ri, &k)
                      : grn_material_hertz_k(&gi->material, ri, &gj->material, rj, &k);
    return rc == GRN_OK ? grn_force_law_hertz(k, law) : rc;
}

int grn_network_add_wall(grn_network *net, const double point[2], const double normal[2],
                         size_t *index)
{
    if (!net)
        return GRN_EINVAL;
    if (!point || !grn__finite2(point))
        return grn__fail(net->err, GRN_EINVAL, "a wall's point must be two finite numbers");
    grn__grain g = {INFINITY, 0.0, {point[0], point[1]}, {0.0, 0.0}, 1, 0, {0.0, 0.0, 0.0}, 1, 1};
    if (!normal || !grn__unit_vector(normal, g.axis))
        return grn__fail(net->err, GRN_EINVAL, "a wall's normal must be finite and non-zero");
    if (grn__reserve((void **)&net->grains, &net->cap_grains, net->n_grains + 1,
                     sizeof g) != GRN_OK)
        return grn__fail(net->err, GRN_ENOMEM, "out of memory adding wall %zu", net->n_grains);
    net->grains[net->n_grains] = g;
    if (index)
        *index = net->n_grains;
    net->n_grains++;
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_network_fix_grain(grn_network *net, size_t g)
{
    if (!net)
        return GRN_EINVAL;
    if (g >= net->n_grains)
        return grn__fail(net->err, GRN_ERANGE, "grain %zu: the network has %zu grains", g,
                         net->n_grains);
    net->grains[g].fixed = 1;
    grn__clear_error(net->err);
    return GRN_OK;
}

int grn_network_grain_kind(const grn_network *net, size_t g, grn_grain_kind *kind)
{
    if (!net || !kind)
        return GRN_EINVAL;
    if (g >= net->n_grains)
        return GRN_ERANGE;
    const grn__grain *gr = &net->grains[g];
    *kind = gr->wall ? GRN_GRAIN_WALL : gr->fixed ? GRN_GRAIN_FIXED : GRN_GRAIN_FREE;
    return GRN_OK;
}
