/*
 * Simulations (see sim.h): set-up from a network, state access, stepping,
 * events and the checks that keep non-finite numbers from ever reaching a
 * caller.
 */
#include <float.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "integrator_internal.h"
#include "kernel.h"
#include "loads.h"
#include "sleep.h"
#include "network_internal.h"
#include "sim_internal.h"

/* Rest overlaps within this many ulps of the coordinates' magnitude are
 * round-off of the layout ("barely touching") and are set to exactly zero:
 * far from the origin, |x_j - x_i| carries an error of a few ulps of |x|. */
#define REST_OVERLAP_ULPS 64.0
/* Geometric coefficients this close to 0 or +-1 are set to those values. */
#define COEF_SNAP 1e-12
/* Two contact normals of one grain are collinear if |n1 x n2| is below this. */
#define COLLINEAR_TOL 1e-9
/* Off-axis velocity/displacement tolerance for one-dof grains (relative). */
#define AXIS_TOL 1e-12
/* The energy bound is checked at every this many state checks. */
#define ENERGY_CHECK_EVERY 16

/* ---- creation ----------------------------------------------------------- */

static int check_options(grn_sim_options *o, const grn_sim_options *given, char *err)
{
    const grn_sim_options defaults = GRN_SIM_OPTIONS_INIT;
    *o = defaults;
    o->integrator = grn_integrator_verlet;
    if (!given)
        return GRN_OK;
    if (given->struct_size != sizeof(grn_sim_options))
        return grn__fail(err, GRN_EVERSION, "grn_sim_options size %zu, expected %zu",
                         given->struct_size, sizeof(grn_sim_options));
    *o = *given;
    if (o->model != GRN_MODEL_AXIAL && o->model != GRN_MODEL_PLANAR)
        return grn__fail(err, GRN_EINVAL, "unknown model %d", (int)o->model);
    if (!grn__positive(o->dt))
        return grn__fail(err, GRN_EINVAL, "dt must be finite and > 0 (got %g)", o->dt);
    if (!(o->max_energy_error > 0.0))
        return grn__fail(err, GRN_EINVAL, "max_energy_error must be > 0 (inf to disable)");
    if (o->check_interval < 1)
        return grn__fail(err, GRN_EINVAL, "check_interval must be >= 1");
    if (o->sleep != 0 && o->sleep != 1)
        return grn__fail(err, GRN_EINVAL, "sleep must be 0 or 1");
    if (!(isfinite(o->rtol) && o->rtol >= 0.0 && isfinite(o->atol) && o->atol >= 0.0))
        return grn__fail(err, GRN_EINVAL, "rtol and atol must be finite and >= 0");
    if (!o->integrator)
        o->integrator = grn_integrator_verlet;
    int rc = grn__integrator_type_check(o->integrator);
    if (rc != GRN_OK)
        return grn__fail(err, rc, "invalid integrator type");
    return GRN_OK;
}

static int alloc_arrays(grn_sim *s, size_t ng, size_t nc)
{
    size_t g1 = ng ? ng : 1, c1 = nc ? nc : 1;
    s->mass = malloc(g1 * sizeof(double));
    s->radius = malloc(g1 * sizeof(double));
    s->ref = malloc(2 * g1 * sizeof(double));
    s->axis = malloc(2 * g1 * sizeof(double));
    s->dof0 = malloc(g1 * sizeof(size_t));
    s->ndof = malloc(g1);
    s->junction_flag = calloc(g1, 1);
    s->kinematic = calloc(g1, 1);
    s->wall = calloc(g1, 1);
    s->linear_contact = calloc(c1, 1);
    s->ci = malloc(c1 * sizeof(size_t));
    s->cj = malloc(c1 * sizeof(size_t));
    s->claw = malloc(c1 * sizeof(size_t));
    s->z0 = malloc(c1 * sizeof(double));
    s->z_open = malloc(c1 * sizeof(double));
    s->normal = malloc(2 * c1 * sizeof(double));
    s->rest_len = malloc(c1 * sizeof(double));
    s->gdof = malloc(4 * c1 * sizeof(size_t));
    s->gcoef = malloc(4 * c1 * sizeof(double));
    s->laws = malloc(c1 * sizeof(grn_force_law));
    return s->mass && s->radius && s->ref && s->axis && s->dof0 && s->ndof &&
                   s->junction_flag && s->kinematic && s->wall && s->linear_contact && s->ci && s->cj && s->claw && s->z0 && s->z_open &&
                   s->normal && s->rest_len && s->gdof && s->gcoef && s->laws
               ? GRN_OK
               : GRN_ENOMEM;
}

/* Grains: copy, and give each its degrees of freedom in order. */
static int setup_grains(grn_sim *s, const grn_network *net)
{
    size_t dof = 0;
    for (size_t g = 0; g < s->n_grains; g++) {
        const grn__grain *gr = &net->grains[g];
        s->mass[g] = gr->mass;
        s->radius[g] = gr->radius;
        s->ref[2 * g] = gr->pos[0];
        s->ref[2 * g + 1] = gr->pos[1];
        s->axis[2 * g] = gr->axis[0];
        s->axis[2 * g + 1] = gr->axis[1];
        s->dof0[g] = dof;
        s->ndof[g] = (s->model == GRN_MODEL_AXIAL && gr->has_axis) ? 1 : 2;
        s->kinematic[g] = (unsigned char)(gr->fixed || gr->wall);
        s->wall[g] = (unsigned char)gr->wall;
        s->n_kin_dofs += s->kinematic[g] ? s->ndof[g] : 0;
        dof += s->ndof[g];
    }
    s->n_dof = dof;
    s->q = calloc(dof, sizeof(double));
    s->v = calloc(dof, sizeof(double));
    s->im = malloc(dof * sizeof(double));
    s->kin_dofs = malloc((s->n_kin_dofs ? s->n_kin_dofs : 1) * sizeof(size_t));
    if (!s->q || !s->v || !s->im || !s->kin_dofs)
        return GRN_ENOMEM;
    size_t k_kin = 0;
    for (size_t g = 0; g < s->n_grains; g++)
        for (unsigned k = 0; k < s->ndof[g]; k++) {
            const size_t d = s->dof0[g] + k;
            /* a body that never moves: its accelerations are zeroed (kernel.c);
             * im 1 keeps the arithmetic finite */
            s->im[d] = s->kinematic[g] ? 1.0 : 1.0 / s->mass[g];
            if (s->kinematic[g])
                s->kin_dofs[k_kin++] = d;
        }
    return GRN_OK;
}

static int same_law(const grn_force_law *a, const grn_force_law *b)
{
    if (a->type != b->type)
        return 0;
    for (int k = 0; k < GRN_FORCE_MAX_PARAMS; k++)
        if (!(a->params[k] == b->params[k]))
            return 0;
    return 1;
}

static size_t intern_law(grn_sim *s, const grn_force_law *law)
{
    for (size_t l = 0; l < s->n_laws; l++)
        if (same_law(&s->laws[l], law))
            return l;
    s->laws[s->n_laws] = *law;
    s->ledger.dissipative |= grn__law_dissipative(law);
    return s->n_laws++;
}

