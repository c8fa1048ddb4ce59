/*
 * Junctions of straight chains (see junction.h): stars with any branch
 * angles and chains of their own, and cascades of stars. Written on the
 * public API only: the whole geometry is planned and checked first, then
 * laid by grn_chain_add() and friends, and rolled back if laying fails.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "granular/junction.h"
#include "internal.h"

/* pi as the nearest double (M_PI is not part of C11). */
static const double jn_pi = 3.14159265358979323846;

/* Grains closer than (1 - this) times the sum of their radii overlap;
 * grains laid to just touch are within round-off of the sum. */
static const double overlap_tolerance = 1e-9;

#define MAX_PLANNED_CHAINS (GRN_CASCADE_MAX_JUNCTIONS * GRN_JUNCTION_MAX_CHAINS)

/* One chain as it will be laid: grain k (1..n) at origin + k d axis. */
typedef struct planned_chain {
    grn_junction_chain_spec spec; /* law and n as given */
    grn_material material;
    double mass, diameter;
    double origin[2], axis[2];
    size_t stage, index;          /* junction (0-based) and chain of it (0 MC, k branch k) */
    char region[GRN_REGION_NAME_MAX + 1];
} planned_chain;

typedef struct planned_junction {
    double centre[2], radius, mass, direction[2], direction_deg;
    grn_material material;
    const grn_junction_chain_spec *grain_spec; /* the spec its grain follows */
    size_t chain_of[GRN_JUNCTION_MAX_CHAINS];   /* planned chain of each of its chains */
    size_t n_branches;
    double angle_deg[GRN_JUNCTION_MAX_BRANCHES];
    char region[GRN_REGION_NAME_MAX + 1];
} planned_junction;

typedef struct plan {
    size_t n_junctions, n_chains;
    planned_junction junction[GRN_CASCADE_MAX_JUNCTIONS];
    planned_chain chain[MAX_PLANNED_CHAINS];
    size_t link[GRN_CASCADE_MAX_JUNCTIONS];
} plan;

/* ---- validation of one chain ------------------------------------------------------ */

static int resolve_chain(grn_network *net, const char *name, const grn_junction_chain_spec *s,
                         planned_chain *c)
{
    static const grn_material steel = GRN_MATERIAL_PAPER_STEEL;
    if (s->n < 1)
        return grn_network_set_error(net, GRN_EINVAL, "chain %s needs at least one grain", name);
    if (!grn__positive(s->diameter))
        return grn_network_set_error(net, GRN_EINVAL,
                                     "chain %s: grain diameter must be finite and > 0 (got %g)",
                                     name, s->diameter);
    c->material = s->material ? *s->material : steel;
    if (grn_material_validate(&c->material) != GRN_OK)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "chain %s: the material needs finite E > 0, -1 < nu < 0.5 "
                                     "and density > 0", name);
    if (!isfinite(s->mass) || s->mass < 0.0)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "chain %s: grain mass must be finite and > 0, or 0 for the "
                                     "material's (got %g)", name, s->mass);
    c->mass = s->mass;
    if (s->mass == 0.0 && grn_material_sphere_mass(&c->material, s->diameter, &c->mass) != GRN_OK)
        return grn_network_set_error(net, GRN_EDOMAIN,
                                     "chain %s: the material's grain mass is not representable",
                                     name);
    const double r = 0.5 * s->diameter;
    double k;
    if (!s->law.type && grn_material_hertz_k(&c->material, r, &c->material, r, &k) != GRN_OK)
        return grn_network_set_error(net, GRN_EDOMAIN,
                                     "chain %s: the material's Hertz constant is not representable",
                                     name);
    if (s->law.type) {
        const int rc = grn_force_law_validate(&s->law);
        if (rc != GRN_OK)
            return grn_network_set_error(net, rc, "chain %s: invalid contact law (%s)", name,
                                         grn_strerror(rc));
    }
    c->spec = *s;
    c->diameter = s->diameter;
    return GRN_OK;
}

/* ---- geometry ------------------------------------------------------------------- */

static void rotate(const double d[2], double angle_deg, double out[2])
{
    const double a = angle_deg * (jn_pi / 180.0), c = cos(a), s = sin(a);
    out[0] = d[0] * c - d[1] * s;
    out[1] = d[0] * s + d[1] * c;
}

