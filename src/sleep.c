/*
 * Sleeping grains (see sleep.h).
 *
 * A grain of a run (its one dof in the axial model, its two in the planar
 * one) may sleep when it sits at an edge of one of its run's awake windows,
 * its contact into the window is open by more than twice the distance the
 * two grains can close in one step, and it does not approach its sleeping
 * neighbour on the other side. A run keeps up to GRN_RUN_WINDOWS windows,
 * one per wave: a grain woken next to a window joins it, one woken
 * elsewhere (next to a junction's pinned grains, say) opens a window of its
 * own while there is room, and windows that meet merge. After a reset every
 * window spans its run, and the first look also splits it around its
 * longest quiet stretch (CARVE_MIN_GRAINS or more grains that may sleep
 * together), so that a chain struck at both ends sleeps between its waves.
 *
 * A grain that may sleep has an acceleration of exactly zero, so dense
 * stepping would only move it along a straight line: asleep, it keeps
 * its velocity and its position is brought up to date when needed
 * (q + v (t - t_sleep)). In the plane, "does not approach" means the
 * distance of the two centres does not shrink now; two points in free
 * flight whose distance does not shrink never come closer (its square is a
 * convex quadratic in time), so that contact stays open. Before every step,
 * a sleeping neighbour of the window is woken if one of the `reach`
 * contacts nearest it could close within the step; the margin is
 * WAKE_SPEED_FACTOR times the distance the pair's speeds can close in a
 * step plus WAKE_ACCEL_FACTOR times what the edge's acceleration can; a
 * contact found already closed with a sleeping grain is counted
 * as a late wake (none are expected: the tests check it). Falling asleep is
 * looked at every SETTLE_EVERY steps: sleeping late costs only time.
 *
 * An overlap up to z_open = eps^2 (r_i + r_j) counts as open, here as in the
 * force kernel (kernel.c), so the far precursor of a wave sleeps.
 *
 * Behind a wave the grains are left at rest to round-off: their overlaps and
 * speeds are the rounding its passage left in their displacements (overlaps
 * of 1-100 eps |u|, 1e-21 m on the paper's chain; speeds near 1e-15 m/s).
 * Two rules let them sleep (without them every grain behind a wave stayed
 * awake):
 * - an overlap up to ROUNDING_ULPS eps (|u_k| + |u_{k+1}|) counts as open
 *   for sleeping. Its Hertz force is below eps times a wave's while |u|
 *   stays below eps^{-1/3} / ROUNDING_ULPS = 160 of the wave's overlaps (3.4
 *   behind the paper's wave); between awake grains the kernel still
 *   evaluates it.
 * - a grain whose drift per step rounds away (u +- WAKE_SPEED_FACTOR v h ==
 *   u) does not move under dense stepping. It sleeps *still*: its
 *   displacement stays as it is and its velocity is kept, as dense stepping
 *   leaves them (in free flight it would move by v t).
 *
 * The hubs (hubs.c: connected groups of the grains outside runs, such as a
 * junction, the pinned grains next to them and the general contacts
 * between them) sleep one by one, each as a whole: when its contacts are
 * open (within ROUNDING_ULPS roundings, as above) and none draws closer,
 * and no window reaches into its pins, its accelerations are zero and stay
 * zero, so its grains are at rest or in free flight (asleep as chain grains
 * are, still or flying); the hub then costs nothing (no ranges, no general
 * contacts), and a window reaching one of its pinned grains wakes it. Its
 * own contacts are not checked while it sleeps: free flight cannot close
 * them (a linear overlap in the axial model, the distance of two points in
 * free flight in the plane: either keeps growing once it grows). Looked at
 * with the windows, after them.
 *
 * Sleeping and dense stepping agree to round-off: a woken grain differs from
 * its densely stepped twin only by the rounding of q + v t against the sum of
 * the per-step drifts, and by the rounding-level forces sleeping leaves out.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "hubs.h"
#include "kernel.h"
#include "sleep.h"

#define WAKE_SPEED_FACTOR 4.0 /* on the distance the speeds close in a step: a sparse
                                * type may evaluate forces up to 4 h v ahead
                                * (integrator.h); the built-in methods stay within
                                * h v, the triple jump of velocity Verlet reaches
                                * 1.35 h v (test_sleep.c) */
#define WAKE_ACCEL_FACTOR 2.0 /* safety on the distance the acceleration closes */
#define SLEEP_HYSTERESIS 2.0  /* sleeping needs this many wake margins of gap */
#define SETTLE_EVERY 16u      /* steps between looks for grains to put to sleep */
#define ROUNDING_ULPS 1024.0  /* overlaps within this many roundings of the displacements
                               * count as open for sleeping (file comment) */
#define CARVE_MIN_GRAINS 16u  /* a window splits around no fewer quiet grains (each split
                               * adds two edges to check and an interval to loop over) */

/* s->sleep.asleep[d]: awake, asleep in free flight (or at rest), asleep still */
enum { DOF_AWAKE = 0, DOF_FLYING = 1, DOF_STILL = 2 };

/* ---- set-up --------------------------------------------------------------- */

/* The awake set changed: the ranges and the window edges are out of date. */
static void windows_changed(grn_sim *s)
{
    s->sleep.ranges_dirty = 1;
    s->sleep.edges_dirty = 1;
}

/* First dof of grain k of run r. */
static size_t run_dof(const grn__run *r, size_t k) { return r->d0 + r->stride * k; }

/* Pin grain k of run r and the `reach` grains on either side of it;
 * called with k ascending. A group that touches the last pinned interval
 * joins it, and so does every group beyond GRN_RUN_PINS intervals.
 *
 * A window edge looks `reach` contacts into its window (reach_may_close())
 * and no further than its run's ends; a pin that wide keeps those contacts
 * inside the run, so that a disturbance coming through the other contacts
 * of grain k (another run, a junction) crosses them all before it reaches
 * a sleeping grain (one contact for velocity Verlet, 8 for yoshida6). */
