/*
 * The junction builders (junction.h): the star {60, -60} of the paper's
 * grains is the symmetric Y of grn_yjunction_add() grain by grain and
 * contact by contact; an asymmetric Y's mirror image is its network
 * reflected and measures mirrored energies; a star of one branch at 0
 * degrees is a straight chain; impossible geometry is refused and leaves
 * the network as it was; a cascade's layout.
 *
 * Positions are computed by the builders as origin + k d axis with axes
 * from cos and sin; they agree with the formulas here to a few ulp of the
 * chain's length (tolerance 1e-13 of n d). Mirror images are exact: sin is
 * odd and cos even in IEEE arithmetic as glibc's libm computes them, and
 * the builder negates nothing else.
 */
#include "test_util.h"

#include "granular/junction.h"
#include "granular/material.h"

#define D TU_DIAMETER
#define PI 3.14159265358979323846

static grn_network *new_net(void)
{
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    return net;
}

static void counts(const grn_network *net, size_t c[4])
{
    grn_network_grain_count(net, &c[0]);
    grn_network_contact_count(net, &c[1]);
    grn_network_region_count(net, &c[2]);
    grn_network_chain_count(net, &c[3]);
}

/* Grain by grain and contact by contact, index by index. */
static void assert_same_network(const grn_network *a, const grn_network *b, int materials)
{
    size_t ca[4], cb[4];
    counts(a, ca);
    counts(b, cb);
    for (int k = 0; k < 4; k++)
        assert_int_equal(ca[k], cb[k]);
    for (size_t g = 0; g < ca[0]; g++) {
        double ma, ra, pa[2], xa[2], mb, rb, pb[2], xb[2];
        assert_int_equal(grn_network_grain(a, g, &ma, &ra, pa, xa), GRN_OK);
        assert_int_equal(grn_network_grain(b, g, &mb, &rb, pb, xb), GRN_OK);
        assert_true(ma == mb && ra == rb);
        assert_true(pa[0] == pb[0] && pa[1] == pb[1]);
        assert_true(xa[0] == xb[0] && xa[1] == xb[1]);
        if (materials) {
            grn_material qa, qb;
            assert_int_equal(grn_network_material(a, g, &qa), GRN_OK);
            assert_int_equal(grn_network_material(b, g, &qb), GRN_OK);
            assert_true(qa.E == qb.E && qa.nu == qb.nu && qa.density == qb.density);
        }
    }
    for (size_t c = 0; c < ca[1]; c++) {
        size_t ia, ja, ib, jb;
        grn_force_law la, lb;
        assert_int_equal(grn_network_contact(a, c, &ia, &ja, &la), GRN_OK);
        assert_int_equal(grn_network_contact(b, c, &ib, &jb, &lb), GRN_OK);
        assert_int_equal(ia, ib);
        assert_int_equal(ja, jb);
        assert_ptr_equal(la.type, lb.type);
        for (int k = 0; k < 4; k++)
            assert_true(la.params[k] == lb.params[k]);
    }
    for (size_t c = 0; c < ca[3]; c++) {
        size_t na, nb;
        double aa[2], ab[2];
        assert_int_equal(grn_chain_layout(a, c, &na, aa), GRN_OK);
        assert_int_equal(grn_chain_layout(b, c, &nb, ab), GRN_OK);
        assert_int_equal(na, nb);
        assert_true(aa[0] == ab[0] && aa[1] == ab[1]);
    }
}

static grn_junction_options star(size_t n_branches, const double *angles)
{
    grn_junction_options o = GRN_JUNCTION_OPTIONS_INIT;
    o.n_branches = n_branches;
    for (size_t k = 0; k < n_branches; k++)
        o.angle_deg[k] = angles[k];
    return o;
}

/* ---- the symmetric Y -------------------------------------------------------------- */