static void grain_position(const planned_chain *c, size_t k, double p[2])
{
    const double dist = (double)k * c->diameter;
    p[0] = c->origin[0] + dist * c->axis[0];
    p[1] = c->origin[1] + dist * c->axis[1];
}

/* The grain of chain c nearest to p (grains are evenly spaced on a line:
 * the one whose projection is nearest) and its centre distance. */
static size_t nearest_grain(const planned_chain *c, const double p[2], double *distance)
{
    const double s = ((p[0] - c->origin[0]) * c->axis[0] + (p[1] - c->origin[1]) * c->axis[1]) /
                     c->diameter;
    const double n = (double)c->spec.n;
    const size_t k = s <= 1.0 ? 1 : s >= n ? c->spec.n : (size_t)(s + 0.5);
    double q[2];
    grain_position(c, k, q);
    *distance = hypot(p[0] - q[0], p[1] - q[1]);
    return k;
}

static int too_close(double distance, double ri, double rj)
{
    return distance < (ri + rj) * (1.0 - overlap_tolerance);
}

static int overlap_error(grn_network *net, const planned_chain *a, size_t ka,
                         const planned_chain *b, size_t kb, double distance)
{
    return grn_network_set_error(
        net, GRN_EDOMAIN,
        "chains %s and %s overlap: their grains %zu and %zu are %.6g m apart, less than the "
        "sum of their radii %.6g m (branches too close to each other or to the main chain)",
        a->region, b->region, ka, kb, distance,
        0.5 * (a->diameter + b->diameter));
}

static int check_chain_pair(grn_network *net, const planned_chain *a, const planned_chain *b)
{
    for (size_t k = 1; k <= a->spec.n; k++) {
        double p[2], distance;
        grain_position(a, k, p);
        const size_t kb = nearest_grain(b, p, &distance);
        if (too_close(distance, 0.5 * a->diameter, 0.5 * b->diameter))
            return overlap_error(net, a, k, b, kb, distance);
    }
    return GRN_OK;
}

static int check_junction_grains(grn_network *net, const plan *p)
{
    for (size_t j = 0; j < p->n_junctions; j++) {
        const planned_junction *J = &p->junction[j];
        for (size_t c = 0; c < p->n_chains; c++) {
            double distance;
            const size_t k = nearest_grain(&p->chain[c], J->centre, &distance);
            if (too_close(distance, J->radius, 0.5 * p->chain[c].diameter))
                return grn_network_set_error(net, GRN_EDOMAIN,
                                             "the junction grain %s overlaps grain %zu of chain "
                                             "%s (centres %.6g m apart)",
                                             J->region, k, p->chain[c].region, distance);
        }
        for (size_t i = 0; i < j; i++) {
            const planned_junction *I = &p->junction[i];
            const double distance = hypot(J->centre[0] - I->centre[0], J->centre[1] - I->centre[1]);
            if (too_close(distance, J->radius, I->radius))
                return grn_network_set_error(net, GRN_EDOMAIN,
                                             "the junction grains %s and %s overlap", I->region,
                                             J->region);
        }
    }
    return GRN_OK;
}

static int check_geometry(grn_network *net, const plan *p)
{
    for (size_t a = 0; a < p->n_chains; a++)
        for (size_t b = a + 1; b < p->n_chains; b++) {
            int rc = check_chain_pair(net, &p->chain[a], &p->chain[b]);
            if (rc != GRN_OK)
                return rc;
        }
    return check_junction_grains(net, p);
}

/* ---- planning ------------------------------------------------------------------- */

static int region_name(grn_network *net, char out[GRN_REGION_NAME_MAX + 1], const char *prefix,
                       const char *name)
{
    const int len = snprintf(out, GRN_REGION_NAME_MAX + 1, "%s%s", prefix ? prefix : "", name);
    if (len < 0 || len > GRN_REGION_NAME_MAX)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "region name '%s%s' is longer than %d bytes",
                                     prefix ? prefix : "", name, GRN_REGION_NAME_MAX);
    size_t existing;
    if (grn_network_find_region(net, out, &existing) == GRN_OK)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "the network has a region named '%s' already", out);
    return GRN_OK;
}