/* With damped contacts each contact keeps its dissipated energy. */
static int setup_ledger(grn_sim *s)
{
    if (!s->ledger.dissipative)
        return GRN_OK;
    const size_t nc = s->n_contacts ? s->n_contacts : 1;
    s->ledger.contact_dissipated = calloc(nc, sizeof(double));
    s->ledger.hot_power = malloc(nc * sizeof(double));
    s->ledger.hot_contacts = malloc(nc * sizeof(size_t));
    s->ledger.rec_power = malloc(nc * sizeof(double));
    s->ledger.rec_contacts = malloc(nc * sizeof(size_t));
    return s->ledger.contact_dissipated && s->ledger.hot_power && s->ledger.hot_contacts && s->ledger.rec_power &&
                   s->ledger.rec_contacts
               ? GRN_OK
               : GRN_ENOMEM;
}

/* A method that needs a(q) alone cannot step damped contacts. */
static int check_integrator_fits(grn_sim *s)
{
    if (s->ledger.dissipative && (s->itype->flags & GRN_INTEGRATOR_VELOCITY_FREE))
        return grn__fail(s->err, GRN_EUNSUPPORTED,
                         "integrator %s needs forces of the positions alone; the network has "
                         "dissipative contacts (use verlet, position_verlet, rk4, dopri5 or gear5)",
                         s->itype->name);
    return GRN_OK;
}

static double snap(double x)
{
    if (fabs(x) < COEF_SNAP)
        return 0.0;
    if (fabs(x - 1.0) < COEF_SNAP)
        return 1.0;
    if (fabs(x + 1.0) < COEF_SNAP)
        return -1.0;
    return x;
}

/* Axial-model coefficients of z = z0 + sum w_m q[d_m]: dz/du_i = +n and
 * dz/du_j = -n, projected on each grain's degrees of freedom. */
static void setup_axial_coefficients(grn_sim *s, size_t c)
{
    size_t *d = s->gdof + 4 * c;
    double *w = s->gcoef + 4 * c;
    const double *n = s->normal + 2 * c;
    const size_t grains[2] = {s->ci[c], s->cj[c]};
    const double sign[2] = {1.0, -1.0};
    int m = 0;
    for (int e = 0; e < 2; e++) {
        size_t g = grains[e];
        if (s->ndof[g] == 1) {
            d[m] = s->dof0[g];
            w[m++] = snap(sign[e] * (n[0] * s->axis[2 * g] + n[1] * s->axis[2 * g + 1]));
        } else {
            d[m] = s->dof0[g];
            w[m++] = snap(sign[e] * n[0]);
            d[m] = s->dof0[g] + 1;
            w[m++] = snap(sign[e] * n[1]);
        }
    }
    for (; m < 4; m++) {
        d[m] = d[0];
        w[m] = 0.0;
    }
}

/* A contact with a wall: the normal is the wall's (from i to j), the rest
 * separation the grain's distance from the plane, which must be positive. */
static int setup_wall_contact(grn_sim *s, size_t c)
{
    const size_t i = s->ci[c], j = s->cj[c];
    const size_t w = s->wall[i] ? i : j, g = s->wall[i] ? j : i;
    const double nx = s->axis[2 * w], ny = s->axis[2 * w + 1];
    const double L = (s->ref[2 * g] - s->ref[2 * w]) * nx + (s->ref[2 * g + 1] - s->ref[2 * w + 1]) * ny;
    if (!(L > 0.0) || !isfinite(L))
        return grn__fail(s->err, GRN_EINVAL,
                         "contact %zu: grain %zu is not on the side of wall %zu its normal points to",
                         c, g, w);
    const double sign = w == i ? 1.0 : -1.0;
    const double z0 = s->radius[g] - L;
    const double scale = s->radius[g] + fabs(s->ref[2 * g]) + fabs(s->ref[2 * g + 1]) +
                         fabs(s->ref[2 * w]) + fabs(s->ref[2 * w + 1]);
    s->z0[c] = fabs(z0) <= REST_OVERLAP_ULPS * DBL_EPSILON * scale ? 0.0 : z0;
    s->z_open[c] = DBL_EPSILON * DBL_EPSILON * s->radius[g];
    s->rest_len[c] = L;
    s->normal[2 * c] = sign * nx;
    s->normal[2 * c + 1] = sign * ny;
    s->linear_contact[c] = 1;
    setup_axial_coefficients(s, c);
    return GRN_OK;
}

/* The contacts that touch a fixed grain or a wall (grn_sim_body_force()). */
static int list_kinematic_contacts(grn_sim *s)
{
    s->kin_contacts = malloc((s->n_contacts ? s->n_contacts : 1) * sizeof(size_t));
    if (!s->kin_contacts)
        return GRN_ENOMEM;
    s->n_kin_contacts = 0;
    for (size_t c = 0; c < s->n_contacts; c++)
        if (s->kinematic[s->ci[c]] || s->kinematic[s->cj[c]])
            s->kin_contacts[s->n_kin_contacts++] = c;
    return GRN_OK;
}

static int setup_contacts(grn_sim *s, const grn_network *net)
{
    for (size_t c = 0; c < s->n_contacts; c++) {
        const grn__contact *ct = &net->contacts[c];
        size_t i = ct->i, j = ct->j;
        s->ci[c] = i;
        s->cj[c] = j;
        s->claw[c] = intern_law(s, &ct->law);
        if (s->kinematic[i] && s->kinematic[j])
            return grn__fail(s->err, GRN_EINVAL,
                             "contact %zu joins grains %zu and %zu, which never move", c, i, j);
        if (s->wall[i] || s->wall[j]) {
            int rc = setup_wall_contact(s, c);
            if (rc != GRN_OK)
                return rc;
            continue;
        }
        double dx = s->ref[2 * j] - s->ref[2 * i], dy = s->ref[2 * j + 1] - s->ref[2 * i + 1];
        double L = sqrt(dx * dx + dy * dy);
        if (!isfinite(L)) /* the squares overflowed: hypot() does not */
            L = hypot(dx, dy);
        if (!(L > 0.0))
            return grn__fail(s->err, GRN_EINVAL, "contact %zu joins grains %zu and %zu at the same place",
                             c, i, j);
        if (!isfinite(L))
            return grn__fail(s->err, GRN_EINVAL,
                             "contact %zu joins grains %zu and %zu too far apart to measure", c, i,
                             j);
        double rsum = s->radius[i] + s->radius[j];
        double z0 = rsum - L;
        double scale = rsum + fabs(s->ref[2 * i]) + fabs(s->ref[2 * i + 1]) +
                       fabs(s->ref[2 * j]) + fabs(s->ref[2 * j + 1]);
        s->z0[c] = fabs(z0) <= REST_OVERLAP_ULPS * DBL_EPSILON * scale ? 0.0 : z0;
        s->z_open[c] = DBL_EPSILON * DBL_EPSILON * rsum;
        s->rest_len[c] = L;
        s->normal[2 * c] = dx / L;
        s->normal[2 * c + 1] = dy / L;
        setup_axial_coefficients(s, c);
    }
    return GRN_OK;
}

static int cmp_pair(const void *a, const void *b)
{
    const size_t *x = a, *y = b;
    if (x[0] != y[0])
        return (x[0] > y[0]) - (x[0] < y[0]);
    return (x[1] > y[1]) - (x[1] < y[1]);
}

