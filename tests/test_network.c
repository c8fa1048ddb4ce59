/*
 * Networks and chains (network.h, chain.h): what is stored, and that every
 * bad input is rejected with its own code while the network stays as it was
 * and usable.
 */
#include "test_util.h"

/* Counts of a network, to compare before and after a failed call. */
typedef struct counts {
    size_t grains, contacts, regions, chains;
} counts;

static counts get_counts(const grn_network *net)
{
    counts c = {0, 0, 0, 0};
    assert_ok(grn_network_grain_count(net, &c.grains));
    assert_ok(grn_network_contact_count(net, &c.contacts));
    assert_ok(grn_network_region_count(net, &c.regions));
    assert_ok(grn_network_chain_count(net, &c.chains));
    return c;
}

static void assert_counts(const grn_network *net, counts want)
{
    counts c = get_counts(net);
    assert_int_equal(c.grains, want.grains);
    assert_int_equal(c.contacts, want.contacts);
    assert_int_equal(c.regions, want.regions);
    assert_int_equal(c.chains, want.chains);
}

static grn_network *new_network(void)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    assert_non_null(net);
    return net;
}

/* A network of three grains on the x axis, moving along it. */
static grn_network *three_grains(void)
{
    grn_network *net = new_network();
    const double axis[2] = {1.0, 0.0};
    for (int g = 0; g < 3; g++) {
        const double pos[2] = {g * 1e-2, 0.0};
        assert_ok(grn_network_add_grain(net, 1e-3, 5e-3, pos, axis, NULL));
    }
    return net;
}

/* ---- creation ----------------------------------------------------------------- */

static void test_create_gives_an_empty_network(void **state)
{
    (void)state;
    grn_network *net = new_network();
    counts zero = {0, 0, 0, 0};
    assert_counts(net, zero);
    assert_string_equal(grn_network_last_error(net), "");
    grn_network_destroy(net);
    grn_network_destroy(NULL);
    assert_status(grn_network_create(NULL), GRN_EINVAL);
}

/* ---- grains -------------------------------------------------------------------- */

static void test_add_grain_stores_its_properties_and_normalises_the_axis(void **state)
{
    (void)state;
    grn_network *net = new_network();
    const double pos[2] = {1.5, -2.0}, axis[2] = {3.0, 4.0};
    size_t idx = 99;
    assert_ok(grn_network_add_grain(net, 2e-3, 4e-3, pos, axis, &idx));
    assert_int_equal(idx, 0);
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, pos, NULL, &idx));
    assert_int_equal(idx, 1);

    double m, r, p[2], a[2];
    assert_ok(grn_network_grain(net, 0, &m, &r, p, a));
    assert_true(m == 2e-3 && r == 4e-3 && p[0] == 1.5 && p[1] == -2.0);
    /* (3, 4) / 5: two correctly rounded divisions */
    assert_near(a[0], 0.6, DBL_EPSILON);
    assert_near(a[1], 0.8, DBL_EPSILON);
    assert_ok(grn_network_grain(net, 1, NULL, NULL, NULL, a));
    assert_true(a[0] == 0.0 && a[1] == 0.0); /* moves in the plane */
    assert_ok(grn_network_grain(net, 1, NULL, NULL, NULL, NULL));
    grn_network_destroy(net);
}