static int check_angles(grn_network *net, const grn_junction_options *o, size_t stage)
{
    if (o->n_branches < 1 || o->n_branches > GRN_JUNCTION_MAX_BRANCHES)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "junction %zu: %zu branches, expected 1 to %d", stage + 1,
                                     o->n_branches, GRN_JUNCTION_MAX_BRANCHES);
    for (size_t k = 0; k < o->n_branches; k++) {
        const double a = o->angle_deg[k];
        if (!isfinite(a))
            return grn_network_set_error(net, GRN_EINVAL,
                                         "junction %zu: branch %zu angle must be finite (got %g)",
                                         stage + 1, k + 1, a);
        if (!(a > -180.0 && a < 180.0))
            return grn_network_set_error(net, GRN_EDOMAIN,
                                         "junction %zu: branch %zu angle %g deg is outside (-180, "
                                         "180): at +-180 it lies on the main chain",
                                         stage + 1, k + 1, a);
    }
    return GRN_OK;
}

/* Plan chain `index` of junction J along `axis`, its grain 1 touching J. */
static int plan_chain(grn_network *net, plan *p, planned_junction *J, size_t stage, size_t index,
                      const grn_junction_chain_spec *spec, const double axis[2],
                      const char *prefix)
{
    if (p->n_chains >= MAX_PLANNED_CHAINS)
        return grn_network_set_error(net, GRN_EINVAL, "too many chains");
    planned_chain *c = &p->chain[p->n_chains];
    memset(c, 0, sizeof *c);
    char name[24];
    if (index == 0)
        snprintf(name, sizeof name, "MC");
    else
        snprintf(name, sizeof name, "B%zu", index);
    int rc = region_name(net, c->region, prefix, name);
    if (rc == GRN_OK)
        rc = resolve_chain(net, c->region, spec, c);
    if (rc != GRN_OK)
        return rc;
    c->axis[0] = axis[0];
    c->axis[1] = axis[1];
    /* grain 1 at J + (r_J + r_c) axis: the chain's origin is J + (r_J - r_c) axis */
    const double shift = J->radius - 0.5 * c->diameter;
    c->origin[0] = J->centre[0] + shift * axis[0];
    c->origin[1] = J->centre[1] + shift * axis[1];
    c->stage = stage;
    c->index = index;
    J->chain_of[index] = p->n_chains++;
    return GRN_OK;
}

static int plan_branches(grn_network *net, plan *p, size_t stage, const grn_junction_options *o,
                         const char *prefix)
{
    planned_junction *J = &p->junction[stage];
    J->n_branches = o->n_branches;
    for (size_t k = 1; k <= o->n_branches; k++) {
        double axis[2];
        rotate(J->direction, o->angle_deg[k - 1], axis);
        J->angle_deg[k - 1] = o->angle_deg[k - 1];
        int rc = plan_chain(net, p, J, stage, k, &o->chain[k], axis, prefix);
        if (rc != GRN_OK)
            return rc;
    }
    return region_name(net, J->region, prefix, "junction");
}

/* Junction 1: its grain follows the main chain's spec. */
static int plan_first(grn_network *net, plan *p, const grn_junction_options *o, const char *prefix)
{
    planned_junction *J = &p->junction[0];
    if (!grn__finite2(o->origin))
        return grn_network_set_error(net, GRN_EINVAL, "junction origin must be finite");
    if (!isfinite(o->direction_deg))
        return grn_network_set_error(net, GRN_EINVAL, "junction direction must be finite (got %g)",
                                     o->direction_deg);
    int rc = check_angles(net, o, 0);
    if (rc != GRN_OK)
        return rc;
    const double x_axis[2] = {1.0, 0.0};
    rotate(x_axis, o->direction_deg, J->direction);
    J->direction_deg = o->direction_deg;
    J->centre[0] = o->origin[0];
    J->centre[1] = o->origin[1];
    J->grain_spec = &o->chain[0];
    /* the main chain's radius decides the junction grain's; validated with the chain */
    J->radius = 0.5 * o->chain[0].diameter;
    const double back[2] = {-J->direction[0], -J->direction[1]};
    rc = plan_chain(net, p, J, 0, 0, &o->chain[0], back, prefix);
    if (rc != GRN_OK)
        return rc;
    const planned_chain *mc = &p->chain[J->chain_of[0]];
    J->mass = mc->mass;
    J->material = mc->material;
    return plan_branches(net, p, 0, o, prefix);
}