static int check_duplicate_pairs(grn_sim *s)
{
    size_t n = s->n_contacts;
    size_t *pairs = malloc((n ? n : 1) * 2 * sizeof(size_t));
    if (!pairs)
        return grn__fail(s->err, GRN_ENOMEM, "out of memory checking contacts");
    for (size_t c = 0; c < n; c++) {
        size_t i = s->ci[c], j = s->cj[c];
        pairs[2 * c] = i < j ? i : j;
        pairs[2 * c + 1] = i < j ? j : i;
    }
    qsort(pairs, n, 2 * sizeof(size_t), cmp_pair);
    int rc = GRN_OK;
    for (size_t c = 1; c < n && rc == GRN_OK; c++)
        if (cmp_pair(pairs + 2 * (c - 1), pairs + 2 * c) == 0)
            rc = grn__fail(s->err, GRN_EINVAL, "grains %zu and %zu are joined by two contacts",
                           pairs[2 * c], pairs[2 * c + 1]);
    free(pairs);
    return rc;
}

/* A grain is a junction grain when two of its contact normals differ. */
static int find_junctions(grn_sim *s)
{
    double *first = calloc(2 * s->n_grains, sizeof(double));
    if (!first)
        return GRN_ENOMEM;
    for (size_t c = 0; c < s->n_contacts; c++) {
        const double *n = s->normal + 2 * c;
        const size_t ends[2] = {s->ci[c], s->cj[c]};
        for (int e = 0; e < 2; e++) {
            if (s->kinematic[ends[e]]) /* never moves: nothing to linearise */
                continue;
            double *f = first + 2 * ends[e];
            if (f[0] == 0.0 && f[1] == 0.0) {
                f[0] = n[0];
                f[1] = n[1];
            } else if (fabs(f[0] * n[1] - f[1] * n[0]) > COLLINEAR_TOL) {
                s->junction_flag[ends[e]] = 1;
            }
        }
    }
    free(first);
    s->n_junctions = 0;
    for (size_t g = 0; g < s->n_grains; g++)
        s->n_junctions += s->junction_flag[g];
    s->junctions = malloc((s->n_junctions ? s->n_junctions : 1) * sizeof(size_t));
    if (!s->junctions)
        return GRN_ENOMEM;
    for (size_t g = 0, k = 0; g < s->n_grains; g++)
        if (s->junction_flag[g])
            s->junctions[k++] = g;
    return GRN_OK;
}

static int copy_regions_and_chains(grn_sim *s, const grn_network *net)
{
    s->n_regions = net->n_regions;
    s->region_n = calloc(s->n_regions ? s->n_regions : 1, sizeof(size_t));
    s->region_grains = calloc(s->n_regions ? s->n_regions : 1, sizeof(size_t *));
    if (!s->region_n || !s->region_grains)
        return GRN_ENOMEM;
    for (size_t r = 0; r < s->n_regions; r++) {
        size_t n = net->regions[r].n;
        s->region_grains[r] = malloc((n ? n : 1) * sizeof(size_t));
        if (!s->region_grains[r])
            return GRN_ENOMEM;
        if (n)
            memcpy(s->region_grains[r], net->regions[r].grains, n * sizeof(size_t));
        s->region_n[r] = n;
    }
    s->n_chains = net->n_chains;
    size_t nch = s->n_chains ? s->n_chains : 1;
    s->chain_first = malloc(nch * sizeof(size_t));
    s->chain_n = malloc(nch * sizeof(size_t));
    s->chain_axis = malloc(2 * nch * sizeof(double));
    if (!s->chain_first || !s->chain_n || !s->chain_axis)
        return GRN_ENOMEM;
    for (size_t k = 0; k < s->n_chains; k++) {
        s->chain_first[k] = net->chains[k].first_grain;
        s->chain_n[k] = net->chains[k].n;
        s->chain_axis[2 * k] = net->chains[k].axis[0];
        s->chain_axis[2 * k + 1] = net->chains[k].axis[1];
    }
    return GRN_OK;
}

static int setup_integrator(grn_sim *s, double rtol, double atol)
{
    const size_t bytes = s->itype->workspace_size(s->n_dof);
    if (bytes == SIZE_MAX) /* does not fit (grn__workspace_bytes()) */
        return GRN_ENOMEM;
    s->ws = calloc(1, bytes ? bytes : 1);
    if (!s->ws)
        return GRN_ENOMEM;
    grn__set_tolerance_fn set = grn__integrator_set_tolerance_fn(s->itype);
    if (set && (rtol > 0.0 || atol > 0.0))
        return set(s->ws, rtol, atol);
    return GRN_OK;
}

static int build(grn_sim *s, const grn_network *net, const grn_sim_options *o)
{
    int rc = alloc_arrays(s, s->n_grains, s->n_contacts);
    if (rc == GRN_OK)
        rc = setup_grains(s, net);
    if (rc == GRN_OK)
        rc = grn__loads_setup(s);
    if (rc == GRN_OK)
        rc = setup_contacts(s, net);
    if (rc == GRN_OK)
        rc = check_duplicate_pairs(s);
    if (rc == GRN_OK)
        rc = find_junctions(s);
    if (rc == GRN_OK)
        rc = copy_regions_and_chains(s, net);
    if (rc == GRN_OK)
        rc = list_kinematic_contacts(s);
    if (rc == GRN_OK)
        rc = check_integrator_fits(s);
    if (rc == GRN_OK)
        rc = setup_ledger(s);
    if (rc == GRN_OK)
        rc = grn__kernel_plan(s);
    if (rc == GRN_OK)
        rc = grn__sleep_setup(s);
    if (rc == GRN_OK)
        rc = setup_integrator(s, o->rtol, o->atol);
    return rc;
}

int grn_sim_create(grn_sim **out, const grn_network *net, const grn_sim_options *opts)
{
    if (!out)
        return GRN_EINVAL;
    *out = NULL;
    if (!net)
        return GRN_EINVAL;
    grn_sim *s = calloc(1, sizeof *s);
    if (!s)
        return GRN_ENOMEM;
    grn_sim_options o;
    int rc = check_options(&o, opts, s->err);
    if (rc == GRN_OK && net->n_grains == 0)
        rc = GRN_EINVAL;
    if (rc == GRN_OK) {
        s->model = o.model;
        s->dt = o.dt;
        s->max_energy_error = o.max_energy_error;
        s->check_interval = o.check_interval;
        s->itype = o.integrator;
        s->sleep.reach = grn__integrator_reach(o.integrator);
        s->sleep.sleeping = o.sleep && s->sleep.reach > 0;
        s->n_grains = net->n_grains;
        s->n_contacts = net->n_contacts;
        rc = build(s, net, &o);
    }
    if (rc != GRN_OK) {
        grn_sim_destroy(s);
        return rc;
    }
    *out = s;
    return GRN_OK;
}