static void test_star_is_the_symmetric_y(void **state)
{
    (void)state;
    const grn_material steel = GRN_MATERIAL_PAPER_STEEL;
    const double alphas[] = {30.0, 60.0, 85.0};
    for (int a = 0; a < 3; a++) {
        /* the Y of steel grains: SI Hertz constants from the material */
        grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
        yo.alpha_deg = alphas[a];
        yo.material = &steel;
        yo.mass = yo.branch_mass = 0.0;
        grn_yjunction_layout yl = GRN_YJUNCTION_LAYOUT_INIT;
        grn_network *ynet = new_net();
        assert_int_equal(grn_yjunction_add(ynet, &yo, &yl), GRN_OK);
        const double angles[] = {alphas[a], -alphas[a]};
        grn_junction_options o = star(2, angles);
        grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
        grn_network *net = new_net();
        assert_int_equal(grn_junction_add(net, &o, &l), GRN_OK);
        assert_same_network(net, ynet, 1);
        for (int c = 0; c < 3; c++) {
            assert_int_equal(l.chain[c], yl.chain[c]);
            assert_int_equal(l.near[c], yl.first[c]);
            assert_int_equal(l.far[c], yl.first[c] + yl.n[c] - 1);
        }
        assert_int_equal(l.junction, yl.junction);
        grn_network_destroy(net);
        grn_network_destroy(ynet);
    }
    /* the paper's own Y: quoted k and masses given, grains without material */
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 60.0;
    grn_yjunction_layout yl = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *ynet = new_net();
    assert_int_equal(grn_yjunction_add(ynet, &yo, &yl), GRN_OK);
    grn_junction_options o = GRN_JUNCTION_OPTIONS_INIT;
    for (int c = 0; c < 3; c++) {
        o.chain[c].mass = TU_MASS;
        o.chain[c].law.type = grn_force_hertz;
        o.chain[c].law.params[0] = GRN_PAPER_HERTZ_K;
    }
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    grn_network *net = new_net();
    assert_int_equal(grn_junction_add(net, &o, &l), GRN_OK);
    assert_same_network(net, ynet, 0);
    grn_network_destroy(net);
    grn_network_destroy(ynet);
}

static void test_layout_and_regions(void **state)
{
    (void)state;
    const double angles[] = {40.0, -70.0, 115.0};
    grn_junction_options o = star(3, angles);
    o.chain[0].n = 7;
    o.chain[1].n = 5;
    o.chain[2].n = 6;
    o.chain[3].n = 4;
    o.prefix = "Y.";
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    grn_network *net = new_net();
    assert_int_equal(grn_junction_add(net, &o, &l), GRN_OK);
    assert_int_equal(l.n_branches, 3);
    assert_int_equal(l.n_chains, 4);
    const char *names[] = {"Y.MC", "Y.B1", "Y.B2", "Y.B3"};
    for (size_t c = 0; c < 4; c++) {
        const char *name;
        size_t n;
        const size_t *g;
        assert_int_equal(grn_network_region(net, l.region[c], &name, &n, &g), GRN_OK);
        assert_string_equal(name, names[c]);
        assert_int_equal(n, o.chain[c].n);
        assert_int_equal(g[0], l.near[c]);
        assert_int_equal(g[n - 1], l.far[c]);
        size_t first;
        assert_int_equal(grn_chain_grain(net, l.chain[c], 1, &first), GRN_OK);
        assert_int_equal(first, l.near[c]);
        /* grain k at k d along the axis; the axis is the angle's */
        const double th = c == 0 ? PI : angles[c - 1] * PI / 180.0;
        assert_near(l.axis[c][0], cos(th), 1e-15);
        assert_near(l.axis[c][1], sin(th), 1e-15);
        for (size_t k = 1; k <= n; k++) {
            double p[2];
            assert_int_equal(grn_network_grain(net, g[k - 1], NULL, NULL, p, NULL), GRN_OK);
            assert_near(p[0], (double)k * D * cos(th), 1e-13 * (double)n * D);
            assert_near(p[1], (double)k * D * sin(th), 1e-13 * (double)n * D);
        }
    }
    const char *name;
    size_t n;
    const size_t *g;
    assert_int_equal(grn_network_region(net, l.junction_region, &name, &n, &g), GRN_OK);
    assert_string_equal(name, "Y.junction");
    assert_int_equal(n, 1);
    assert_int_equal(g[0], l.junction);
    grn_network_destroy(net);
}

/* ---- mirror images ---------------------------------------------------------------- */

