/*
 * The paper's solitary wave: a chain of 50 steel grains (GRN_CHAIN_SPEC_INIT),
 * the far-end grain 50 struck at v_imp toward grain 1, velocity Verlet.
 *
 * Error model used throughout. Velocity Verlet (kick-drift-kick) conserves
 * the modified energy H~ = H + h^2 E2 + O(h^4), with
 *     E2 = (1/12) v.V''.v - (1/24) F.M^{-1}.F
 *        = (1/12) sum_contacts K_c w_c^2 - (1/24) sum_grains |F_g|^2 / m_g,
 * K_c = dF/dz the contact stiffness, w_c its normal relative velocity, F_g
 * the net force on a grain. At t = 0 no contact is compressed, so E2 = 0 and
 * the relative energy error at time t is -h^2 E2(t) / E0 to leading order.
 * The Hertz potential U ~ z^{5/2} is not smooth at z = 0, and every contact
 * starts there: that adds a contribution of order (h/tau)^{5/2}, tau =
 * (m/(k sqrt(v)))^{2/5} the Hertz time unit (1.6 us here), which is the
 * tolerance of the energy tests below.
 */
#include "test_util.h"

#define V_IMP 1.0         /* m/s */
#define DT_PAPER 1e-9     /* s */
#define PROBE_GRAIN 30    /* the paper's timing grain */
#define LEADING_LAST 40   /* grains 1..40: the leading wave without the tail */
#define PAPER_RATIO 0.682 /* v_max / v_imp at grain 30 */

/* A struck paper chain: the network (for grain lookups) and a simulation. */
typedef struct scene {
    grn_network *net;
    size_t chain;
    grn_sim *sim;
    double k, vimp, dt, tau;
} scene;

static scene make_scene(double k, double vimp, double dt, grn_model model)
{
    scene s;
    s.net = tu_paper_chain(k, &s.chain);
    s.sim = tu_sim(s.net, dt, model);
    s.k = k;
    s.vimp = vimp;
    s.dt = dt;
    s.tau = tu_tau(TU_MASS, k, vimp);
    assert_ok(grn_sim_strike_chain(s.sim, s.chain, vimp));
    return s;
}

static void free_scene(scene *s)
{
    grn_sim_destroy(s->sim);
    grn_network_destroy(s->net);
}

static size_t grain(const scene *s, size_t k) { return tu_chain_grain(s->net, s->chain, k); }

static double striker_energy(const scene *s) { return 0.5 * TU_MASS * s->vimp * s->vimp; }

/* Signed relative energy error (E - E0) / E0. */
static double signed_energy_error(const scene *s)
{
    return (tu_energy(s->sim) - striker_energy(s)) / striker_energy(s);
}

/* (h/tau)^{5/2}: size of the non-smooth contact contribution (file comment). */
static double nonsmooth_bound(const scene *s) { return pow(s->dt / s->tau, 2.5); }

/* E2 of the file comment, from the public API: each contact's overlap,
 * normal and relative velocity from the grains' rest positions,
 * displacements and velocities, F and K from its law. */
static double verlet_e2(const scene *s)
{
    size_t ng, nc;
    assert_ok(grn_network_grain_count(s->net, &ng));
    assert_ok(grn_network_contact_count(s->net, &nc));
    double force[TU_N][2];
    assert_true(ng <= TU_N);
    memset(force, 0, sizeof force);
    double stiff_term = 0.0;
    for (size_t c = 0; c < nc; c++) {
        size_t i, j;
        grn_force_law law;
        double xi[2], xj[2], ri, rj, ui[2], uj[2], vi[2], vj[2];
        assert_ok(grn_network_contact(s->net, c, &i, &j, &law));
        assert_ok(grn_network_grain(s->net, i, NULL, &ri, xi, NULL));
        assert_ok(grn_network_grain(s->net, j, NULL, &rj, xj, NULL));
        assert_ok(grn_sim_displacement(s->sim, i, ui));
        assert_ok(grn_sim_displacement(s->sim, j, uj));
        assert_ok(grn_sim_velocity(s->sim, i, vi));
        assert_ok(grn_sim_velocity(s->sim, j, vj));
        /* rest separation first, then the small displacements: no
         * cancellation of the 0.25 m positions */
        double dx = (xj[0] - xi[0]) + (uj[0] - ui[0]), dy = (xj[1] - xi[1]) + (uj[1] - ui[1]);
        double dist = hypot(dx, dy), nx = dx / dist, ny = dy / dist;
        double z = ri + rj - dist, F, K;
        assert_ok(grn_force_law_eval(&law, 1, &z, &F, NULL, &K));
        double w = nx * (vj[0] - vi[0]) + ny * (vj[1] - vi[1]);
        stiff_term += K * w * w;
        force[i][0] -= F * nx;
        force[i][1] -= F * ny;
        force[j][0] += F * nx;
        force[j][1] += F * ny;
    }
    double force_term = 0.0;
    for (size_t g = 0; g < ng; g++) {
        double m;
        assert_ok(grn_network_grain(s->net, g, &m, NULL, NULL, NULL));
        force_term += (force[g][0] * force[g][0] + force[g][1] * force[g][1]) / m;
    }
    return stiff_term / 12.0 - force_term / 24.0;
}

