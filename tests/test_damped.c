/*
 * Dissipative contact laws (force.h, ABI 2) and the energy ledger
 * (grn_sim_ledger()) through the whole simulation.
 *
 * Law checks: the formulas, the clip at zero force, the dissipated power
 * P = (F - F_el) zdot >= 0 and the derivatives against central differences
 * (relative error O(h^2) of the difference quotient: h = 1e-5 of the
 * argument gives ~1e-10, bounded here by 1e-7).
 *
 * Collision checks (two grains, the contact in a run, as a general contact,
 * and in the planar model). The linear spring-dashpot with the clip has a
 * closed form: with x the overlap, w0 = sqrt(k/m), zeta = c / (2 sqrt(k m)),
 * wd = w0 sqrt(1 - zeta^2), x(t) = (v/wd) e^{-zeta w0 t} sin(wd t) until
 * the force k x + c x' reaches zero at tan(wd t_F) = -2 zeta sqrt(1 - zeta^2)
 * / (1 - 2 zeta^2) (wd t_F in (pi/2, pi) for zeta < 1/sqrt(2)); the grains
 * then fly apart, e = -x'(t_F)/v. This law's force jumps from 0 to c v at
 * contact onset, and a method that does not locate the onset is first order
 * there, whatever its order elsewhere: velocity Verlet's error falls as dt
 * (halving the step divides it by 1.6 .. 2.5) and stays below dt / t_F.
 *
 * Ledger closure (Tsuji): velocity Verlet closes at second order. For the
 * other methods the trapezoidal rule of the dissipated power limits it: at
 * onset P grows as t^{1/4} (Tsuji), so the first interval leaves an error
 * of order dt^{5/4}; the test asks for at least first order (a ratio of 2
 * per halving) and for Verlet a ratio of 3.
 */
#include <stdlib.h>

#include "test_util.h"

#define PI 3.14159265358979323846

/* ---- laws ----------------------------------------------------------------- */

/* Central difference of law output `which` (0: force) in z or zdot. */
static double law_force(const grn_force_law *law, double z, double zd)
{
    double F = TU_SENTINEL;
    assert_ok(grn_force_law_eval_rate(law, 1, &z, &zd, &F, NULL, NULL, NULL));
    return F;
}

static void check_derivatives(const grn_force_law *law, double z, double zd)
{
    double F, P, dz, dzd;
    assert_ok(grn_force_law_eval_rate(law, 1, &z, &zd, &F, &P, &dz, &dzd));
    const double hz = 1e-5 * z, hv = 1e-5 * fabs(zd);
    const double fd_z = (law_force(law, z + hz, zd) - law_force(law, z - hz, zd)) / (2.0 * hz);
    const double fd_v = (law_force(law, z, zd + hv) - law_force(law, z, zd - hv)) / (2.0 * hv);
    assert_rel(dz, fd_z, 1e-7);
    assert_rel(dzd, fd_v, 1e-7);
}

