/*
 * Fuzz target: building networks. Up to 64 calls add chains, grains,
 * contacts, regions and Y junctions to one network with fuzzed, often
 * invalid, arguments, read it back, evaluate force laws, compute Hertz
 * constants and simulate the network briefly. Checked: every status is one
 * the function documents; a failed call changes neither the network nor the
 * out-parameters; what is accepted is valid (positive masses, finite
 * positions, unit axes, consistent counts); a law gives zero for z <= 0 and
 * never a negative or NaN value.
 */
#include "fuzz_check.h"
#include "fuzz_input.h"
#include "fuzz_laws.h"

#include <granular/granular.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { MAX_CALLS = 64, MAX_SIM_GRAINS = 300, NAME_SIZE = 96 };

typedef struct network_counts {
    size_t grains, contacts, regions, chains;
} network_counts;

static network_counts count_network(const grn_network *net)
{
    network_counts c;
    grn_network_grain_count(net, &c.grains);
    grn_network_contact_count(net, &c.contacts);
    grn_network_region_count(net, &c.regions);
    grn_network_chain_count(net, &c.chains);
    return c;
}

static int same_counts(const network_counts *a, const network_counts *b)
{
    return a->grains == b->grains && a->contacts == b->contacts && a->regions == b->regions &&
           a->chains == b->chains;
}

static void check_unit_axis(const char *what, const double axis[2], int allow_zero)
{
    if (allow_zero && axis[0] == 0.0 && axis[1] == 0.0)
        return;
    double length = hypot(axis[0], axis[1]);
    if (!(fabs(length - 1.0) < 1e-12))
        fuzz_fail("%s: axis (%.17g, %.17g) is not a unit vector (|a| = %.17g)", what, axis[0],
                  axis[1], length);
}

/* NULL, empty, the longest accepted (63 characters), one too long, or a few short names. */
static const char *fuzz_name(fuzz_input *in, char buf[NAME_SIZE])
{
    switch (fuzz_byte(in) % 11) {
    case 0: return NULL;
    case 1: return "";
    case 2:
        memset(buf, 'a', 63);
        buf[63] = '\0';
        return buf;
    case 3:
        memset(buf, 'b', 64);
        buf[64] = '\0';
        return buf;
    case 4: return "MC";
    case 5: return "chain";
    default:
        snprintf(buf, NAME_SIZE, "r%u", (unsigned)(fuzz_byte(in) % 6));
        return buf;
    }
}

static void check_added_chain(const grn_network *net, const grn_chain_spec *spec, size_t chain,
                              const network_counts *before)
{
    network_counts after = count_network(net);
    if (chain != before->chains)
        fuzz_fail("grn_chain_add: chain index %zu, expected %zu", chain, before->chains);
    if (after.grains != before->grains + spec->n || after.chains != before->chains + 1)
        fuzz_fail("grn_chain_add: grain or chain count wrong");
    if (after.contacts != before->contacts + spec->n - 1 + (spec->attach_to != GRN_NONE))
        fuzz_fail("grn_chain_add: contact count wrong");
    if (after.regions != before->regions + (spec->region != NULL))
        fuzz_fail("grn_chain_add: region count wrong");
    if (!(isfinite(spec->mass) && spec->mass > 0 && isfinite(spec->diameter) &&
          spec->diameter > 0))
        fuzz_fail("grn_chain_add accepted mass %g, diameter %g", spec->mass, spec->diameter);
    if (!isfinite(spec->origin[0]) || !isfinite(spec->origin[1]))
        fuzz_fail("grn_chain_add accepted a non-finite origin");
    size_t n;
    double axis[2];
    if (grn_chain_layout(net, chain, &n, axis) != GRN_OK || n != spec->n)
        fuzz_fail("grn_chain_layout of a new chain");
    check_unit_axis("grn_chain_layout", axis, 0);
    for (size_t k = 1; k <= spec->n; k++) {
        size_t g;
        double mass, radius, pos[2], grain_axis[2];
        if (grn_chain_grain(net, chain, k, &g) != GRN_OK)
            fuzz_fail("grn_chain_grain(%zu) of a new chain", k);
        if (grn_network_grain(net, g, &mass, &radius, pos, grain_axis) != GRN_OK)
            fuzz_fail("grn_network_grain(%zu) of a new chain", g);
        check_unit_axis("chain grain", grain_axis, 0);
        if (!isfinite(pos[0]) || !isfinite(pos[1]))
            fuzz_fail("chain grain %zu at a non-finite position", g);
    }
}