static void pin_grain(grn__run *r, size_t k, size_t reach)
{
    const size_t lo = k > reach ? k - reach : 0;
    const size_t hi = r->count - k > reach ? k + reach : r->count;
    grn__pin *last = r->n_pins > 0 ? &r->pins[r->n_pins - 1] : NULL;
    if (last && (lo <= last->hi + 1 || r->n_pins == GRN_RUN_PINS)) {
        last->hi = hi > last->hi ? hi : last->hi;
        return;
    }
    r->pins[r->n_pins].lo = lo;
    r->pins[r->n_pins].hi = hi;
    r->n_pins++;
}

/* Grains that other contacts act on (general contacts, another run) must
 * stay awake, and so must their `reach` neighbours in the run (pin_grain()),
 * so that every window edge feels only the contacts of its run. A grain is
 * marked by its first dof. The pins of a run are the groups of such grains:
 * an axial run joined to junctions at both ends has two, and its grains in
 * between sleep. */
static int setup_pins(grn_sim *s)
{
    unsigned char *cover = calloc(s->n_dof, 1), *touched = calloc(s->n_dof, 1);
    if (!cover || !touched) {
        free(cover);
        free(touched);
        return GRN_ENOMEM;
    }
    for (size_t r = 0; r < s->plan.n_runs; r++)
        for (size_t k = 0; k <= s->plan.runs[r].count; k++) {
            size_t d = run_dof(&s->plan.runs[r], k);
            cover[d] += cover[d] < 2;
        }
    for (size_t d = 0; d < s->n_dof; d++)
        touched[d] = cover[d] > 1;
    for (size_t g = 0; g < s->plan.n_general; g++) {
        size_t c = s->plan.general[g];
        touched[s->dof0[s->ci[c]]] = touched[s->dof0[s->cj[c]]] = 1;
    }
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        grn__run *run = &s->plan.runs[r];
        for (size_t k = 0; k <= run->count; k++)
            if (touched[run_dof(run, k)])
                pin_grain(run, k, s->sleep.reach);
    }
    free(cover);
    free(touched);
    return GRN_OK;
}

static void build_awake_lists(grn_sim *s);

int grn__sleep_setup(grn_sim *s)
{
    s->sleep.t_sleep = calloc(s->n_dof, sizeof(double));
    s->sleep.asleep = calloc(s->n_dof, 1);
    /* at most GRN_RUN_INTERVALS intervals per run, two edges each */
    s->sleep.edges = malloc((2 * GRN_RUN_INTERVALS * s->plan.n_runs + 1) * sizeof *s->sleep.edges);
    s->sleep.edges_dirty = 1;
    s->sleep.carve_pending = 1;
    s->sleep.active_runs = malloc((s->plan.n_runs ? s->plan.n_runs : 1) * sizeof(size_t));
    s->sleep.run_n_iv = malloc((s->plan.n_runs ? s->plan.n_runs : 1) * sizeof(size_t));
    s->sleep.run_iv = malloc((s->plan.n_runs ? s->plan.n_runs : 1) * 2 * GRN_RUN_INTERVALS * sizeof(size_t));
    s->sleep.awake_junctions = malloc((s->n_junctions ? s->n_junctions : 1) * sizeof(size_t));
    if (!s->sleep.t_sleep || !s->sleep.asleep || !s->sleep.edges || !s->sleep.active_runs || !s->sleep.awake_junctions ||
        !s->sleep.run_n_iv || !s->sleep.run_iv || setup_pins(s) != GRN_OK || grn__hubs_setup(s) != GRN_OK)
        return GRN_ENOMEM;
    s->sleep.awake_hubs = malloc((s->sleep.n_hubs ? s->sleep.n_hubs : 1) * sizeof(size_t));
    if (!s->sleep.awake_hubs)
        return GRN_ENOMEM;
    build_awake_lists(s); /* every window full: the intervals of dense stepping */
    return GRN_OK;
}

/* ---- helpers -------------------------------------------------------------- */

static double run_z0(const grn_sim *s, const grn__run *r, size_t k)
{
    return r->uniform ? r->z0 : s->z0[r->c0 + k];
}

/* Position of dof d now, whether it sleeps or not. */
static double position_now(const grn_sim *s, size_t d)
{
    return s->sleep.asleep[d] == DOF_FLYING ? s->q[d] + s->v[d] * (s->t - s->sleep.t_sleep[d]) : s->q[d];
}

/* Whether dense stepping leaves the awake dof d where it is: every drift of
 * a step (up to WAKE_SPEED_FACTOR h v, for the compositions' sub-steps)
 * rounds away. Never with an adaptive method, whose steps grow (a larger
 * fixed step wakes every grain: grn_sim_set_dt()). */
static int drift_rounds_away(const grn_sim *s, size_t d)
{
    if (s->itype->flags & GRN_INTEGRATOR_ADAPTIVE)
        return 0;
    const double q = s->q[d], drift = WAKE_SPEED_FACTOR * s->dt * s->v[d];
    return q + drift == q && q - drift == q;
}

/* The velocity dof d's position moves with once asleep: 0 for a still one. */
static double drift_velocity(const grn_sim *s, size_t d)
{
    if (s->sleep.asleep[d] == DOF_STILL || (s->sleep.asleep[d] == DOF_AWAKE && drift_rounds_away(s, d)))
        return 0.0;
    return s->v[d];
}

/* Relative displacement u_{k+1} - u_k of the grains of contact k now. */
static void relative_now(const grn_sim *s, const grn__run *r, size_t k, double u[2])
{
    const size_t d = run_dof(r, k), e = run_dof(r, k + 1);
    u[0] = position_now(s, e) - position_now(s, d);
    u[1] = r->stride == 2 ? position_now(s, e + 1) - position_now(s, d + 1) : 0.0;
}

/* Exact overlap of contact k of a planar run now (kernel.c's formula). */
static double planar_run_overlap(const grn_sim *s, const grn__run *r, size_t k)
{
    double u[2], sx, sy, L;
    relative_now(s, r, k, u);
    grn__planar_rest(s, r, k, &sx, &sy, &L);
    const double dx = sx + u[0], dy = sy + u[1];
    return run_z0(s, r, k) -
           grn__stretch_numerator(sx, sy, u[0], u[1]) / (sqrt(dx * dx + dy * dy) + L);
}