static void test_damped_law_formulas(void **state)
{
    (void)state;
    const double k = 5.0e9, z = 1.0e-6, zd = 0.3;
    grn_force_law ts, kk, dp;
    assert_ok(grn_force_law_tsuji(k, 0.4, 2.0e-4, &ts));
    assert_ok(grn_force_law_kuwabara_kono(k, 2.0e-6, &kk));
    assert_ok(grn_force_law_dashpot(1.0e6, 3.0, &dp));
    const double eta = 0.4 * sqrt(2.0e-4 * k);
    assert_rel(ts.params[1], eta, 4 * DBL_EPSILON);
    const double fe = k * pow(z, 1.5);
    assert_rel(law_force(&ts, z, zd), fe + eta * pow(z, 0.25) * zd, 1e-14);
    assert_rel(law_force(&kk, z, zd), fe + 1.5 * 2.0e-6 * k * sqrt(z) * zd, 1e-14);
    assert_rel(law_force(&dp, z, zd), 1.0e6 * z + 3.0 * zd, 1e-14);
    const grn_force_law *laws[] = {&ts, &kk, &dp};
    for (size_t l = 0; l < 3; l++) {
        int diss = -1;
        assert_ok(grn_force_law_is_dissipative(laws[l], &diss));
        assert_int_equal(diss, 1);
        check_derivatives(laws[l], z, zd);
        check_derivatives(laws[l], z, -0.01 * zd);
        /* the power is (F - F_el) zdot and never negative */
        for (double r = -3.0; r <= 3.0; r += 0.25) {
            double F, P, Fel, rate = r * zd;
            assert_ok(grn_force_law_eval_rate(laws[l], 1, &z, &rate, &F, &P, NULL, NULL));
            assert_ok(grn_force_law_eval(laws[l], 1, &z, &Fel, NULL, NULL));
            assert_true(F >= 0.0);
            assert_true(P >= 0.0);
            assert_rel(P, (F - Fel) * rate, 1e-14);
        }
        /* open contacts carry nothing, whatever the rate */
        const double zs[] = {0.0, -1e-6}, rates[] = {1.0, -1.0};
        for (size_t i = 0; i < 2; i++) {
            double F = 1, P = 1, dz = 1, dzd = 1;
            assert_ok(grn_force_law_eval_rate(laws[l], 1, &zs[i], &rates[i], &F, &P, &dz, &dzd));
            assert_true(F == 0.0 && P == 0.0 && dz == 0.0 && dzd == 0.0);
        }
    }
    /* a fast separation clips the force: zero, no derivatives, P = -F_el zdot */
    double zd_fast = -1.0e3, F, P, dz, dzd, Fel;
    assert_ok(grn_force_law_eval_rate(&dp, 1, &z, &zd_fast, &F, &P, &dz, &dzd));
    assert_ok(grn_force_law_eval(&dp, 1, &z, &Fel, NULL, NULL));
    assert_true(F == 0.0 && dz == 0.0 && dzd == 0.0);
    assert_rel(P, -Fel * zd_fast, 1e-15);
}

static void test_conservative_law_through_eval_rate(void **state)
{
    (void)state;
    grn_force_law h;
    assert_ok(grn_force_law_hertz(5.0e9, &h));
    const double z[2] = {1e-6, 0.0}, zd[2] = {0.5, 0.5};
    double F[2], P[2] = {1, 1}, dz[2], dzd[2] = {1, 1}, Fh[2], kh[2];
    assert_ok(grn_force_law_eval_rate(&h, 2, z, zd, F, P, dz, dzd));
    assert_ok(grn_force_law_eval(&h, 2, z, Fh, NULL, kh));
    int diss = -1;
    assert_ok(grn_force_law_is_dissipative(&h, &diss));
    assert_int_equal(diss, 0);
    for (int i = 0; i < 2; i++)
        assert_true(F[i] == Fh[i] && dz[i] == kh[i] && P[i] == 0.0 && dzd[i] == 0.0);
}

/* The layout of a law type built against ABI 1: it ends before eval_rate. */
typedef struct v1_law_type {
    unsigned abi_version;
    const char *name;
    unsigned n_params;
    int (*validate)(const double *params);
    void (*eval)(const double *params, size_t n, const double *z, double *force,
                 double *energy, double *stiffness);
} v1_law_type;

static int v1_validate(const double *p) { return p[0] > 0.0 ? GRN_OK : GRN_EINVAL; }

static void v1_eval(const double *p, size_t n, const double *z, double *force, double *energy,
                    double *stiffness)
{
    for (size_t i = 0; i < n; i++) {
        const double zp = z[i] > 0.0 ? z[i] : 0.0;
        if (force)
            force[i] = p[0] * zp * sqrt(zp);
        if (energy)
            energy[i] = 0.4 * p[0] * zp * zp * sqrt(zp);
        if (stiffness)
            stiffness[i] = 1.5 * p[0] * sqrt(zp);
    }
}

/* A version-1 type in an allocation of exactly its size: reading eval_rate
 * would run past it (AddressSanitizer reports it). It validates, is not
 * dissipative and steps a chain exactly as the built-in Hertz law. */
