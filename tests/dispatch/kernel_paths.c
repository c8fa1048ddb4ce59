/*
 * Physics through every Hertz loop of the force kernel (src/kernel.c), on
 * every instruction set it is compiled for. tests/dispatch.cmake builds this
 * program against the library (whose vector clones run the CPU's widest
 * code), against a copy without clones (the baseline, SSE2 on x86-64) and
 * against a copy without clones compiled for AVX2, so that the AVX2 code
 * runs on an AVX-512 machine too. Within one build the loop follows from
 * the model, whether grains sleep, the window's length and the vector width
 * the kernel planned for (grn_sim::vector_doubles, set here as
 * grn_sim_create() sets it on a CPU of that width):
 *
 *   axial run, dense, 2 wide      grouped loop, run_forces_hertz()
 *   axial run, dense, 8 wide      two-pass loop, run_forces_hertz_closed()
 *   axial run, sleeping           two-pass loop on windows of 8 contacts or
 *                                 more, the grouped loop's scalar tail below
 *   planar run, dense, 2 wide     planar_run_hertz()
 *   planar run, dense, 4 wide     planar_run_hertz_wide()
 *   planar run, sleeping          planar_run_hertz_wide(), planar_run_hertz()
 *                                 on short windows
 *   general contacts, each model  the inline Hertz of axial_block() and
 *                                 planar_block() (a chain whose contacts run
 *                                 from grain k+1 to grain k is no run)
 *
 * Each case is the paper's solitary wave: a chain of 100 paper grains along
 * a tilted axis, the last struck at v_imp toward the first, velocity Verlet
 * at dt = 1e-9 s, and it must show the physics test_solitary.c checks on
 * the paper's chain:
 * - energy: the relative error is Verlet's modified-energy term
 *   -h^2 E2 / E0 to within the (h/tau)^{5/2} of the non-smooth contacts;
 * - momentum: conserved to rounding, (sqrt(N) + 1) eps |P0| per step
 *   (sum |m v| <= sqrt(N) |P0| by Cauchy-Schwarz with the kinetic energy);
 * - amplitude: v_max / v_imp = 0.682 (the paper's three digits, +-0.001)
 *   at the grain 20 contacts from the striker, as at grain 30 of the paper's
 *   50-grain chain.
 */
#include "sim_internal.h"
#include "test_util.h"

#define N_GRAINS 100
#define V_IMP 1.0
#define DT 1e-9
#define PROBE (N_GRAINS - 1 - 20)
#define PAPER_RATIO 0.682
#define ANGLE 0.3 /* rad: the chain's axis is (cos, sin) of it */

typedef enum contacts { RUN, GENERAL } contacts;

typedef struct path {
    const char *name;
    grn_model model;
    contacts contacts;
    int sleep;
    unsigned vector_doubles; /* 0: as planned */
} path;

static grn_network *tilted_chain(grn_model model, contacts kind)
{
    const double e[2] = {cos(ANGLE), sin(ANGLE)};
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    for (size_t k = 0; k < N_GRAINS; k++) {
        const double pos[2] = {(double)k * TU_DIAMETER * e[0], (double)k * TU_DIAMETER * e[1]};
        assert_ok(grn_network_add_grain(net, TU_MASS, 0.5 * TU_DIAMETER, pos,
                                        model == GRN_MODEL_AXIAL ? e : NULL, NULL));
    }
    grn_force_law law;
    assert_ok(grn_force_law_hertz(GRN_PAPER_HERTZ_K, &law));
    for (size_t k = 0; k + 1 < N_GRAINS; k++) {
        const size_t i = kind == RUN ? k : k + 1, j = kind == RUN ? k + 1 : k;
        assert_ok(grn_network_add_contact(net, i, j, &law, NULL));
    }
    return net;
}

/* E2 of Verlet's modified energy (test_solitary.c): (1/12) sum_c K_c w_c^2 -
 * (1/24) sum_g |F_g|^2 / m_g from the contacts' exact geometry. */