void grn_sim_destroy(grn_sim *s)
{
    if (!s)
        return;
    grn__observers_destroy(&s->observers);
    grn__loads_free(s);
    for (size_t r = 0; r < s->n_regions && s->region_grains; r++)
        free(s->region_grains[r]);
    grn__kernel_free(&s->plan);
    grn__sleep_free(&s->sleep);
    void *arrays[] = {s->mass, s->radius, s->ref, s->axis, s->dof0, s->ndof,
                      s->junction_flag, s->q, s->v, s->im, s->ci, s->cj, s->claw, s->z0,
                      s->z_open, s->normal, s->rest_len, s->gdof, s->gcoef, s->laws,
                      s->region_n, s->region_grains, s->chain_first, s->chain_n, s->chain_axis,
                      s->junctions, s->ws, s->kinematic, s->wall, s->linear_contact, s->kin_dofs,
                      s->kin_contacts, s->ledger.contact_dissipated, s->ledger.hot_power,
                      s->ledger.hot_contacts, s->ledger.rec_power, s->ledger.rec_contacts};
    for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++)
        free(arrays[k]);
    free(s);
}

/* ---- simple queries ---------------------------------------------------------- */

const char *grn_sim_last_error(const grn_sim *s) { return s ? s->err : "NULL simulation"; }

int grn_sim_model(const grn_sim *s, grn_model *model)
{
    if (!s || !model)
        return GRN_EINVAL;
    *model = s->model;
    return GRN_OK;
}

int grn_sim_grain_count(const grn_sim *s, size_t *count)
{
    if (!s || !count)
        return GRN_EINVAL;
    *count = s->n_grains;
    return GRN_OK;
}

int grn_sim_dof_count(const grn_sim *s, size_t *count)
{
    if (!s || !count)
        return GRN_EINVAL;
    *count = s->n_dof;
    return GRN_OK;
}

int grn_sim_time(const grn_sim *s, double *t)
{
    if (!s || !t)
        return GRN_EINVAL;
    *t = s->t;
    return GRN_OK;
}

int grn_sim_dt(const grn_sim *s, double *dt)
{
    if (!s || !dt)
        return GRN_EINVAL;
    *dt = s->dt;
    return GRN_OK;
}

int grn_sim_set_dt(grn_sim *s, double dt)
{
    if (!s)
        return GRN_EINVAL;
    if (!grn__positive(dt))
        return grn__fail(s->err, GRN_EINVAL, "dt must be finite and > 0 (got %g)", dt);
    if (s->sleep.sleeping && dt > s->dt)
        grn__sleep_wake_all(s); /* a grain asleep still may drift with the longer step */
    s->dt = dt;
    s->t_base = s->t;
    s->k_since_base = 0;
    return GRN_OK;
}

int grn_sim_integrator(const grn_sim *s, const grn_integrator_type **type)
{
    if (!s || !type)
        return GRN_EINVAL;
    *type = s->itype;
    return GRN_OK;
}

int grn_sim_stats(const grn_sim *s, grn_integrator_stats *stats)
{
    if (!s || !stats)
        return GRN_EINVAL;
    *stats = s->stats;
    return GRN_OK;
}

int grn_sim_is_junction(const grn_sim *s, size_t g, int *is_junction)
{
    if (!s || !is_junction)
        return GRN_EINVAL;
    if (g >= s->n_grains)
        return GRN_ERANGE; /* a const getter records no message (status.h) */
    *is_junction = s->junction_flag[g];
    return GRN_OK;
}

/* ---- state ---------------------------------------------------------------- */

/* The state changed from outside: the integrator and the energy reference
 * are set up again at the next step, and the observers start from the new
 * state (between stepping calls every position is up to date: finish_call()). */
static void state_changed(grn_sim *s)
{
    s->ready = 0;
    grn__observers_restart(&s->observers, s);
}

int grn_sim_reset(grn_sim *s)
{
    if (!s)
        return GRN_EINVAL;
    memset(s->q, 0, s->n_dof * sizeof(double));
    memset(s->v, 0, s->n_dof * sizeof(double));
    if (s->sleep.sleeping)
        grn__sleep_forget(s);
    s->t = s->t_base = 0.0;
    s->k_since_base = s->steps = 0;
    s->failed = 0;
    s->junction_max2 = 0.0;
    state_changed(s);
    grn__clear_error(s->err);
    return GRN_OK;
}

void grn__sim_grain_velocity(const grn_sim *s, size_t g, double v[2])
{
    const double *x = s->v + s->dof0[g];
    if (s->ndof[g] == 1) {
        v[0] = x[0] * s->axis[2 * g];
        v[1] = x[0] * s->axis[2 * g + 1];
    } else {
        v[0] = x[0];
        v[1] = x[1];
    }
}

void grn__sim_grain_displacement(const grn_sim *s, size_t g, double u[2])
{
    const double *x = s->q + s->dof0[g];
    if (s->ndof[g] == 1) {
        u[0] = x[0] * s->axis[2 * g];
        u[1] = x[0] * s->axis[2 * g + 1];
    } else {
        u[0] = x[0];
        u[1] = x[1];
    }
}

/* Whether plane vector x leaves the unit axis (ax, ay) by more than
 * AXIS_TOL of its length; in coordinates scaled by a power of two (exact)
 * when its length overflows. */
static int off_axis(const double x[2], double ax, double ay)
{
    double x0 = x[0], x1 = x[1];
    if (!isfinite(hypot(x0, x1))) {
        x0 *= 0x1p-600;
        x1 *= 0x1p-600;
    }
    return fabs(x0 * ay - x1 * ax) > AXIS_TOL * hypot(x0, x1);
}

/* Write a plane vector into grain g's degrees of freedom of `dst`. */
static int set_grain_vector(grn_sim *s, size_t g, const double x[2], double *dst,
                            const char *what)
{
    if (!x || !grn__finite2(x))
        return grn__fail(s->err, GRN_EINVAL, "%s of grain %zu must be two finite numbers", what, g);
    if (g >= s->n_grains)
        return grn__fail(s->err, GRN_ERANGE, "grain %zu: the simulation has %zu grains", g,
                         s->n_grains);
    if (s->failed)
        return grn__fail(s->err, GRN_ESTATE, "the simulation is unstable: call grn_sim_reset()");
    if (s->kinematic[g])
        return grn__fail(s->err, GRN_EINVAL,
                         "grain %zu is a fixed grain or a wall: only a driver moves it", g);
    double *d = dst + s->dof0[g];
    if (s->ndof[g] == 2) {
        d[0] = x[0];
        d[1] = x[1];
    } else {
        const double ax = s->axis[2 * g], ay = s->axis[2 * g + 1];
        const double along = x[0] * ax + x[1] * ay;
        if (off_axis(x, ax, ay))
            return grn__fail(s->err, GRN_EINVAL,
                             "%s of grain %zu is not along its axis (%g, %g) in the axial model",
                             what, g, ax, ay);
        if (!isfinite(along))
            return grn__fail(s->err, GRN_EINVAL,
                             "%s of grain %zu is too large: its component along the axis "
                             "overflows",
                             what, g);
        d[0] = along;
    }
    state_changed(s);
    grn__clear_error(s->err);
    return GRN_OK;
}

int grn_sim_set_velocity(grn_sim *s, size_t g, const double v[2])
{
    if (!s)
        return GRN_EINVAL;
    return set_grain_vector(s, g, v, s->v, "velocity");
}

int grn_sim_set_displacement(grn_sim *s, size_t g, const double u[2])
{
    if (!s)
        return GRN_EINVAL;
    return set_grain_vector(s, g, u, s->q, "displacement");
}