static void test_version_one_law_type_keeps_working(void **state)
{
    (void)state;
    v1_law_type *t = malloc(sizeof *t);
    assert_non_null(t);
    *t = (v1_law_type){1u, "v1_hertz", 1u, v1_validate, v1_eval};
    grn_force_law law = {(const grn_force_law_type *)(void *)t, {GRN_PAPER_HERTZ_K, 0, 0, 0}};
    int diss = -1;
    assert_ok(grn_force_law_is_dissipative(&law, &diss));
    assert_int_equal(diss, 0);
    double vx[2];
    for (int pass = 0; pass < 2; pass++) {
        grn_network *net = NULL;
        assert_ok(grn_network_create(&net));
        grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
        spec.n = 20;
        if (pass == 0)
            spec.law = law;
        assert_ok(grn_chain_add(net, &spec, NULL));
        grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
        assert_ok(grn_sim_strike_chain(sim, 0, 1.0));
        assert_ok(grn_sim_step(sim, 20000));
        vx[pass] = tu_vx(sim, tu_chain_grain(net, 0, 12));
        grn_sim_destroy(sim);
        grn_network_destroy(net);
    }
    free(t);
    assert_true(vx[0] != 0.0);
    assert_true(vx[0] == vx[1]);
}

/* ---- collisions ------------------------------------------------------------- */

enum layout { IN_RUN, GENERAL, PLANAR, PLANAR_GENERAL };

typedef struct outcome {
    double e;       /* restitution coefficient */
    double closure; /* ledger closure after the collision */
    double dissipated, e_in;
} outcome;

/* Grain a (mass m, moving at v toward b) and grain b (mass m at rest),
 * touching, joined by `law`; the contact is a run's (consecutive dofs), a
 * general one (the grains listed in the other order), planar, or a planar
 * general one (a third grain far away between them in index order). Runs for
 * t_run and returns the restitution coefficient and the ledger. */
static outcome collide(const grn_force_law *law, const grn_integrator_type *it, double m,
                       double v, double dt, double t_run, enum layout lay)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double axis[2] = {1.0, 0.0}, p0[2] = {0.0, 0.0}, p1[2] = {TU_DIAMETER, 0.0};
    size_t a, b;
    if (lay == PLANAR_GENERAL) {
        /* a grain far away between them in index order: not a run's contact */
        const double far[2] = {1.0, 1.0};
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p0, axis, &a));
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, far, axis, NULL));
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p1, axis, &b));
        assert_ok(grn_network_add_contact(net, a, b, law, NULL));
    } else if (lay == GENERAL) {
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p1, axis, &b));
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p0, axis, &a));
        assert_ok(grn_network_add_contact(net, b, a, law, NULL));
    } else {
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p0, axis, &a));
        assert_ok(grn_network_add_grain(net, m, 0.5 * TU_DIAMETER, p1, axis, &b));
        assert_ok(grn_network_add_contact(net, a, b, law, NULL));
    }
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = dt;
    o.model = lay == PLANAR || lay == PLANAR_GENERAL ? GRN_MODEL_PLANAR : GRN_MODEL_AXIAL;
    o.integrator = it;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    const double va[2] = {v, 0.0};
    assert_ok(grn_sim_set_velocity(sim, a, va));
    assert_ok(grn_sim_advance_to(sim, t_run));
    grn_ledger l;
    assert_ok(grn_sim_ledger(sim, &l));
    outcome out = {(tu_vx(sim, b) - tu_vx(sim, a)) / v, l.closure, l.dissipated, l.initial};
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return out;
}

/* Closed-form restitution and force-zero time of the clipped dashpot. */
static void dashpot_exact(double k, double c, double m, double *e, double *t_f)
{
    const double w0 = sqrt(k / m), zeta = c / (2.0 * sqrt(k * m));
    const double wd = w0 * sqrt(1.0 - zeta * zeta);
    /* wd t_F in (pi/2, pi): atan2 of a positive sine and a negative cosine */
    const double phase = atan2(2.0 * zeta * sqrt(1.0 - zeta * zeta), -(1.0 - 2.0 * zeta * zeta));
    *t_f = phase / wd;
    const double xdot = exp(-zeta * w0 * *t_f) *
                        (cos(phase) - zeta * w0 / wd * sin(phase));
    *e = -xdot;
}

