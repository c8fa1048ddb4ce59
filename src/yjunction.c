/*
 * The symmetric Y of the paper (see yjunction.h): validation, layout of the
 * junction grain and its three chains, grain lookup and the scenes' strikes.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "granular/chain.h"
#include "granular/yjunction.h"
#include "internal.h"

static const char *const chain_names[GRN_YJUNCTION_CHAINS] = {"MC", "TBC", "BBC"};
static const char *const junction_region_name = "junction";

/* pi as the nearest double (M_PI is not part of C11). */
static const double yj_pi = 3.14159265358979323846;

/* ---- validation ---------------------------------------------------------------- */

static int check_alpha(grn_network *net, double alpha_deg)
{
    if (!isfinite(alpha_deg))
        return grn_network_set_error(net, GRN_EINVAL, "branch angle must be finite (got %g)", alpha_deg);
    if (alpha_deg < GRN_YJUNCTION_ALPHA_MIN_DEG)
        return grn_network_set_error(net, GRN_EDOMAIN,
                         "branch angle %g deg is below 30 deg: TBC 1 and BBC 1 would overlap "
                         "(they are 2 d sin(alpha) apart)", alpha_deg);
    if (alpha_deg >= GRN_YJUNCTION_ALPHA_MAX_DEG)
        return grn_network_set_error(net, GRN_EDOMAIN,
                         "branch angle %g deg is not below 90 deg: the branches would not point "
                         "away from the main chain", alpha_deg);
    return GRN_OK;
}

static int check_sizes_and_masses(grn_network *net, const grn_yjunction_options *o)
{
    if (o->n_main < 1 || o->n_branch < 1)
        return grn_network_set_error(net, GRN_EINVAL,
                         "every chain needs at least one grain (n_main %zu, n_branch %zu)",
                         o->n_main, o->n_branch);
    if (!grn__positive(o->mass) || !grn__positive(o->branch_mass))
        return grn_network_set_error(net, GRN_EINVAL,
                         "grain masses must be finite and > 0 (mass %g, branch_mass %g)", o->mass,
                         o->branch_mass);
    if (!grn__positive(o->diameter))
        return grn_network_set_error(net, GRN_EINVAL, "grain diameter must be finite and > 0 (got %g)",
                         o->diameter);
    return GRN_OK;
}

static int check_law(grn_network *net, const grn_force_law *given, grn_force_law *law)
{
    *law = *given;
    if (!law->type)
        law->type = grn_force_hertz;
    int rc = grn_force_law_validate(law);
    if (rc != GRN_OK)
        return grn_network_set_error(net, rc, "invalid contact law (%s)", grn_strerror(rc));
    return GRN_OK;
}

static int check_region_names(grn_network *net)
{
    const char *names[] = {chain_names[0], chain_names[1], chain_names[2], junction_region_name};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        size_t existing;
        if (grn_network_find_region(net, names[k], &existing) == GRN_OK)
            return grn_network_set_error(net, GRN_EINVAL, "the network has a region named '%s' already",
                             names[k]);
    }
    return GRN_OK;
}

/* The options as this version reads them (material NULL for options of the
 * earlier size), with a material resolved into the masses and, for a
 * NULL-type law, the pair's Hertz constant. */
static int read_options(grn_network *net, const grn_yjunction_options *given,
                        grn_yjunction_options *o)
{
    const size_t before_material = offsetof(grn_yjunction_options, material);
    if (given->struct_size != sizeof(grn_yjunction_options) &&
        given->struct_size != before_material)
        return grn_network_set_error(net, GRN_EVERSION, "grn_yjunction_options size %zu, expected %zu",
                         given->struct_size, sizeof(grn_yjunction_options));
    memset(o, 0, sizeof *o);
    memcpy(o, given, given->struct_size);
    o->struct_size = sizeof *o;
    if (!o->material)
        return GRN_OK;
    if (grn_material_validate(o->material) != GRN_OK)
        return grn_network_set_error(net, GRN_EINVAL,
                         "the Y's material needs finite E > 0, -1 < nu < 0.5 and density > 0");
    if (o->mass != 0.0 || o->branch_mass != 0.0)
        return grn_network_set_error(net, GRN_EINVAL,
                         "masses %g and %g and a material: set mass and branch_mass to 0 to take "
                         "them from the density",
                         o->mass, o->branch_mass);
    if (!grn__positive(o->diameter))
        return grn_network_set_error(net, GRN_EINVAL, "grain diameter must be finite and > 0 (got %g)",
                         o->diameter);
    const double r = 0.5 * o->diameter;
    int rc = grn_material_sphere_mass(o->material, o->diameter, &o->mass);
    if (rc == GRN_OK && !o->law.type)
        rc = grn_material_hertz_k(o->material, r, o->material, r, &o->law.params[0]);
    if (rc != GRN_OK)
        return grn_network_set_error(net, rc, "the material's mass or Hertz constant is not representable");
    o->branch_mass = o->mass;
    return GRN_OK;
}

