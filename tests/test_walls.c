/*
 * Walls, fixed grains, loads and drivers (network.h, sim.h).
 *
 * Error bounds: velocity Verlet's outgoing velocity after a Hertz contact
 * is exact up to the non-smooth ends of the contact, a relative error below
 * (dt / tau_c)^{5/2}, tau_c = delta_max / v (test_collision.c); the contact
 * time seen on the step grid is within two steps of the closed form
 * (grn_restitution_hertz()). A driven body's state is written from its
 * motion after every step, so it follows the motion to the rounding of
 * sin(): a few ulp of the amplitude.
 */
#include "test_util.h"

#include "granular/material.h"
#include "granular/restitution.h"

static const grn_material steel = GRN_MATERIAL_PAPER_STEEL;

/* A sphere of the paper's steel at distance r from a wall through the
 * origin with unit normal n, moving at v toward it; Hertz with R* = r. */
typedef struct wall_scene {
    grn_network *net;
    size_t wall, ball;
    double k, m;
} wall_scene;

static wall_scene wall_and_ball(const double n[2], int fixed_sphere)
{
    wall_scene w;
    const double r = 2.5e-3, origin[2] = {0.0, 0.0};
    assert_ok(grn_network_create(&w.net));
    assert_ok(grn_material_sphere_mass(&steel, 2.0 * r, &w.m));
    const double p[2] = {n[0] * (fixed_sphere ? 2.0 * r : r), n[1] * (fixed_sphere ? 2.0 * r : r)};
    if (fixed_sphere) {
        assert_ok(grn_network_add_grain(w.net, w.m, r, origin, n, &w.wall));
        assert_ok(grn_network_fix_grain(w.net, w.wall));
    } else {
        assert_ok(grn_network_add_wall(w.net, origin, n, &w.wall));
    }
    assert_ok(grn_network_add_grain(w.net, w.m, r, p, n, &w.ball));
    assert_ok(grn_network_set_material(w.net, w.wall, &steel));
    assert_ok(grn_network_set_material(w.net, w.ball, &steel));
    grn_force_law law;
    assert_ok(grn_network_hertz_law(w.net, w.wall, w.ball, &law));
    w.k = law.params[0];
    assert_ok(grn_network_add_contact(w.net, w.wall, w.ball, &law, NULL));
    return w;
}

/* Bounce at 1 m/s: the speed comes back to -v, the contact time (first
 * and last step with a force on the wall) is the closed form, the largest
 * wall force k delta_max^{3/2}, and the wall's impulse 2 m v. */
static void bounce(const double n[2], int fixed_sphere, grn_model model)
{
    wall_scene w = wall_and_ball(n, fixed_sphere);
    const double v = 1.0;
    double t_c, delta;
    assert_ok(grn_restitution_hertz(w.k, w.m, v, &t_c, &delta));
    const double tau_c = delta / v, dt = tau_c / 1.0e4;
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = dt;
    o.model = model;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, w.net, &o));
    const double v0[2] = {-v * n[0], -v * n[1]};
    assert_ok(grn_sim_set_velocity(sim, w.ball, v0));
    double t_on = -1.0, t_off = -1.0, f_max = 0.0, impulse = 0.0, f_prev = 0.0;
    for (int step = 0; step < 60000 && t_off < 0.0; step++) {
        assert_ok(grn_sim_step(sim, 1));
        double F[2], t;
        assert_ok(grn_sim_body_force(sim, w.wall, F));
        assert_ok(grn_sim_time(sim, &t));
        const double f = -(F[0] * n[0] + F[1] * n[1]); /* pushed into the wall */
        impulse += 0.5 * (f + f_prev) * dt;
        f_prev = f;
        f_max = fmax(f_max, f);
        if (f > 0.0 && t_on < 0.0)
            t_on = t;
        if (f == 0.0 && t_on >= 0.0)
            t_off = t;
    }
    assert_true(t_off > 0.0);
    assert_ok(grn_sim_advance_to(sim, 3.0 * t_c));
    double vb[2];
    assert_ok(grn_sim_velocity(sim, w.ball, vb));
    const double bound = pow(dt / tau_c, 2.5);
    print_message("model %d: v_out %.12f, contact %.6e s (closed form %.6e), F_max %.6e "
                  "(%.6e), impulse %.9e (%.9e)\n",
                  (int)model, vb[0] * n[0] + vb[1] * n[1], t_off - t_on, t_c, f_max,
                  w.k * pow(delta, 1.5), impulse, 2.0 * w.m * v);
    assert_near(vb[0], v * n[0], bound * v + 4 * DBL_EPSILON);
    assert_near(vb[1], v * n[1], bound * v + 4 * DBL_EPSILON);
    assert_near(t_off - t_on, t_c, 2.0 * dt);
    /* F = k z^{3/2} near its top: sampling the peak once per step misses it
     * by at most (3/8) k z^{-1/2} (v_max dt)^2 ... bounded by dt/tau_c */
    assert_rel(f_max, w.k * pow(delta, 1.5), dt / tau_c);
    assert_rel(impulse, 2.0 * w.m * v, 2.0 * dt / t_c);
    grn_sim_destroy(sim);
    grn_network_destroy(w.net);
}

