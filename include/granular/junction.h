/**
 * @file junction.h
 * @brief Junctions of straight chains: asymmetric Ys, stars and cascades.
 *
 * A star is a junction grain with a main chain (MC) running into it and
 * 1..GRN_JUNCTION_MAX_BRANCHES branch chains leaving it (docs/junctions.md).
 * Angles are in degrees, measured from the direction in which the main
 * chain runs into the junction, positive counter-clockwise ("above"): with
 * the default direction that is the +x axis, the MC lying along -x. The
 * paper's symmetric Y at 60 degrees is the star {60, -60}; a straight chain
 * is {0}.
 *
 * Every chain is laid by grn_chain_add() with its grain 1 touching the
 * junction grain and its grain n, the far end, as its striker
 * (grn_sim_strike_chain() strikes grain n toward grain 1, i.e. toward the
 * junction). Each chain has its own grain count, mass, diameter, material
 * and contact law (grn_junction_chain_spec); the junction grain has the
 * main chain's. By default every grain is the paper's steel
 * (GRN_MATERIAL_PAPER_STEEL, d = 5.0 mm, m = 0.517 g) and every contact
 * gets the Hertz constant of its pair from the two grains' materials and
 * radii (grn_network_hertz_law(), SI units), so mixed diameters make a
 * radius interface at the junction.
 *
 * Geometry that cannot exist is refused before anything is added: two
 * grains of different chains (or a junction grain and a chain grain) whose
 * centres are closer than the sum of their radii, by more than 1e-9 of
 * that sum (grains that just touch, such as the first grains of the star
 * {30, -30}, are accepted). A failed call leaves the network as it was
 * (grn_network_mark_take() / grn_network_rollback()), with a message in
 * grn_network_last_error().
 *
 * The layouts give, per chain, the network chain index (for striking it)
 * and the network region index (for energy ports), and the junction's
 * grain and region: what a measurement over any network takes.
 */
#ifndef GRANULAR_JUNCTION_H
#define GRANULAR_JUNCTION_H

#include <stddef.h>

#include "granular/chain.h"
#include "granular/export.h"
#include "granular/force.h"
#include "granular/material.h"
#include "granular/network.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most branches of one junction. */
#define GRN_JUNCTION_MAX_BRANCHES 8
/** Most chains of one junction: the main chain and its branches. */
#define GRN_JUNCTION_MAX_CHAINS (GRN_JUNCTION_MAX_BRANCHES + 1)
/** Most junctions of a cascade. */
#define GRN_CASCADE_MAX_JUNCTIONS 8

/**
 * One chain of a junction (no struct_size of its own: it is part of
 * grn_junction_options). Start from GRN_JUNCTION_CHAIN_SPEC_INIT.
 */
typedef struct grn_junction_chain_spec {
    size_t n;                     /**< grains, >= 1; default 50 */
    /** Grain mass, kg: > 0, or 0 (default) for density * pi d^3 / 6 of the material. */
    double mass;
    double diameter;              /**< grain diameter, m, finite and > 0; default 5.0e-3 */
    /** The grains' material (copied); NULL (default) is GRN_MATERIAL_PAPER_STEEL. */
    const grn_material *material;
    /**
     * Law of the chain's contacts and of its contact with the junction
     * grain. A NULL type (default) means the Hertz law of each pair from
     * the grains' materials and radii (grn_network_hertz_law()); a law with
     * a type is used as given.
     */
    grn_force_law law;
} grn_junction_chain_spec;

/** Defaults of a chain: 50 grains of the paper's steel, d = 5.0 mm, SI Hertz contacts. */
#define GRN_JUNCTION_CHAIN_SPEC_INIT {50, 0.0, 5.0e-3, NULL, {NULL, {0.0, 0.0, 0.0, 0.0}}}

/** GRN_JUNCTION_MAX_CHAINS copies of GRN_JUNCTION_CHAIN_SPEC_INIT. */
#define GRN_JUNCTION_CHAIN_SPECS_INIT                                          \
    {GRN_JUNCTION_CHAIN_SPEC_INIT, GRN_JUNCTION_CHAIN_SPEC_INIT,              \
     GRN_JUNCTION_CHAIN_SPEC_INIT, GRN_JUNCTION_CHAIN_SPEC_INIT,              \
     GRN_JUNCTION_CHAIN_SPEC_INIT, GRN_JUNCTION_CHAIN_SPEC_INIT,              \
     GRN_JUNCTION_CHAIN_SPEC_INIT, GRN_JUNCTION_CHAIN_SPEC_INIT,              \
     GRN_JUNCTION_CHAIN_SPEC_INIT}