/* Leading-order prediction of the signed relative energy error. */
static double predicted_energy_error(const scene *s)
{
    return -s->dt * s->dt * verlet_e2(s) / striker_energy(s);
}

static unsigned long long steps_for(const scene *s, double t)
{
    return (unsigned long long)llround(t / s->dt);
}

/* Advance to the first speed maximum of chain grain 30. */
static void advance_to_grain30_peak(scene *s, double *t_peak, double *v_peak)
{
    assert_ok(grn_sim_advance_to_peak(s->sim, grain(s, PROBE_GRAIN), 1000.0 * s->tau, t_peak,
                                      v_peak));
}

/* ---- the published amplitude --------------------------------------------------- */

static void test_paper_wave_amplitude_at_grain_30(void **state)
{
    (void)state;
    scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    double t_peak = TU_SENTINEL, v_peak = TU_SENTINEL, t;
    advance_to_grain30_peak(&s, &t_peak, &v_peak);
    print_message("    v_max/v_imp at grain 30 = %.6f (paper %.3f), peak at %.4f us\n",
                  v_peak / V_IMP, PAPER_RATIO, t_peak * 1e6);
    /* The paper's three digits: +-0.001. */
    assert_near(v_peak / V_IMP, PAPER_RATIO, 1e-3);
    /* the simulation stops one step after the peak, which the parabola
     * places between the last three samples */
    assert_ok(grn_sim_time(s.sim, &t));
    assert_true(t_peak >= t - 2.0 * s.dt && t_peak <= t);
    free_scene(&s);
}

/* ---- energy --------------------------------------------------------------------- */

/* After ~100 us the wave has reached grain 1, the chain has come apart and
 * no contact is compressed any more: E2 = 0, the h^2 term has gone, and the
 * remaining error is the non-smooth (h/tau)^{5/2} ~ 1e-8 part. */
static void test_energy_error_after_400_us_is_below_1e8(void **state)
{
    (void)state;
    scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_advance_to(s.sim, 400e-6));
    double ek, ep, err;
    assert_ok(grn_probe_energy(s.sim, &ek, &ep));
    assert_true(ep == 0.0); /* every contact open */
    assert_ok(grn_probe_energy_error(s.sim, &err));
    print_message("    relative energy error after 400 us: %.3e\n", err);
    assert_below(err, 1e-8);
    assert_below(err, nonsmooth_bound(&s));
    /* the probe's error is |E - E0| / E0 with E0 the striker's energy */
    assert_near(err, fabs(signed_energy_error(&s)), 4.0 * DBL_EPSILON);
    free_scene(&s);
}

/*
 * While contacts are compressed, the instantaneous error is Verlet's
 * -h^2 E2 / E0 (file comment) and is not below 1e-8 at dt = 1e-9: we found
 * |error| up to 4.8e-8 during the first impact (t ~ 0.6 us, striker and
 * grain 49 near their deepest compression, when few grains share large
 * forces) and 0.6e-8 to 2.2e-8 while the solitary wave crosses the chain
 * (20-90 us), oscillating with the wave's position on the lattice. Both
 * agree with the prediction to 1-3%; the rest, a nearly constant 5e-10
 * left by the non-smooth start of the first contact, is far below the
 * (h/tau)^{5/2} = 9.7e-9 tolerance. So the error is the method's, and what
 * is asserted is that it is exactly that: |error - prediction| <=
 * (h/tau)^{5/2}, which no error of another origin (a wrong force, a
 * missing half kick) would meet.
 */