static void test_sphere_bounces_off_a_wall(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0}, tilted[2] = {0.8660254037844386, 0.5};
    bounce(x, 0, GRN_MODEL_AXIAL);
    bounce(x, 0, GRN_MODEL_PLANAR);
    bounce(tilted, 0, GRN_MODEL_PLANAR);
}

/* A fixed sphere of the same kind: the same bounce with the pair's k. */
static void test_sphere_bounces_off_a_fixed_grain(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0};
    bounce(x, 1, GRN_MODEL_AXIAL);
    bounce(x, 1, GRN_MODEL_PLANAR);
}

static void test_fixed_grains_and_walls_refuse_being_moved(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0};
    wall_scene w = wall_and_ball(x, 0);
    grn_sim *sim = tu_sim(w.net, 1e-9, GRN_MODEL_AXIAL);
    const double v[2] = {1.0, 0.0};
    assert_status(grn_sim_set_velocity(sim, w.wall, v), GRN_EINVAL);
    assert_status(grn_sim_set_displacement(sim, w.wall, v), GRN_EINVAL);
    assert_status(grn_sim_set_force(sim, w.wall, v), GRN_EINVAL);
    assert_status(grn_sim_drive(sim, w.ball, NULL), GRN_EINVAL);
    grn_grain_kind kind;
    assert_ok(grn_network_grain_kind(w.net, w.wall, &kind));
    assert_int_equal(kind, GRN_GRAIN_WALL);
    grn_sim_destroy(sim);
    /* a grain behind the wall, and two bodies that never move, are refused */
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double o[2] = {0.0, 0.0}, behind[2] = {-1e-3, 0.0};
    size_t wall, g, f;
    assert_ok(grn_network_add_wall(net, o, x, &wall));
    assert_ok(grn_network_add_grain(net, 1e-3, 2.5e-3, behind, x, &g));
    grn_force_law law;
    assert_ok(grn_force_law_hertz(1e9, &law));
    assert_ok(grn_network_add_contact(net, wall, g, &law, NULL));
    grn_sim *bad = NULL;
    assert_status(grn_sim_create(&bad, net, NULL), GRN_EINVAL);
    assert_ok(grn_network_add_grain(net, 1e-3, 2.5e-3, x, x, &f));
    assert_ok(grn_network_fix_grain(net, f));
    assert_ok(grn_network_add_contact(net, wall, f, &law, NULL));
    assert_status(grn_sim_create(&bad, net, NULL), GRN_EINVAL);
    grn_network_destroy(net);
    grn_network_destroy(w.net);
}