static int check_options(grn_network *net, const grn_yjunction_options *o,
                         const grn_yjunction_layout *layout, grn_force_law *law)
{
    if (layout->struct_size != sizeof(grn_yjunction_layout))
        return grn_network_set_error(net, GRN_EVERSION, "grn_yjunction_layout size %zu, expected %zu",
                         layout->struct_size, sizeof(grn_yjunction_layout));
    int rc = check_alpha(net, o->alpha_deg);
    if (rc == GRN_OK)
        rc = check_sizes_and_masses(net, o);
    if (rc == GRN_OK)
        rc = check_law(net, &o->law, law);
    if (rc == GRN_OK)
        rc = check_region_names(net);
    return rc;
}

/* ---- layout --------------------------------------------------------------------- */

/* Unit axes of MC, TBC and BBC for a branch angle in degrees. */
static void yjunction_axes(double alpha_deg, double axes[GRN_YJUNCTION_CHAINS][2])
{
    const double a = alpha_deg * (yj_pi / 180.0);
    axes[GRN_YJUNCTION_MC][0] = -1.0;
    axes[GRN_YJUNCTION_MC][1] = 0.0;
    axes[GRN_YJUNCTION_TBC][0] = cos(a);
    axes[GRN_YJUNCTION_TBC][1] = sin(a);
    axes[GRN_YJUNCTION_BBC][0] = cos(a);
    axes[GRN_YJUNCTION_BBC][1] = -sin(a);
}

static int lay_chain(grn_network *net, const grn_yjunction_options *o, const grn_force_law *law,
                     grn_yjunction_chain c, const double axis[2], grn_yjunction_layout *y)
{
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = c == GRN_YJUNCTION_MC ? o->n_main : o->n_branch;
    spec.mass = c == GRN_YJUNCTION_MC ? o->mass : o->branch_mass;
    spec.diameter = o->diameter;
    spec.origin[0] = spec.origin[1] = 0.0;
    spec.axis[0] = axis[0];
    spec.axis[1] = axis[1];
    spec.law = *law;
    spec.attach_to = y->junction;
    spec.region = chain_names[c];
    if (o->material) { /* the masses and the law come from it already (read_options()) */
        spec.material = o->material;
        spec.mass = 0.0;
    }
    int rc = grn_chain_add(net, &spec, &y->chain[c]);
    if (rc == GRN_OK)
        rc = grn_chain_grain(net, y->chain[c], 1, &y->first[c]);
    if (rc == GRN_OK)
        rc = grn_network_find_region(net, chain_names[c], &y->region[c]);
    y->n[c] = spec.n;
    y->mass[c] = spec.mass;
    return rc;
}