static void test_energy_error_during_run_is_verlet_modified_energy_term(void **state)
{
    (void)state;
    scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    const double times[] = {0.6e-6, 3e-6, 20e-6, 30e-6, 40e-6, 60e-6, 80e-6};
    double worst_wave = 0.0;
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++) {
        /* whole steps only: the prediction assumes one step size */
        assert_ok(grn_sim_step(s.sim, steps_for(&s, times[i]) - tu_steps(s.sim)));
        double err = signed_energy_error(&s), pred = predicted_energy_error(&s);
        assert_near(err, pred, nonsmooth_bound(&s));
        if (times[i] == 0.6e-6)
            print_message("    first impact (0.6 us): energy error %.3e, predicted %.3e\n", err,
                          pred);
        else if (times[i] >= 20e-6 && fabs(err) > worst_wave)
            worst_wave = fabs(err);
    }
    print_message("    largest |energy error| at 20-80 us checkpoints: %.3e\n", worst_wave);
    free_scene(&s);
}

/* Relative energy error at t = 30 us (wave inside the chain), dt = 2e-9 and
 * 1e-9: the h^2 E2 term dominates, ratio 4 +- 25%. */
static void test_energy_error_is_second_order_in_dt(void **state)
{
    (void)state;
    double err[2];
    const double dts[2] = {2e-9, 1e-9};
    for (int i = 0; i < 2; i++) {
        scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, dts[i], GRN_MODEL_AXIAL);
        assert_ok(grn_sim_step(s.sim, steps_for(&s, 30e-6)));
        err[i] = signed_energy_error(&s);
        free_scene(&s);
    }
    print_message("    energy error ratio dt=2e-9 / dt=1e-9 at 30 us: %.4f\n", err[0] / err[1]);
    assert_near(err[0] / err[1], 4.0, 1.0);
}

/* Displacement of grain 30 at t = 40 us (the wave is passing it), for
 * h = 4e-9, h/2 and a reference at h/8. With e(h) = C h^2 the ratio
 * (u(h) - u(h/8)) / (u(h/2) - u(h/8)) is (1 - 1/64) / (1/4 - 1/64) = 4.2;
 * 25% covers the non-smooth (h/tau)^{5/2} part. */
static void test_displacement_converges_at_second_order(void **state)
{
    (void)state;
    const double h = 4e-9, t = 40e-6;
    const double dts[3] = {h, h / 2.0, h / 8.0};
    double u[3];
    for (int i = 0; i < 3; i++) {
        scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, dts[i], GRN_MODEL_AXIAL);
        assert_ok(grn_sim_step(s.sim, steps_for(&s, t)));
        u[i] = tu_ux(s.sim, grain(&s, PROBE_GRAIN));
        free_scene(&s);
    }
    double ratio = (u[0] - u[2]) / (u[1] - u[2]);
    print_message("    grain-30 displacement error ratio h/(h/2) = %.4f (expected 4.2)\n", ratio);
    assert_near(ratio, 4.2, 0.25 * 4.2);
}

/* ---- momentum -------------------------------------------------------------------- */

/* Total momentum along the axis, sum m v_x. The contact forces are equal and
 * opposite, so only rounding moves it: each step rounds every grain's
 * velocity, at most eps sum_g |m v_g| <= eps sqrt(50) |P0| (kinetic energy
 * bounds sum |m v| by Cauchy-Schwarz), plus the far smaller rounding of the
 * per-step increments. Tolerance 8 eps N |P0| after N steps. */
static void test_total_momentum_is_conserved_to_roundoff(void **state)
{
    (void)state;
    scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    const double p0 = -TU_MASS * V_IMP;
    double worst = 0.0;
    for (int block = 1; block <= 400; block++) {
        assert_ok(grn_sim_step(s.sim, 1000));
        double p = 0.0;
        for (size_t g = 0; g < TU_N; g++)
            p += TU_MASS * tu_vx(s.sim, g);
        double n = (double)tu_steps(s.sim);
        assert_near(p, p0, 8.0 * DBL_EPSILON * n * fabs(p0));
        worst = fmax(worst, fabs(p - p0) / fabs(p0));
    }
    print_message("    largest relative momentum change over 400 us: %.2e\n", worst);
    free_scene(&s);
}

/* ---- scale invariance --------------------------------------------------------------- */