/* A driven wall follows its motion to the rounding of sin() and pushes a
 * grain; its work enters the ledger, which closes at second order. */
static double driven_closure(double dt, double *u_err)
{
    const double x[2] = {1.0, 0.0};
    wall_scene w = wall_and_ball(x, 0);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = dt;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, w.net, &o));
    grn_drive d = GRN_DRIVE_INIT;
    d.amplitude = 1e-6;
    d.omega = 2.0 * 3.14159265358979323846 * 2.0e4;
    d.phase = 0.0;
    assert_ok(grn_sim_drive(sim, w.wall, &d));
    *u_err = 0.0;
    for (int k = 1; k <= 40; k++) {
        assert_ok(grn_sim_advance_to(sim, k * 2.5e-6));
        double u[2], t;
        assert_ok(grn_sim_displacement(sim, w.wall, u));
        assert_ok(grn_sim_time(sim, &t));
        *u_err = fmax(*u_err, fabs(u[0] - d.amplitude * sin(d.omega * t)));
    }
    grn_ledger l;
    assert_ok(grn_sim_ledger(sim, &l));
    assert_true(l.work != 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(w.net);
    return l.closure;
}

/* A grain pressed against a harmonically driven wall by a load stays in
 * contact (the load's overlap is far above the drive's amplitude), so its
 * motion is smooth and rk4 must show its fourth order: the differences to a
 * run at dt/8 fall by at least 8 per halving (2^3). The drive's
 * acceleration u'' enters rk4's stages; without it the wall moved at
 * constant speed within a step and the order fell to two. */
static double pressed_against_driven_wall(double dt, double ramp)
{
    const double x[2] = {1.0, 0.0};
    wall_scene w = wall_and_ball(x, 0);
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = dt;
    o.integrator = grn_integrator_rk4;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, w.net, &o));
    const double F[2] = {-50.0, 0.0}; /* overlap (F/k)^(2/3), about 2e-6 m */
    assert_ok(grn_sim_set_force(sim, w.ball, F));
    grn_drive d = GRN_DRIVE_INIT;
    d.amplitude = 2e-8;
    d.omega = 2.0 * 3.14159265358979323846 * 1e5;
    d.ramp = ramp;
    assert_ok(grn_sim_drive(sim, w.wall, &d));
    assert_ok(grn_sim_advance_to(sim, 2e-5));
    double u[2];
    assert_ok(grn_sim_displacement(sim, w.ball, u));
    grn_sim_destroy(sim);
    grn_network_destroy(w.net);
    return u[0];
}

/* The same with the drive ramped up over 1.5e-5 s: the envelope's u' and
 * u'' enter the stages too (a ramp without them would fall to order two). */
static void test_driven_wall_keeps_the_method_order(void **state)
{
    (void)state;
    const double ramps[2] = {0.0, 1.5e-5};
    for (int k = 0; k < 2; k++) {
        const double dt = 2e-8, ref = pressed_against_driven_wall(dt / 8.0, ramps[k]);
        const double e1 = fabs(pressed_against_driven_wall(dt, ramps[k]) - ref);
        const double e2 = fabs(pressed_against_driven_wall(dt / 2.0, ramps[k]) - ref);
        print_message("pressed grain, driven wall (ramp %g s), rk4: differences %.3e, %.3e "
                      "(ratio %.1f)\n",
                      ramps[k], e1, e2, e1 / e2);
        assert_true(e2 > 0.0);
        assert_true(e1 >= 8.0 * e2);
    }
}

/* A ramped harmonic drive: the wall's displacement and velocity are the
 * envelope sin^2(pi t / (2 T)) times the sine and its derivative, exactly
 * after every step, and the full sine after T; a grn_drive of the earlier
 * size (without the ramp) is read as unramped. */