static grn_junction_options asymmetric(double a1, double a2)
{
    const double angles[] = {a1, a2};
    grn_junction_options o = star(2, angles);
    o.chain[0].n = 24;
    o.chain[1].n = 20;
    o.chain[1].diameter = 6.0e-3; /* a radius interface at the junction */
    o.chain[2].n = 22;
    o.chain[2].mass = 2.0 * TU_MASS; /* a mass interface */
    return o;
}

static double port_energy(grn_model model, const grn_junction_options *o, size_t port)
{
    grn_network *net = new_net();
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    assert_int_equal(grn_junction_add(net, o, &l), GRN_OK);
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = model;
    so.dt = 1e-8; /* tau / 640 for SI steel at 1 m/s */
    grn_sim *sim = NULL;
    assert_int_equal(grn_sim_create(&sim, net, &so), GRN_OK);
    assert_int_equal(grn_sim_strike_chain(sim, l.chain[0], 1.0), GRN_OK);
    assert_int_equal(grn_sim_advance_to(sim, 2.5e-4), GRN_OK); /* about 40 tau */
    double e;
    assert_int_equal(grn_probe_region_energy(sim, l.region[port], &e), GRN_OK);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return e;
}

static void test_mirror_image(void **state)
{
    (void)state;
    const grn_junction_options o = asymmetric(40.0, -70.0), m = asymmetric(-40.0, 70.0);
    grn_network *a = new_net(), *b = new_net();
    grn_junction_layout la = GRN_JUNCTION_LAYOUT_INIT, lb = GRN_JUNCTION_LAYOUT_INIT;
    assert_int_equal(grn_junction_add(a, &o, &la), GRN_OK);
    assert_int_equal(grn_junction_add(b, &m, &lb), GRN_OK);
    size_t n;
    grn_network_grain_count(a, &n);
    for (size_t g = 0; g < n; g++) {
        double pa[2], pb[2];
        grn_network_grain(a, g, NULL, NULL, pa, NULL);
        grn_network_grain(b, g, NULL, NULL, pb, NULL);
        assert_true(pa[0] == pb[0] && pa[1] == -pb[1]);
    }
    /* energy at the striker, of the same order as every port's */
    const double e0 = 0.5 * TU_MASS;
    const grn_model models[] = {GRN_MODEL_AXIAL, GRN_MODEL_PLANAR};
    for (int k = 0; k < 2; k++)
        for (size_t port = 0; port < 3; port++) {
            const double ea = port_energy(models[k], &o, port);
            const double eb = port_energy(models[k], &m, port);
            assert_true(ea > 1e-3 * e0); /* the wave reached every port */
            assert_near(eb, ea, 1e-12 * e0);
        }
    grn_network_destroy(a);
    grn_network_destroy(b);
}

/* ---- one branch at 0 degrees -------------------------------------------------------- */

static void test_one_branch_is_a_straight_chain(void **state)
{
    (void)state;
    const double angles[] = {0.0};
    grn_junction_options o = star(1, angles);
    o.chain[0].n = 10;
    o.chain[1].n = 12;
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    grn_network *net = new_net();
    assert_int_equal(grn_junction_add(net, &o, &l), GRN_OK);
    size_t n, nc;
    grn_network_grain_count(net, &n);
    grn_network_contact_count(net, &nc);
    assert_int_equal(n, 23);
    assert_int_equal(nc, 22);
    /* every grain on the x axis, the MC's far end at -10 d, B1's at +12 d */
    for (size_t g = 0; g < n; g++) {
        double p[2];
        grn_network_grain(net, g, NULL, NULL, p, NULL);
        assert_true(p[1] == 0.0);
    }
    /* each contact joins grains one diameter apart: a straight chain */
    for (size_t c = 0; c < nc; c++) {
        size_t i, j;
        double pi[2], pj[2];
        grn_network_contact(net, c, &i, &j, NULL);
        grn_network_grain(net, i, NULL, NULL, pi, NULL);
        grn_network_grain(net, j, NULL, NULL, pj, NULL);
        assert_near(fabs(pj[0] - pi[0]), D, 1e-13 * 12 * D);
    }
    double p[2];
    grn_network_grain(net, l.far[0], NULL, NULL, p, NULL);
    assert_near(p[0], -10 * D, 1e-13 * 10 * D);
    grn_network_grain(net, l.far[1], NULL, NULL, p, NULL);
    assert_near(p[0], 12 * D, 1e-13 * 12 * D);
    grn_network_destroy(net);
}