static void op_add_chain(fuzz_input *in, grn_network *net, const network_counts *before)
{
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    char name[NAME_SIZE];
    uint8_t flags = fuzz_byte(in);
    spec.n = (flags & 1) ? (size_t)(fuzz_byte(in) % 40) : (size_t)(fuzz_byte(in) % 8);
    spec.mass = (flags & 2) ? fuzz_double(in, 1e-3) : fuzz_near(in, 1e-3);
    spec.diameter = (flags & 4) ? fuzz_double(in, 5e-3) : fuzz_near(in, 5e-3);
    if (flags & 8) {
        spec.origin[0] = fuzz_double(in, 1.0);
        spec.origin[1] = fuzz_double(in, 1.0);
    }
    if (flags & 16) {
        spec.axis[0] = fuzz_double(in, 1.0);
        spec.axis[1] = fuzz_double(in, 1.0);
    }
    if (flags & 32)
        fuzz_any_law(in, &spec.law);
    if (flags & 64)
        spec.attach_to = fuzz_index(in, before->grains);
    if (flags & 128)
        spec.region = fuzz_name(in, name);
    if (fuzz_byte(in) == 7)
        spec.struct_size = 8;

    size_t chain = (size_t)FUZZ_UNSET;
    int rc = grn_chain_add(net, &spec, &chain);
    FUZZ_EXPECT("grn_chain_add", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_EVERSION, GRN_ENOMEM);
    if (rc == GRN_OK) {
        check_added_chain(net, &spec, chain, before);
        return;
    }
    network_counts after = count_network(net);
    if (chain != (size_t)FUZZ_UNSET)
        fuzz_fail("grn_chain_add wrote *chain on failure");
    if (!same_counts(&after, before))
        fuzz_fail("grn_chain_add failed (%s) but changed the network", grn_status_name(rc));
}

static void op_add_grain(fuzz_input *in, grn_network *net)
{
    uint8_t flags = fuzz_byte(in);
    double mass = (flags & 1) ? fuzz_double(in, 1e-3) : fuzz_near(in, 1e-3);
    double radius = (flags & 2) ? fuzz_double(in, 2.5e-3) : fuzz_near(in, 2.5e-3);
    double pos[2];
    pos[0] = fuzz_near(in, 0.01);
    pos[1] = fuzz_near(in, 0.01);
    if (flags & 4) {
        pos[0] = fuzz_double(in, 0.01);
        pos[1] = fuzz_double(in, 0.01);
    }
    double axis[2];
    axis[0] = fuzz_double(in, 1.0);
    axis[1] = fuzz_double(in, 1.0);
    int no_position = (flags & 8) != 0, has_axis = (flags & 16) != 0;

    size_t index = (size_t)FUZZ_UNSET;
    int rc = grn_network_add_grain(net, mass, radius, no_position ? NULL : pos,
                                   has_axis ? axis : NULL, &index);
    FUZZ_EXPECT("grn_network_add_grain", rc, GRN_OK, GRN_EINVAL, GRN_ENOMEM);
    if (rc != GRN_OK) {
        if (index != (size_t)FUZZ_UNSET)
            fuzz_fail("grn_network_add_grain wrote *index on failure");
        return;
    }
    if (no_position)
        fuzz_fail("grn_network_add_grain accepted a NULL position");
    double stored_mass, stored_radius, stored_pos[2], stored_axis[2];
    grn_network_grain(net, index, &stored_mass, &stored_radius, stored_pos, stored_axis);
    check_unit_axis("grn_network_add_grain", stored_axis, !has_axis);
}