/** A star junction. Start from GRN_JUNCTION_OPTIONS_INIT. */
typedef struct grn_junction_options {
    size_t struct_size; /**< sizeof(grn_junction_options), set by the INIT macro */
    size_t n_branches;  /**< 1..GRN_JUNCTION_MAX_BRANCHES; default 2 */
    /**
     * Branch angles, degrees, -180 < angle < 180, measured from the
     * direction in which the main chain runs into the junction, positive
     * counter-clockwise; default {60, -60}. Branch k (1-based) is
     * angle_deg[k - 1].
     */
    double angle_deg[GRN_JUNCTION_MAX_BRANCHES];
    /** chain[0]: the main chain (and the junction grain); chain[k]: branch k. */
    grn_junction_chain_spec chain[GRN_JUNCTION_MAX_CHAINS];
    double origin[2];     /**< the junction grain's centre, m; default (0, 0) */
    /** Direction in which the main chain runs into the junction, degrees from +x; default 0. */
    double direction_deg;
    /**
     * Prefix of the region names (copied), or NULL (default) for none:
     * regions are PREFIX "MC", PREFIX "B1", ..., PREFIX "junction".
     */
    const char *prefix;
} grn_junction_options;

/** The paper's Y at 60 degrees, made of steel with SI Hertz contacts. */
#define GRN_JUNCTION_OPTIONS_INIT                                              \
    {sizeof(grn_junction_options), 2, {60.0, -60.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, \
     GRN_JUNCTION_CHAIN_SPECS_INIT, {0.0, 0.0}, 0.0, NULL}

/**
 * Where a junction lives in its network, filled by grn_junction_add() (or,
 * one per junction, by grn_cascade_add()). Arrays are indexed by chain:
 * [0] the main chain, [k] branch k in the order of angle_deg. A plain
 * value; valid as long as the network keeps the junction.
 */
typedef struct grn_junction_layout {
    size_t struct_size;  /**< sizeof(grn_junction_layout), set by the caller */
    size_t n_branches;   /**< branches */
    size_t n_chains;     /**< 1 + n_branches */
    double angle_deg[GRN_JUNCTION_MAX_BRANCHES]; /**< branch angles as given, degrees */
    double direction_deg; /**< direction in which the main chain runs into the junction */
    size_t junction;        /**< grain index of the junction grain */
    size_t junction_region; /**< region holding the junction grain alone */
    size_t chain[GRN_JUNCTION_MAX_CHAINS];  /**< network chain index (grn_sim_strike_chain()) */
    size_t region[GRN_JUNCTION_MAX_CHAINS]; /**< region of the chain's grains 1..n */
    size_t n[GRN_JUNCTION_MAX_CHAINS];      /**< grains of each chain */
    /** Grain index of the chain's grain next to this junction (grain 1, or grain n of a cascade's link). */
    size_t near[GRN_JUNCTION_MAX_CHAINS];
    /** Grain index of the chain's far end from this junction (its striker for a chain of its own). */
    size_t far[GRN_JUNCTION_MAX_CHAINS];
    /** Unit vector from the junction along each chain, outward. */
    double axis[GRN_JUNCTION_MAX_CHAINS][2];
    double mass[GRN_JUNCTION_MAX_CHAINS];     /**< grain mass of each chain, kg */
    double diameter[GRN_JUNCTION_MAX_CHAINS]; /**< grain diameter of each chain, m */
} grn_junction_layout;

/** Initialiser of a layout to be filled (the other fields are written by the call). */
#define GRN_JUNCTION_LAYOUT_INIT                                               \
    {sizeof(grn_junction_layout), 0, 0, {0.0}, 0.0, 0, 0, {0}, {0}, {0}, {0}, {0}, \
     {{0.0}}, {0.0}, {0.0}}

/**
 * Lay a star junction into a network: the junction grain (free in the
 * plane, the main chain's grain, at `origin`), the main chain along
 * -direction, and branch k along direction + angle_deg[k - 1], each chain
 * a grn_chain_add() chain attached to the junction grain, its grain 1 at
 * the distance r_J + r_chain from the junction's centre; then regions
 * PREFIX "MC", PREFIX "B1" ... (each chain's grains 1..n) and PREFIX
 * "junction". Chains are added in the order MC, B1, B2, ... Grains that
 * were in the network before the call are not checked for overlaps.
 *
 * Validation, each with a message: NULL net (GRN_EINVAL, no message) or
 * layout (GRN_EINVAL); struct_size of opts or layout (GRN_EVERSION);
 * n_branches outside 1..GRN_JUNCTION_MAX_BRANCHES (GRN_EINVAL); an angle or
 * direction not finite (GRN_EINVAL) or an angle outside (-180, 180)
 * (GRN_EDOMAIN); origin not finite (GRN_EINVAL); a chain with n = 0, a
 * mass < 0 or not finite, a diameter not finite and > 0, an invalid
 * material or law (GRN_EINVAL, or GRN_EVERSION for a law type of another
 * ABI), or a mass or Hertz constant not representable (GRN_EDOMAIN);
 * a region name in use or longer than GRN_REGION_NAME_MAX (GRN_EINVAL);
 * overlapping grains (GRN_EDOMAIN, naming the two chains and grains).
 *
 * @param net    the network
 * @param opts   the star; NULL for GRN_JUNCTION_OPTIONS_INIT
 * @param layout receives where the star is; struct_size set by the caller
 * @return GRN_OK, an error above or GRN_ENOMEM; on error the network
 *         (except its message) and *layout are as they were
 */
GRN_API int grn_junction_add(grn_network *net, const grn_junction_options *opts,
                             grn_junction_layout *layout);

/**
 * A cascade: junctions joined by chains. Junction 1 is the star
 * junction[0] (with its main chain). For s >= 1, branch link[s-1] of
 * junction s (1-based) is the link: a chain of junction[s-1].chain[link]
 * grains whose far end touches the junction grain of junction s+1, which
 * has the link's grain properties; junction s+1 then takes the link as its
 * main chain (its own chain[0], origin, direction_deg and prefix are
 * ignored) and lays its branches at its angles measured from the link's
 * direction. Start from GRN_CASCADE_OPTIONS_INIT.
 */
typedef struct grn_cascade_options {
    size_t struct_size; /**< sizeof(grn_cascade_options), set by the INIT macro */
    size_t n_junctions; /**< 1..GRN_CASCADE_MAX_JUNCTIONS; default 2 */
    /** The junctions (each struct_size set; junction[s].prefix ignored). */
    grn_junction_options junction[GRN_CASCADE_MAX_JUNCTIONS];
    /** link[s]: the branch (1-based) of junction s+1 leading to junction s+2; default 1. */
    size_t link[GRN_CASCADE_MAX_JUNCTIONS];
} grn_cascade_options;

/** Two Ys at {60, -60} joined by the first Y's branch B1 (the stacked diode). */
#define GRN_CASCADE_OPTIONS_INIT                                               \
    {sizeof(grn_cascade_options), 2,                                           \
     {GRN_JUNCTION_OPTIONS_INIT, GRN_JUNCTION_OPTIONS_INIT, GRN_JUNCTION_OPTIONS_INIT, \
      GRN_JUNCTION_OPTIONS_INIT, GRN_JUNCTION_OPTIONS_INIT, GRN_JUNCTION_OPTIONS_INIT, \
      GRN_JUNCTION_OPTIONS_INIT, GRN_JUNCTION_OPTIONS_INIT},                   \
     {1, 1, 1, 1, 1, 1, 1, 1}}

/** Where a cascade lives in its network, filled by grn_cascade_add(). */
typedef struct grn_cascade_layout {
    size_t struct_size; /**< sizeof(grn_cascade_layout), set by the caller */
    size_t n_junctions; /**< junctions */
    /**
     * One layout per junction. Junction s (1-based) names its regions
     * "J<s>.MC" (junction 1 only), "J<s>.B1", ..., "J<s>.junction"; for
     * s >= 2, chain[0] and region[0] are the link (region "J<s-1>.B<link>"),
     * whose grain next to junction s is its grain n (near[0]).
     */
    grn_junction_layout junction[GRN_CASCADE_MAX_JUNCTIONS];
    size_t junctions_region; /**< region "junctions": every junction grain, in order */
} grn_cascade_layout;

/** Initialiser of a cascade layout to be filled. */
#define GRN_CASCADE_LAYOUT_INIT {sizeof(grn_cascade_layout), 0, {{0}}, 0}

/**
 * Lay a cascade into a network (see grn_cascade_options): junction 1, its
 * chains, then junction 2 at the far end of the link, its branches, and so
 * on; the regions of grn_cascade_layout. The whole cascade's geometry is
 * checked before anything is added (grains of any two chains, also of
 * different junctions, must not overlap).
 * @return as grn_junction_add(), plus GRN_EINVAL for n_junctions outside
 *         1..GRN_CASCADE_MAX_JUNCTIONS or a link outside 1..n_branches;
 *         on error the network (except its message) and *layout are as
 *         they were
 */
GRN_API int grn_cascade_add(grn_network *net, const grn_cascade_options *opts,
                            grn_cascade_layout *layout);

#ifdef __cplusplus
}
#endif

#endif