static int get_grain_vector(const grn_sim *s, size_t g, double out[2], int velocity)
{
    if (!s || !out)
        return GRN_EINVAL;
    if (g >= s->n_grains)
        return GRN_ERANGE; /* a const getter records no message (status.h) */
    double x[2];
    if (velocity)
        grn__sim_grain_velocity(s, g, x);
    else
        grn__sim_grain_displacement(s, g, x);
    if (!grn__finite2(x))
        return GRN_EUNSTABLE;
    out[0] = x[0];
    out[1] = x[1];
    return GRN_OK;
}

int grn_sim_velocity(const grn_sim *s, size_t g, double v[2])
{
    return get_grain_vector(s, g, v, 1);
}

int grn_sim_displacement(const grn_sim *s, size_t g, double u[2])
{
    return get_grain_vector(s, g, u, 0);
}

int grn_sim_set_error(grn_sim *s, int status, const char *fmt, ...)
{
    if (!s || !fmt)
        return status;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->err, GRN_ERRMSG_SIZE, fmt, ap);
    va_end(ap);
    return status;
}

int grn_sim_grain(const grn_sim *s, size_t g, double *mass, double *radius, double ref[2])
{
    if (!s)
        return GRN_EINVAL;
    if (g >= s->n_grains)
        return GRN_ERANGE; /* a const getter records no message (status.h) */
    if (mass)
        *mass = s->mass[g];
    if (radius)
        *radius = s->radius[g];
    if (ref) {
        ref[0] = s->ref[2 * g];
        ref[1] = s->ref[2 * g + 1];
    }
    return GRN_OK;
}

int grn_sim_chain_count(const grn_sim *s, size_t *count)
{
    if (!s || !count)
        return GRN_EINVAL;
    *count = s->n_chains;
    return GRN_OK;
}

int grn_sim_chain(const grn_sim *s, size_t chain, size_t *first, size_t *n, double axis[2])
{
    if (!s)
        return GRN_EINVAL;
    if (chain >= s->n_chains)
        return GRN_ERANGE;
    if (first)
        *first = s->chain_first[chain];
    if (n)
        *n = s->chain_n[chain];
    if (axis) {
        axis[0] = s->chain_axis[2 * chain];
        axis[1] = s->chain_axis[2 * chain + 1];
    }
    return GRN_OK;
}

int grn_sim_contact_count(const grn_sim *s, size_t *count)
{
    if (!s || !count)
        return GRN_EINVAL;
    *count = s->n_contacts;
    return GRN_OK;
}

int grn_sim_contact(const grn_sim *s, size_t c, size_t *i, size_t *j, grn_force_law *law)
{
    if (!s)
        return GRN_EINVAL;
    if (c >= s->n_contacts)
        return GRN_ERANGE; /* a const getter records no message (status.h) */
    if (i)
        *i = s->ci[c];
    if (j)
        *j = s->cj[c];
    if (law)
        *law = s->laws[s->claw[c]];
    return GRN_OK;
}

int grn_sim_strike_chain(grn_sim *s, size_t chain, double vimp)
{
    if (!s)
        return GRN_EINVAL;
    if (chain >= s->n_chains)
        return grn__fail(s->err, GRN_ERANGE, "chain %zu: the network has %zu chains", chain,
                         s->n_chains);
    if (!grn__positive(vimp))
        return grn__fail(s->err, GRN_EINVAL, "impact speed must be finite and > 0 (got %g)", vimp);
    size_t striker = s->chain_first[chain] + s->chain_n[chain] - 1;
    const double v[2] = {-vimp * s->chain_axis[2 * chain], -vimp * s->chain_axis[2 * chain + 1]};
    return grn_sim_set_velocity(s, striker, v);
}

int grn_sim_awake_count(const grn_sim *s, size_t *awake_dofs)
{
    if (!s || !awake_dofs)
        return GRN_EINVAL;
    *awake_dofs = s->sleep.sleeping ? grn__sleep_awake_count(s) : s->n_dof;
    return GRN_OK;
}

int grn_sim_junction_displacement(const grn_sim *s, double *max_over_d)
{
    if (!s || !max_over_d)
        return GRN_EINVAL;
    if (!isfinite(s->junction_max2))
        return GRN_EUNSTABLE;
    *max_over_d = sqrt(s->junction_max2);
    return GRN_OK;
}

/* ---- energy and checks -------------------------------------------------------- */

/* Length of the block of contacts from c0 that share one law (<= GRN_BLOCK). */
static size_t same_law_block(const grn_sim *s, size_t c0)
{
    size_t n = 1;
    while (n < GRN_BLOCK && c0 + n < s->n_contacts && s->claw[c0 + n] == s->claw[c0])
        n++;
    return n;
}

void grn__sim_contact_energies(const grn_sim *s, double *U)
{
    double z[GRN_BLOCK];
    for (size_t c = 0; c < s->n_contacts;) {
        size_t n = same_law_block(s, c);
        const grn_force_law *law = &s->laws[s->claw[c]];
        grn__kernel_overlaps(s, c, n, z);
        law->type->eval(law->params, n, z, NULL, U + c, NULL);
        c += n;
    }
}

/* Contact energy of contacts c .. c+n-1, which share one law. */
static double contacts_energy(const grn_sim *s, size_t c, size_t n)
{
    double e = 0.0, z[GRN_BLOCK], U[GRN_BLOCK];
    const grn_force_law *law = &s->laws[s->claw[c]];
    for (size_t b = 0; b < n; b += GRN_BLOCK) {
        size_t nb = n - b < GRN_BLOCK ? n - b : GRN_BLOCK;
        grn__kernel_overlaps(s, c + b, nb, z);
        law->type->eval(law->params, nb, z, NULL, U, NULL);
        for (size_t k = 0; k < nb; k++)
            e += U[k];
    }
    return e;
}

/* The dofs that move: the integrator's ranges when grains sleep (possibly
 * none), else one range of all. */
static int moving_ranges(grn_sim *s, size_t *n, const size_t **ranges, size_t all[2])
{
    if (s->sleep.sleeping)
        return grn__sleep_ranges(s, n, ranges);
    all[0] = 0;
    all[1] = s->n_dof;
    *n = 1;
    *ranges = all;
    return GRN_OK;
}

/* Kinetic and contact (elastic) energy from the moving part: sleeping dofs
 * add their (constant) kinetic energy, and their contacts are open.
 * GRN_OK or GRN_ENOMEM. */
static int energy_parts(grn_sim *s, double *kinetic, double *elastic)
{
    size_t n, all[2];
    const size_t *ranges;
    double ke = s->sleep.sleep_ke, pe = 0.0;
    if (moving_ranges(s, &n, &ranges, all) != GRN_OK)
        return GRN_ENOMEM;
    for (size_t k = 0; k < n; k++)
        for (size_t d = ranges[2 * k]; d < ranges[2 * k + 1]; d++)
            ke += 0.5 * s->v[d] * s->v[d] / s->im[d];
    /* bodies moved only by drivers carry no kinetic energy of the system */
    for (size_t k = 0; k < s->n_kin_dofs; k++) {
        const size_t d = s->kin_dofs[k];
        ke -= 0.5 * s->v[d] * s->v[d];
    }
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        const grn__run *run = &s->plan.runs[r];
        size_t iv[2 * GRN_RUN_INTERVALS], n_iv = grn__run_intervals(run, iv);
        for (size_t k = 0; k < n_iv; k++)
            if (iv[2 * k] < iv[2 * k + 1])
                pe += contacts_energy(s, run->c0 + iv[2 * k], iv[2 * k + 1] - iv[2 * k]);
    }
    for (size_t g = 0; g < s->plan.n_general; g++)
        pe += contacts_energy(s, s->plan.general[g], 1);
    *kinetic = ke;
    *elastic = pe;
    return GRN_OK;
}