static void test_add_grain_rejects_bad_values_and_keeps_the_network(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    counts before = get_counts(net);
    const double bad[] = {0.0, -0.0, -1.0, NAN, INFINITY, -INFINITY};
    const double ok_pos[2] = {0.0, 0.0}, ok_axis[2] = {1.0, 0.0};
    size_t idx = 77;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        assert_status(grn_network_add_grain(net, bad[i], 1e-3, ok_pos, ok_axis, &idx), GRN_EINVAL);
        assert_status(grn_network_add_grain(net, 1e-3, bad[i], ok_pos, ok_axis, &idx), GRN_EINVAL);
        assert_true(grn_network_last_error(net)[0] != '\0');
    }
    const double bad_vec[][2] = {{NAN, 0.0}, {0.0, INFINITY}, {-INFINITY, 0.0}};
    for (size_t i = 0; i < sizeof bad_vec / sizeof bad_vec[0]; i++) {
        assert_status(grn_network_add_grain(net, 1e-3, 1e-3, bad_vec[i], ok_axis, &idx), GRN_EINVAL);
        assert_status(grn_network_add_grain(net, 1e-3, 1e-3, ok_pos, bad_vec[i], &idx), GRN_EINVAL);
    }
    const double zero_axis[2] = {0.0, 0.0};
    assert_status(grn_network_add_grain(net, 1e-3, 1e-3, ok_pos, zero_axis, &idx), GRN_EINVAL);
    assert_status(grn_network_add_grain(net, 1e-3, 1e-3, NULL, ok_axis, &idx), GRN_EINVAL);
    assert_status(grn_network_add_grain(NULL, 1e-3, 1e-3, ok_pos, ok_axis, &idx), GRN_EINVAL);
    assert_int_equal(idx, 77);
    assert_counts(net, before);

    /* still usable: the next grain gets the next index and clears the error */
    assert_ok(grn_network_add_grain(net, 1e-3, 1e-3, ok_pos, ok_axis, &idx));
    assert_int_equal(idx, before.grains);
    assert_string_equal(grn_network_last_error(net), "");
    grn_network_destroy(net);
}

static void test_grain_getter_rejects_bad_index_and_leaves_outputs(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    double m = TU_SENTINEL, p[2] = {TU_SENTINEL, TU_SENTINEL};
    assert_status(grn_network_grain(net, 3, &m, NULL, p, NULL), GRN_ERANGE);
    assert_status(grn_network_grain(net, (size_t)-1, &m, NULL, p, NULL), GRN_ERANGE);
    assert_status(grn_network_grain(NULL, 0, &m, NULL, p, NULL), GRN_EINVAL);
    assert_true(m == TU_SENTINEL && p[0] == TU_SENTINEL && p[1] == TU_SENTINEL);
    grn_network_destroy(net);
}

/* ---- contacts -------------------------------------------------------------------- */

static void test_add_contact_stores_pair_and_law(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    grn_force_law law, got;
    assert_ok(grn_force_law_power(2e9, 2.5, &law));
    size_t idx = 99, i, j;
    assert_ok(grn_network_add_contact(net, 2, 1, &law, &idx));
    assert_int_equal(idx, 0);
    assert_ok(grn_network_contact(net, 0, &i, &j, &got));
    assert_int_equal(i, 2);
    assert_int_equal(j, 1);
    assert_ptr_equal(got.type, grn_force_power);
    assert_true(got.params[0] == 2e9 && got.params[1] == 2.5);
    assert_ok(grn_network_contact(net, 0, NULL, NULL, NULL));
    grn_network_destroy(net);
}

static void test_add_contact_rejects_bad_pairs_and_laws(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    grn_force_law law;
    assert_ok(grn_force_law_hertz(1e9, &law));
    assert_ok(grn_network_add_contact(net, 0, 1, &law, NULL));
    counts before = get_counts(net);
    size_t idx = 77;

    assert_status(grn_network_add_contact(net, 0, 3, &law, &idx), GRN_ERANGE);
    assert_status(grn_network_add_contact(net, 3, 0, &law, &idx), GRN_ERANGE);
    assert_status(grn_network_add_contact(net, (size_t)-1, 0, &law, &idx), GRN_ERANGE);
    assert_status(grn_network_add_contact(net, 1, 1, &law, &idx), GRN_EINVAL);
    assert_status(grn_network_add_contact(net, 1, 2, NULL, &idx), GRN_EINVAL);
    assert_status(grn_network_add_contact(NULL, 1, 2, &law, &idx), GRN_EINVAL);

    grn_force_law bad = law;
    bad.params[0] = -1.0;
    assert_status(grn_network_add_contact(net, 1, 2, &bad, &idx), GRN_EINVAL);
    bad.params[0] = NAN;
    assert_status(grn_network_add_contact(net, 1, 2, &bad, &idx), GRN_EINVAL);
    bad.type = NULL;
    bad.params[0] = 1e9;
    assert_status(grn_network_add_contact(net, 1, 2, &bad, &idx), GRN_EINVAL);

    grn_force_law_type future = *grn_force_hertz;
    future.abi_version = GRN_FORCE_LAW_TYPE_ABI + 1u;
    grn_force_law versioned = {&future, {1e9, 0.0, 0.0, 0.0}};
    assert_status(grn_network_add_contact(net, 1, 2, &versioned, &idx), GRN_EVERSION);

    assert_int_equal(idx, 77);
    assert_counts(net, before);
    assert_ok(grn_network_add_contact(net, 1, 2, &law, &idx));
    assert_int_equal(idx, 1);
    grn_network_destroy(net);
}