/* Overlap of contact k of run r (between its grains k and k+1) now: the
 * run's linear overlap in the axial model (small enough to inline into the
 * checks made every step), the exact one in the plane. */
static inline double run_overlap(const grn_sim *s, const grn__run *r, size_t k)
{
    if (r->stride != 1)
        return planar_run_overlap(s, r, k);
    const size_t d = r->d0 + k;
    return run_z0(s, r, k) + position_now(s, d) - position_now(s, d + 1);
}

/* The overlap up to which contact k of run r counts as open for sleeping:
 * z_open, or ROUNDING_ULPS roundings of the two displacements (file
 * comment). */
static double open_overlap(const grn_sim *s, const grn__run *r, size_t k)
{
    const size_t d = run_dof(r, k), e = run_dof(r, k + 1);
    double u = fabs(position_now(s, d)) + fabs(position_now(s, e));
    if (r->stride == 2)
        u += fabs(position_now(s, d + 1)) + fabs(position_now(s, e + 1));
    const double rounding = ROUNDING_ULPS * DBL_EPSILON * u;
    return rounding > r->z_open ? rounding : r->z_open;
}

/* Magnitude of the vector x[d .. d+stride-1] (for the wake margins, which
 * carry safety factors: a plain square root, no hypot(), whose guard
 * against overflow speeds and accelerations never need). */
static double grain_norm(const grn__run *r, const double *x, size_t d)
{
    return r->stride == 1 ? fabs(x[d]) : sqrt(x[d] * x[d] + x[d + 1] * x[d + 1]);
}

/* Acceleration magnitude of grain k of run r: from the last force evaluation
 * for an awake grain (at the current state for velocity Verlet, at the last
 * stage for other methods: the safety factors cover the difference), zero
 * for a sleeping one; plus its load's, which acts before any evaluation (a
 * method whose start evaluates nothing, such as rk4, leaves last_a unset)
 * and is 0 but for loaded grains, which never sleep. */
static double grain_accel(const grn_sim *s, const grn__run *r, size_t k)
{
    size_t d = run_dof(r, k);
    const double load = s->loads.n_ext_dofs ? grain_norm(r, s->loads.f_ext, d) * s->im[d] : 0.0;
    return (s->sleep.asleep[d] || !s->plan.last_a ? 0.0 : grain_norm(r, s->plan.last_a, d)) + load;
}

/* How far the overlap of contact k (grains k, k+1) can grow in a step of h:
 * at most by what the two speeds and accelerations move the centres. */
static double wake_margin(const grn_sim *s, const grn__run *r, size_t k, double h)
{
    const size_t d = run_dof(r, k), e = run_dof(r, k + 1);
    return WAKE_SPEED_FACTOR * h * (grain_norm(r, s->v, d) + grain_norm(r, s->v, e)) +
           WAKE_ACCEL_FACTOR * h * h * (grain_accel(s, r, k) + grain_accel(s, r, k + 1));
}

/* Whether grains k and k+1 of run r draw closer now: the overlap's rate,
 * (v_k - v_{k+1}) along the axis, -(s + u).(v_{k+1} - v_k) / |s + u| in the
 * plane, is positive. */
static int approaching(const grn_sim *s, const grn__run *r, size_t k)
{
    const size_t d = run_dof(r, k), e = run_dof(r, k + 1);
    if (r->stride == 1)
        return !(drift_velocity(s, d) - drift_velocity(s, e) <= 0.0);
    double u[2], sx, sy, L;
    relative_now(s, r, k, u);
    grn__planar_rest(s, r, k, &sx, &sy, &L);
    const double rate = (sx + u[0]) * (drift_velocity(s, e) - drift_velocity(s, d)) +
                        (sy + u[1]) * (drift_velocity(s, e + 1) - drift_velocity(s, d + 1));
    return !(rate >= 0.0);
}

/* Whether contact k may close within a step of h, with `factor` times the
 * margin (1 to wake, SLEEP_HYSTERESIS to fall asleep). */
static GRN_ALWAYS_INLINE int may_close(const grn_sim *s, const grn__run *r, size_t k, double h,
                                        double factor)
{
    const double reach = run_overlap(s, r, k) + factor * wake_margin(s, r, k, h);
    /* NaN (a step so long that h^2 overflows, times a zero acceleration)
     * counts as closing */
    return !(reach <= r->z_open) && !(reach <= open_overlap(s, r, k)); /* the cheap test first */
}

/* Whether any of the `reach` contacts from contact k0 in direction dir may
 * close within a step: within one step a disturbance crosses up to `reach`
 * contacts (grn_integrator_type::reach), so a sleeping grain is woken that
 * many contacts ahead of it. */
static GRN_ALWAYS_INLINE int reach_may_close(const grn_sim *s, const grn__run *r, size_t k0,
                                              int dir, double h, double factor)
{
    for (unsigned j = 0; j < s->sleep.reach; j++) {
        if (dir < 0 && j > k0)
            break;
        size_t k = dir > 0 ? k0 + j : k0 - j;
        if (k >= r->count)
            break;
        if (may_close(s, r, k, h, factor))
            return 1;
    }
    return 0;
}

static double dof_kinetic(const grn_sim *s, size_t d) { return 0.5 * s->v[d] * s->v[d] / s->im[d]; }

static void wake(grn_sim *s, size_t d)
{
    s->q[d] = position_now(s, d);
    s->sleep.asleep[d] = DOF_AWAKE;
    s->sleep.sleep_ke -= dof_kinetic(s, d);
    windows_changed(s);
}

static void wake_grain(grn_sim *s, const grn__run *r, size_t k)
{
    for (size_t c = 0; c < r->stride; c++)
        if (s->sleep.asleep[run_dof(r, k) + c])
            wake(s, run_dof(r, k) + c);
}

/* Room for n more flyers, so that putting n dofs to sleep cannot fail half
 * way. */
static int reserve_flyers(grn_sim *s, size_t n)
{
    return grn__reserve((void **)&s->sleep.flyers, &s->sleep.cap_flyers, s->sleep.n_flyers + n, sizeof(size_t));
}