typedef struct wave_figures {
    double ratio, leading_fraction, t_peak_over_tau;
    unsigned long long steps;
} wave_figures;

/* v_max/v_imp at grain 30 and the energy of grains 1..40 at that moment
 * over the striker's energy, with dt the paper's 1e-9 s in units of tau. */
static wave_figures scaled_wave(double k, double vimp)
{
    const double tau_paper = tu_tau(TU_MASS, GRN_PAPER_HERTZ_K, V_IMP);
    const double tau = tu_tau(TU_MASS, k, vimp);
    scene s = make_scene(k, vimp, DT_PAPER * tau / tau_paper, GRN_MODEL_AXIAL);
    double t_peak, v_peak;
    advance_to_grain30_peak(&s, &t_peak, &v_peak);
    size_t leading[LEADING_LAST];
    for (size_t kk = 1; kk <= LEADING_LAST; kk++)
        leading[kk - 1] = grain(&s, kk);
    double e_lead;
    assert_ok(grn_probe_grains_energy(s.sim, LEADING_LAST, leading, &e_lead));
    wave_figures f = {v_peak / vimp, e_lead / striker_energy(&s), t_peak / tau, tu_steps(s.sim)};
    free_scene(&s);
    return f;
}

/*
 * With dt scaled by tau, Verlet's discrete trajectory of a pure Hertz chain
 * is exactly the scaled one (q = delta Q, v = v_imp V, t = tau T with
 * delta = v_imp tau turns every step into the same dimensionless step), so
 * the figures differ only by the rounding of the scaled inputs and of the
 * arithmetic, growing at most ~eps per step: tolerance 16 eps N, far inside
 * the required 1e-6 (which an unscaled dt, off by (dt/tau)^2 ~ 4e-7, would
 * still meet).
 */
static void assert_same_wave(wave_figures a, wave_figures b)
{
    assert_int_equal(a.steps, b.steps);
    const double tol = 16.0 * DBL_EPSILON * (double)a.steps;
    assert_true(tol <= 1e-6);
    assert_near(a.ratio, b.ratio, tol);
    assert_near(a.leading_fraction, b.leading_fraction, tol);
    assert_near(a.t_peak_over_tau, b.t_peak_over_tau, tol * a.t_peak_over_tau);
}

static void test_wave_is_invariant_under_impact_speed(void **state)
{
    (void)state;
    wave_figures ref = scaled_wave(GRN_PAPER_HERTZ_K, 1.0);
    const double speeds[] = {0.01, 10.0};
    for (size_t i = 0; i < 2; i++)
        assert_same_wave(scaled_wave(GRN_PAPER_HERTZ_K, speeds[i]), ref);
    print_message("    leading-wave energy fraction (grains 1..40 at the grain-30 peak): %.6f\n",
                  ref.leading_fraction);
}

static void test_wave_is_invariant_under_stiffness(void **state)
{
    (void)state;
    wave_figures paper = scaled_wave(GRN_PAPER_HERTZ_K, 1.0);
    assert_same_wave(scaled_wave(5e9, 1.0), paper);
    double k_si;
    assert_ok(grn_force_hertz_k(193e9, 0.3, TU_DIAMETER, &k_si));
    assert_same_wave(scaled_wave(k_si, 1.0), paper);
}

/* ---- the two geometric models ------------------------------------------------------- */

/* On a straight chain the planar model's exact overlaps equal the axial
 * model's linear ones up to rounding. The solitary wave is stable, so
 * rounding differences grow at most ~linearly, by at most one rounding of
 * the velocity (eps v_imp) per step: tolerance N eps v_imp after N steps.
 * Normals are exactly (1, 0), so the planar y components stay exactly 0. */
static void test_axial_and_planar_models_agree_on_straight_chain(void **state)
{
    (void)state;
    scene a = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    scene p = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_PLANAR);
    const unsigned long long n = steps_for(&a, 60e-6);
    assert_ok(grn_sim_step(a.sim, n));
    assert_ok(grn_sim_step(p.sim, n));
    const double tol = (double)n * DBL_EPSILON * V_IMP;
    double worst = 0.0;
    for (size_t g = 0; g < TU_N; g++) {
        double va[2], vp[2];
        assert_ok(grn_sim_velocity(a.sim, g, va));
        assert_ok(grn_sim_velocity(p.sim, g, vp));
        assert_near(vp[0], va[0], tol);
        assert_true(vp[1] == 0.0);
        worst = fmax(worst, fabs(vp[0] - va[0]));
    }
    print_message("    axial vs planar after 60 us: max |dv| = %.2e m/s (tolerance %.2e)\n",
                  worst, tol);
    free_scene(&a);
    free_scene(&p);
}