static void test_contact_getter_rejects_bad_index(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    size_t i = 55;
    assert_status(grn_network_contact(net, 0, &i, NULL, NULL), GRN_ERANGE);
    assert_status(grn_network_contact(NULL, 0, &i, NULL, NULL), GRN_EINVAL);
    assert_int_equal(i, 55);
    grn_network_destroy(net);
}

/* ---- regions ---------------------------------------------------------------------- */

static void test_add_region_stores_name_and_grains_in_order(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    const size_t list[] = {2, 0};
    size_t idx = 99, found = 99, n = 0;
    assert_ok(grn_network_add_region(net, "ends", 2, list, &idx));
    assert_int_equal(idx, 0);
    assert_ok(grn_network_add_region(net, "empty", 0, NULL, &idx));
    assert_int_equal(idx, 1);
    assert_ok(grn_network_find_region(net, "ends", &found));
    assert_int_equal(found, 0);
    const char *name = NULL;
    const size_t *grains = NULL;
    assert_ok(grn_network_region(net, 0, &name, &n, &grains));
    assert_string_equal(name, "ends");
    assert_int_equal(n, 2);
    assert_int_equal(grains[0], 2);
    assert_int_equal(grains[1], 0);
    assert_ok(grn_network_region(net, 1, NULL, &n, NULL));
    assert_int_equal(n, 0);
    grn_network_destroy(net);
}

static void test_region_name_of_maximal_length_is_accepted(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    char name[GRN_REGION_NAME_MAX + 2];
    memset(name, 'r', sizeof name);
    name[GRN_REGION_NAME_MAX] = '\0';
    const size_t g = 1;
    assert_ok(grn_network_add_region(net, name, 1, &g, NULL));
    name[GRN_REGION_NAME_MAX] = 'r';
    name[GRN_REGION_NAME_MAX + 1] = '\0';
    assert_status(grn_network_add_region(net, name, 1, &g, NULL), GRN_EINVAL);
    grn_network_destroy(net);
}

static void test_add_region_rejects_bad_names_lists_and_duplicates(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    const size_t one = 1, list[] = {0, 1}, repeated[] = {0, 2, 0}, outside[] = {0, 3};
    assert_ok(grn_network_add_region(net, "left", 2, list, NULL));
    counts before = get_counts(net);
    size_t idx = 77;
    assert_status(grn_network_add_region(net, "left", 1, &one, &idx), GRN_EINVAL);
    assert_true(grn_network_last_error(net)[0] != '\0');
    assert_status(grn_network_add_region(net, "", 1, &one, &idx), GRN_EINVAL);
    assert_status(grn_network_add_region(net, NULL, 1, &one, &idx), GRN_EINVAL);
    assert_status(grn_network_add_region(net, "x", 1, NULL, &idx), GRN_EINVAL);
    assert_status(grn_network_add_region(net, "x", 3, repeated, &idx), GRN_EINVAL);
    assert_status(grn_network_add_region(net, "x", 2, outside, &idx), GRN_ERANGE);
    assert_status(grn_network_add_region(NULL, "x", 1, &one, &idx), GRN_EINVAL);
    assert_int_equal(idx, 77);
    assert_counts(net, before);
    /* the first region is intact, and a new name still works */
    size_t n = 0;
    const size_t *grains = NULL;
    assert_ok(grn_network_region(net, 0, NULL, &n, &grains));
    assert_int_equal(n, 2);
    assert_int_equal(grains[1], 1);
    assert_ok(grn_network_add_region(net, "x", 1, &one, &idx));
    assert_int_equal(idx, 1);
    grn_network_destroy(net);
}