static void test_ramped_drive_follows_its_envelope(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0}, pi = 3.14159265358979323846;
    wall_scene w = wall_and_ball(x, 0);
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, w.net, NULL));
    grn_drive d = GRN_DRIVE_INIT;
    d.amplitude = 1e-7;
    d.omega = 2.0 * pi * 1e5;
    d.ramp = 4e-5;
    assert_ok(grn_sim_drive(sim, w.wall, &d));
    double err_u = 0.0, err_v = 0.0;
    for (int k = 1; k <= 60; k++) {
        assert_ok(grn_sim_advance_to(sim, k * 1e-6));
        double u[2], v[2], t;
        assert_ok(grn_sim_displacement(sim, w.wall, u));
        assert_ok(grn_sim_velocity(sim, w.wall, v));
        assert_ok(grn_sim_time(sim, &t));
        const double q = pi / (2.0 * d.ramp), e = t < d.ramp ? sin(q * t) * sin(q * t) : 1.0;
        const double de = t < d.ramp ? q * sin(2.0 * q * t) : 0.0;
        const double sn = sin(d.omega * t), cs = cos(d.omega * t);
        err_u = fmax(err_u, fabs(u[0] - d.amplitude * e * sn));
        err_v = fmax(err_v, fabs(v[0] - d.amplitude * (de * sn + e * d.omega * cs)));
    }
    print_message("ramped drive: |u - e(t) a sin| %.3e m, |v - (e a sin)'| %.3e m/s\n", err_u, err_v);
    assert_below(err_u, 16.0 * DBL_EPSILON * d.amplitude);
    assert_below(err_v, 16.0 * DBL_EPSILON * d.amplitude * d.omega);
    /* the earlier layout: everything up to the ramp */
    grn_drive old = GRN_DRIVE_INIT;
    old.struct_size = offsetof(grn_drive, ramp);
    old.amplitude = 1e-7;
    old.omega = d.omega;
    old.ramp = NAN; /* beyond the earlier size: never read */
    assert_ok(grn_sim_drive(sim, w.wall, &old));
    grn_sim_destroy(sim);
    grn_network_destroy(w.net);
}

static void test_driven_wall_follows_its_motion(void **state)
{
    (void)state;
    double e1, e2;
    const double c1 = driven_closure(4e-8, &e1), c2 = driven_closure(2e-8, &e2);
    print_message("driven wall: |u - a sin(wt)| %.3e; ledger closure %.3e at 40 ns, %.3e at 20 ns\n",
                  fmax(e1, e2), c1, c2);
    assert_below(fmax(e1, e2), 8.0 * DBL_EPSILON * 1e-6);
    assert_true(fabs(c2) * 3.0 <= fabs(c1));
}

/* A chain pressed against a wall by a force F0 on its far grain, with
 * damped contacts, comes to rest with every contact carrying F0: overlaps
 * (F0/k)^{2/3}. The damping makes the residual motion decay as e^{-t/T};
 * after 40 T it is far below 1e-6 of the static overlap. */