/* ---- refused geometry --------------------------------------------------------------- */

static void expect_refused(const grn_junction_options *o, int code, const char *words)
{
    grn_network *net = new_net();
    grn_junction_layout first = GRN_JUNCTION_LAYOUT_INIT;
    assert_int_equal(grn_junction_add(net, NULL, &first), GRN_OK); /* something there already */
    size_t before[4], after[4];
    counts(net, before);
    grn_junction_options p = *o;
    p.prefix = "second.";
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    l.n_chains = 777;
    assert_int_equal(grn_junction_add(net, &p, &l), code);
    counts(net, after);
    for (int k = 0; k < 4; k++)
        assert_int_equal(after[k], before[k]);
    assert_int_equal(l.n_chains, 777);
    if (words && !strstr(grn_network_last_error(net), words)) {
        print_error("message '%s' lacks '%s'\n", grn_network_last_error(net), words);
        fail();
    }
    grn_network_destroy(net);
}

static void test_impossible_geometry_refused(void **state)
{
    (void)state;
    const double narrow[] = {29.0, -29.0}, same_side[] = {60.0, 50.0}, back[] = {170.0},
                 edge[] = {30.0, -30.0}, twice[] = {45.0, 45.0};
    expect_refused(&(grn_junction_options){0}, GRN_EVERSION, "size");
    grn_junction_options o = star(2, narrow);
    expect_refused(&o, GRN_EDOMAIN, "overlap");
    o = star(2, same_side);
    expect_refused(&o, GRN_EDOMAIN, "overlap");
    o = star(2, twice);
    expect_refused(&o, GRN_EDOMAIN, "overlap");
    o = star(1, back); /* B1 grain 1 is 2 d sin 5 deg from MC grain 1 */
    expect_refused(&o, GRN_EDOMAIN, "MC");
    /* 30 degrees: the first branch grains just touch, accepted... */
    o = star(2, edge);
    grn_network *net = new_net();
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    assert_int_equal(grn_junction_add(net, &o, &l), GRN_OK);
    grn_network_destroy(net);
    /* ...unless a branch has larger grains: sin 30 < d_b / (d + d_b) */
    o.chain[1].diameter = 5.5e-3;
    expect_refused(&o, GRN_EDOMAIN, "overlap");
    o = star(2, edge);
    o.angle_deg[0] = 180.0;
    expect_refused(&o, GRN_EDOMAIN, "(-180, 180)");
    o.angle_deg[0] = NAN;
    expect_refused(&o, GRN_EINVAL, "finite");
    o = star(2, edge);
    o.n_branches = 0;
    expect_refused(&o, GRN_EINVAL, "branches");
    o.n_branches = GRN_JUNCTION_MAX_BRANCHES + 1;
    expect_refused(&o, GRN_EINVAL, "branches");
    o = star(2, edge);
    o.chain[2].n = 0;
    expect_refused(&o, GRN_EINVAL, "B2");
    o = star(2, edge);
    o.chain[0].mass = -1.0;
    expect_refused(&o, GRN_EINVAL, "MC");
    o = star(2, edge);
    o.chain[1].diameter = 0.0;
    expect_refused(&o, GRN_EINVAL, "B1");
    o = star(2, edge);
    o.prefix = NULL; /* the first star's names */
    grn_network *twice_net = new_net();
    assert_int_equal(grn_junction_add(twice_net, &o, &l), GRN_OK);
    assert_int_equal(grn_junction_add(twice_net, &o, &l), GRN_EINVAL);
    grn_network_destroy(twice_net);
}

/* Chains of a star whose branches point away from each other, and a
 * cascade whose second junction's branch crosses the first one's. */