/* Junction s + 1 at the far end of the link, the link's grain. */
static int plan_next(grn_network *net, plan *p, size_t s, const grn_junction_options *o,
                     const char *prefix)
{
    planned_junction *prev = &p->junction[s - 1], *J = &p->junction[s];
    const size_t link = p->link[s - 1];
    if (link < 1 || link > prev->n_branches)
        return grn_network_set_error(net, GRN_EINVAL,
                                     "link of junction %zu is branch %zu: it has %zu branches", s,
                                     link, prev->n_branches);
    int rc = check_angles(net, o, s);
    if (rc != GRN_OK)
        return rc;
    const planned_chain *lc = &p->chain[prev->chain_of[link]];
    double far[2];
    grain_position(lc, lc->spec.n, far);
    J->radius = 0.5 * lc->diameter;
    J->mass = lc->mass;
    J->material = lc->material;
    J->grain_spec = &lc->spec;
    J->direction[0] = lc->axis[0];
    J->direction[1] = lc->axis[1];
    J->direction_deg = prev->direction_deg + prev->angle_deg[link - 1];
    J->centre[0] = far[0] + lc->diameter * lc->axis[0];
    J->centre[1] = far[1] + lc->diameter * lc->axis[1];
    J->chain_of[0] = prev->chain_of[link];
    return plan_branches(net, p, s, o, prefix);
}

/* ---- laying --------------------------------------------------------------------- */

static int add_junction_grain(grn_network *net, const planned_junction *J, size_t *grain)
{
    int rc = grn_network_add_grain(net, J->mass, J->radius, J->centre, NULL, grain);
    if (rc == GRN_OK)
        rc = grn_network_set_material(net, *grain, &J->material);
    return rc;
}

/* The law of the contact between a chain's grain g and the junction grain. */
static int pair_law(grn_network *net, const planned_chain *c, size_t junction, size_t g,
                    grn_force_law *law)
{
    if (c->spec.law.type) {
        *law = c->spec.law;
        return GRN_OK;
    }
    return grn_network_hertz_law(net, junction, g, law);
}

/* A chain whose mass follows its material is a material chain of
 * grn_chain_add(); one of a mass of its own gets its material grain by grain. */
static int lay_chain(grn_network *net, const planned_chain *c, size_t attach_to, size_t *chain,
                     size_t *first)
{
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = c->spec.n;
    spec.diameter = c->diameter;
    spec.origin[0] = c->origin[0];
    spec.origin[1] = c->origin[1];
    spec.axis[0] = c->axis[0];
    spec.axis[1] = c->axis[1];
    spec.law = c->spec.law;
    spec.region = c->region;
    const int own_mass = c->spec.mass != 0.0;
    if (own_mass) {
        spec.mass = c->mass;
        if (!spec.law.type) { /* the pair law of two equal grains */
            const double r = 0.5 * c->diameter;
            spec.law.type = grn_force_hertz;
            grn_material_hertz_k(&c->material, r, &c->material, r, &spec.law.params[0]);
        }
        spec.attach_to = c->spec.law.type ? attach_to : GRN_NONE;
    } else {
        spec.mass = 0.0;
        spec.material = &c->material;
        spec.attach_to = attach_to;
    }
    int rc = grn_chain_add(net, &spec, chain);
    if (rc == GRN_OK)
        rc = grn_chain_grain(net, *chain, 1, first);
    for (size_t k = 0; own_mass && rc == GRN_OK && k < c->spec.n; k++)
        rc = grn_network_set_material(net, *first + k, &c->material);
    if (rc == GRN_OK && own_mass && !c->spec.law.type && attach_to != GRN_NONE) {
        grn_force_law law;
        rc = pair_law(net, c, attach_to, *first, &law);
        if (rc == GRN_OK)
            rc = grn_network_add_contact(net, attach_to, *first, &law, NULL);
    }
    return rc;
}