/* ---- validity measure ------------------------------------------------------------- */

static void test_straight_chain_has_zero_junction_displacement(void **state)
{
    (void)state;
    scene s = make_scene(GRN_PAPER_HERTZ_K, V_IMP, DT_PAPER, GRN_MODEL_AXIAL);
    for (size_t g = 0; g < TU_N; g++) {
        int is_junction = -1;
        assert_ok(grn_sim_is_junction(s.sim, g, &is_junction));
        assert_int_equal(is_junction, 0);
    }
    double jd = TU_SENTINEL;
    assert_ok(grn_sim_junction_displacement(s.sim, &jd));
    assert_true(jd == 0.0);
    assert_ok(grn_sim_advance_to(s.sim, 400e-6));
    /* grain 1, the free end, has flown off: moving away, its gap open */
    const size_t g1 = grain(&s, 1), g2 = grain(&s, 2);
    assert_true(tu_vx(s.sim, g1) < 0.0);
    assert_true(tu_ux(s.sim, g1) - tu_ux(s.sim, g2) < 0.0);
    assert_ok(grn_sim_junction_displacement(s.sim, &jd));
    assert_true(jd == 0.0);
    free_scene(&s);
}

/* Positive control for the measure above: a junction grain free in the
 * plane, joined to chains along +x (10 grains), +y (10) and -x (20). The +x
 * and -x chains are struck at once: the wave from +x arrives first and
 * shifts the junction grain along -x by one wave's shift (about v_imp times
 * the ~2 us the wave takes per grain, 2 um = 4e-4 d), the one from -x comes
 * later and shifts it back. So |u|/d peaks and falls, and the measure must
 * be the peak, not the current value. It is sampled after every step, as
 * the library tracks it (src/sim.c track_junctions: (|u|/d)^2 per step);
 * both take the squared ratio of the same displacement, and sqrt() and the
 * square of the result add a rounding each, so they agree within 4 eps. */
#define JD_CAP_S 200e-6     /* the return wave is back at about 40 us */
#define JD_SHIFTED 1e-5     /* |u|/d far above the precursor, below one shift */
static void test_junction_grain_displacement_is_tracked(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double origin[2] = {0.0, 0.0};
    size_t hub, cx, cy, cz;
    assert_ok(grn_network_add_grain(net, TU_MASS, 0.5 * TU_DIAMETER, origin, NULL, &hub));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 10;
    spec.attach_to = hub;
    assert_ok(grn_chain_add(net, &spec, &cx));
    spec.axis[0] = 0.0;
    spec.axis[1] = 1.0;
    assert_ok(grn_chain_add(net, &spec, &cy));
    spec.n = 20;
    spec.axis[0] = -1.0;
    spec.axis[1] = 0.0;
    assert_ok(grn_chain_add(net, &spec, &cz));
    const grn_model models[2] = {GRN_MODEL_AXIAL, GRN_MODEL_PLANAR};
    const double d2 = TU_DIAMETER * TU_DIAMETER;
    for (int m = 0; m < 2; m++) {
        grn_sim *sim = tu_sim(net, DT_PAPER, models[m]);
        int flag = -1;
        assert_ok(grn_sim_is_junction(sim, hub, &flag));
        assert_int_equal(flag, 1);
        assert_ok(grn_sim_is_junction(sim, tu_chain_grain(net, cx, 1), &flag));
        assert_int_equal(flag, 0);
        assert_ok(grn_sim_strike_chain(sim, cx, V_IMP));
        assert_ok(grn_sim_strike_chain(sim, cz, V_IMP));
        const unsigned long long cap = (unsigned long long)llround(JD_CAP_S / DT_PAPER);
        double u[2], max2 = 0.0, ux_at_max = 0.0, now2 = 0.0;
        unsigned long long k = 0;
        /* until past the peak: |u|/d below half its maximum */
        while (k < cap && !(max2 > JD_SHIFTED * JD_SHIFTED && now2 < 0.25 * max2)) {
            assert_ok(grn_sim_step(sim, 1));
            k++;
            assert_ok(grn_sim_displacement(sim, hub, u));
            now2 = (u[0] * u[0] + u[1] * u[1]) / d2;
            if (now2 > max2) {
                max2 = now2;
                ux_at_max = u[0];
            }
        }
        assert_true(k < cap); /* the peak was passed */
        assert_true(ux_at_max < 0.0); /* pushed along -x by the first wave */
        double jd = TU_SENTINEL;
        assert_ok(grn_sim_junction_displacement(sim, &jd));
        assert_rel(jd * jd, max2, 4.0 * DBL_EPSILON);
        assert_true(jd > sqrt(now2));
        print_message("    %s: peak |u|/d = %.3e, %.3e at %.1f us\n", m ? "planar" : "axial", jd,
                      sqrt(now2), (double)k * DT_PAPER * 1e6);
        grn_sim_destroy(sim);
    }
    grn_network_destroy(net);
}

