/**
 * @file network.h
 * @brief Networks of grains: grains, contacts, chains and named regions.
 *
 * A network is an opaque description of a scene at rest: grains (mass,
 * radius, reference position in the plane, axis of motion), contacts
 * between pairs of grains (each with its force law), straight chains (see
 * chain.h) and named regions (sets of grains used by energy probes). It is
 * a blueprint: a simulation (sim.h) copies what it needs, so the network
 * may be changed or destroyed after a simulation was created from it.
 *
 * Indices (grain, contact, chain, region) are assigned in order of
 * creation starting at 0 and never change.
 */
#ifndef GRANULAR_NETWORK_H
#define GRANULAR_NETWORK_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/force.h"
#include "granular/material.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Opaque network handle. */
typedef struct grn_network grn_network;

/** Longest region name, in bytes without the terminating NUL. */
#define GRN_REGION_NAME_MAX 63

/**
 * Create an empty network.
 * @param out receives the handle (NULL on failure)
 * @return GRN_OK, GRN_EINVAL or GRN_ENOMEM
 */
GRN_API int grn_network_create(grn_network **out);

/** Destroy a network; NULL is a no-op. */
GRN_API void grn_network_destroy(grn_network *net);

/**
 * Message describing the last failed call on this network ("" if none).
 * Borrowed: valid until the next call on the network.
 */
GRN_API const char *grn_network_last_error(const grn_network *net);

/**
 * Add a grain.
 * @param mass     kg, finite and > 0
 * @param radius   m, finite and > 0
 * @param position reference position (x, y) in m, finite
 * @param axis     direction (x, y) along which the grain moves in the axial
 *                 model, finite and non-zero (normalised on entry); NULL for
 *                 a grain that moves in the whole plane in both models (a
 *                 junction grain or a loose grain)
 * @param index    receives the grain's index (may be NULL)
 * @return GRN_OK, GRN_EINVAL or GRN_ENOMEM
 */
GRN_API int grn_network_add_grain(grn_network *net, double mass, double radius,
                                  const double position[2], const double axis[2],
                                  size_t *index);

/**
 * Add a contact between grains i and j (i != j) with the given law. The
 * overlap is z = r_i + r_j - |x_j - x_i|; a rest overlap within the
 * round-off of the coordinates (64 ulps of their magnitude) counts as
 * exactly zero, so grains laid "barely touching" exert no force at rest. The same pair may be added only
 * once (checked when a simulation is created: grn_sim_create() returns
 * GRN_EINVAL for a repeated pair).
 * @param index receives the contact's index (may be NULL)
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_EVERSION or GRN_ENOMEM
 */
GRN_API int grn_network_add_contact(grn_network *net, size_t i, size_t j,
                                    const grn_force_law *law, size_t *index);

/**
 * Add a named region: a set of grains (copied; order is kept, a grain may
 * be listed once). Names are unique, 1..GRN_REGION_NAME_MAX bytes.
 * @param index receives the region's index (may be NULL)
 * @return GRN_OK, GRN_EINVAL (bad or duplicate name, repeated grain),
 *         GRN_ERANGE (grain index) or GRN_ENOMEM
 */
GRN_API int grn_network_add_region(grn_network *net, const char *name,
                                   size_t n_grains, const size_t *grains,
                                   size_t *index);

/** Number of grains. */
GRN_API int grn_network_grain_count(const grn_network *net, size_t *count);
/** Number of contacts. */
GRN_API int grn_network_contact_count(const grn_network *net, size_t *count);
/** Number of regions. */
GRN_API int grn_network_region_count(const grn_network *net, size_t *count);
/** Number of chains (see chain.h). */
GRN_API int grn_network_chain_count(const grn_network *net, size_t *count);

/**
 * Properties of grain g. Any output may be NULL. axis receives (0, 0) for a
 * grain that moves in the whole plane.
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_network_grain(const grn_network *net, size_t g, double *mass,
                              double *radius, double position[2],
                              double axis[2]);

/**
 * Grains and law of contact c. Any output may be NULL.
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_network_contact(const grn_network *net, size_t c, size_t *i,
                                size_t *j, grn_force_law *law);

/**
 * Look a region up by name.
 * @return GRN_OK, GRN_EINVAL or GRN_ENOTFOUND
 */
GRN_API int grn_network_find_region(const grn_network *net, const char *name,
                                    size_t *index);