/* Fill the layout entries of chain `index` of a junction. */
static int record_chain(const grn_network *net, const planned_chain *c, size_t index, size_t chain,
                        int is_link, grn_junction_layout *y)
{
    y->chain[index] = chain;
    y->n[index] = c->spec.n;
    y->mass[index] = c->mass;
    y->diameter[index] = c->diameter;
    const double sign = is_link ? -1.0 : 1.0;
    y->axis[index][0] = sign * c->axis[0];
    y->axis[index][1] = sign * c->axis[1];
    int rc = grn_chain_grain(net, chain, is_link ? c->spec.n : 1, &y->near[index]);
    if (rc == GRN_OK)
        rc = grn_chain_grain(net, chain, is_link ? 1 : c->spec.n, &y->far[index]);
    if (rc == GRN_OK)
        rc = grn_network_find_region(net, c->region, &y->region[index]);
    return rc;
}

typedef struct laid {
    size_t chain[MAX_PLANNED_CHAINS];
    size_t junction_grain[GRN_CASCADE_MAX_JUNCTIONS];
} laid;

static int lay_junction(grn_network *net, const plan *p, size_t s, laid *l, grn_junction_layout *y)
{
    const planned_junction *J = &p->junction[s];
    size_t *g = &l->junction_grain[s];
    int rc = add_junction_grain(net, J, g);
    y->n_branches = J->n_branches;
    y->n_chains = J->n_branches + 1;
    y->direction_deg = J->direction_deg;
    memcpy(y->angle_deg, J->angle_deg, sizeof y->angle_deg);
    y->junction = *g;
    size_t first;
    if (rc == GRN_OK && s == 0) {
        const size_t c = J->chain_of[0];
        rc = lay_chain(net, &p->chain[c], *g, &l->chain[c], &first);
    } else if (rc == GRN_OK) { /* the link's far grain touches this junction grain */
        const planned_chain *lc = &p->chain[J->chain_of[0]];
        size_t near;
        grn_force_law law;
        rc = grn_chain_grain(net, l->chain[J->chain_of[0]], lc->spec.n, &near);
        if (rc == GRN_OK)
            rc = pair_law(net, lc, *g, near, &law);
        if (rc == GRN_OK)
            rc = grn_network_add_contact(net, near, *g, &law, NULL);
    }
    if (rc == GRN_OK)
        rc = record_chain(net, &p->chain[J->chain_of[0]], 0, l->chain[J->chain_of[0]], s > 0, y);
    for (size_t k = 1; k <= J->n_branches && rc == GRN_OK; k++) {
        const size_t c = J->chain_of[k];
        rc = lay_chain(net, &p->chain[c], *g, &l->chain[c], &first);
        if (rc == GRN_OK)
            rc = record_chain(net, &p->chain[c], k, l->chain[c], 0, y);
    }
    if (rc == GRN_OK)
        rc = grn_network_add_region(net, J->region, 1, g, &y->junction_region);
    y->struct_size = sizeof *y;
    return rc;
}