static void test_crossing_chains_refused(void **state)
{
    (void)state;
    grn_cascade_options o = GRN_CASCADE_OPTIONS_INIT;
    o.junction[0].chain[1].n = 10;
    o.junction[1].angle_deg[1] = -150.0; /* back across junction 1's B2 */
    o.junction[1].angle_deg[0] = 30.0;
    grn_network *net = new_net();
    size_t before[4], after[4];
    counts(net, before);
    grn_cascade_layout l = GRN_CASCADE_LAYOUT_INIT;
    assert_int_equal(grn_cascade_add(net, &o, &l), GRN_EDOMAIN);
    assert_non_null(strstr(grn_network_last_error(net), "J2.B2"));
    counts(net, after);
    for (int k = 0; k < 4; k++)
        assert_int_equal(after[k], before[k]);
    grn_network_destroy(net);
}

/* ---- cascades ----------------------------------------------------------------------- */

static void test_cascade_layout(void **state)
{
    (void)state;
    grn_cascade_options o = GRN_CASCADE_OPTIONS_INIT;
    o.n_junctions = 3;
    o.junction[0].chain[0].n = 8;
    o.junction[0].chain[1].n = 6; /* link 1 -> 2 */
    o.junction[0].chain[2].n = 5;
    o.junction[1].angle_deg[0] = 0.0;
    o.junction[1].angle_deg[1] = -90.0;
    o.junction[1].chain[1].n = 4; /* link 2 -> 3, straight on */
    o.junction[1].chain[2].n = 3;
    o.link[1] = 1;
    o.junction[2].n_branches = 1;
    o.junction[2].angle_deg[0] = -60.0;
    o.junction[2].chain[1].n = 7;
    grn_network *net = new_net();
    grn_cascade_layout l = GRN_CASCADE_LAYOUT_INIT;
    assert_int_equal(grn_cascade_add(net, &o, &l), GRN_OK);
    assert_int_equal(l.n_junctions, 3);
    size_t n;
    grn_network_grain_count(net, &n);
    assert_int_equal(n, 3 + 8 + 6 + 5 + 4 + 3 + 7);
    /* junction 2 sits one diameter past the link's far end, along 60 degrees */
    const double a = 60.0 * PI / 180.0;
    double p[2];
    grn_network_grain(net, l.junction[1].junction, NULL, NULL, p, NULL);
    assert_near(p[0], 7 * D * cos(a), 1e-13 * 7 * D);
    assert_near(p[1], 7 * D * sin(a), 1e-13 * 7 * D);
    /* the link is junction 1's B1 and junction 2's main chain, reversed */
    assert_int_equal(l.junction[1].chain[0], l.junction[0].chain[1]);
    assert_int_equal(l.junction[1].region[0], l.junction[0].region[1]);
    assert_int_equal(l.junction[1].near[0], l.junction[0].far[1]);
    assert_int_equal(l.junction[1].far[0], l.junction[0].near[1]);
    assert_near(l.junction[1].axis[0][0], -cos(a), 1e-15);
    assert_near(l.junction[1].direction_deg, 60.0, 0.0);
    /* junction 3: along 60 degrees again, 4 + 1 diameters further; its branch at 0 deg */
    grn_network_grain(net, l.junction[2].junction, NULL, NULL, p, NULL);
    assert_near(p[0], 12 * D * cos(a), 1e-13 * 12 * D);
    assert_near(l.junction[2].direction_deg, 60.0, 0.0);
    assert_near(l.junction[2].axis[1][0], 1.0, 1e-15);
    /* a contact joins each link's far grain to the next junction grain */
    size_t nc, found = 0;
    grn_network_contact_count(net, &nc);
    for (size_t c = 0; c < nc; c++) {
        size_t i, j;
        grn_network_contact(net, c, &i, &j, NULL);
        for (int s = 1; s < 3; s++)
            found += (i == l.junction[s].near[0] && j == l.junction[s].junction) ||
                     (j == l.junction[s].near[0] && i == l.junction[s].junction);
    }
    assert_int_equal(found, 2);
    assert_int_equal(nc, n - 1); /* a tree: every grain but one joined to its parent */
    const char *names[] = {"J1.MC", "J1.B1", "J1.B2", "J1.junction", "J2.B1", "J2.B2",
                           "J2.junction", "J3.B1", "J3.junction", "junctions"};
    for (int k = 0; k < 10; k++) {
        size_t r;
        assert_int_equal(grn_network_find_region(net, names[k], &r), GRN_OK);
    }
    const size_t *g;
    size_t ng;
    grn_network_region(net, l.junctions_region, NULL, &ng, &g);
    assert_int_equal(ng, 3);
    for (int s = 0; s < 3; s++)
        assert_int_equal(g[s], l.junction[s].junction);
    /* a link that is not a branch */
    o.link[0] = 3;
    grn_network *other = new_net();
    assert_int_equal(grn_cascade_add(other, &o, &l), GRN_EINVAL);
    grn_network_destroy(other);
    grn_network_destroy(net);
}