static void op_add_contact(fuzz_input *in, grn_network *net, size_t n_grains)
{
    grn_force_law law;
    fuzz_any_law(in, &law);
    size_t i = fuzz_index(in, n_grains);
    size_t j = fuzz_index(in, n_grains);
    const grn_force_law *law_arg = fuzz_byte(in) == 3 ? NULL : &law;
    size_t index = (size_t)FUZZ_UNSET;
    int rc = grn_network_add_contact(net, i, j, law_arg, &index);
    FUZZ_EXPECT("grn_network_add_contact", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_EVERSION,
                GRN_ENOMEM);
    if (rc != GRN_OK && index != (size_t)FUZZ_UNSET)
        fuzz_fail("grn_network_add_contact wrote *index on failure");
    if (rc == GRN_OK && (i == j || i >= n_grains || j >= n_grains))
        fuzz_fail("grn_network_add_contact accepted the pair (%zu, %zu) of %zu grains", i, j,
                  n_grains);
}

static void op_add_region(fuzz_input *in, grn_network *net, size_t n_grains)
{
    size_t n = fuzz_byte(in) % 6, grains[6];
    char name_buf[NAME_SIZE];
    for (size_t k = 0; k < n; k++)
        grains[k] = fuzz_index(in, n_grains);
    const char *name = fuzz_name(in, name_buf);
    const size_t *grains_arg = fuzz_byte(in) == 1 ? NULL : grains;
    size_t index = (size_t)FUZZ_UNSET;
    int rc = grn_network_add_region(net, name, n, grains_arg, &index);
    FUZZ_EXPECT("grn_network_add_region", rc, GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOMEM);
    if (rc != GRN_OK && index != (size_t)FUZZ_UNSET)
        fuzz_fail("grn_network_add_region wrote *index on failure");
}

static void read_grain(fuzz_input *in, const grn_network *net, size_t n_grains)
{
    size_t g = fuzz_index(in, n_grains);
    double mass = FUZZ_UNSET, radius = FUZZ_UNSET;
    double pos[2] = {FUZZ_UNSET, FUZZ_UNSET}, axis[2] = {FUZZ_UNSET, FUZZ_UNSET};
    int rc = grn_network_grain(net, g, &mass, &radius, pos, axis);
    FUZZ_EXPECT("grn_network_grain", rc, GRN_OK, GRN_ERANGE);
    if (rc != GRN_OK && (mass != FUZZ_UNSET || radius != FUZZ_UNSET || pos[0] != FUZZ_UNSET ||
                         axis[0] != FUZZ_UNSET))
        fuzz_fail("grn_network_grain wrote its outputs on failure");
}

static void read_contact(fuzz_input *in, const grn_network *net, size_t n_contacts)
{
    size_t c = fuzz_index(in, n_contacts), i, j;
    grn_force_law law;
    int rc = grn_network_contact(net, c, &i, &j, &law);
    FUZZ_EXPECT("grn_network_contact", rc, GRN_OK, GRN_ERANGE);
    if (rc == GRN_OK && grn_force_law_validate(&law) != GRN_OK)
        fuzz_fail("contact %zu holds an invalid law", c);
}

static void read_region(fuzz_input *in, const grn_network *net, const network_counts *counts)
{
    const char *name = NULL;
    size_t n = 0;
    const size_t *grains = NULL;
    int rc = grn_network_region(net, fuzz_index(in, counts->regions), &name, &n, &grains);
    FUZZ_EXPECT("grn_network_region", rc, GRN_OK, GRN_ERANGE);
    if (rc != GRN_OK)
        return;
    size_t found;
    if (grn_network_find_region(net, name, &found) != GRN_OK)
        fuzz_fail("grn_network_find_region does not find region \"%s\"", name);
    for (size_t k = 0; k < n; k++)
        if (grains[k] >= counts->grains)
            fuzz_fail("region \"%s\" holds grain %zu of %zu", name, grains[k], counts->grains);
}