static int put_to_sleep(grn_sim *s, size_t d)
{
    const int still = drift_rounds_away(s, d);
    if (s->v[d] != 0.0 && !still) {
        if (reserve_flyers(s, 1) != GRN_OK)
            return GRN_ENOMEM;
        s->sleep.flyers[s->sleep.n_flyers++] = d;
    }
    s->sleep.asleep[d] = still ? DOF_STILL : DOF_FLYING;
    s->sleep.t_sleep[d] = s->t;
    s->sleep.sleep_ke += dof_kinetic(s, d);
    windows_changed(s);
    return GRN_OK;
}

static int put_grain_to_sleep(grn_sim *s, const grn__run *r, size_t k)
{
    if (reserve_flyers(s, r->stride) != GRN_OK)
        return GRN_ENOMEM;
    for (size_t c = 0; c < r->stride; c++)
        put_to_sleep(s, run_dof(r, k) + c);
    return GRN_OK;
}

static int in_pin(const grn__pin *p, size_t k) { return k >= p->lo && k <= p->hi; }

/* The pin of run r that holds grain k (an awake one, or any with all = 1),
 * or NULL. */
static const grn__pin *pin_holding(const grn__run *r, size_t k, int all)
{
    for (size_t p = 0; p < r->n_pins; p++)
        if ((all || r->pins[p].awake) && in_pin(&r->pins[p], k))
            return &r->pins[p];
    return NULL;
}

static int pinned(const grn__run *r, size_t k) { return pin_holding(r, k, 0) != NULL; }

/* ---- the hubs ----------------------------------------------------------------- */

/* Pin k of hub `hub`; *run (if run is not NULL) receives the run it lies in. */
static grn__pin *hub_pin(const grn_sim *s, const grn__hub *hub, size_t k, grn__run **run)
{
    const size_t *rp = s->sleep.hub_pins + 2 * (hub->pin0 + k);
    if (run)
        *run = &s->plan.runs[rp[0]];
    return &s->plan.runs[rp[0]].pins[rp[1]];
}

/* Call fn on every dof of hub h: its dofs outside runs, then its pinned
 * grains' dofs. Stops at the first status other than GRN_OK and returns it. */
static int for_hub_dofs(grn_sim *s, size_t h, int (*fn)(grn_sim *, size_t))
{
    const grn__hub *hub = &s->sleep.hubs[h];
    int rc = GRN_OK;
    for (size_t k = 0; k < hub->n_dofs && rc == GRN_OK; k++)
        rc = fn(s, s->sleep.hub_dofs[hub->dof0 + k]);
    for (size_t p = 0; p < hub->n_pins && rc == GRN_OK; p++) {
        grn__run *run;
        const grn__pin *pin = hub_pin(s, hub, p, &run);
        for (size_t k = pin->lo; k <= pin->hi && rc == GRN_OK; k++)
            for (size_t c = 0; c < run->stride && rc == GRN_OK; c++)
                rc = fn(s, run_dof(run, k) + c);
    }
    return rc;
}

static size_t hub_dof_count(const grn_sim *s, size_t h)
{
    const grn__hub *hub = &s->sleep.hubs[h];
    size_t n = hub->n_dofs;
    for (size_t p = 0; p < hub->n_pins; p++) {
        grn__run *run;
        const grn__pin *pin = hub_pin(s, hub, p, &run);
        n += run->stride * (pin->hi - pin->lo + 1);
    }
    return n;
}

static void set_hub_awake(grn_sim *s, size_t h, int awake)
{
    grn__hub *hub = &s->sleep.hubs[h];
    if (hub->awake == awake)
        return;
    hub->awake = awake;
    for (size_t p = 0; p < hub->n_pins; p++)
        hub_pin(s, hub, p, NULL)->awake = awake;
    if (awake)
        s->sleep.n_hubs_asleep--;
    else
        s->sleep.n_hubs_asleep++;
    windows_changed(s);
}

static int wake_hub_dof(grn_sim *s, size_t d)
{
    if (s->sleep.asleep[d])
        wake(s, d);
    return GRN_OK;
}

static void wake_hub(grn_sim *s, size_t h)
{
    for_hub_dofs(s, h, wake_hub_dof);
    set_hub_awake(s, h, 1);
}

/* The overlap up to which general contact c counts as open for sleeping:
 * z_open, or ROUNDING_ULPS roundings of its grains' displacements (as
 * open_overlap() for a run's contact; hub dofs are awake when asked). */
static double general_open_overlap(const grn_sim *s, size_t c)
{
    const size_t grains[2] = {s->ci[c], s->cj[c]};
    double u = 0.0;
    for (int e = 0; e < 2; e++)
        for (unsigned k = 0; k < s->ndof[grains[e]]; k++)
            u += fabs(s->q[s->dof0[grains[e]] + k]);
    const double rounding = ROUNDING_ULPS * DBL_EPSILON * u;
    return rounding > s->z_open[c] ? rounding : s->z_open[c];
}

/* Whether the grains of general contact c draw closer now (hub dofs are
 * awake when asked): the rate of its overlap, sum_m w_m v_m in the axial
 * model, -(s + u).(v_j - v_i) / |s + u| in the plane, is positive. */
static int general_approaching(const grn_sim *s, size_t c)
{
    if (s->model == GRN_MODEL_AXIAL) {
        double rate = 0.0;
        for (int m = 0; m < 4; m++)
            rate += s->gcoef[4 * c + m] * drift_velocity(s, s->gdof[4 * c + m]);
        return !(rate <= 0.0);
    }
    const size_t di = s->dof0[s->ci[c]], dj = s->dof0[s->cj[c]];
    double dot = 0.0;
    for (int k = 0; k < 2; k++) {
        const double rest = s->rest_len[c] * s->normal[2 * c + k];
        dot += (rest + s->q[dj + k] - s->q[di + k]) *
               (drift_velocity(s, dj + k) - drift_velocity(s, di + k));
    }
    return !(dot >= 0.0);
}