static int lay_y(grn_network *net, const grn_yjunction_options *o, const grn_force_law *law,
                 grn_yjunction_layout *y)
{
    double axes[GRN_YJUNCTION_CHAINS][2];
    yjunction_axes(o->alpha_deg, axes);
    const double origin[2] = {0.0, 0.0};
    int rc = grn_network_add_grain(net, o->mass, 0.5 * o->diameter, origin, NULL, &y->junction);
    if (rc == GRN_OK && o->material)
        rc = grn_network_set_material(net, y->junction, o->material);
    for (int c = 0; c < GRN_YJUNCTION_CHAINS && rc == GRN_OK; c++)
        rc = lay_chain(net, o, law, (grn_yjunction_chain)c, axes[c], y);
    if (rc == GRN_OK)
        rc = grn_network_add_region(net, junction_region_name, 1, &y->junction,
                                    &y->junction_region);
    y->branch_contact = GRN_NONE;
    if (rc == GRN_OK && o->branch_contact)
        rc = grn_network_add_contact(net, y->first[GRN_YJUNCTION_TBC], y->first[GRN_YJUNCTION_BBC],
                                     law, &y->branch_contact);
    y->alpha_deg = o->alpha_deg;
    y->junction_mass = o->mass;
    y->diameter = o->diameter;
    y->law = *law;
    return rc;
}

int grn_yjunction_add(grn_network *net, const grn_yjunction_options *opts,
                      grn_yjunction_layout *layout)
{
    if (!net)
        return GRN_EINVAL;
    if (!layout)
        return grn_network_set_error(net, GRN_EINVAL, "NULL layout");
    const grn_yjunction_options defaults = GRN_YJUNCTION_OPTIONS_INIT;
    grn_yjunction_options resolved;
    int rc = read_options(net, opts ? opts : &defaults, &resolved);
    if (rc != GRN_OK)
        return rc;
    const grn_yjunction_options *o = &resolved;
    grn_force_law law;
    rc = check_options(net, o, layout, &law);
    if (rc != GRN_OK)
        return rc;
    /* Past validation only memory can fail; undo everything if it does. */
    grn_network_mark mark;
    rc = grn_network_mark_take(net, &mark);
    if (rc != GRN_OK)
        return rc;
    grn_yjunction_layout y = *layout;
    rc = lay_y(net, o, &law, &y);
    if (rc != GRN_OK) {
        char msg[GRN_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", grn_network_last_error(net));
        grn_network_rollback(net, &mark);
        return grn_network_set_error(net, rc, "laying the Y failed: %s", msg);
    }
    *layout = y;
    return grn_network_set_error(net, GRN_OK, "%s", "");
}

int grn_yjunction_build(grn_network **out, const grn_yjunction_options *opts,
                        grn_yjunction_layout *layout)
{
    if (!out)
        return GRN_EINVAL;
    *out = NULL;
    grn_network *net = NULL;
    int rc = grn_network_create(&net);
    if (rc != GRN_OK)
        return rc;
    rc = grn_yjunction_add(net, opts, layout);
    if (rc != GRN_OK) {
        grn_network_destroy(net);
        return rc;
    }
    *out = net;
    return GRN_OK;
}

static int chain_ok(grn_yjunction_chain c) { return (unsigned)c < GRN_YJUNCTION_CHAINS; }

/* Layout is usable: right struct size, known scene-independent fields sane. */
static int layout_ok(const grn_yjunction_layout *y)
{
    if (!y || y->struct_size != sizeof *y || !grn__positive(y->diameter) ||
        !grn__positive(y->junction_mass))
        return 0;
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        if (y->n[c] < 1 || !grn__positive(y->mass[c]))
            return 0;
    return y->law.type != NULL;
}

int grn_yjunction_grain(const grn_yjunction_layout *y, grn_yjunction_chain chain, size_t i,
                        size_t *grain)
{
    if (!grain || !chain_ok(chain) || !layout_ok(y))
        return GRN_EINVAL;
    if (i > y->n[chain])
        return GRN_ERANGE;
    *grain = i == 0 ? y->junction : y->first[chain] + i - 1;
    return GRN_OK;
}

const char *grn_yjunction_chain_name(grn_yjunction_chain chain)
{
    return chain_ok(chain) ? chain_names[chain] : NULL;
}

/* ---- scenes ---------------------------------------------------------------------- */

static const char *const scene_names[GRN_YJUNCTION_SCENES] = {"plus", "minus", "single"};

static int scene_ok(grn_yjunction_scene s) { return (unsigned)s < GRN_YJUNCTION_SCENES; }

const char *grn_yjunction_scene_name(grn_yjunction_scene scene)
{
    return scene_ok(scene) ? scene_names[scene] : NULL;
}

int grn_yjunction_scene_find(const char *name, grn_yjunction_scene *scene)
{
    if (!name || !scene)
        return GRN_EINVAL;
    static const struct {
        const char *name;
        grn_yjunction_scene scene;
    } table[] = {{"plus", GRN_YJUNCTION_PLUS},     {"+", GRN_YJUNCTION_PLUS},
                 {"minus", GRN_YJUNCTION_MINUS},   {"-", GRN_YJUNCTION_MINUS},
                 {"\xe2\x88\x92", GRN_YJUNCTION_MINUS}, {"single", GRN_YJUNCTION_SINGLE}};
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (strcmp(name, table[k].name) == 0) {
            *scene = table[k].scene;
            return GRN_OK;
        }
    return GRN_ENOTFOUND;
}

int grn_yjunction_scene_roles(grn_yjunction_scene scene, grn_yjunction_roles *roles)
{
    if (!roles || !scene_ok(scene))
        return GRN_EINVAL;
    grn_yjunction_roles r;
    memset(&r, 0, sizeof r);
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++) {
        int struck = scene == GRN_YJUNCTION_PLUS    ? c != GRN_YJUNCTION_MC
                     : scene == GRN_YJUNCTION_MINUS ? c == GRN_YJUNCTION_MC
                                                    : c == GRN_YJUNCTION_TBC;
        if (struck)
            r.incident[r.n_incident++] = (grn_yjunction_chain)c;
        else
            r.output[r.n_output++] = (grn_yjunction_chain)c;
    }
    *roles = r;
    return GRN_OK;
}