static void test_loaded_chain_settles_into_static_equilibrium(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0}, origin[2] = {0.0, 0.0};
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    size_t wall;
    assert_ok(grn_network_add_wall(net, origin, x, &wall));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 8;
    spec.origin[0] = -2.5e-3; /* grain 1 touches the wall */
    assert_ok(grn_force_law_kuwabara_kono(GRN_PAPER_HERTZ_K, 2e-6, &spec.law));
    spec.attach_to = wall;
    assert_ok(grn_chain_add(net, &spec, NULL));
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = 1e-8;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    const double F0 = 10.0, push[2] = {-F0, 0.0};
    const size_t last = tu_chain_grain(net, 0, 8);
    assert_ok(grn_sim_set_force(sim, last, push));
    assert_ok(grn_sim_advance_to(sim, 5e-3));
    const double z_static = pow(F0 / GRN_PAPER_HERTZ_K, 2.0 / 3.0);
    double F[2];
    assert_ok(grn_sim_body_force(sim, wall, F));
    double worst = 0.0, prev = 0.0;
    for (size_t k = 1; k <= 8; k++) {
        double u[2];
        assert_ok(grn_sim_displacement(sim, tu_chain_grain(net, 0, k), u));
        const double z = (k == 1 ? -u[0] : prev - u[0]);
        worst = fmax(worst, fabs(z - z_static) / z_static);
        prev = u[0];
    }
    grn_ledger l;
    assert_ok(grn_sim_ledger(sim, &l));
    print_message("loaded chain: overlaps within %.3e of (F0/k)^(2/3); wall force %.9f N; "
                  "W %.6e J, D %.6e J, closure %.3e\n",
                  worst, -F[0], l.work, l.dissipated, l.closure);
    assert_below(worst, 1e-6);
    assert_rel(-F[0], F0, 1e-6);
    assert_true(l.work > 0.0 && l.dissipated > 0.0);
    assert_below(fabs(l.closure), 1e-4);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A load on a grain at rest does all of the run's energy: the energy
 * error is relative to its work (found by tests/fuzz/fuzz_sim: with
 * E0 = 0 it was the absolute residual, 3.7e142 J for a force of 1e300 N,
 * far above max_energy_error). Under a constant force velocity Verlet is
 * exact but for rounding. */