static void test_find_region_and_region_getter_reject_bad_input(void **state)
{
    (void)state;
    grn_network *net = three_grains();
    const size_t g = 0;
    assert_ok(grn_network_add_region(net, "a", 1, &g, NULL));
    size_t idx = 77;
    assert_status(grn_network_find_region(net, "b", &idx), GRN_ENOTFOUND);
    assert_status(grn_network_find_region(net, "A", &idx), GRN_ENOTFOUND);
    assert_status(grn_network_find_region(net, NULL, &idx), GRN_EINVAL);
    assert_status(grn_network_find_region(NULL, "a", &idx), GRN_EINVAL);
    assert_status(grn_network_find_region(net, "a", NULL), GRN_EINVAL);
    assert_int_equal(idx, 77);
    const char *name = "untouched";
    assert_status(grn_network_region(net, 1, &name, NULL, NULL), GRN_ERANGE);
    assert_status(grn_network_region(NULL, 0, &name, NULL, NULL), GRN_EINVAL);
    assert_string_equal(name, "untouched");
    grn_network_destroy(net);
}

static void test_count_getters_reject_null(void **state)
{
    (void)state;
    grn_network *net = new_network();
    size_t c = 5;
    assert_status(grn_network_grain_count(NULL, &c), GRN_EINVAL);
    assert_status(grn_network_contact_count(NULL, &c), GRN_EINVAL);
    assert_status(grn_network_region_count(NULL, &c), GRN_EINVAL);
    assert_status(grn_network_chain_count(NULL, &c), GRN_EINVAL);
    assert_int_equal(c, 5);
    assert_status(grn_network_grain_count(net, NULL), GRN_EINVAL);
    assert_status(grn_network_contact_count(net, NULL), GRN_EINVAL);
    assert_status(grn_network_region_count(net, NULL), GRN_EINVAL);
    assert_status(grn_network_chain_count(net, NULL), GRN_EINVAL);
    assert_non_null(grn_network_last_error(NULL));
    grn_network_destroy(net);
}

/* ---- chains ---------------------------------------------------------------------- */

static void test_default_chain_is_the_papers_fifty_touching_grains(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.region = "mc";
    size_t ch = 99;
    assert_ok(grn_chain_add(net, &spec, &ch));
    assert_int_equal(ch, 0);
    counts want = {TU_N, TU_N - 1, 1, 1};
    assert_counts(net, want);

    size_t n = 0;
    double axis[2];
    assert_ok(grn_chain_layout(net, ch, &n, axis));
    assert_int_equal(n, TU_N);
    assert_true(axis[0] == 1.0 && axis[1] == 0.0);
    for (size_t k = 1; k <= TU_N; k++) {
        size_t g = tu_chain_grain(net, ch, k);
        double m, r, p[2], a[2];
        assert_ok(grn_network_grain(net, g, &m, &r, p, a));
        assert_true(m == TU_MASS && r == 0.5 * TU_DIAMETER);
        /* grain k at k d along the axis: k * d rounded once */
        assert_true(p[0] == (double)k * TU_DIAMETER && p[1] == 0.0);
        assert_true(a[0] == 1.0 && a[1] == 0.0);
    }
    /* consecutive grains are joined by the paper's Hertz law */
    for (size_t c = 0; c < TU_N - 1; c++) {
        size_t i, j;
        grn_force_law law;
        assert_ok(grn_network_contact(net, c, &i, &j, &law));
        size_t lo = i < j ? i : j, hi = i < j ? j : i;
        assert_int_equal(hi, lo + 1);
        assert_ptr_equal(law.type, grn_force_hertz);
        assert_true(law.params[0] == GRN_PAPER_HERTZ_K);
    }
    size_t region = 99, rn = 0;
    const size_t *grains = NULL;
    assert_ok(grn_network_find_region(net, "mc", &region));
    assert_ok(grn_network_region(net, region, NULL, &rn, &grains));
    assert_int_equal(rn, TU_N);
    for (size_t k = 0; k < TU_N; k++)
        assert_int_equal(grains[k], tu_chain_grain(net, ch, k + 1));
    grn_network_destroy(net);
}