int grn_yjunction_strike(grn_sim *sim, const grn_yjunction_layout *y, grn_yjunction_scene scene,
                         double vimp)
{
    if (!sim)
        return GRN_EINVAL;
    if (!layout_ok(y))
        return grn_sim_set_error(sim, GRN_EINVAL,
                                 "the layout is NULL or was not filled by grn_yjunction_add()");
    grn_yjunction_roles roles;
    if (grn_yjunction_scene_roles(scene, &roles) != GRN_OK)
        return grn_sim_set_error(sim, GRN_EINVAL, "unknown scene %d", (int)scene);
    if (!grn__positive(vimp))
        return grn_sim_strike_chain(sim, y->chain[roles.incident[0]], vimp); /* its message */
    /* remember the strikers' velocities so that a failed strike undoes the others */
    double before[GRN_YJUNCTION_CHAINS][2];
    size_t striker[GRN_YJUNCTION_CHAINS];
    for (size_t k = 0; k < roles.n_incident; k++) {
        grn_yjunction_chain c = roles.incident[k];
        const size_t chain = y->chain[c];
        size_t first, n, n_chains = 0;
        grn_sim_chain_count(sim, &n_chains);
        if (grn_sim_chain(sim, chain, &first, &n, NULL) != GRN_OK)
            return grn_sim_set_error(sim, GRN_ERANGE,
                                     "the layout's %s is chain %zu: the network has %zu",
                                     grn_yjunction_chain_name(c), chain, n_chains);
        striker[k] = first + n - 1; /* the grain grn_sim_strike_chain() sets */
        int rc = grn_sim_velocity(sim, striker[k], before[k]);
        if (rc != GRN_OK)
            return grn_sim_set_error(sim, rc, "the striker of %s, grain %zu, %s",
                                     grn_yjunction_chain_name(c), striker[k],
                                     rc == GRN_ERANGE ? "is not in the simulation"
                                                      : "has no finite velocity");
    }
    for (size_t k = 0; k < roles.n_incident; k++) {
        int rc = grn_sim_strike_chain(sim, y->chain[roles.incident[k]], vimp);
        if (rc != GRN_OK) {
            char why[GRN_ERRMSG_SIZE]; /* the undo's setters clear the message */
            snprintf(why, sizeof why, "%s", grn_sim_last_error(sim));
            while (k-- > 0)
                grn_sim_set_velocity(sim, striker[k], before[k]);
            return grn_sim_set_error(sim, rc, "%s", why);
        }
    }
    return GRN_OK;
}