/* Whether the general contacts of hub h are open and stay open while its
 * grains fly freely: not drawing closer (a linear overlap in the axial
 * model, the distance of two points in free flight in the plane: either
 * keeps growing once it grows). */
static int hub_contacts_apart(const grn_sim *s, const grn__hub *hub)
{
    for (size_t g = 0; g < hub->n_general; g++) {
        const size_t c = s->sleep.hub_general[hub->gen0 + g];
        double z;
        grn__kernel_overlaps(s, c, 1, &z);
        if ((z > s->z_open[c] && z > general_open_overlap(s, c)) || general_approaching(s, c))
            return 0;
    }
    return 1;
}

static int in_window(const grn__window *w, size_t k) { return k >= w->lo && k <= w->hi; }

static int awake(const grn__run *r, size_t k)
{
    for (size_t w = 0; w < r->n_win; w++)
        if (in_window(&r->win[w], k))
            return 1;
    return pinned(r, k);
}

/* Whether contact k of run r, between a pin and its neighbour `other` (a
 * grain of the run outside the pin), lets the pin sleep: an awake neighbour
 * is checked at every step (a window edge), so the contact must be open by
 * twice the wake margin; a sleeping one is not, so the contact must be
 * open and not closing. */
static int pin_side_apart(const grn_sim *s, const grn__run *r, size_t k, size_t other)
{
    if (awake(r, other))
        return !may_close(s, r, k, s->dt, SLEEP_HYSTERESIS);
    return !(run_overlap(s, r, k) > open_overlap(s, r, k)) && !approaching(s, r, k);
}

/* Whether the grains of pin p of run r keep to themselves: no window
 * reaches into them, their contacts are open and do not close, and so are
 * the contacts to their neighbours (pin_side_apart()). */
static int pin_apart(const grn_sim *s, const grn__run *r, const grn__pin *p)
{
    for (size_t w = 0; w < r->n_win; w++)
        if (r->win[w].lo <= p->hi && r->win[w].hi >= p->lo)
            return 0;
    for (size_t k = p->lo; k < p->hi; k++)
        if (run_overlap(s, r, k) > open_overlap(s, r, k) || approaching(s, r, k))
            return 0;
    if (p->lo > 0 && !pin_side_apart(s, r, p->lo - 1, p->lo - 1))
        return 0;
    return !(p->hi < r->count && !pin_side_apart(s, r, p->hi, p->hi + 1));
}

/* A hub may sleep, at rest or in free flight, when its contacts are open
 * and stay open: then its accelerations are zero and stay zero, and dense
 * stepping would move its grains along straight lines (or leave them where
 * they are). */
/* Nonzero for a loaded or driven dof (for_hub_dofs() stops there). */
static int dof_restless(grn_sim *s, size_t d) { return s->loads.restless[d]; }

static int hub_may_sleep(grn_sim *s, size_t h)
{
    const grn__hub *hub = &s->sleep.hubs[h];
    if (!hub_contacts_apart(s, hub) || for_hub_dofs(s, h, dof_restless) != 0)
        return 0;
    for (size_t p = 0; p < hub->n_pins; p++) {
        grn__run *run;
        const grn__pin *pin = hub_pin(s, hub, p, &run);
        if (!pin_apart(s, run, pin))
            return 0;
    }
    return 1;
}

/* A grain shared by two runs is pinned in both: its dofs are visited twice
 * and go to sleep once. */
static int put_hub_dof_to_sleep(grn_sim *s, size_t d)
{
    return s->sleep.asleep[d] ? GRN_OK : put_to_sleep(s, d);
}

/* Put hub h to sleep if it may: its pins step aside (asleep), so that
 * windows, ranges and intervals leave them out, and the kernel skips its
 * contacts. */
static int settle_hub(grn_sim *s, size_t h)
{
    if (!hub_may_sleep(s, h))
        return GRN_OK;
    if (reserve_flyers(s, hub_dof_count(s, h)) != GRN_OK)
        return GRN_ENOMEM;
    for_hub_dofs(s, h, put_hub_dof_to_sleep); /* cannot fail: the flyers have room */
    set_hub_awake(s, h, 0);
    return GRN_OK;
}

/* ---- waking ----------------------------------------------------------------- */

void grn__sleep_forget(grn_sim *s)
{
    for (size_t h = 0; h < s->sleep.n_hubs; h++)
        set_hub_awake(s, h, 1);
    memset(s->sleep.asleep, 0, s->n_dof);
    s->sleep.n_flyers = 0;
    s->sleep.sleep_ke = 0.0;
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        s->plan.runs[r].win[0] = (grn__window){0, s->plan.runs[r].count};
        s->plan.runs[r].n_win = 1;
    }
    s->sleep.carve_pending = 1; /* the first look splits the windows around quiet stretches */
    windows_changed(s);
}

void grn__sleep_wake_all(grn_sim *s)
{
    grn__sleep_sync(s);
    grn__sleep_forget(s);
}

/* Remove window w of run r. */
static void drop_window(grn__run *r, size_t w)
{
    memmove(&r->win[w], &r->win[w + 1], (r->n_win - w - 1) * sizeof r->win[0]);
    r->n_win--;
}

/* Insert window [lo, hi] at position w of run r (there is room). */
static void insert_window(grn__run *r, size_t w, size_t lo, size_t hi)
{
    memmove(&r->win[w + 1], &r->win[w], (r->n_win - w) * sizeof r->win[0]);
    r->win[w] = (grn__window){lo, hi};
    r->n_win++;
}

/* Join the windows of run r that touch or overlap. */
static void merge_windows(grn__run *r)
{
    for (size_t w = 0; w + 1 < r->n_win;) {
        if (r->win[w].hi + 1 < r->win[w + 1].lo) {
            w++;
            continue;
        }
        if (r->win[w + 1].hi > r->win[w].hi)
            r->win[w].hi = r->win[w + 1].hi;
        drop_window(r, w + 1);
    }
}

/* The window of run r that grain k joins: one that holds it or ends next
 * to it; else a new one, [k, k], while there is room; else the nearest. */