static void test_dashpot_restitution_converges_at_second_order(void **state)
{
    (void)state;
    const double m = TU_MASS, k = 1.0e7, c = 0.2 * 2.0 * sqrt(k * m); /* zeta = 0.2 */
    double e_exact, t_f;
    dashpot_exact(k, c, m, &e_exact, &t_f);
    grn_force_law law;
    assert_ok(grn_force_law_dashpot(k, c, &law));
    const enum layout lays[] = {IN_RUN, GENERAL, PLANAR, PLANAR_GENERAL};
    for (size_t l = 0; l < 4; l++) {
        /* m here is each grain's mass; the pair's reduced mass is m/2 */
        double e_pair, t_pair;
        dashpot_exact(k, c, 0.5 * m, &e_pair, &t_pair);
        const double dt = t_pair / 400.0;
        const outcome o1 = collide(&law, grn_integrator_verlet, m, 0.1, dt, 3.0 * t_pair, lays[l]);
        const outcome o2 =
            collide(&law, grn_integrator_verlet, m, 0.1, 0.5 * dt, 3.0 * t_pair, lays[l]);
        const double err1 = fabs(o1.e - e_pair), err2 = fabs(o2.e - e_pair);
        print_message("layout %zu: e = %.12f (exact %.12f), errors %.3e %.3e\n", l, o2.e, e_pair,
                      err1, err2);
        assert_true(err1 >= 1.6 * err2 && err1 <= 2.5 * err2);
        assert_below(err2, 0.5 * dt / t_pair);
        /* the lost kinetic energy is in the ledger's D, to the same order */
        assert_below(fabs(o2.closure), 0.5 * dt / t_pair);
    }
    (void)e_exact;
    (void)t_f;
}

/* The ledger closes as the method converges, at its order or better: rk4
 * and dopri5 carry the trapezoidal rule's second-order error in D. */
static void test_ledger_closure_converges(void **state)
{
    (void)state;
    const double m = TU_MASS, k = 5.0e9, v = 1.0, mu = 0.5 * m;
    const double t_c = 2.9433 * pow(5.0 * mu * v * v / (4.0 * k), 0.4) / v;
    grn_force_law law;
    assert_ok(grn_force_law_tsuji(k, 0.3, mu, &law));
    const grn_integrator_type *types[] = {grn_integrator_verlet, grn_integrator_position_verlet,
                                          grn_integrator_rk4, grn_integrator_gear5};
    for (size_t i = 0; i < 4; i++) {
        const double dt = t_c / 100.0;
        const outcome o1 = collide(&law, types[i], m, v, dt, 2.0 * t_c, IN_RUN);
        const outcome o2 = collide(&law, types[i], m, v, 0.5 * dt, 2.0 * t_c, IN_RUN);
        print_message("%s: closure %.3e at dt, %.3e at dt/2; D/E0 %.6f\n", types[i]->name,
                      o1.closure, o2.closure, o2.dissipated / o2.e_in);
        assert_true(o2.dissipated > 0.1 * o2.e_in);
        const double ratio = types[i] == grn_integrator_verlet ? 3.0 : 2.0;
        assert_true(fabs(o2.closure) * ratio <= fabs(o1.closure));
    }
}

/* Tsuji: e depends on alpha only. Collisions at 0.01 and 10 m/s with the
 * step a fixed fraction of the contact time are the same dimensionless
 * problem: e agrees to round-off. */