int grn__sim_total_energy(grn_sim *s, double *total)
{
    double ke, pe;
    if (energy_parts(s, &ke, &pe) != GRN_OK)
        return GRN_ENOMEM;
    *total = ke + pe;
    return GRN_OK;
}

int grn__sim_fail_unstable(grn_sim *s, const char *why)
{
    s->failed = 1;
    size_t bad = s->n_grains;
    for (size_t g = 0; g < s->n_grains && bad == s->n_grains; g++)
        for (unsigned k = 0; k < s->ndof[g]; k++)
            if (!isfinite(s->q[s->dof0[g] + k]) || !isfinite(s->v[s->dof0[g] + k]))
                bad = g;
    if (bad < s->n_grains)
        return grn__fail(s->err, GRN_EUNSTABLE, "unstable at step %llu (t = %.9g s): %s; grain %zu is not finite",
                         s->steps, s->t, why, bad);
    return grn__fail(s->err, GRN_EUNSTABLE, "unstable at step %llu (t = %.9g s): %s", s->steps,
                     s->t, why);
}

/* Whether the moving dofs are finite; GRN_ENOMEM if their ranges could
 * not be built. */
static int state_is_finite(grn_sim *s, int *finite)
{
    size_t n, all[2];
    const size_t *ranges;
    if (moving_ranges(s, &n, &ranges, all) != GRN_OK)
        return GRN_ENOMEM;
    int ok = 1;
    for (size_t k = 0; k < n; k++)
        for (size_t d = ranges[2 * k]; d < ranges[2 * k + 1]; d++)
            ok &= isfinite(s->q[d]) & isfinite(s->v[d]);
    *finite = ok;
    return GRN_OK;
}

static int out_of_memory(grn_sim *s, const char *what)
{
    return grn__fail(s->err, GRN_ENOMEM, "out of memory %s", what);
}

/* Full check: finite state, and every ENERGY_CHECK_EVERY-th time (and at
 * the end of every stepping call) the energy within its bound. */
/* Work done from outside since the reference: loads (exact) and drivers. */
static double outside_work(const grn_sim *s)
{
    return grn__loads_work(s, NULL);
}

static int check_state(grn_sim *s, int with_energy)
{
    int finite;
    if (state_is_finite(s, &finite) != GRN_OK)
        return out_of_memory(s, "checking the state");
    if (!finite)
        return grn__sim_fail_unstable(s, "non-finite state");
    if (!with_energy && --s->energy_countdown > 0)
        return GRN_OK;
    s->energy_countdown = ENERGY_CHECK_EVERY;
    const double work = outside_work(s);
    /* relative to the energy that entered the balance: E0, and what was
     * dissipated and done from outside (a loaded grain starting at rest) */
    const double scale = fmax(s->e_ref, fmax(s->ledger.dissipated, fabs(work)));
    if (isfinite(s->max_energy_error) && scale > 0.0) {
        double e;
        if (grn__sim_total_energy(s, &e) != GRN_OK)
            return out_of_memory(s, "checking the energy");
        double rel = fabs(e + s->ledger.dissipated - work - s->e_ref) / scale;
        if (!(rel <= s->max_energy_error)) {
            char why[96];
            snprintf(why, sizeof why, "relative energy error %.3g exceeds %.3g", rel,
                     s->max_energy_error);
            return grn__sim_fail_unstable(s, why);
        }
    }
    return GRN_OK;
}

int grn_sim_ledger(grn_sim *s, grn_ledger *out)
{
    if (!s || !out)
        return s ? grn__fail(s->err, GRN_EINVAL, "NULL ledger") : GRN_EINVAL;
    grn_ledger l;
    memset(&l, 0, sizeof l);
    if (s->sleep.sleeping && s->ready)
        grn__sleep_sync(s);
    if (energy_parts(s, &l.kinetic, &l.elastic) != GRN_OK)
        return out_of_memory(s, "for the ledger");
    /* before the first step the current state is the reference */
    l.initial = s->ready ? s->e_ref : l.kinetic + l.elastic;
    l.dissipated = s->ready ? s->ledger.dissipated : 0.0;
    l.work = s->ready ? outside_work(s) : 0.0;
    const double scale = fmax(l.initial, fmax(l.dissipated, fabs(l.work)));
    const double residual = l.initial + l.work - l.dissipated - (l.kinetic + l.elastic);
    l.closure = scale > 0.0 ? residual / scale : residual;
    if (!(isfinite(l.kinetic) && isfinite(l.elastic) && isfinite(l.initial) &&
          isfinite(l.dissipated) && isfinite(l.work) && isfinite(l.closure)))
        return grn__fail(s->err, GRN_EUNSTABLE, "the energy ledger is not finite");
    *out = l;
    return GRN_OK;
}

/* The checks every load and drive setter makes. */
static int loads_settable(grn_sim *s)
{
    if (s->failed)
        return grn__fail(s->err, GRN_ESTATE, "the simulation is unstable: call grn_sim_reset()");
    return GRN_OK;
}

int grn_sim_set_force(grn_sim *s, size_t g, const double force[2])
{
    if (!s)
        return GRN_EINVAL;
    if (!force || !grn__finite2(force))
        return grn__fail(s->err, GRN_EINVAL, "the force on grain %zu must be two finite numbers", g);
    if (g >= s->n_grains)
        return grn__fail(s->err, GRN_ERANGE, "grain %zu: the simulation has %zu grains", g,
                         s->n_grains);
    if (s->kinematic[g])
        return grn__fail(s->err, GRN_EINVAL, "grain %zu is a fixed grain or a wall: it never moves", g);
    int rc = loads_settable(s);
    if (rc != GRN_OK)
        return rc;
    if (s->sleep.sleeping && s->ready)
        grn__sleep_sync(s);
    grn__loads_set_force(s, g, force);
    state_changed(s);
    grn__clear_error(s->err);
    return GRN_OK;
}

int grn_sim_set_body_force(grn_sim *s, const double accel[2])
{
    if (!s)
        return GRN_EINVAL;
    if (!accel || !grn__finite2(accel))
        return grn__fail(s->err, GRN_EINVAL, "the body acceleration must be two finite numbers");
    int rc = loads_settable(s);
    if (rc != GRN_OK)
        return rc;
    if (s->sleep.sleeping && s->ready)
        grn__sleep_sync(s);
    grn__loads_set_force(s, SIZE_MAX, accel);
    state_changed(s);
    grn__clear_error(s->err);
    return GRN_OK;
}