/**
 * Name and grains of region r. *grains is borrowed: valid until the next
 * call that changes the network. Any output may be NULL.
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_network_region(const grn_network *net, size_t r,
                               const char **name, size_t *n_grains,
                               const size_t **grains);

/** The sizes of a network at one moment (grn_network_mark_take()). */
typedef struct grn_network_mark {
    size_t grains, contacts, regions, chains;
} grn_network_mark;

/** Take a mark of the network's current sizes. @return GRN_OK or GRN_EINVAL */
GRN_API int grn_network_mark_take(const grn_network *net, grn_network_mark *mark);

/**
 * Undo every addition (grains, walls, contacts, regions, chains) made since
 * `mark` was taken: how a builder that fails half way leaves the network as
 * it found it. Changes to grains older than the mark (materials, fixing)
 * stay.
 * @return GRN_OK, GRN_EINVAL (NULL, or a mark larger than the network: not
 *         taken from it, or taken before an earlier rollback)
 */
GRN_API int grn_network_rollback(grn_network *net, const grn_network_mark *mark);

/**
 * Record a message as the network's last error and return `status`: how a
 * builder written on top of the library reports its failures the way the
 * library's own do (`return grn_network_set_error(net, GRN_EINVAL, ...)`).
 * The message is formatted as printf() does and cut to the library's
 * message size. net NULL or fmt NULL: nothing is recorded.
 */
GRN_API int grn_network_set_error(grn_network *net, int status, const char *fmt, ...)
    GRN_PRINTF_LIKE(3, 4);

/**
 * Give grain g of a network a material (copied). Grains start without one.
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE (net's message says why)
 */
GRN_API int grn_network_set_material(grn_network *net, size_t g, const grn_material *material);

/**
 * The material of grain g.
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE, or GRN_ENOTFOUND when the grain
 *         has none (*material untouched)
 */
GRN_API int grn_network_material(const grn_network *net, size_t g, grn_material *material);

/**
 * The Hertz law of a contact between grains i and j from their materials
 * and radii (grn_material_hertz_k()): one call per pair.
 * @return GRN_OK, GRN_EINVAL, GRN_ERANGE, GRN_ENOTFOUND (a grain without a
 *         material) or GRN_EDOMAIN; *law untouched on failure
 */
GRN_API int grn_network_hertz_law(const grn_network *net, size_t i, size_t j,
                                  grn_force_law *law);

/** What a grain of a network is. */
typedef enum grn_grain_kind {
    GRN_GRAIN_FREE = 0,  /**< moves under its contacts' forces */
    GRN_GRAIN_FIXED = 1, /**< a sphere that takes forces and never moves (unless driven) */
    GRN_GRAIN_WALL = 2   /**< a plane that takes forces and never moves (unless driven) */
} grn_grain_kind;

/**
 * Add a planar wall: the line through `point` with unit normal `normal`
 * (normalised; it points to the side the grains are on). Contacts with it
 * are sphere-plane contacts of any law: a grain of radius r at x has the
 * overlap r - (x - point).normal, linear in the displacements in both
 * models (exact). A wall is a grain of the network of radius 0 and
 * infinite mass (grn_network_grain() reports them), moving along its
 * normal when driven (grn_sim_drive()). For a Hertz contact with it use
 * R* = r (grn_material_hertz_k() with INFINITY, or grn_network_hertz_law()
 * once the wall has a material).
 * @param index receives the wall's grain index (may be NULL)
 * @return GRN_OK, GRN_EINVAL or GRN_ENOMEM
 */
GRN_API int grn_network_add_wall(grn_network *net, const double point[2],
                                 const double normal[2], size_t *index);

/**
 * Make grain g a fixed grain: it takes forces (readable with
 * grn_sim_body_force()) and never moves unless driven. Its mass still
 * enters laws that use it (e.g. m_eff of Tsuji's law is then the other
 * grain's mass). A contact between two fixed grains or walls is refused by
 * grn_sim_create().
 * @return GRN_OK, GRN_EINVAL or GRN_ERANGE
 */
GRN_API int grn_network_fix_grain(grn_network *net, size_t g);

/** What grain g is: GRN_OK, GRN_EINVAL or GRN_ERANGE. */
GRN_API int grn_network_grain_kind(const grn_network *net, size_t g, grn_grain_kind *kind);

#ifdef __cplusplus
}
#endif

#endif