static double verlet_e2(const grn_network *net, const grn_sim *sim)
{
    size_t nc;
    assert_ok(grn_network_contact_count(net, &nc));
    double force[N_GRAINS][2];
    memset(force, 0, sizeof force);
    double stiff_term = 0.0;
    for (size_t c = 0; c < nc; c++) {
        size_t i, j;
        grn_force_law law;
        double xi[2], xj[2], ri, rj, ui[2], uj[2], vi[2], vj[2];
        assert_ok(grn_network_contact(net, c, &i, &j, &law));
        assert_ok(grn_network_grain(net, i, NULL, &ri, xi, NULL));
        assert_ok(grn_network_grain(net, j, NULL, &rj, xj, NULL));
        assert_ok(grn_sim_displacement(sim, i, ui));
        assert_ok(grn_sim_displacement(sim, j, uj));
        assert_ok(grn_sim_velocity(sim, i, vi));
        assert_ok(grn_sim_velocity(sim, j, vj));
        const double dx = (xj[0] - xi[0]) + (uj[0] - ui[0]);
        const double dy = (xj[1] - xi[1]) + (uj[1] - ui[1]);
        const double dist = hypot(dx, dy), nx = dx / dist, ny = dy / dist;
        double z = ri + rj - dist, F, K;
        assert_ok(grn_force_law_eval(&law, 1, &z, &F, NULL, &K));
        const double w = nx * (vj[0] - vi[0]) + ny * (vj[1] - vi[1]);
        stiff_term += K * w * w;
        force[i][0] -= F * nx;
        force[i][1] -= F * ny;
        force[j][0] += F * nx;
        force[j][1] += F * ny;
    }
    double force_term = 0.0;
    for (size_t g = 0; g < N_GRAINS; g++)
        force_term += (force[g][0] * force[g][0] + force[g][1] * force[g][1]) / TU_MASS;
    return stiff_term / 12.0 - force_term / 24.0;
}

static void momentum(const grn_sim *sim, double p[2])
{
    p[0] = p[1] = 0.0;
    for (size_t g = 0; g < N_GRAINS; g++) {
        double v[2];
        assert_ok(grn_sim_velocity(sim, g, v));
        p[0] += TU_MASS * v[0];
        p[1] += TU_MASS * v[1];
    }
}

/* The loop the case is about is the one the kernel takes at this step:
 * general contacts only, one run, the grouped loop of a dense axial run
 * narrower than 8 (its last evaluation found few groups closed). Returns
 * the dofs awake. */
static size_t check_on_path(const path *p, const grn_sim *sim)
{
    size_t awake;
    assert_ok(grn_sim_awake_count(sim, &awake));
    assert_int_equal(sim->plan.n_runs, p->contacts == GENERAL ? 0 : 1);
    if (p->contacts == RUN && !p->sleep && p->model == GRN_MODEL_AXIAL && p->vector_doubles < 8)
        assert_false(sim->plan.runs[0].mostly_closed);
    return awake;
}

/* A sleeping run must have had both a window of fewer than 8 contacts (the
 * short-window loop) and one of 8 or more (the two-pass loop), and no more
 * than half the chain awake. */
static void check_windows_seen(const path *p, size_t fewest, size_t most)
{
    const size_t per_grain = p->model == GRN_MODEL_PLANAR ? 2 : 1;
    if (fewest >= 9 * per_grain || most < 9 * per_grain || most > N_GRAINS / 2 * per_grain)
        fail_msg("%s: %zu to %zu dofs awake: not the windows of a wave", p->name, fewest, most);
}

