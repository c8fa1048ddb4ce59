/*
 * The planar model's chain kernel (runs of consecutive grains, kernel.c)
 * against its general contact loop: the same tilted chain is laid twice,
 * once with its contacts joining grain k to grain k+1 (a run) and once
 * joining k+1 to k (general contacts: the dofs are not consecutive that way
 * round). Both evaluate the same formulas in a different order, so after N
 * steps of a stable wave the velocities agree to N roundings of the speed
 * (N eps v_imp), and the energies to round-off.
 *
 * Cases: the built-in Hertz law on equal grains (the fused loop), grains of
 * two sizes and masses (the loop with per-contact rest separations and
 * masses) and a power law (the batched loop, one law call per block), with
 * the grains in free flight or at rest on either side of the wave.
 */
#include "test_util.h"

#define N_GRAINS 40
#define V_IMP 1.0
#define DT 1e-9
#define STEPS 40000ull

typedef struct chain_case {
    const char *name;
    int two_sizes;
    int power_law;
} chain_case;

/* Grain k of a chain along the unit vector (cos 0.3, sin 0.3), touching. */
static grn_network *tilted_chain(const chain_case *cc, int as_run)
{
    const double ex = cos(0.3), ey = sin(0.3);
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    double along = 0.0, r_prev = 0.0;
    for (size_t k = 0; k < N_GRAINS; k++) {
        const int small = cc->two_sizes && k % 2;
        const double r = small ? 0.4 * TU_DIAMETER : 0.5 * TU_DIAMETER;
        const double m = small ? 0.512 * TU_MASS : TU_MASS;
        along += k ? r_prev + r : 0.0;
        const double pos[2] = {along * ex, along * ey};
        assert_ok(grn_network_add_grain(net, m, r, pos, NULL, NULL));
        r_prev = r;
    }
    grn_force_law law;
    if (cc->power_law)
        assert_ok(grn_force_law_power(GRN_PAPER_HERTZ_K, 1.3, &law));
    else
        assert_ok(grn_force_law_hertz(GRN_PAPER_HERTZ_K, &law));
    for (size_t k = 0; k + 1 < N_GRAINS; k++) {
        if (as_run)
            assert_ok(grn_network_add_contact(net, k, k + 1, &law, NULL));
        else
            assert_ok(grn_network_add_contact(net, k + 1, k, &law, NULL));
    }
    return net;
}

static grn_sim *struck_sim(const grn_network *net)
{
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.model = GRN_MODEL_PLANAR;
    o.dt = DT;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    const double v[2] = {V_IMP * cos(0.3), V_IMP * sin(0.3)};
    assert_ok(grn_sim_set_velocity(sim, 0, v));
    return sim;
}

static void check_case(const chain_case *cc)
{
    grn_network *run_net = tilted_chain(cc, 1), *gen_net = tilted_chain(cc, 0);
    grn_sim *run = struck_sim(run_net), *gen = struck_sim(gen_net);
    assert_ok(grn_sim_step(run, STEPS));
    assert_ok(grn_sim_step(gen, STEPS));
    const double tol = (double)STEPS * DBL_EPSILON * V_IMP;
    double worst = 0.0, moving = 0.0;
    for (size_t g = 0; g < N_GRAINS; g++) {
        double vr[2], vg[2];
        assert_ok(grn_sim_velocity(run, g, vr));
        assert_ok(grn_sim_velocity(gen, g, vg));
        for (int c = 0; c < 2; c++) {
            assert_near(vr[c], vg[c], tol);
            worst = fmax(worst, fabs(vr[c] - vg[c]));
        }
        moving = fmax(moving, hypot(vr[0], vr[1]));
    }
    /* the wave is under way: the comparison is not between grains at rest */
    assert_true(moving > 0.3 * V_IMP);
    double kr, ur, kg, ug;
    assert_ok(grn_probe_energy(run, &kr, &ur));
    assert_ok(grn_probe_energy(gen, &kg, &ug));
    assert_rel(kr + ur, kg + ug, 2.0 * (double)STEPS * DBL_EPSILON);
    print_message("    %s: max |dv| = %.2e m/s (tolerance %.2e)\n", cc->name, worst, tol);
    grn_sim_destroy(run);
    grn_sim_destroy(gen);
    grn_network_destroy(run_net);
    grn_network_destroy(gen_net);
}

static void test_hertz_equal_grains(void **state)
{
    (void)state;
    const chain_case cc = {"Hertz, equal grains", 0, 0};
    check_case(&cc);
}

static void test_hertz_two_sizes(void **state)
{
    (void)state;
    const chain_case cc = {"Hertz, two sizes", 1, 0};
    check_case(&cc);
}

static void test_power_law(void **state)
{
    (void)state;
    const chain_case cc = {"power law 1.3", 0, 1};
    check_case(&cc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hertz_equal_grains),
        cmocka_unit_test(test_hertz_two_sizes),
        cmocka_unit_test(test_power_law),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