static void test_attached_chain_starts_at_its_junction_grain(void **state)
{
    (void)state;
    grn_network *net = new_network();
    const double origin[2] = {0.0, 0.0};
    size_t hub;
    assert_ok(grn_network_add_grain(net, TU_MASS, 0.5 * TU_DIAMETER, origin, NULL, &hub));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 4;
    spec.axis[0] = 0.0;
    spec.axis[1] = -2.0; /* normalised to (0, -1) */
    spec.attach_to = hub;
    size_t ch;
    assert_ok(grn_chain_add(net, &spec, &ch));
    counts want = {5, 4, 0, 1};
    assert_counts(net, want);
    double axis[2];
    assert_ok(grn_chain_layout(net, ch, NULL, axis));
    assert_true(axis[0] == 0.0 && axis[1] == -1.0);
    size_t first = tu_chain_grain(net, ch, 1), i, j;
    double p[2];
    assert_ok(grn_network_grain(net, first, NULL, NULL, p, NULL));
    assert_true(p[0] == 0.0 && p[1] == -TU_DIAMETER);
    /* one contact joins the junction grain and chain grain 1 */
    int found = 0;
    for (size_t c = 0; c < 4; c++) {
        assert_ok(grn_network_contact(net, c, &i, &j, NULL));
        found += (i == hub && j == first) || (i == first && j == hub);
    }
    assert_int_equal(found, 1);
    grn_network_destroy(net);
}

static void test_chain_law_without_type_means_hertz(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 3;
    spec.law.type = NULL;
    spec.law.params[0] = 4.2e9;
    assert_ok(grn_chain_add(net, &spec, NULL));
    grn_force_law law;
    assert_ok(grn_network_contact(net, 1, NULL, NULL, &law));
    assert_ptr_equal(law.type, grn_force_hertz);
    assert_true(law.params[0] == 4.2e9);
    grn_network_destroy(net);
}

static void test_single_grain_chain_has_no_contact(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 1;
    assert_ok(grn_chain_add(net, &spec, NULL));
    counts want = {1, 0, 0, 1};
    assert_counts(net, want);
    grn_network_destroy(net);
}

/* Every rejected spec leaves the network as it was. */
static void expect_chain_rejected(grn_network *net, const grn_chain_spec *spec, int code)
{
    counts before = get_counts(net);
    size_t ch = 77;
    assert_status(grn_chain_add(net, spec, &ch), code);
    assert_int_equal(ch, 77);
    assert_counts(net, before);
}

static void test_chain_add_rejects_bad_specs_and_keeps_the_network(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec good = GRN_CHAIN_SPEC_INIT;
    good.n = 3;
    good.region = "first";
    assert_ok(grn_chain_add(net, &good, NULL));
    good.region = NULL;

    grn_chain_spec s = good;
    s.struct_size = sizeof(grn_chain_spec) - 1;
    expect_chain_rejected(net, &s, GRN_EVERSION);
    s.struct_size = sizeof(grn_chain_spec) + 8;
    expect_chain_rejected(net, &s, GRN_EVERSION);
    s = good;
    s.n = 0;
    expect_chain_rejected(net, &s, GRN_EINVAL);

    const double bad[] = {0.0, -1.0, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        s = good;
        s.mass = bad[i];
        expect_chain_rejected(net, &s, GRN_EINVAL);
        s = good;
        s.diameter = bad[i];
        expect_chain_rejected(net, &s, GRN_EINVAL);
        s = good;
        s.law.params[0] = bad[i];
        expect_chain_rejected(net, &s, GRN_EINVAL);
    }
    s = good;
    s.origin[1] = NAN;
    expect_chain_rejected(net, &s, GRN_EINVAL);
    s = good;
    s.origin[0] = -INFINITY;
    expect_chain_rejected(net, &s, GRN_EINVAL);
    s = good;
    s.axis[0] = s.axis[1] = 0.0;
    expect_chain_rejected(net, &s, GRN_EINVAL);
    s = good;
    s.axis[1] = INFINITY;
    expect_chain_rejected(net, &s, GRN_EINVAL);
    s = good;
    s.attach_to = 3; /* the network has grains 0..2 */
    expect_chain_rejected(net, &s, GRN_ERANGE);
    s = good;
    s.region = "first"; /* duplicate region name */
    expect_chain_rejected(net, &s, GRN_EINVAL);

    expect_chain_rejected(net, NULL, GRN_EINVAL);
    assert_status(grn_chain_add(NULL, &good, NULL), GRN_EINVAL);

    /* usable afterwards */
    size_t ch;
    assert_ok(grn_chain_add(net, &good, &ch));
    assert_int_equal(ch, 1);
    grn_network_destroy(net);
}