static void read_chain(fuzz_input *in, const grn_network *net, const network_counts *counts)
{
    size_t chain = fuzz_index(in, counts->chains);
    size_t k = fuzz_index(in, 40);
    size_t g = SIZE_MAX;
    int rc = grn_chain_grain(net, chain, k, &g);
    FUZZ_EXPECT("grn_chain_grain", rc, GRN_OK, GRN_ERANGE);
    if (rc == GRN_OK && g >= counts->grains)
        fuzz_fail("grn_chain_grain gave grain %zu of %zu", g, counts->grains);
    rc = grn_chain_layout(net, fuzz_index(in, counts->chains), NULL, NULL);
    FUZZ_EXPECT("grn_chain_layout", rc, GRN_OK, GRN_ERANGE);
}

static void op_read_back(fuzz_input *in, const grn_network *net, const network_counts *counts)
{
    read_grain(in, net, counts->grains);
    read_contact(in, net, counts->contacts);
    read_region(in, net, counts);
    read_chain(in, net, counts);
}

static void check_law_values(const grn_force_law *law, double z, double force, double energy,
                             double stiffness)
{
    /* 0.4 k underflows to zero for k below about 1e-300, and 0 * inf is NaN:
       an infinite overlap, which no simulation produces, is not checked there */
    if (!isfinite(z) && law->params[0] < 1e-300)
        return;
    if (!(z > 0) && (force != 0 || energy != 0 || stiffness != 0))
        fuzz_fail("law %s (k %.17g, p %.17g) is not zero at z = %g: F %g, U %g, dF/dz %g",
                  law->type->name, law->params[0], law->params[1], z, force, energy, stiffness);
    if (!(force >= 0 && energy >= 0 && stiffness >= 0))
        fuzz_fail("law %s (k %.17g, p %.17g) at z = %.17g: F %g, U %g, dF/dz %g", law->type->name,
                  law->params[0], law->params[1], z, force, energy, stiffness);
}

static void op_eval_law(fuzz_input *in)
{
    grn_force_law law;
    FUZZ_EXPECT("grn_force_law_hertz/power/linear", fuzz_any_law(in, &law), GRN_OK, GRN_EINVAL);
    double z[8], force[8], energy[8], stiffness[8];
    size_t n = fuzz_byte(in) % 9;
    for (size_t k = 0; k < n; k++)
        z[k] = (fuzz_byte(in) & 1) ? fuzz_double(in, 1e-6) : fuzz_near(in, 1e-6);
    int rc = grn_force_law_eval(&law, n, z, force, energy, stiffness);
    FUZZ_EXPECT("grn_force_law_eval", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION);
    if (rc == GRN_OK)
        for (size_t k = 0; k < n; k++)
            check_law_values(&law, z[k], force[k], energy[k], stiffness[k]);
}

static void op_hertz_k(fuzz_input *in)
{
    double young = fuzz_double(in, 2e11);
    double poisson = fuzz_double(in, 0.3);
    double diameter = fuzz_double(in, 5e-3);
    double k = FUZZ_UNSET;
    int rc = grn_force_hertz_k(young, poisson, diameter, &k);
    FUZZ_EXPECT("grn_force_hertz_k", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc == GRN_OK && !(isfinite(k) && k > 0))
        fuzz_fail("grn_force_hertz_k(%.17g, %.17g, %.17g) = GRN_OK with k = %g", young, poisson,
                  diameter, k);
    if (rc != GRN_OK && k != FUZZ_UNSET)
        fuzz_fail("grn_force_hertz_k wrote *k on failure");
}