/* Until the wave reaches the second junction, a cascade's first junction
 * is a single star: a strike on the MC puts the same energies into J1's
 * chains as into the star's, to round-off (the networks differ only beyond
 * the link's far end, where every grain is still at rest and the contact
 * with junction 2 is still open). */
static void test_cascade_first_junction_is_a_star(void **state)
{
    (void)state;
    grn_cascade_options co = GRN_CASCADE_OPTIONS_INIT;
    for (int s = 0; s < 2; s++)
        for (int c = 0; c < 3; c++)
            co.junction[s].chain[c].n = 20;
    grn_network *cnet = new_net(), *snet = new_net();
    grn_cascade_layout cl = GRN_CASCADE_LAYOUT_INIT;
    grn_junction_layout sl = GRN_JUNCTION_LAYOUT_INIT;
    assert_int_equal(grn_cascade_add(cnet, &co, &cl), GRN_OK);
    assert_int_equal(grn_junction_add(snet, &co.junction[0], &sl), GRN_OK);
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = 1e-8; /* tau / 640 for SI steel at 1 m/s */
    grn_sim *cs = NULL, *ss = NULL;
    assert_int_equal(grn_sim_create(&cs, cnet, &so), GRN_OK);
    assert_int_equal(grn_sim_create(&ss, snet, &so), GRN_OK);
    assert_int_equal(grn_sim_strike_chain(cs, cl.junction[0].chain[0], 1.0), GRN_OK);
    assert_int_equal(grn_sim_strike_chain(ss, sl.chain[0], 1.0), GRN_OK);
    /* 35 tau: past junction 1 (about 24 tau away), short of junction 2 (about 48 tau) */
    const double t = 2.24e-4, e0 = 0.5 * TU_MASS;
    assert_int_equal(grn_sim_advance_to(cs, t), GRN_OK);
    assert_int_equal(grn_sim_advance_to(ss, t), GRN_OK);
    for (int c = 0; c < 3; c++) {
        double ec, es;
        assert_int_equal(grn_probe_region_energy(cs, cl.junction[0].region[c], &ec), GRN_OK);
        assert_int_equal(grn_probe_region_energy(ss, sl.region[c], &es), GRN_OK);
        assert_true(es > 1e-3 * e0 || c == 0); /* the wave crossed junction 1 */
        assert_near(ec, es, 1e-12 * e0);
    }
    double e2;
    assert_int_equal(grn_probe_region_energy(cs, cl.junction[1].junction_region, &e2), GRN_OK);
    assert_true(e2 < 1e-12 * e0); /* nothing reached junction 2 yet */
    /* later the cascade's B1 loses energy to junction 2 and the star's does not */
    assert_int_equal(grn_sim_advance_to(cs, 5.0 * t), GRN_OK);
    assert_int_equal(grn_probe_region_energy(cs, cl.junction[1].region[1], &e2), GRN_OK);
    assert_true(e2 > 1e-3 * e0);
    grn_sim_destroy(cs);
    grn_sim_destroy(ss);
    grn_network_destroy(cnet);
    grn_network_destroy(snet);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_star_is_the_symmetric_y),
        cmocka_unit_test(test_layout_and_regions),
        cmocka_unit_test(test_mirror_image),
        cmocka_unit_test(test_one_branch_is_a_straight_chain),
        cmocka_unit_test(test_impossible_geometry_refused),
        cmocka_unit_test(test_crossing_chains_refused),
        cmocka_unit_test(test_cascade_layout),
        cmocka_unit_test(test_cascade_first_junction_is_a_star),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