static void test_chain_with_versioned_law_is_rejected(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_force_law_type future = *grn_force_hertz;
    future.abi_version = GRN_FORCE_LAW_TYPE_ABI + 1u;
    grn_chain_spec s = GRN_CHAIN_SPEC_INIT;
    s.n = 3;
    s.law.type = &future;
    counts before = get_counts(net);
    /* chain.h: GRN_EVERSION for a law type of another ABI version */
    assert_status(grn_chain_add(net, &s, NULL), GRN_EVERSION);
    assert_counts(net, before);
    grn_network_destroy(net);
}

/* A region name that add_region refuses is only found after the grains and
 * contacts were laid: the chain must be rolled back completely. */
static void test_chain_with_bad_region_name_is_rolled_back(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec good = GRN_CHAIN_SPEC_INIT;
    good.n = 4;
    good.region = "kept";
    assert_ok(grn_chain_add(net, &good, NULL));

    char long_name[GRN_REGION_NAME_MAX + 2];
    memset(long_name, 'n', sizeof long_name - 1);
    long_name[sizeof long_name - 1] = '\0';
    grn_chain_spec s = good;
    s.region = long_name;
    s.origin[1] = 0.1; /* beside the first chain */
    s.attach_to = 0;
    expect_chain_rejected(net, &s, GRN_EINVAL);
    s.region = "";
    expect_chain_rejected(net, &s, GRN_EINVAL);

    /* the earlier chain and its region are intact; a new chain takes the
     * next indices */
    size_t region, rn;
    assert_ok(grn_network_find_region(net, "kept", &region));
    assert_ok(grn_network_region(net, region, NULL, &rn, NULL));
    assert_int_equal(rn, 4);
    s.region = "new";
    size_t ch;
    assert_ok(grn_chain_add(net, &s, &ch));
    assert_int_equal(ch, 1);
    assert_int_equal(tu_chain_grain(net, ch, 1), 4);
    counts want = {8, 3 + 4, 2, 2};
    assert_counts(net, want);
    grn_network_destroy(net);
}

static void test_chain_getters_reject_bad_indices(void **state)
{
    (void)state;
    grn_network *net = new_network();
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 3;
    assert_ok(grn_chain_add(net, &spec, NULL));
    size_t g = 77, n = 77;
    double axis[2] = {TU_SENTINEL, TU_SENTINEL};
    assert_status(grn_chain_grain(net, 0, 0, &g), GRN_ERANGE);
    assert_status(grn_chain_grain(net, 0, 4, &g), GRN_ERANGE);
    assert_status(grn_chain_grain(net, 1, 1, &g), GRN_ERANGE);
    assert_status(grn_chain_grain(NULL, 0, 1, &g), GRN_EINVAL);
    assert_status(grn_chain_grain(net, 0, 1, NULL), GRN_EINVAL);
    assert_int_equal(g, 77);
    assert_status(grn_chain_layout(net, 1, &n, axis), GRN_ERANGE);
    assert_status(grn_chain_layout(NULL, 0, &n, axis), GRN_EINVAL);
    assert_int_equal(n, 77);
    assert_true(axis[0] == TU_SENTINEL && axis[1] == TU_SENTINEL);
    assert_ok(grn_chain_grain(net, 0, 3, &g));
    assert_int_equal(g, 2);
    grn_network_destroy(net);
}