static void op_add_yjunction(fuzz_input *in, grn_network *net, const network_counts *before)
{
    grn_yjunction_options opts = GRN_YJUNCTION_OPTIONS_INIT;
    opts.n_main = 1 + fuzz_byte(in) % 8;
    opts.n_branch = 1 + fuzz_byte(in) % 8;
    opts.alpha_deg = fuzz_near(in, 45.0);
    if (fuzz_byte(in) & 1)
        opts.mass = fuzz_double(in, 1e-3);
    if (fuzz_byte(in) & 1)
        fuzz_any_law(in, &opts.law);
    opts.branch_contact = fuzz_byte(in) & 1;
    grn_yjunction_layout layout = GRN_YJUNCTION_LAYOUT_INIT;
    grn_yjunction_layout untouched;
    memcpy(&untouched, &layout, sizeof untouched);
    int rc = grn_yjunction_add(net, &opts, &layout);
    FUZZ_EXPECT("grn_yjunction_add", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_EVERSION,
                GRN_ENOMEM);
    if (rc == GRN_OK)
        return;
    network_counts after = count_network(net);
    if (!fuzz_same_bytes(&layout, &untouched, sizeof layout))
        fuzz_fail("grn_yjunction_add wrote *layout on failure");
    if (!same_counts(&after, before))
        fuzz_fail("grn_yjunction_add failed (%s) but changed the network", grn_status_name(rc));
}


/* What rounding the coordinates of two grains can do to their distance:
 * 64 ulps of the larger coordinate (the network's own bare-touch rule). */
static double coordinate_roundoff(const double a[2], const double b[2])
{
    const double big = fmax(fmax(fabs(a[0]), fabs(a[1])), fmax(fabs(b[0]), fabs(b[1])));
    return 64.0 * DBL_EPSILON * big;
}

/* No two grains added by a star overlap (beyond round-off), and every
 * chain's grain 1 touches the junction grain. */
static void check_star_geometry(const grn_network *net, const network_counts *before,
                                const grn_junction_layout *l)
{
    network_counts after = count_network(net);
    for (size_t i = before->grains; i < after.grains; i++)
        for (size_t j = i + 1; j < after.grains; j++) {
            double ri, rj, pi[2], pj[2];
            grn_network_grain(net, i, NULL, &ri, pi, NULL);
            grn_network_grain(net, j, NULL, &rj, pj, NULL);
            const double distance = hypot(pj[0] - pi[0], pj[1] - pi[1]);
            if (distance < (ri + rj) * (1.0 - 1e-8) - coordinate_roundoff(pi, pj))
                fuzz_fail("grn_junction_add laid grains %zu and %zu overlapping (%.17g < %.17g)",
                          i, j, distance, ri + rj);
        }
    double rj, pj[2];
    grn_network_grain(net, l->junction, NULL, &rj, pj, NULL);
    for (size_t c = 0; c < l->n_chains; c++) {
        double r, p[2];
        grn_network_grain(net, l->near[c], NULL, &r, p, NULL);
        const double distance = hypot(p[0] - pj[0], p[1] - pj[1]);
        if (fabs(distance - (r + rj)) > 1e-9 * (r + rj) + coordinate_roundoff(p, pj))
            fuzz_fail("grn_junction_add: chain %zu's grain 1 is %.17g from the junction, not %.17g",
                      c, distance, r + rj);
    }
}

static void op_add_junction(fuzz_input *in, grn_network *net, const network_counts *before)
{
    grn_junction_options opts = GRN_JUNCTION_OPTIONS_INIT;
    opts.n_branches = fuzz_byte(in) % (GRN_JUNCTION_MAX_BRANCHES + 2);
    const size_t used = opts.n_branches < GRN_JUNCTION_MAX_BRANCHES ? opts.n_branches
                                                                    : GRN_JUNCTION_MAX_BRANCHES;
    /* few bytes per chain, so that short inputs build stars too */
    for (size_t k = 0; k < used; k++)
        opts.angle_deg[k] = (fuzz_byte(in) & 7) ? -180.0 + 360.0 * fuzz_byte(in) / 255.0
                                                : fuzz_double(in, 60.0);
    for (size_t c = 0; c <= used; c++) {
        const uint8_t what = fuzz_byte(in);
        opts.chain[c].n = what == 255 ? 0 : 1 + what % 5;
        if (what & 8)
            opts.chain[c].diameter = fuzz_near(in, 5e-3);
        if (what == 16)
            opts.chain[c].mass = fuzz_double(in, 1e-3);
        if (what == 32)
            fuzz_any_law(in, &opts.chain[c].law);
    }
    if (fuzz_byte(in) & 1) {
        opts.origin[0] = fuzz_near(in, 1.0);
        opts.direction_deg = fuzz_double(in, 30.0);
    }
    opts.prefix = (fuzz_byte(in) & 1) ? "s." : NULL;
    grn_junction_layout layout = GRN_JUNCTION_LAYOUT_INIT;
    grn_junction_layout untouched;
    memcpy(&untouched, &layout, sizeof untouched);
    int rc = grn_junction_add(net, &opts, &layout);
    FUZZ_EXPECT("grn_junction_add", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_EVERSION,
                GRN_ENOMEM);
    if (rc == GRN_OK) {
        check_star_geometry(net, before, &layout);
        return;
    }
    network_counts after = count_network(net);
    if (!fuzz_same_bytes(&layout, &untouched, sizeof layout))
        fuzz_fail("grn_junction_add wrote *layout on failure");
    if (!same_counts(&after, before))
        fuzz_fail("grn_junction_add failed (%s) but changed the network", grn_status_name(rc));
}

