/*
 * Helpers shared by the core test programs (force, network, collision,
 * solitary wave, sim API): comparison macros that print both numbers on
 * failure, the paper's grain data and small builders for the scenes the
 * tests use. Include after <cmocka.h>'s prerequisites; this header includes
 * them itself.
 */
#ifndef GRN_TEST_UTIL_H
#define GRN_TEST_UTIL_H

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "granular/chain.h"
#include "granular/force.h"
#include "granular/integrator.h"
#include "granular/network.h"
#include "granular/probe.h"
#include "granular/sim.h"
#include "granular/status.h"
#include "granular/yjunction.h"

/* The paper's grains (DESIGN section 2). */
#define TU_MASS 0.517e-3   /* kg */
#define TU_DIAMETER 5.0e-3 /* m */
#define TU_N 50            /* grains per chain */

/* A value no function may write on failure. */
#define TU_SENTINEL (-12345.0)

/* |got - want| <= tol, printing both values when it is not. */
#define assert_near(got, want, tol)                                            \
    do {                                                                       \
        const double got_ = (got), want_ = (want), tol_ = (tol);              \
        if (!(fabs(got_ - want_) <= tol_)) {                                   \
            print_error("%s = %.17g, expected %.17g (difference %.3g, "        \
                        "tolerance %.3g)\n",                                   \
                        #got, got_, want_, got_ - want_, tol_);                \
            fail();                                                            \
        }                                                                      \
    } while (0)

/* Relative comparison: |got - want| <= rel |want|. */
#define assert_rel(got, want, rel) assert_near(got, want, (rel) * fabs(want))

/* got <= bound, printing both when it is not. */
#define assert_below(got, bound)                                               \
    do {                                                                       \
        const double got_ = (got), bound_ = (bound);                           \
        if (!(got_ <= bound_)) {                                               \
            print_error("%s = %.6g exceeds its bound %.6g\n", #got, got_,      \
                        bound_);                                               \
            fail();                                                            \
        }                                                                      \
    } while (0)

/* A call returns the expected status; prints the status names if not. */
#define assert_status(call, want)                                              \
    do {                                                                       \
        const int got_rc_ = (call), want_rc_ = (want);                         \
        if (got_rc_ != want_rc_) {                                             \
            print_error("%s returned %s, expected %s\n", #call,                \
                        grn_status_name(got_rc_), grn_status_name(want_rc_));  \
            fail();                                                            \
        }                                                                      \
    } while (0)

#define assert_ok(call) assert_status(call, GRN_OK)

/* Hertz time unit tau = (m / (k sqrt(v)))^{2/5} (DESIGN section 2). */
static inline double tu_tau(double mass, double k, double v)
{
    return pow(mass / (k * sqrt(v)), 0.4);
}

/* A network holding one chain of the paper's grains with the Hertz law of
 * stiffness k (GRN_CHAIN_SPEC_INIT otherwise). */
static inline grn_network *tu_paper_chain(double k, size_t *chain)
{
    grn_network *net = NULL;
    assert_ok(grn_network_create(&net));
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    assert_ok(grn_force_law_hertz(k, &spec.law));
    assert_ok(grn_chain_add(net, &spec, chain));
    return net;
}

/* A network holding the paper's Y at branch angle alpha (degrees). */
static inline grn_network *tu_paper_y(double alpha, grn_yjunction_layout *layout)
{
    grn_yjunction_options o = GRN_YJUNCTION_OPTIONS_INIT;
    o.alpha_deg = alpha;
    grn_network *net = NULL;
    assert_ok(grn_yjunction_build(&net, &o, layout));
    return net;
}

/* Network grain index of chain grain k (1-based, as in the paper). */
static inline size_t tu_chain_grain(const grn_network *net, size_t chain, size_t k)
{
    size_t g = (size_t)-1;
    assert_ok(grn_chain_grain(net, chain, k, &g));
    return g;
}

/* A simulation of net with step dt and the given model (Verlet). */
static inline grn_sim *tu_sim(const grn_network *net, double dt, grn_model model)
{
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.dt = dt;
    o.model = model;
    grn_sim *sim = NULL;
    assert_ok(grn_sim_create(&sim, net, &o));
    return sim;
}

/* x-component of grain g's velocity / displacement. */
static inline double tu_vx(const grn_sim *sim, size_t g)
{
    double v[2] = {TU_SENTINEL, TU_SENTINEL};
    assert_ok(grn_sim_velocity(sim, g, v));
    return v[0];
}

static inline double tu_ux(const grn_sim *sim, size_t g)
{
    double u[2] = {TU_SENTINEL, TU_SENTINEL};
    assert_ok(grn_sim_displacement(sim, g, u));
    return u[0];
}

/* Total energy (kinetic + potential), J. */
static inline double tu_energy(const grn_sim *sim)
{
    double ek = TU_SENTINEL, ep = TU_SENTINEL;
    assert_ok(grn_probe_energy(sim, &ek, &ep));
    return ek + ep;
}

/* Integrator steps taken so far. */
static inline unsigned long long tu_steps(const grn_sim *sim)
{
    grn_integrator_stats st;
    assert_ok(grn_sim_stats(sim, &st));
    return st.steps;
}

#endif