/* A rollback to a mark removes what was added after it and nothing else;
 * a message set from outside is the network's last error. */
static void test_rollback_undoes_additions_after_the_mark(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_int_equal(grn_network_create(&net), GRN_OK);
    grn_chain_spec c = GRN_CHAIN_SPEC_INIT;
    c.n = 3;
    c.region = "first";
    size_t chain;
    assert_int_equal(grn_chain_add(net, &c, &chain), GRN_OK);
    grn_network_mark mark;
    assert_int_equal(grn_network_mark_take(net, &mark), GRN_OK);
    assert_int_equal(mark.grains, 3);
    assert_int_equal(mark.contacts, 2);
    c.n = 4;
    c.region = "second";
    c.origin[1] = 1.0;
    assert_int_equal(grn_chain_add(net, &c, &chain), GRN_OK);
    const double p[2] = {0.0, -1.0}, nrm[2] = {0.0, 1.0};
    assert_int_equal(grn_network_add_wall(net, p, nrm, NULL), GRN_OK);
    assert_int_equal(grn_network_rollback(net, &mark), GRN_OK);
    size_t grains, contacts, regions, chains;
    assert_int_equal(grn_network_grain_count(net, &grains), GRN_OK);
    assert_int_equal(grn_network_contact_count(net, &contacts), GRN_OK);
    assert_int_equal(grn_network_region_count(net, &regions), GRN_OK);
    assert_int_equal(grn_network_chain_count(net, &chains), GRN_OK);
    assert_int_equal(grains, 3);
    assert_int_equal(contacts, 2);
    assert_int_equal(regions, 1);
    assert_int_equal(chains, 1);
    size_t found;
    assert_int_equal(grn_network_find_region(net, "second", &found), GRN_ENOTFOUND);
    assert_int_equal(grn_network_find_region(net, "first", &found), GRN_OK);
    assert_int_equal(grn_network_set_error(net, GRN_EDOMAIN, "angle %d too steep", 91),
                     GRN_EDOMAIN);
    assert_string_equal(grn_network_last_error(net), "angle 91 too steep");
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_create_gives_an_empty_network),
        cmocka_unit_test(test_add_grain_stores_its_properties_and_normalises_the_axis),
        cmocka_unit_test(test_add_grain_rejects_bad_values_and_keeps_the_network),
        cmocka_unit_test(test_grain_getter_rejects_bad_index_and_leaves_outputs),
        cmocka_unit_test(test_add_contact_stores_pair_and_law),
        cmocka_unit_test(test_add_contact_rejects_bad_pairs_and_laws),
        cmocka_unit_test(test_contact_getter_rejects_bad_index),
        cmocka_unit_test(test_add_region_stores_name_and_grains_in_order),
        cmocka_unit_test(test_region_name_of_maximal_length_is_accepted),
        cmocka_unit_test(test_add_region_rejects_bad_names_lists_and_duplicates),
        cmocka_unit_test(test_find_region_and_region_getter_reject_bad_input),
        cmocka_unit_test(test_count_getters_reject_null),
        cmocka_unit_test(test_default_chain_is_the_papers_fifty_touching_grains),
        cmocka_unit_test(test_attached_chain_starts_at_its_junction_grain),
        cmocka_unit_test(test_chain_law_without_type_means_hertz),
        cmocka_unit_test(test_single_grain_chain_has_no_contact),
        cmocka_unit_test(test_chain_add_rejects_bad_specs_and_keeps_the_network),
        cmocka_unit_test(test_chain_with_versioned_law_is_rejected),
        cmocka_unit_test(test_chain_with_bad_region_name_is_rolled_back),
        cmocka_unit_test(test_rollback_undoes_additions_after_the_mark),
        cmocka_unit_test(test_chain_getters_reject_bad_indices),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