static void run_briefly(grn_sim *sim, const grn_sim_options *opts, const network_counts *counts)
{
    if (opts->model != GRN_MODEL_AXIAL && opts->model != GRN_MODEL_PLANAR)
        fuzz_fail("grn_sim_create accepted model %d", (int)opts->model);
    size_t n;
    grn_sim_grain_count(sim, &n);
    if (n != counts->grains)
        fuzz_fail("simulation has %zu grains, its network %zu", n, counts->grains);
    if (counts->chains > 0)
        grn_sim_strike_chain(sim, 0, 1.0);
    int rc = grn_sim_step(sim, 20);
    FUZZ_EXPECT("grn_sim_step", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    double kinetic, potential;
    rc = grn_probe_energy(sim, &kinetic, &potential);
    FUZZ_EXPECT("grn_probe_energy", rc, GRN_OK, GRN_EUNSTABLE, GRN_ENOMEM);
    if (rc == GRN_OK && !(isfinite(kinetic) && isfinite(potential)))
        fuzz_fail("grn_probe_energy = GRN_OK with energies %g, %g", kinetic, potential);
}

static void op_simulate(fuzz_input *in, const grn_network *net, const network_counts *counts)
{
    grn_sim_options opts = GRN_SIM_OPTIONS_INIT;
    opts.model = (grn_model)(fuzz_byte(in) % 3); /* 2 is no model */
    opts.sleep = fuzz_byte(in) % 2;
    if (counts->grains > MAX_SIM_GRAINS)
        return;
    grn_sim *sim = FUZZ_NOT_NULL;
    int rc = grn_sim_create(&sim, net, &opts);
    FUZZ_EXPECT("grn_sim_create", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_ENOMEM);
    if (rc != GRN_OK) {
        if (sim != NULL)
            fuzz_fail("grn_sim_create failed but left *sim not NULL");
        return;
    }
    run_briefly(sim, &opts, counts);
    grn_sim_destroy(sim);
}

static void run_call(fuzz_input *in, grn_network *net)
{
    network_counts before = count_network(net);
    switch (fuzz_byte(in) % 11) {
    case 0:
    case 1: op_add_chain(in, net, &before); break;
    case 2: op_add_grain(in, net); break;
    case 3: op_add_contact(in, net, before.grains); break;
    case 4: op_add_region(in, net, before.grains); break;
    case 5: op_read_back(in, net, &before); break;
    case 6: op_eval_law(in); break;
    case 7: op_hertz_k(in); break;
    case 8: op_add_yjunction(in, net, &before); break;
    case 9: op_add_junction(in, net, &before); break;
    default: op_simulate(in, net, &before); break;
    }
    const char *message = grn_network_last_error(net);
    if (message == NULL || strlen(message) >= 256)
        fuzz_fail("grn_network_last_error: NULL or longer than 255 characters");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_input in = {data, size, 0};
    grn_network *net = NULL;
    if (grn_network_create(&net) != GRN_OK)
        return 0;
    for (int calls = 0; fuzz_has_more(&in) && calls < MAX_CALLS; calls++)
        run_call(&in, net);
    grn_network_destroy(net);
    return 0;
}