static void check_path(const path *p)
{
    grn_network *net = tilted_chain(p->model, p->contacts);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.model = p->model;
    o.dt = DT;
    o.sleep = p->sleep;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    if (p->vector_doubles)
        sim->plan.vector_doubles = p->vector_doubles;
    const double v0[2] = {-V_IMP * cos(ANGLE), -V_IMP * sin(ANGLE)};
    assert_ok(grn_sim_set_velocity(sim, N_GRAINS - 1, v0));
    const double e0 = 0.5 * TU_MASS * V_IMP * V_IMP, p0 = TU_MASS * V_IMP;
    const double tau = tu_tau(TU_MASS, GRN_PAPER_HERTZ_K, V_IMP);
    const double nonsmooth = pow(DT / tau, 2.5);
    const unsigned long long checkpoints[] = {600, 3000, 8000, 13000};
    double worst_energy = 0.0;
    size_t fewest = SIZE_MAX, most = 0;
    for (size_t k = 0; k < sizeof checkpoints / sizeof checkpoints[0]; k++) {
        assert_ok(grn_sim_step(sim, checkpoints[k] - tu_steps(sim)));
        const double err = (tu_energy(sim) - e0) / e0;
        const double predicted = -DT * DT * verlet_e2(net, sim) / e0;
        if (!(fabs(err - predicted) <= nonsmooth))
            fail_msg("%s: energy error %.3e at step %llu, Verlet's %.3e (allowed %.1e)",
                     p->name, err, checkpoints[k], predicted, nonsmooth);
        worst_energy = fmax(worst_energy, fabs(err - predicted));
        double pm[2];
        momentum(sim, pm);
        const double tol =
            (sqrt((double)N_GRAINS) + 1.0) * DBL_EPSILON * (double)checkpoints[k] * p0;
        if (!(fabs(pm[0] - TU_MASS * v0[0]) <= tol && fabs(pm[1] - TU_MASS * v0[1]) <= tol))
            fail_msg("%s: momentum (%.17g, %.17g), expected (%.17g, %.17g) to %.2g", p->name,
                     pm[0], pm[1], TU_MASS * v0[0], TU_MASS * v0[1], tol);
        const size_t awake = check_on_path(p, sim);
        fewest = awake < fewest ? awake : fewest;
        most = awake > most ? awake : most;
    }
    if (p->sleep)
        check_windows_seen(p, fewest, most);
    double t_peak, v_peak;
    assert_ok(grn_sim_advance_to_peak(sim, PROBE, 1000.0 * tau, &t_peak, &v_peak));
    print_message("    %-28s v_max/v_imp %.6f, |energy error - Verlet's| <= %.2e\n", p->name,
                  v_peak / V_IMP, worst_energy);
    if (!(fabs(v_peak / V_IMP - PAPER_RATIO) <= 1e-3))
        fail_msg("%s: v_max/v_imp = %.6f, the paper's %.3f", p->name, v_peak / V_IMP,
                 PAPER_RATIO);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

static void test_axial_paths(void **state)
{
    (void)state;
    const path paths[] = {
        {"axial run, dense, 2 wide", GRN_MODEL_AXIAL, RUN, 0, 2},
        {"axial run, dense, 8 wide", GRN_MODEL_AXIAL, RUN, 0, 8},
        {"axial run, sleeping", GRN_MODEL_AXIAL, RUN, 1, 0},
        {"axial general contacts", GRN_MODEL_AXIAL, GENERAL, 0, 0},
    };
    for (size_t k = 0; k < sizeof paths / sizeof paths[0]; k++)
        check_path(&paths[k]);
}

static void test_planar_paths(void **state)
{
    (void)state;
    const path paths[] = {
        {"planar run, dense, 2 wide", GRN_MODEL_PLANAR, RUN, 0, 2},
        {"planar run, dense, 4 wide", GRN_MODEL_PLANAR, RUN, 0, 4},
        {"planar run, sleeping", GRN_MODEL_PLANAR, RUN, 1, 0},
        {"planar general contacts", GRN_MODEL_PLANAR, GENERAL, 0, 0},
    };
    for (size_t k = 0; k < sizeof paths / sizeof paths[0]; k++)
        check_path(&paths[k]);
}

int main(void)
{
#if defined(GRN_TEST_NEEDS_AVX2) && (defined(__GNUC__) || defined(__clang__))
    if (!__builtin_cpu_supports("avx2")) {
        printf("kernel_paths: this CPU has no AVX2; the AVX2 build is not run\n");
        return 77; /* ctest: skipped */
    }
#endif
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_axial_paths),
        cmocka_unit_test(test_planar_paths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