/* Whether any grain's displacement or velocity is a subnormal number. */
static int state_has_subnormal(const grn_sim *sim)
{
    size_t n;
    assert_ok(grn_sim_grain_count(sim, &n));
    for (size_t g = 0; g < n; g++) {
        double u[2], v[2];
        assert_ok(grn_sim_displacement(sim, g, u));
        assert_ok(grn_sim_velocity(sim, g, v));
        for (int c = 0; c < 2; c++)
            if (fpclassify(u[c]) == FP_SUBNORMAL || fpclassify(v[c]) == FP_SUBNORMAL)
                return 1;
    }
    return 0;
}

#define FRONT_STEPS 2000ull /* between looks: the front crosses about a grain */

/*
 * Ahead of a wave the displacements fall faster than exponentially, so with
 * every overlap above 0 closed they pass through the subnormal numbers (slow
 * arithmetic) within a few grains of the front. The kernel counts overlaps
 * up to eps^2 (r_i + r_j) as open (src/kernel.c), which stops the precursor
 * while its numbers are normal. Dense stepping, both models, the paper's
 * chain and its 60 degree Y (runs and the junction's general contacts),
 * until the wave is past the junction (with a floor of 0 the test fails).
 */
static void test_wave_front_leaves_no_subnormal_numbers(void **state)
{
    (void)state;
    const grn_model models[2] = {GRN_MODEL_AXIAL, GRN_MODEL_PLANAR};
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 60.0;
    for (int m = 0; m < 2; m++) {
        grn_network *nets[2] = {NULL, NULL};
        grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
        size_t chain;
        nets[0] = tu_paper_chain(GRN_PAPER_HERTZ_K, &chain);
        assert_ok(grn_yjunction_build(&nets[1], &yo, &y));
        for (int k = 0; k < 2; k++) {
            grn_sim_options o = GRN_SIM_OPTIONS_INIT;
            o.model = models[m];
            o.sleep = 0;
            grn_sim *sim = NULL;
            assert_ok(grn_sim_create(&sim, nets[k], &o));
            if (k == 0)
                assert_ok(grn_sim_strike_chain(sim, chain, V_IMP));
            else
                assert_ok(grn_yjunction_strike(sim, &y, GRN_YJUNCTION_PLUS, V_IMP));
            for (int look = 0; look < 40; look++) {
                assert_ok(grn_sim_step(sim, FRONT_STEPS));
                assert_false(state_has_subnormal(sim));
            }
            grn_sim_destroy(sim);
            grn_network_destroy(nets[k]);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_paper_wave_amplitude_at_grain_30),
        cmocka_unit_test(test_energy_error_after_400_us_is_below_1e8),
        cmocka_unit_test(test_energy_error_during_run_is_verlet_modified_energy_term),
        cmocka_unit_test(test_energy_error_is_second_order_in_dt),
        cmocka_unit_test(test_displacement_converges_at_second_order),
        cmocka_unit_test(test_total_momentum_is_conserved_to_roundoff),
        cmocka_unit_test(test_wave_is_invariant_under_impact_speed),
        cmocka_unit_test(test_wave_is_invariant_under_stiffness),
        cmocka_unit_test(test_axial_and_planar_models_agree_on_straight_chain),
        cmocka_unit_test(test_straight_chain_has_zero_junction_displacement),
        cmocka_unit_test(test_junction_grain_displacement_is_tracked),
        cmocka_unit_test(test_wave_front_leaves_no_subnormal_numbers),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