int grn_sim_drive(grn_sim *s, size_t body, const grn_drive *drive)
{
    if (!s)
        return GRN_EINVAL;
    if (body >= s->n_grains)
        return grn__fail(s->err, GRN_ERANGE, "grain %zu: the simulation has %zu grains", body,
                         s->n_grains);
    if (!s->kinematic[body])
        return grn__fail(s->err, GRN_EINVAL,
                         "grain %zu is free: only a fixed grain or a wall can be driven", body);
    int rc = loads_settable(s);
    if (rc != GRN_OK)
        return rc;
    if (s->sleep.sleeping && s->ready)
        grn__sleep_sync(s);
    rc = grn__loads_set_drive(s, body, drive);
    if (rc != GRN_OK)
        return rc;
    state_changed(s);
    grn__clear_error(s->err);
    return GRN_OK;
}

int grn_sim_body_force(grn_sim *s, size_t g, double force[2])
{
    if (!s)
        return GRN_EINVAL;
    if (!force)
        return grn__fail(s->err, GRN_EINVAL, "NULL force");
    if (g >= s->n_grains)
        return grn__fail(s->err, GRN_ERANGE, "grain %zu: the simulation has %zu grains", g,
                         s->n_grains);
    if (s->sleep.sleeping && s->ready)
        grn__sleep_sync(s);
    double F[2] = {0.0, 0.0};
    const size_t *list = s->kinematic[g] ? s->kin_contacts : NULL;
    const size_t n = s->kinematic[g] ? s->n_kin_contacts : s->n_contacts;
    for (size_t k = 0; k < n; k++) {
        const size_t c = list ? list[k] : k;
        if (s->ci[c] == g || s->cj[c] == g)
            grn__kernel_force_on(s, c, g, F);
    }
    if (!grn__finite2(F))
        return grn__fail(s->err, GRN_EUNSTABLE, "the force on grain %zu is not finite", g);
    force[0] = F[0];
    force[1] = F[1];
    grn__clear_error(s->err);
    return GRN_OK;
}

/* ---- stepping ------------------------------------------------------------------ */

static int sim_accel(void *ctx, double t, const double *q, const double *v, double *a)
{
    grn_sim *s = ctx;
    grn__kernel_accel(s, q, v, a);
    return s->loads.n_ext_dofs || s->loads.n_drives ? grn__loads_accel(s, t, a) : GRN_OK;
}

/* The ledger over the step just taken from time t0: the dissipated energy
 * and the drivers' work, by the trapezoidal rule on their powers (second
 * order in the step; docs/physics.md). */
static void account_step(grn_sim *s, double t0)
{
    if (s->ledger.dissipative) {
        const double h = s->t - t0;
        const double p = s->ledger.power_recordable && (s->itype->flags & GRN_INTEGRATOR_END_STATE_EVAL)
                             ? grn__kernel_power_recorded(s, h)
                             : grn__kernel_power(s, s->q, s->v, h);
        s->ledger.dissipated += 0.5 * (s->ledger.power + p) * (s->t - t0);
        s->ledger.power = p;
    }
    if (s->loads.n_drives)
        grn__loads_account(s, s->t - t0);
}


static grn_system sim_system(grn_sim *s)
{
    grn_system sys = {s->n_dof, sim_accel, s, 0, NULL};
    return sys;
}

/* The largest junction displacement so far. After a step, while grains
 * sleep, only the awake junction grains are looked at (all = 0): a sleeping
 * one's q is not advanced, and in free flight its distance from its rest
 * place is largest at an end of the flight: it is looked at again once it
 * is awake, and, brought up to date, at the end of every stepping call
 * (all = 1). */
static void track_junctions(grn_sim *s, int all)
{
    const int listed = !all && s->sleep.sleeping && !s->sleep.ranges_dirty;
    const size_t *list = listed ? s->sleep.awake_junctions : s->junctions;
    const size_t n = listed ? s->sleep.n_awake_junctions : s->n_junctions;
    for (size_t k = 0; k < n; k++) {
        size_t g = list[k];
        double u[2];
        grn__sim_grain_displacement(s, g, u);
        /* squared, over d^2: no square root or division per step */
        const double d = 2.0 * s->radius[g];
        const double r2 = u[0] * u[0] + u[1] * u[1], bound = s->junction_max2 * d * d;
        if (r2 > bound || !isfinite(r2))
            s->junction_max2 = r2 / (d * d);
    }
}

/* Set up the integrator and the energy reference for the current state. */
static int ensure_ready(grn_sim *s)
{
    if (s->failed)
        return grn__fail(s->err, GRN_EUNSTABLE, "the simulation is unstable: call grn_sim_reset()");
    if (s->ready)
        return GRN_OK;
    if (s->sleep.sleeping)
        grn__sleep_wake_all(s);
    int finite;
    if (state_is_finite(s, &finite) != GRN_OK)
        return out_of_memory(s, "checking the state");
    if (!finite)
        return grn__sim_fail_unstable(s, "non-finite initial state");
    if (grn__loads_set_state(s, s->t) != GRN_OK)
        return grn__sim_fail_unstable(s, "a driver's motion failed or is not finite");
    grn_system sys = sim_system(s);
    int rc = s->itype->init(s->ws, &sys, &s->stats, s->t, s->q, s->v);
    if (rc != GRN_OK)
        return grn__fail(s->err, rc, "integrator %s failed to start", s->itype->name);
    if (s->sleep.sleeping && grn__sleep_settle(s) != GRN_OK)
        return out_of_memory(s, "putting grains to sleep");
    if (grn__sim_total_energy(s, &s->e_ref) != GRN_OK)
        return out_of_memory(s, "for the energy reference");
    s->ledger.dissipated = 0.0;
    if (s->ledger.dissipative) {
        memset(s->ledger.contact_dissipated, 0, s->n_contacts * sizeof(double));
        s->ledger.n_hot = 0;
    }
    s->ledger.power = s->ledger.dissipative ? grn__kernel_power(s, s->q, s->v, 0.0) : 0.0;
    grn__loads_reference(s);
    s->junction_max2 = 0.0;
    track_junctions(s, 1);
    s->t_base = s->t;
    s->k_since_base = 0;
    s->check_countdown = s->check_interval;
    s->energy_countdown = ENERGY_CHECK_EVERY;
    s->ready = 1;
    return GRN_OK;
}

static int notify_observers(grn_sim *s)
{
    if (s->sleep.sleeping && grn__observers_due(&s->observers))
        grn__sleep_sync(s);
    int stop;
    const int rc = grn__observers_after_step(&s->observers, s, &stop);
    s->stop_requested |= stop;
    if (rc == GRN_EUNSTABLE)
        return grn__sim_fail_unstable(s, "an observer saw a non-finite value");
    if (rc == GRN_ENOMEM)
        return grn__fail(s->err, rc, "an observer ran out of memory");
    if (rc != GRN_OK)
        return grn__fail(s->err, rc, "an observer failed: %s", grn_strerror(rc));
    return GRN_OK;
}

/* One step of the integrator over the awake ranges (the last step of
 * grn_sim_advance_to() may be short). With every grain asleep there is
 * nothing to integrate; an adaptive method's step then grows as over a
 * step with zero error, as in dense stepping of grains in free flight
 * (kept as it was, a quiet stretch of 1e123 s took steps of 1e-3 s). */