static void test_tsuji_restitution_does_not_depend_on_speed(void **state)
{
    (void)state;
    const double m = TU_MASS, k = 5.0e9, mu = 0.5 * m;
    grn_force_law law;
    assert_ok(grn_force_law_tsuji(k, 0.2, mu, &law));
    double e[2];
    const double speeds[2] = {0.01, 10.0};
    for (int s = 0; s < 2; s++) {
        const double v = speeds[s];
        const double t_c = 2.9433 * pow(5.0 * mu * v * v / (4.0 * k), 0.4) / v;
        e[s] = collide(&law, grn_integrator_verlet, m, v, t_c / 400.0, 2.0 * t_c, IN_RUN).e;
    }
    print_message("tsuji alpha 0.2: e = %.15f at 0.01 m/s, %.15f at 10 m/s\n", e[0], e[1]);
    assert_true(e[0] < 0.99 && e[0] > 0.3);
    assert_near(e[0], e[1], 1e-12);
}

/* A Tsuji law made for e = 0.7 (grn_force_law_tsuji_restitution()) gives
 * that e in a simulated collision, to the method's error. At first touch
 * the damping force grows as z^{1/4} zdot ~ t^{1/4}, so the step that
 * straddles the onset leaves a velocity error of order dt^{5/4}: the error
 * falls by at least 2 per halving (2^{5/4} = 2.4 expected) and stays below
 * (dt / t_c)^{5/4}. */
static void test_tsuji_law_meets_its_requested_restitution(void **state)
{
    (void)state;
    const double m = TU_MASS, k = 5.0e9, mu = 0.5 * m, v = 1.0, e_want = 0.7;
    grn_force_law law;
    assert_ok(grn_force_law_tsuji_restitution(k, e_want, mu, &law));
    const double t_c = 2.9433 * pow(5.0 * mu * v * v / (4.0 * k), 0.4) / v;
    double err[2];
    for (int i = 0; i < 2; i++) {
        const double dt = t_c / (200.0 * (1 << i));
        err[i] = fabs(collide(&law, grn_integrator_verlet, m, v, dt, 2.0 * t_c, IN_RUN).e - e_want);
    }
    print_message("tsuji e = 0.7: errors %.3e at t_c/200, %.3e at t_c/400\n", err[0], err[1]);
    assert_true(err[1] * 2.0 <= err[0]);
    assert_below(err[1], pow(1.0 / 400.0, 1.25));
}

/* Kuwabara-Kono: 1 - e grows as v^{1/5} for small A (the leading term of
 * Schwager & Poeschel's expansion); over 0.01 .. 1 m/s the fitted exponent is
 * 0.2 within the next term's contribution (1 - e stays below 0.05). */
static void test_kuwabara_kono_restitution_falls_as_v_to_one_fifth(void **state)
{
    (void)state;
    const double m = TU_MASS, k = 5.0e9, mu = 0.5 * m;
    grn_force_law law;
    assert_ok(grn_force_law_kuwabara_kono(k, 2.0e-8, &law));
    const double speeds[2] = {0.01, 1.0};
    double loss[2];
    for (int s = 0; s < 2; s++) {
        const double v = speeds[s];
        const double t_c = 2.9433 * pow(5.0 * mu * v * v / (4.0 * k), 0.4) / v;
        loss[s] = 1.0 - collide(&law, grn_integrator_verlet, m, v, t_c / 400.0, 2.0 * t_c,
                                IN_RUN).e;
    }
    const double slope = log(loss[1] / loss[0]) / log(speeds[1] / speeds[0]);
    print_message("kuwabara_kono: 1 - e = %.4e, %.4e; exponent %.4f\n", loss[0], loss[1], slope);
    assert_true(loss[1] < 0.05 && loss[0] > 0.0);
    assert_near(slope, 0.2, 0.02);
}

/* Methods that need a(q) alone refuse damped contacts. */
static void test_velocity_free_methods_refuse_damped_contacts(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 5;
    assert_ok(grn_force_law_tsuji(5.0e9, 0.1, 0.5 * TU_MASS, &spec.law));
    assert_ok(grn_chain_add(net, &spec, NULL));
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *t;
        assert_ok(grn_integrator_type_at(i, &t));
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.integrator = t;
        grn_sim *sim = NULL;
        const int want = (t->flags & GRN_INTEGRATOR_VELOCITY_FREE) ? GRN_EUNSUPPORTED : GRN_OK;
        assert_status(grn_sim_create(&sim, net, &o), want);
        grn_sim_destroy(sim);
    }
    grn_network_destroy(net);
}