static grn__window *window_taking(grn__run *r, size_t k)
{
    size_t nearest = 0, nearest_gap = SIZE_MAX, at = r->n_win;
    for (size_t w = 0; w < r->n_win; w++) {
        const grn__window *x = &r->win[w];
        const size_t gap = k < x->lo ? x->lo - k : k > x->hi ? k - x->hi : 0;
        if (gap <= 1)
            return &r->win[w];
        if (gap < nearest_gap) {
            nearest_gap = gap;
            nearest = w;
        }
        if (at == r->n_win && k < x->lo)
            at = w;
    }
    if (r->n_win == GRN_RUN_WINDOWS)
        return &r->win[nearest];
    insert_window(r, at, k, k);
    return &r->win[at];
}

/* Wake the hubs of the sleeping pins of run r that overlap grains lo .. hi:
 * a pinned grain is awake only with its hub (the hub's contacts act on it). */
static void wake_pinned_hubs(grn_sim *s, const grn__run *r, size_t lo, size_t hi)
{
    for (size_t p = 0; p < r->n_pins; p++)
        if (!r->pins[p].awake && r->pins[p].lo <= hi && r->pins[p].hi >= lo)
            wake_hub(s, r->pins[p].hub);
}

/* Wake grain k of run r and let a window cover it (window_taking()): the
 * window becomes the hull of itself and k, and the grains in between
 * (asleep, at rest or in free flight) wake too, with the hubs of any pins
 * among them (a full run stretches its nearest window across them). */
static void wake_into_window(grn_sim *s, grn__run *r, size_t k)
{
    grn__window *w = window_taking(r, k);
    const size_t lo = w->lo < k ? w->lo : k, hi = w->hi > k ? w->hi : k;
    wake_pinned_hubs(s, r, lo, hi);
    for (size_t j = lo; j <= hi; j++)
        wake_grain(s, r, j);
    w->lo = lo;
    w->hi = hi;
    merge_windows(r);
}

/* Wake the sleeping neighbour behind contact k of run r; a contact already
 * closed means the previous step missed it: counted as a late wake. Not
 * inlined: it is rare, and the edge checks made every step stay compact. */
static GRN_NOINLINE void wake_behind(grn_sim *s, grn__run *r, size_t k, size_t grain)
{
    if (run_overlap(s, r, k) > open_overlap(s, r, k))
        s->sleep.late_wakes++;
    wake_into_window(s, r, grain);
}

/* The edges of every run's awake intervals that have a sleeping grain
 * beyond them, in the order of the runs and, within a run, of its
 * intervals (left edge first). */
static void build_edges(grn_sim *s)
{
    size_t n = 0;
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        const grn__run *run = &s->plan.runs[r];
        size_t iv[2 * GRN_RUN_INTERVALS], n_iv = grn__run_intervals(run, iv);
        for (size_t k = 0; k < n_iv; k++) {
            const size_t a = iv[2 * k], b = iv[2 * k + 1];
            if (a > 0)
                s->sleep.edges[n++] = (grn__edge){r, a - 1, +1};
            if (b < run->count)
                s->sleep.edges[n++] = (grn__edge){r, b, -1};
        }
    }
    s->sleep.n_edges = n;
    s->sleep.edges_dirty = 0;
}

/* may_close() with factor 1 for the contact of edge e of an axial run,
 * whose awake and sleeping sides are known: the same arithmetic, in the
 * same order, without the tests for the stride and for which side sleeps
 * (the sleeping side's acceleration counts as 0, as in grain_accel(), and
 * adding 0 is exact). */
static GRN_ALWAYS_INLINE int axial_edge_may_close(const grn_sim *s, const grn__run *r,
                                                  const grn__edge *e, double h)
{
    const size_t d = r->d0 + e->k0, sleeper = e->dir > 0 ? d : d + 1;
    const size_t woke = e->dir > 0 ? d + 1 : d;
    const double q_sleeper = position_now(s, sleeper);
    const double q_lo = e->dir > 0 ? q_sleeper : s->q[d];
    const double q_hi = e->dir > 0 ? s->q[d + 1] : q_sleeper;
    const double z = run_z0(s, r, e->k0) + q_lo - q_hi;
    const double a_load = s->loads.n_ext_dofs ? fabs(s->loads.f_ext[woke]) * s->im[woke] : 0.0;
    const double a_woke = (s->plan.last_a ? fabs(s->plan.last_a[woke]) : 0.0) + a_load;
    const double margin = WAKE_SPEED_FACTOR * h * (fabs(s->v[d]) + fabs(s->v[d + 1])) +
                          WAKE_ACCEL_FACTOR * h * h * a_woke;
    const double reach = z + margin;
    return !(reach <= r->z_open) && !(reach <= open_overlap(s, r, e->k0)); /* NaN: closing */
}

/* Wake one sleeping neighbour of an awake interval that a step of h may
 * reach; 1 if one woke (the edges are then out of date). Velocity Verlet
 * on the axial model (one contact of reach) takes axial_edge_may_close(). */
static int wake_one(grn_sim *s, double h)
{
    for (size_t k = 0; k < s->sleep.n_edges; k++) {
        const grn__edge *e = &s->sleep.edges[k];
        grn__run *r = &s->plan.runs[e->run];
        const int may = r->stride == 1 && s->sleep.reach == 1
                            ? axial_edge_may_close(s, r, e, h)
                            : reach_may_close(s, r, e->k0, e->dir, h, 1.0);
        if (may) {
            wake_behind(s, r, e->k0, e->dir > 0 ? e->k0 : e->k0 + 1);
            return 1;
        }
    }
    return 0;
}

/* The window edges are kept from step to step (build_edges()): the checks
 * of a step then cost a pass over a short list. */
void grn__sleep_wake_before_step(grn_sim *s, double h)
{
    do {
        if (s->sleep.edges_dirty)
            build_edges(s);
    } while (wake_one(s, h));
}

/* ---- falling asleep ------------------------------------------------------------ */

/* May grain k, an edge of the window, sleep now? Then the wake rule must not
 * want it back: toward an awake neighbour the contacts within reach stay
 * open by twice the margin, and it does not approach a sleeping neighbour. */