static int integrate(grn_sim *s, double *t, double *dt)
{
    grn_system sys = sim_system(s);
    if (s->sleep.sleeping) {
        grn__sleep_wake_before_step(s, *dt);
        if (grn__sleep_ranges(s, &sys.n_ranges, &sys.ranges) != GRN_OK)
            return GRN_ENOMEM;
        if (sys.n_ranges == 0) {
            s->ledger.n_rec = 0; /* no evaluation: every contact is open */
            *t += *dt;
            s->stats.steps++;
            if (s->itype->flags & GRN_INTEGRATOR_ADAPTIVE) {
                const double next = *dt * grn__integrator_idle_growth(s->itype);
                *dt = isfinite(next) ? next : *dt; /* as dopri5 keeps its step */
            }
            return GRN_OK;
        }
    }
    return s->itype->step(s->ws, &sys, &s->stats, t, s->q, s->v, dt);
}

static int step_once(grn_sim *s, double h)
{
    const double t0 = s->t;
    double t = s->t, dt = h;
    int rc = integrate(s, &t, &dt);
    s->steps++;
    if (rc == GRN_ENOMEM)
        return out_of_memory(s, "for the awake ranges");
    if (rc != GRN_OK)
        return grn__sim_fail_unstable(s, "the integrator step failed");
    if (s->itype->flags & GRN_INTEGRATOR_ADAPTIVE) {
        s->t = t;
        s->dt = dt;
        s->t_base = t;
        s->k_since_base = 0;
    } else if (h == s->dt) {
        s->k_since_base++;
        s->t = s->t_base + (double)s->k_since_base * s->dt;
    } else {
        s->t = s->t_base = t;
        s->k_since_base = 0;
    }
    if (!isfinite(s->t))
        return grn__sim_fail_unstable(s, "the time overflowed (a step too long for the run)");
    if (s->loads.n_drives && grn__loads_set_state(s, s->t) != GRN_OK)
        return grn__sim_fail_unstable(s, "a driver's motion failed or is not finite");
    account_step(s, t0);
    track_junctions(s, 0);
    if (s->sleep.sleeping && grn__sleep_after_step(s) != GRN_OK)
        return out_of_memory(s, "putting grains to sleep");
    if (--s->check_countdown == 0) {
        s->check_countdown = s->check_interval;
        rc = check_state(s, 0);
        if (rc != GRN_OK)
            return rc;
    }
    return s->observers.n ? notify_observers(s) : GRN_OK;
}

/* End of a stepping call: sleeping dofs brought up to date, full check. */
static int finish_call(grn_sim *s, int rc)
{
    if (s->sleep.sleeping) {
        grn__sleep_sync(s);
        track_junctions(s, 1);
    }
    return rc == GRN_OK ? check_state(s, 1) : rc;
}

int grn__sim_begin(grn_sim *s) { return ensure_ready(s); }

int grn__sim_step_once(grn_sim *s, double h) { return step_once(s, h); }

int grn__sim_end(grn_sim *s, int rc) { return finish_call(s, rc); }

int grn__sim_accel_now(grn_sim *s, double *a)
{
    const double *last = s->plan.last_a;
    memset(a, 0, s->n_dof * sizeof(double));
    const int rc = sim_accel(s, s->t, s->q, s->v, a);
    s->plan.last_a = last;
    for (size_t k = 0; k < s->n_kin_dofs; k++)
        a[s->kin_dofs[k]] = 0.0;
    if (s->sleep.sleeping)
        for (size_t d = 0; d < s->n_dof; d++)
            a[d] = s->sleep.asleep[d] ? 0.0 : a[d];
    return rc;
}

int grn_sim_step(grn_sim *s, unsigned long long n)
{
    if (!s)
        return GRN_EINVAL;
    int rc = ensure_ready(s);
    s->stop_requested = 0;
    for (unsigned long long k = 0; k < n && rc == GRN_OK && !s->stop_requested; k++)
        rc = step_once(s, s->dt);
    return finish_call(s, rc);
}

int grn_sim_advance_to(grn_sim *s, double t_end)
{
    if (!s)
        return GRN_EINVAL;
    if (!isfinite(t_end) || t_end < s->t)
        return grn__fail(s->err, GRN_EINVAL, "cannot advance from t = %g s to %g s", s->t, t_end);
    int rc = ensure_ready(s);
    s->stop_requested = 0;
    while (rc == GRN_OK && s->t < t_end && !s->stop_requested) {
        double left = t_end - s->t;
        if (left <= 1e-9 * s->dt) {
            /* closer than any step worth taking: the state is that of t_end
             * to far below the integrator's error */
            s->t = s->t_base = t_end;
            s->k_since_base = 0;
            break;
        }
        const int last = left < s->dt * (1.0 + 1e-9);
        rc = step_once(s, last ? left : s->dt);
        if (rc == GRN_OK && last && fabs(s->t - t_end) <= 4.0 * DBL_EPSILON * fabs(t_end)) {
            /* the step of t_end - t covered it: t + (t_end - t) rounds to
             * within an ulp of t_end, not always onto it */
            s->t = s->t_base = t_end;
            s->k_since_base = 0;
        }
    }
    return finish_call(s, rc);
}

/* ---- observers ---------------------------------------------------------------------- */

int grn_sim_add_observer(grn_sim *s, const grn_observer *o, size_t *id)
{
    if (!s)
        return GRN_EINVAL;
    if (!o)
        return grn__fail(s->err, GRN_EINVAL, "NULL observer");
    if (o->struct_size != sizeof *o)
        return grn__fail(s->err, GRN_EVERSION, "grn_observer size %zu, expected %zu",
                         o->struct_size, sizeof *o);
    if (!o->step || o->stride < 1)
        return grn__fail(s->err, GRN_EINVAL, "an observer needs a step callback and a stride >= 1");
    if (grn__observers_add(&s->observers, o, id) != GRN_OK)
        return grn__fail(s->err, GRN_ENOMEM, "out of memory for an observer");
    grn__clear_error(s->err);
    return GRN_OK;
}

int grn_sim_remove_observer(grn_sim *s, size_t id)
{
    if (!s)
        return GRN_EINVAL;
    if (grn__observers_remove(&s->observers, id) != GRN_OK)
        return grn__fail(s->err, GRN_ERANGE, "no observer %zu is attached", id);
    return GRN_OK; /* the last error stays: a failed call's clean-up keeps its message */
}

int grn_sim_contact_overlap(const grn_sim *s, size_t c, double *z)
{
    if (!s || !z)
        return GRN_EINVAL;
    if (c >= s->n_contacts)
        return GRN_ERANGE; /* a const getter records no message (status.h) */
    double overlap;
    grn__kernel_overlaps(s, c, 1, &overlap);
    if (!isfinite(overlap))
        return GRN_EUNSTABLE;
    *z = overlap;
    return GRN_OK;
}

int grn_sim_state_view(const grn_sim *s, grn_state_view *view)
{
    if (!s || !view)
        return GRN_EINVAL;
    view->n_dof = s->n_dof;
    view->n_grains = s->n_grains;
    view->q = s->q;
    view->v = s->v;
    view->dof0 = s->dof0;
    view->ndof = s->ndof;
    view->axis = s->axis;
    return GRN_OK;
}