/* A damped wave in a chain: sleeping grains give dense stepping's state to
 * round-off, and the ledger's dissipated energy is the same. As in
 * test_sleep.c, a sleeping grain's position is q + v t where dense stepping
 * sums the drifts, which differ by at most 2 eps |u| per step; behind a
 * damped wave grains meet again, and a position error du then changes the
 * velocities by about du / tau over a contact (tau the Hertz time unit). */
static void test_damped_chain_sleeps_as_dense(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 300;
    assert_ok(grn_force_law_tsuji(GRN_PAPER_HERTZ_K, 0.2, 0.5 * TU_MASS, &spec.law));
    assert_ok(grn_chain_add(net, &spec, NULL));
    double v[2][300], u[2][300], D[2];
    size_t awake = 0;
    const size_t steps = 60000; /* 60 us at the default 1 ns */
    for (int dense = 0; dense < 2; dense++) {
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.sleep = !dense;
        grn_sim *sim = NULL;
        assert_ok(grn_sim_create(&sim, net, &o));
        assert_ok(grn_sim_strike_chain(sim, 0, 1.0));
        assert_ok(grn_sim_advance_to(sim, 60e-6));
        if (!dense)
            assert_ok(grn_sim_awake_count(sim, &awake));
        for (size_t g = 0; g < 300; g++) {
            v[dense][g] = tu_vx(sim, tu_chain_grain(net, 0, g + 1));
            u[dense][g] = tu_ux(sim, tu_chain_grain(net, 0, g + 1));
        }
        grn_ledger l;
        assert_ok(grn_sim_ledger(sim, &l));
        D[dense] = l.dissipated;
        assert_below(fabs(l.closure), 1e-6);
        grn_sim_destroy(sim);
    }
    double umax = 0.0, diff = 0.0, udiff = 0.0;
    for (size_t g = 0; g < 300; g++) {
        umax = fmax(umax, fabs(u[1][g]));
        diff = fmax(diff, fabs(v[0][g] - v[1][g]));
        udiff = fmax(udiff, fabs(u[0][g] - u[1][g]));
    }
    const double du_tol = 2.0 * (double)steps * DBL_EPSILON * umax;
    const double tau = tu_tau(TU_MASS, GRN_PAPER_HERTZ_K, 1.0);
    print_message("damped chain: %zu of 300 dofs awake, |du| %.3e (allowed %.3e), |dv| %.3e "
                  "(allowed %.3e)\n",
                  awake, udiff, du_tol, diff, du_tol / tau);
    assert_true(awake < 150);
    assert_below(udiff, du_tol);
    assert_below(diff, du_tol / tau);
    assert_rel(D[0], D[1], 1e-12);
    grn_network_destroy(net);
}

/* Two regions that split a damped, loaded chain share out the whole
 * ledger: kinetic, elastic, dissipated and work add up to the totals (to
 * the rounding of the sums). */