static int may_sleep(const grn_sim *s, const grn__run *r, size_t k)
{
    if (pinned(r, k))
        return 0;
    for (size_t c = 0; c < r->stride; c++)
        if (s->loads.restless[run_dof(r, k) + c]) /* loaded or driven: never at rest */
            return 0;
    if (k > 0) {
        if (awake(r, k - 1)) {
            if (reach_may_close(s, r, k - 1, -1, s->dt, SLEEP_HYSTERESIS))
                return 0;
        } else if (approaching(s, r, k - 1)) {
            return 0;
        }
    }
    if (k < r->count) {
        if (awake(r, k + 1)) {
            if (reach_may_close(s, r, k, +1, s->dt, SLEEP_HYSTERESIS))
                return 0;
        } else if (approaching(s, r, k)) {
            return 0;
        }
    }
    return 1;
}

/* The pinned dofs are awake on their own: an edge of window w inside a pin
 * moves past it, so that the window can leave the pins behind (a pin inside
 * the window stays inside); 0 when nothing of the window is left. */
static int window_off_pins(const grn__run *r, grn__window *w)
{
    const grn__pin *p;
    while ((p = pin_holding(r, w->lo, 0)) != NULL) {
        if (p->hi >= w->hi)
            return 0;
        w->lo = p->hi + 1;
    }
    while ((p = pin_holding(r, w->hi, 0)) != NULL) {
        if (p->lo <= w->lo)
            return 0;
        w->hi = p->lo - 1;
    }
    return 1;
}

/* Put the edge grains of window w to sleep while they may; *empty when
 * the whole window fell asleep. */
static int shrink_window(grn_sim *s, grn__run *r, grn__window *w, int *empty)
{
    while (may_sleep(s, r, w->lo)) {
        if (put_grain_to_sleep(s, r, w->lo) != GRN_OK)
            return GRN_ENOMEM;
        if (w->lo == w->hi) {
            *empty = 1;
            return GRN_OK;
        }
        w->lo++;
    }
    while (may_sleep(s, r, w->hi)) {
        if (put_grain_to_sleep(s, r, w->hi) != GRN_OK)
            return GRN_ENOMEM;
        if (w->hi == w->lo) { /* the lower edge may sleep once its neighbour does */
            *empty = 1;
            return GRN_OK;
        }
        w->hi--;
    }
    return GRN_OK;
}

/* The longest stretch a .. b strictly inside window w of run r whose
 * grains may sleep together: each may sleep next to awake neighbours
 * (may_sleep()), and no two neighbours in it draw closer (asleep, their
 * contact is not looked at). 0 when there is none of CARVE_MIN_GRAINS. */
static int quiet_stretch(const grn_sim *s, const grn__run *r, const grn__window *w, size_t *a,
                         size_t *b)
{
    size_t best = 0, start = 0, len = 0;
    for (size_t k = w->lo + 1; k < w->hi; k++) {
        if (!may_sleep(s, r, k)) {
            len = 0;
            continue;
        }
        if (len > 0 && approaching(s, r, k - 1))
            len = 0;
        if (len++ == 0)
            start = k;
        if (len > best) {
            best = len;
            *a = start;
            *b = k;
        }
    }
    return best >= CARVE_MIN_GRAINS;
}

/* Split window w of run r around a quiet stretch inside it, when there is
 * room for one more window: at the first look after every window was set to
 * a whole run (grn__sleep_forget()), so that a chain struck at both ends,
 * or anywhere inside, sleeps between its waves. */
static int carve_window(grn_sim *s, grn__run *r, size_t w)
{
    size_t a, b;
    if (r->n_win == GRN_RUN_WINDOWS || !quiet_stretch(s, r, &r->win[w], &a, &b))
        return GRN_OK;
    if (reserve_flyers(s, r->stride * (b - a + 1)) != GRN_OK)
        return GRN_ENOMEM;
    for (size_t k = a; k <= b; k++)
        put_grain_to_sleep(s, r, k); /* cannot fail: the flyers have room */
    insert_window(r, w + 1, b + 1, r->win[w].hi);
    r->win[w].hi = a - 1;
    return GRN_OK;
}

/* Windows shrink from their edges at every look, and split around a quiet
 * stretch at the first look after a reset (a scan of the whole window). */
static int settle_run(grn_sim *s, grn__run *r, int carve)
{
    for (size_t w = 0; w < r->n_win;) {
        int empty = !window_off_pins(r, &r->win[w]);
        if (!empty && shrink_window(s, r, &r->win[w], &empty) != GRN_OK)
            return GRN_ENOMEM;
        if (empty) {
            drop_window(r, w);
            continue;
        }
        if (carve && carve_window(s, r, w) != GRN_OK)
            return GRN_ENOMEM;
        w++;
    }
    return GRN_OK;
}

int grn__sleep_settle(grn_sim *s)
{
    s->sleep.settle_countdown = SETTLE_EVERY;
    const int carve = s->sleep.carve_pending;
    s->sleep.carve_pending = 0;
    /* settling only puts to sleep: with the lists up to date, what is
     * asleep now stays asleep, and only the listed parts are looked at */
    const int listed = !s->sleep.ranges_dirty;
    const size_t n_runs = listed ? s->sleep.n_active_runs : s->plan.n_runs;
    const size_t n_hubs = listed ? s->sleep.n_awake_hubs : s->sleep.n_hubs;
    for (size_t k = 0; k < n_runs; k++)
        if (settle_run(s, &s->plan.runs[listed ? s->sleep.active_runs[k] : k], carve) != GRN_OK)
            return GRN_ENOMEM;
    /* after the windows: a hub sleeps only when no window reaches its pins */
    for (size_t k = 0; k < n_hubs; k++) {
        const size_t h = listed ? s->sleep.awake_hubs[k] : k;
        if (s->sleep.hubs[h].awake && settle_hub(s, h) != GRN_OK)
            return GRN_ENOMEM;
    }
    return GRN_OK;
}

int grn__sleep_after_step(grn_sim *s)
{
    return --s->sleep.settle_countdown == 0 ? grn__sleep_settle(s) : GRN_OK;
}