static void test_energy_error_of_a_load_from_rest(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    const double p[2] = {0.0, 0.0}, x[2] = {1.0, 0.0}, F[2] = {1e100, 0.0};
    size_t g;
    assert_ok(grn_network_add_grain(net, TU_MASS, 0.5 * TU_DIAMETER, p, x, &g));
    grn_sim *sim = tu_sim(net, 1e-9, GRN_MODEL_AXIAL);
    assert_ok(grn_sim_set_force(sim, g, F));
    assert_ok(grn_sim_step(sim, 100));
    double err = -1.0;
    grn_ledger l;
    assert_ok(grn_probe_energy_error(sim, &err));
    assert_ok(grn_sim_ledger(sim, &l));
    print_message("load from rest: energy error %.3e, closure %.3e, W %.3e J\n", err, l.closure,
                  l.work);
    assert_below(err, 1e-12);
    assert_below(fabs(l.closure), 1e-12);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A column of 6 grains between a floor and a ceiling, under gravity
 * (grn_sim_set_body_force()) with damped contacts, settles where contact j
 * from the top carries the weight of the j grains above it: overlaps
 * (j m g / k)^{2/3}, the floor reading 6 m g, the ceiling nothing. */
static void test_column_between_walls_settles_under_gravity(void **state)
{
    (void)state;
    const double up[2] = {0.0, 1.0}, down[2] = {0.0, -1.0}, floor_at[2] = {0.0, 0.0};
    const double g = 9.81, r = 0.5 * TU_DIAMETER;
    const size_t n = 6;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    size_t floor_wall, ceiling;
    assert_ok(grn_network_add_wall(net, floor_at, up, &floor_wall));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = n;
    spec.origin[1] = -r; /* grain 1 touches the floor */
    spec.axis[0] = 0.0;
    spec.axis[1] = 1.0;
    assert_ok(grn_force_law_kuwabara_kono(GRN_PAPER_HERTZ_K, 2e-6, &spec.law));
    spec.attach_to = floor_wall;
    size_t chain;
    assert_ok(grn_chain_add(net, &spec, &chain));
    const size_t top = tu_chain_grain(net, chain, n);
    const double ceiling_at[2] = {0.0, (double)n * TU_DIAMETER};
    assert_ok(grn_network_add_wall(net, ceiling_at, down, &ceiling));
    assert_ok(grn_network_add_contact(net, top, ceiling, &spec.law, NULL));
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = 1e-8;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    const double gravity[2] = {0.0, -g};
    assert_ok(grn_sim_set_body_force(sim, gravity));
    assert_ok(grn_sim_advance_to(sim, 2e-2));
    double worst = 0.0, above = 0.0;
    for (size_t j = n; j >= 1; j--) { /* contact below grain j carries n - j + 1 weights */
        double u[2], below[2] = {0.0, 0.0};
        assert_ok(grn_sim_displacement(sim, tu_chain_grain(net, chain, j), u));
        if (j > 1)
            assert_ok(grn_sim_displacement(sim, tu_chain_grain(net, chain, j - 1), below));
        const double z = below[1] - u[1];
        const double want = pow((double)(n - j + 1) * TU_MASS * g / GRN_PAPER_HERTZ_K, 2.0 / 3.0);
        worst = fmax(worst, fabs(z - want) / want);
        above = u[1];
    }
    (void)above;
    double F_floor[2], F_ceiling[2];
    assert_ok(grn_sim_body_force(sim, floor_wall, F_floor));
    assert_ok(grn_sim_body_force(sim, ceiling, F_ceiling));
    print_message("column: overlaps within %.3e of (j m g / k)^(2/3); floor %.9f N (6 m g = %.9f), "
                  "ceiling %.3e N\n", worst, -F_floor[1], 6.0 * TU_MASS * g, F_ceiling[1]);
    assert_below(worst, 1e-6);
    assert_rel(-F_floor[1], (double)n * TU_MASS * g, 1e-6);
    assert_true(F_ceiling[1] == 0.0 && F_ceiling[0] == 0.0);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

/* A loaded grain never sleeps: alone and at rest it accelerates under its
 * load as in dense stepping, u = F t^2 / (2 m). */
static void test_loaded_grain_never_sleeps(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 40;
    assert_ok(grn_chain_add(net, &spec, NULL));
    const size_t far = tu_chain_grain(net, 0, 40);
    const double t_end = 2e-5, F[2] = {1e-3, 0.0};
    double u[2][2];
    for (int dense = 0; dense < 2; dense++) {
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.sleep = !dense;
        grn_sim *sim = NULL;
        assert_ok(grn_sim_create(&sim, net, &o));
        assert_ok(grn_sim_step(sim, 10)); /* the chain at rest falls asleep */
        assert_ok(grn_sim_set_force(sim, far, F));
        assert_ok(grn_sim_advance_to(sim, t_end));
        assert_ok(grn_sim_displacement(sim, far, u[dense]));
        grn_sim_destroy(sim);
    }
    double t0 = 10 * 1e-9;
    const double exact = F[0] * (t_end - t0) * (t_end - t0) / (2.0 * TU_MASS);
    print_message("loaded grain: u %.12e sleeping, %.12e dense, %.12e exact\n", u[0][0],
                  u[1][0], exact);
    assert_rel(u[0][0], exact, 1e-9);
    assert_near(u[0][0], u[1][0], 16 * DBL_EPSILON * exact);
    grn_network_destroy(net);
}

/* A load on a grain at rest in a sleeping chain wakes the neighbour it
 * pushes before the first step, whatever the method: rk4 evaluates nothing
 * at its start, so the load's acceleration must enter the wake margin
 * without a force evaluation (found by tests/fuzz/fuzz_diff: the first
 * step missed the contact, 3e-9 of v_max off dense stepping). */
static void test_load_wakes_the_neighbour_it_pushes(void **state)
{
    (void)state;
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 30;
    assert_ok(grn_chain_add(net, &spec, NULL));
    const size_t g = tu_chain_grain(net, 0, 15), next = tu_chain_grain(net, 0, 16);
    const double F[2] = {0.1, 0.0};
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *t;
        assert_ok(grn_integrator_type_at(i, &t));
        if (!(t->flags & GRN_INTEGRATOR_SPARSE) || (t->flags & GRN_INTEGRATOR_ADAPTIVE))
            continue;
        double v[2][2];
        for (int dense = 0; dense < 2; dense++) {
            grn_sim_options o = GRN_SIM_OPTIONS_INIT;
            o.sleep = !dense;
            o.integrator = t;
            o.dt = 3e-8;
            grn_sim *sim = NULL;
            assert_ok(grn_sim_create(&sim, net, &o));
            assert_ok(grn_sim_set_force(sim, g, F));
            assert_ok(grn_sim_step(sim, 3));
            assert_ok(grn_sim_velocity(sim, next, v[dense]));
            grn_sim_destroy(sim);
        }
        print_message("%s: pushed neighbour %.17g sleeping, %.17g dense\n", t->name, v[0][0],
                      v[1][0]);
        assert_true(v[1][0] > 0.0);
        assert_near(v[0][0], v[1][0], 4.0 * DBL_EPSILON * v[1][0]);
    }
    grn_network_destroy(net);
}

/* Walls, drivers and damping with sleeping grains give dense stepping's
 * state to round-off (test_sleep.c's bound): a damped chain against a
 * driven wall, struck at its far end. */
static void test_walls_and_drivers_sleep_as_dense(void **state)
{
    (void)state;
    const double x[2] = {1.0, 0.0}, origin[2] = {0.0, 0.0};
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    size_t wall;
    assert_ok(grn_network_add_wall(net, origin, x, &wall));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 200;
    spec.origin[0] = -2.5e-3;
    assert_ok(grn_force_law_tsuji(GRN_PAPER_HERTZ_K, 0.1, 0.5 * TU_MASS, &spec.law));
    spec.attach_to = wall;
    assert_ok(grn_chain_add(net, &spec, NULL));
    double v[2][200], D[2];
    size_t awake = 0;
    for (int dense = 0; dense < 2; dense++) {
        grn_sim_options o = GRN_SIM_OPTIONS_INIT;
        o.sleep = !dense;
        grn_sim *sim = NULL;
        assert_ok(grn_sim_create(&sim, net, &o));
        grn_drive d = GRN_DRIVE_INIT;
        d.kind = GRN_DRIVE_HALF_SINE;
        d.amplitude = 2e-7;
        d.duration = 5e-6;
        d.start = 1e-6;
        assert_ok(grn_sim_drive(sim, wall, &d));
        assert_ok(grn_sim_strike_chain(sim, 0, 1.0));
        assert_ok(grn_sim_advance_to(sim, 40e-6));
        if (!dense)
            assert_ok(grn_sim_awake_count(sim, &awake));
        for (size_t g = 0; g < 200; g++)
            v[dense][g] = tu_vx(sim, tu_chain_grain(net, 0, g + 1));
        grn_ledger l;
        assert_ok(grn_sim_ledger(sim, &l));
        D[dense] = l.dissipated;
        grn_sim_destroy(sim);
    }
    double diff = 0.0;
    for (size_t g = 0; g < 200; g++)
        diff = fmax(diff, fabs(v[0][g] - v[1][g]));
    print_message("wall, driver, damping: %zu of 201 dofs awake, |dv| %.3e\n", awake, diff);
    assert_true(awake < 120);
    assert_below(diff, 64.0 * DBL_EPSILON);
    assert_rel(D[0], D[1], 1e-12);
    grn_network_destroy(net);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sphere_bounces_off_a_wall),
        cmocka_unit_test(test_sphere_bounces_off_a_fixed_grain),
        cmocka_unit_test(test_fixed_grains_and_walls_refuse_being_moved),
        cmocka_unit_test(test_driven_wall_follows_its_motion),
        cmocka_unit_test(test_driven_wall_keeps_the_method_order),
        cmocka_unit_test(test_ramped_drive_follows_its_envelope),
        cmocka_unit_test(test_loaded_chain_settles_into_static_equilibrium),
        cmocka_unit_test(test_energy_error_of_a_load_from_rest),
        cmocka_unit_test(test_column_between_walls_settles_under_gravity),
        cmocka_unit_test(test_loaded_grain_never_sleeps),
        cmocka_unit_test(test_load_wakes_the_neighbour_it_pushes),
        cmocka_unit_test(test_walls_and_drivers_sleep_as_dense),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