static void test_region_ledgers_add_up(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 100;
    assert_ok(grn_force_law_tsuji(GRN_PAPER_HERTZ_K, 0.3, 0.5 * TU_MASS, &spec.law));
    assert_ok(grn_chain_add(net, &spec, NULL));
    size_t first[50], second[50], ra, rb;
    for (size_t k = 0; k < 50; k++) {
        first[k] = k;
        second[k] = 50 + k;
    }
    assert_ok(grn_network_add_region(net, "a", 50, first, &ra));
    assert_ok(grn_network_add_region(net, "b", 50, second, &rb));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    const double F[2] = {0.05, 0.0};
    assert_ok(grn_sim_set_force(sim, 10, F));
    assert_ok(grn_sim_strike_chain(sim, 0, 1.0));
    assert_ok(grn_sim_advance_to(sim, 50e-6));
    grn_ledger all, a, b;
    assert_ok(grn_sim_ledger(sim, &all));
    assert_ok(grn_probe_region_ledger(sim, ra, &a));
    assert_ok(grn_probe_region_ledger(sim, rb, &b));
    print_message("ledger: D %.9e = %.9e + %.9e; W %.9e = %.9e + %.9e\n", all.dissipated,
                  a.dissipated, b.dissipated, all.work, a.work, b.work);
    assert_true(isnan(a.closure) && isnan(a.initial));
    assert_true(a.dissipated > 0.0 && b.dissipated > 0.0 && a.work != 0.0 && b.work == 0.0);
    assert_rel(a.kinetic + b.kinetic, all.kinetic, 1e-12);
    assert_rel(a.elastic + b.elastic, all.elastic, 1e-12);
    assert_rel(a.dissipated + b.dissipated, all.dissipated, 1e-12);
    assert_rel(a.work + b.work, all.work, 1e-12);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* Every contact of a chain joins an odd and an even grain: regions of the
 * odd and of the even grains each get half of every contact's elastic and
 * dissipated energy, so their dissipated shares are equal (to rounding),
 * and a region's kinetic plus elastic share is its energy by
 * grn_probe_region_energy(). */
static void test_region_ledger_splits_contacts_in_halves(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 60;
    assert_ok(grn_force_law_tsuji(GRN_PAPER_HERTZ_K, 0.3, 0.5 * TU_MASS, &spec.law));
    assert_ok(grn_chain_add(net, &spec, NULL));
    size_t odd[30], even[30], ro, re;
    for (size_t k = 0; k < 30; k++) {
        even[k] = 2 * k;
        odd[k] = 2 * k + 1;
    }
    assert_ok(grn_network_add_region(net, "odd", 30, odd, &ro));
    assert_ok(grn_network_add_region(net, "even", 30, even, &re));
    /* Verlet takes the powers its force loop recorded, rk4 the ledger's own
     * pass over the contacts: both split and add up the same way */
    const grn_integrator_type *methods[2] = {grn_integrator_verlet, grn_integrator_rk4};
    for (int m = 0; m < 2; m++) {
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.dt = 1e-9;
        o.integrator = methods[m];
        grn_sim *sim = NULL;
        assert_ok(grn_sim_create(&sim, net, &o));
        assert_ok(grn_sim_strike_chain(sim, 0, 1.0));
        assert_ok(grn_sim_advance_to(sim, 30e-6));
        grn_ledger lo, le, all;
        double e_odd;
        assert_ok(grn_probe_region_ledger(sim, ro, &lo));
        assert_ok(grn_probe_region_ledger(sim, re, &le));
        assert_ok(grn_sim_ledger(sim, &all));
        assert_ok(grn_probe_region_energy(sim, ro, &e_odd));
        print_message("%s: odd/even regions: D %.12e and %.12e of %.12e\n", methods[m]->name,
                      lo.dissipated, le.dissipated, all.dissipated);
        assert_true(lo.dissipated > 0.0);
        assert_rel(lo.dissipated, le.dissipated, 1e-12);
        /* the contacts' entries add up to the whole ledger's trapezoid (the
         * same sums in another order) */
        assert_rel(lo.dissipated + le.dissipated, all.dissipated, 1e-12);
        assert_rel(lo.kinetic + lo.elastic, e_odd, 1e-12);
        grn_sim_destroy(sim);
    }
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_damped_law_formulas),
        cmocka_unit_test(test_conservative_law_through_eval_rate),
        cmocka_unit_test(test_version_one_law_type_keeps_working),
        cmocka_unit_test(test_dashpot_restitution_converges_at_second_order),
        cmocka_unit_test(test_ledger_closure_converges),
        cmocka_unit_test(test_tsuji_restitution_does_not_depend_on_speed),
        cmocka_unit_test(test_tsuji_law_meets_its_requested_restitution),
        cmocka_unit_test(test_kuwabara_kono_restitution_falls_as_v_to_one_fifth),
        cmocka_unit_test(test_velocity_free_methods_refuse_damped_contacts),
        cmocka_unit_test(test_damped_chain_sleeps_as_dense),
        cmocka_unit_test(test_region_ledgers_add_up),
        cmocka_unit_test(test_region_ledger_splits_contacts_in_halves),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