/* ---- state and ranges --------------------------------------------------------------- */

void grn__sleep_sync(grn_sim *s)
{
    size_t kept = 0;
    for (size_t k = 0; k < s->sleep.n_flyers; k++) {
        size_t d = s->sleep.flyers[k];
        if (s->sleep.asleep[d] != DOF_FLYING)
            continue;
        s->q[d] = position_now(s, d);
        s->sleep.t_sleep[d] = s->t;
        s->sleep.flyers[kept++] = d;
    }
    s->sleep.n_flyers = kept;
}

static int cmp_range(const void *a, const void *b)
{
    size_t x = *(const size_t *)a, y = *(const size_t *)b;
    return (x > y) - (x < y);
}

static int push_range(grn_sim *s, size_t *n, size_t begin, size_t end)
{
    if (grn__reserve((void **)&s->sleep.ranges, &s->sleep.cap_ranges, 2 * (*n + 1), sizeof(size_t)) != GRN_OK)
        return GRN_ENOMEM;
    s->sleep.ranges[2 * *n] = begin;
    s->sleep.ranges[2 * *n + 1] = end;
    (*n)++;
    return GRN_OK;
}

/* Every run's intervals, the runs with an awake grain, the awake hubs and
 * junction grains: what the kernel, the settling and the junction tracking
 * look at while the ranges are up to date, so that a step costs nothing
 * for a sleeping part of a network. */
static void build_awake_lists(grn_sim *s)
{
    s->sleep.n_active_runs = s->sleep.n_awake_hubs = s->sleep.n_awake_junctions = 0;
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        size_t *iv = s->sleep.run_iv + 2 * GRN_RUN_INTERVALS * r;
        s->sleep.run_n_iv[r] = grn__run_intervals(&s->plan.runs[r], iv);
        if (s->sleep.run_n_iv[r] > 0)
            s->sleep.active_runs[s->sleep.n_active_runs++] = r;
    }
    for (size_t h = 0; h < s->sleep.n_hubs; h++)
        if (s->sleep.hubs[h].awake)
            s->sleep.awake_hubs[s->sleep.n_awake_hubs++] = h;
    for (size_t k = 0; k < s->n_junctions; k++)
        if (!s->sleep.asleep[s->dof0[s->junctions[k]]])
            s->sleep.awake_junctions[s->sleep.n_awake_junctions++] = s->junctions[k];
}

/* Sorted, merged list of the awake windows and the dofs outside runs, from
 * the awake lists (rebuilt first). */
static int build_ranges(grn_sim *s)
{
    build_awake_lists(s);
    size_t n = 0;
    for (size_t a = 0; a < s->sleep.n_active_runs; a++) {
        const size_t r = s->sleep.active_runs[a];
        const size_t *iv = s->sleep.run_iv + 2 * GRN_RUN_INTERVALS * r;
        for (size_t k = 0; k < s->sleep.run_n_iv[r]; k++)
            if (push_range(s, &n, run_dof(&s->plan.runs[r], iv[2 * k]),
                           run_dof(&s->plan.runs[r], iv[2 * k + 1] + 1)) != GRN_OK)
                return GRN_ENOMEM;
    }
    for (size_t a = 0; a < s->sleep.n_awake_hubs; a++) {
        const grn__hub *hub = &s->sleep.hubs[s->sleep.awake_hubs[a]];
        for (size_t k = 0; k < hub->n_dofs; k++) {
            const size_t d = s->sleep.hub_dofs[hub->dof0 + k];
            if (push_range(s, &n, d, d + 1) != GRN_OK)
                return GRN_ENOMEM;
        }
    }
    qsort(s->sleep.ranges, n, 2 * sizeof(size_t), cmp_range);
    size_t m = 0;
    for (size_t k = 0; k < n; k++) {
        if (m > 0 && s->sleep.ranges[2 * k] <= s->sleep.ranges[2 * m - 1]) {
            if (s->sleep.ranges[2 * k + 1] > s->sleep.ranges[2 * m - 1])
                s->sleep.ranges[2 * m - 1] = s->sleep.ranges[2 * k + 1];
            continue;
        }
        s->sleep.ranges[2 * m] = s->sleep.ranges[2 * k];
        s->sleep.ranges[2 * m + 1] = s->sleep.ranges[2 * k + 1];
        m++;
    }
    s->sleep.n_ranges = m;
    s->sleep.ranges_dirty = 0;
    return GRN_OK;
}

int grn__sleep_ranges(grn_sim *s, size_t *n_ranges, const size_t **ranges)
{
    if (s->sleep.ranges_dirty && build_ranges(s) != GRN_OK)
        return GRN_ENOMEM;
    *n_ranges = s->sleep.n_ranges;
    *ranges = s->sleep.ranges;
    return GRN_OK;
}

size_t grn__sleep_awake_count(const grn_sim *s)
{
    size_t n = 0;
    for (size_t h = 0; h < s->sleep.n_hubs; h++)
        n += s->sleep.hubs[h].awake ? s->sleep.hubs[h].n_dofs : 0;
    for (size_t r = 0; r < s->plan.n_runs; r++) {
        const grn__run *run = &s->plan.runs[r];
        size_t iv[2 * GRN_RUN_INTERVALS], n_iv = grn__run_intervals(run, iv);
        for (size_t k = 0; k < n_iv; k++) {
            /* an end grain an earlier run also writes is counted there */
            const size_t lo = iv[2 * k], hi = iv[2 * k + 1];
            const int first = run->shares_first && lo == 0;
            const int last = run->shares_last && hi == run->count;
            n += run->stride * (hi - lo + 1 - (size_t)first - (size_t)last);
        }
    }
    return n;
}

void grn__sleep_free(grn__sleep *sl)
{
    void *arrays[] = {sl->t_sleep, sl->asleep, sl->flyers, sl->ranges, sl->edges,
                      sl->hubs, sl->hub_dofs, sl->hub_general, sl->hub_pins, sl->active_runs,
                      sl->awake_hubs, sl->awake_junctions, sl->run_iv, sl->run_n_iv};
    for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++)
        free(arrays[k]);
}