/* Lay a checked plan; on failure roll the network back to `mark`. */
static int lay_plan(grn_network *net, const plan *p, const grn_network_mark *mark,
                    grn_junction_layout *layouts, size_t *junctions_region)
{
    laid l;
    int rc = GRN_OK;
    for (size_t s = 0; s < p->n_junctions && rc == GRN_OK; s++)
        rc = lay_junction(net, p, s, &l, &layouts[s]);
    if (rc == GRN_OK && junctions_region)
        rc = grn_network_add_region(net, "junctions", p->n_junctions, l.junction_grain,
                                    junctions_region);
    if (rc != GRN_OK) {
        char msg[GRN_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", grn_network_last_error(net));
        grn_network_rollback(net, mark);
        return grn_network_set_error(net, rc, "laying the junction failed: %s", msg);
    }
    return GRN_OK;
}

static int check_junction_struct(grn_network *net, const grn_junction_options *o, size_t s)
{
    if (o->struct_size != sizeof(grn_junction_options))
        return grn_network_set_error(net, GRN_EVERSION,
                                     "junction %zu: grn_junction_options size %zu, expected %zu",
                                     s + 1, o->struct_size, sizeof(grn_junction_options));
    return GRN_OK;
}

int grn_junction_add(grn_network *net, const grn_junction_options *opts,
                     grn_junction_layout *layout)
{
    if (!net)
        return GRN_EINVAL;
    if (!layout)
        return grn_network_set_error(net, GRN_EINVAL, "NULL layout");
    static const grn_junction_options defaults = GRN_JUNCTION_OPTIONS_INIT;
    const grn_junction_options *o = opts ? opts : &defaults;
    int rc = check_junction_struct(net, o, 0);
    if (rc != GRN_OK)
        return rc;
    if (layout->struct_size != sizeof(grn_junction_layout))
        return grn_network_set_error(net, GRN_EVERSION,
                                     "grn_junction_layout size %zu, expected %zu",
                                     layout->struct_size, sizeof(grn_junction_layout));
    plan local;
    plan *pl = &local;
    memset(pl, 0, sizeof *pl);
    pl->n_junctions = 1;
    rc = plan_first(net, pl, o, o->prefix);
    if (rc == GRN_OK)
        rc = check_geometry(net, pl);
    grn_network_mark mark;
    if (rc == GRN_OK)
        rc = grn_network_mark_take(net, &mark);
    grn_junction_layout y = GRN_JUNCTION_LAYOUT_INIT;
    if (rc == GRN_OK)
        rc = lay_plan(net, pl, &mark, &y, NULL);
    if (rc != GRN_OK)
        return rc;
    *layout = y;
    return grn_network_set_error(net, GRN_OK, "%s", "");
}

int grn_cascade_add(grn_network *net, const grn_cascade_options *opts, grn_cascade_layout *layout)
{
    if (!net)
        return GRN_EINVAL;
    if (!layout)
        return grn_network_set_error(net, GRN_EINVAL, "NULL layout");
    static const grn_cascade_options defaults = GRN_CASCADE_OPTIONS_INIT;
    const grn_cascade_options *o = opts ? opts : &defaults;
    if (o->struct_size != sizeof(grn_cascade_options))
        return grn_network_set_error(net, GRN_EVERSION,
                                     "grn_cascade_options size %zu, expected %zu", o->struct_size,
                                     sizeof(grn_cascade_options));
    if (layout->struct_size != sizeof(grn_cascade_layout))
        return grn_network_set_error(net, GRN_EVERSION, "grn_cascade_layout size %zu, expected %zu",
                                     layout->struct_size, sizeof(grn_cascade_layout));
    if (o->n_junctions < 1 || o->n_junctions > GRN_CASCADE_MAX_JUNCTIONS)
        return grn_network_set_error(net, GRN_EINVAL, "%zu junctions, expected 1 to %d",
                                     o->n_junctions, GRN_CASCADE_MAX_JUNCTIONS);
    plan local;
    plan *pl = &local;
    memset(pl, 0, sizeof *pl);
    pl->n_junctions = o->n_junctions;
    memcpy(pl->link, o->link, sizeof pl->link);
    int rc = GRN_OK;
    for (size_t s = 0; s < o->n_junctions && rc == GRN_OK; s++) {
        char prefix[24];
        snprintf(prefix, sizeof prefix, "J%zu.", s + 1);
        rc = check_junction_struct(net, &o->junction[s], s);
        if (rc == GRN_OK)
            rc = s == 0 ? plan_first(net, pl, &o->junction[0], prefix)
                        : plan_next(net, pl, s, &o->junction[s], prefix);
    }
    size_t existing;
    if (rc == GRN_OK && grn_network_find_region(net, "junctions", &existing) == GRN_OK)
        rc = grn_network_set_error(net, GRN_EINVAL,
                                   "the network has a region named 'junctions' already");
    if (rc == GRN_OK)
        rc = check_geometry(net, pl);
    grn_network_mark mark;
    if (rc == GRN_OK)
        rc = grn_network_mark_take(net, &mark);
    grn_cascade_layout y = GRN_CASCADE_LAYOUT_INIT;
    y.n_junctions = o->n_junctions;
    if (rc == GRN_OK)
        rc = lay_plan(net, pl, &mark, y.junction, &y.junctions_region);
    if (rc != GRN_OK)
        return rc;
    *layout = y;
    return grn_network_set_error(net, GRN_OK, "%s", "");
}
