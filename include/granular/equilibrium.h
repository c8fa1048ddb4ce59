/**
 * @file equilibrium.h
 * @brief Static equilibrium of a network under its loads, and simulations
 *        started from it.
 *
 * A network at rest under static forces F_g on its free grains (and a body
 * acceleration g_b acting on their masses), held by its walls and fixed
 * grains, is in equilibrium where the net force on every degree of freedom
 * of every free grain vanishes. With u the grains' displacements from their
 * reference positions and U(z) the potential of each contact's law (the
 * elastic part of a damped law: damping does no work at rest), this is a
 * stationary point of the potential energy
 *
 *     Pi(u) = sum_contacts U(z_c(u)) - sum_free (F_g + m_g g_b) . u_g,
 *
 * and a stable equilibrium is a minimum. The overlaps z_c(u) are those of
 * the geometric model (sim.h): linear in u in the axial model, where Pi is
 * convex for laws with dF/dz >= 0; exact distances in the planar model. In
 * the axial model a grain with an axis has one degree of freedom along it
 * (forces across it are taken by the constraint).
 *
 * grn_equilibrium_solve() minimises Pi by Newton's method on the force
 * balance R(u) = -grad Pi = 0 with a Levenberg-Marquardt shift: each step
 * solves (K + mu I) du = R, K = dR/du negated (the stiffness matrix: per
 * contact dF/dz n n^T, plus the geometric term -(F/L)(I - n n^T) of a
 * sphere-sphere contact in the planar model, n the unit normal and L the
 * centre distance), by a banded Cholesky factorisation in the grains'
 * order (O(dofs b^2), b the largest index distance between two dofs that
 * share a contact: O(dofs) for chains, dense for a network whose contacts
 * join far-apart indices). A step is taken when it lowers Pi or halves the
 * largest residual force; mu then shrinks fourfold (to 0: pure Newton,
 * quadratic convergence), otherwise it grows fourfold and the step is
 * tried again. A start where contacts carry no stiffness (Hertz grains
 * barely touching: dF/dz = 0 at z = 0) is thus handled as gradient steps
 * that Newton's take over once contacts close; contacts may open and close
 * on the way.
 *
 * Outcomes:
 * - an equilibrium where K is positive definite: GRN_OK (stable, unique
 *   near by);
 * - no equilibrium: a grain (or a group) whose loads no contact can balance
 *   moves away without bound (its displacement exceeds ten times the size
 *   of the network): GRN_EDOMAIN, report->grain names it;
 * - a zero residual where K is singular (a mechanism: a free grain without
 *   loads or closed contacts, a direction no contact resists) or not
 *   positive definite (an unstable equilibrium, e.g. a straight chain
 *   compressed in the planar model with grains free across it):
 *   GRN_EUNSTABLE, report->grain names a grain of the weak direction;
 * - no convergence in max_iterations: GRN_ENOEVENT.
 *
 * Pure functions of their arguments: no state, safe from any thread.
 */
#ifndef GRANULAR_EQUILIBRIUM_H
#define GRANULAR_EQUILIBRIUM_H

#include <stddef.h>

#include "granular/eigen.h"
#include "granular/export.h"
#include "granular/network.h"
#include "granular/sim.h"
#include "granular/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What loads a network and how it is solved. Start from GRN_EQUILIBRIUM_OPTIONS_INIT. */
typedef struct grn_equilibrium_options {
    size_t struct_size; /**< sizeof(grn_equilibrium_options), set by the INIT macro */
    grn_model model;    /**< the geometric model (sim.h); default GRN_MODEL_AXIAL */
    /** NULL (no point forces) or 2 doubles per grain of the network: the
     * static force on grain g at force[2g], force[2g + 1], N, finite; 0 on
     * fixed grains and walls (which take no loads: grn_sim_set_force()). */
    const double *force;
    /** A body acceleration every free grain feels as m a (gravity:
     * (0, -9.81)), m/s^2, finite; default (0, 0). */
    double body_accel[2];
    /** Converged when the largest net force on a degree of freedom is at
     * most tolerance times the force scale (the largest load or contact
     * force), finite and > 0; default 2e-15 (about 9 eps: round-off). A
     * residual below 1e-8 of the scale that has not halved in 4 iterations
     * also counts as converged (the round-off of the network at hand). */
    double tolerance;
    /** Newton steps tried at most, >= 1; default 500. */
    unsigned max_iterations;
} grn_equilibrium_options;

/** Axial model, no loads, tolerance 2e-15, 500 iterations. */
#define GRN_EQUILIBRIUM_OPTIONS_INIT                                                         \
    {sizeof(grn_equilibrium_options), GRN_MODEL_AXIAL, NULL, {0.0, 0.0}, 2e-15, 500u}

/** How a solve went (filled whatever the outcome). */
typedef struct grn_equilibrium_report {
    unsigned iterations; /**< Newton steps tried */
    double residual;     /**< largest net force on a degree of freedom at the end, N */
    double force_scale;  /**< the largest load or contact force at the end, N */
    /** The grain that escapes (GRN_EDOMAIN) or moves freely along a weak
     * direction (GRN_EUNSTABLE); SIZE_MAX otherwise. */
    size_t grain;
    /** A sentence saying what happened ("" on success). */
    char message[160];
} grn_equilibrium_report;

/**
 * Static equilibrium of a network under the loads of opts, by the method
 * of the file comment, starting from the reference positions (u = 0).
 *
 * @param net     the network (read only); its contacts' laws give the
 *                forces (a damped law's elastic part)
 * @param opts    loads and solver settings; NULL: the defaults (no loads)
 * @param u       receives 2 doubles per grain, the displacements from the
 *                reference positions, m (0 for fixed grains and walls;
 *                along its axis for a grain with one in the axial model);
 *                written only on GRN_OK
 * @param report  NULL, or receives how the solve went
 * @return GRN_OK; GRN_EINVAL (NULL net or u, an empty network, a bad
 *         option, a load on a fixed grain or wall, a contact between two
 *         grains at the same place); GRN_EVERSION (struct_size);
 *         GRN_EDOMAIN (no equilibrium: a grain escapes); GRN_EUNSTABLE (a
 *         mechanism or an unstable equilibrium); GRN_ENOEVENT (not
 *         converged); GRN_ENOMEM
 */
GRN_API int grn_equilibrium_solve(const grn_network *net, const grn_equilibrium_options *opts,
                                  double *u, grn_equilibrium_report *report);

/**
 * Start a simulation of `net` from an equilibrium: its time and state go
 * back to rest (grn_sim_reset()), the loads of opts are set on it
 * (grn_sim_set_force() on every grain with a non-zero force,
 * grn_sim_set_body_force()), every free grain gets the displacement u and
 * zero velocity. The simulation's ledger then counts from this state: its
 * initial energy E_0 is the elastic energy of the static overlaps, and the
 * loads' work is counted from the equilibrium positions. Drives set
 * afterwards (grn_sim_drive()) and pulses run on the precompressed state.
 *
 * @param sim   a simulation created from net, in the model of opts
 * @param net   the network the simulation was made from
 * @param opts  the loads the equilibrium was solved for (NULL: none)
 * @param u     2 doubles per grain, as grn_equilibrium_solve() gives them
 * Loads that other grains had before stay (start from a fresh simulation).
 *
 * @return GRN_OK; GRN_EINVAL (NULL sim, net or u, a grain count or model
 *         that differs from the simulation's, a bad option: the simulation
 *         is left as it was; a displacement off a grain's axis in the axial
 *         model); GRN_EVERSION; GRN_ENOMEM; after a failure while setting
 *         the state the simulation is left reset
 */
GRN_API int grn_equilibrium_start(grn_sim *sim, const grn_network *net,
                                  const grn_equilibrium_options *opts, const double *u);

/**
 * The degrees of freedom of the network's free grains in the model of
 * opts, in the order grn_equilibrium_stiffness() and
 * grn_equilibrium_modes() use: grain by grain in index order, one along
 * its axis for a grain with one in the axial model, else two (x, y).
 *
 * @param net        the network
 * @param opts       NULL (axial model) or options whose model is used
 * @param count      receives the number of dofs n_dof
 * @param grain      NULL or n_dof entries: the grain of each dof
 * @param direction  NULL or 2 n_dof doubles: each dof's unit direction
 * @return GRN_OK, GRN_EINVAL (NULL net or count, a bad option) or
 *         GRN_EVERSION
 */
GRN_API int grn_equilibrium_dofs(const grn_network *net, const grn_equilibrium_options *opts,
                                 size_t *count, size_t *grain, double *direction);

/**
 * The stiffness matrix of the network at the displacements u: the
 * linearisation K = -dR/du of the contact forces on the free dofs
 * (grn_equilibrium_dofs()), per contact of normal n, force F and
 * stiffness dF/dz (a damped law's elastic part)
 *
 *     S = (dF/dz) n n^T - (F / L) (I - n n^T)
 *
 * between its grains (+S on the diagonal blocks, -S off them), the second
 * term (the rotation of the normal; L the centre distance) only for
 * sphere-sphere contacts of the planar model. At an equilibrium the small
 * motions obey M u'' = -K u. Loads do not enter (they are constant).
 *
 * @param net   the network
 * @param opts  NULL (axial model) or options whose model is used
 * @param u     2 doubles per grain: displacements from the reference
 *              positions, m, finite (as grn_equilibrium_solve() gives;
 *              read only for free grains, projected on their dofs)
 * @param K     receives n_dof * n_dof doubles, row-major, N/m, exactly
 *              symmetric
 * @return GRN_OK, GRN_EINVAL (NULL, a bad option, a non-finite u, a
 *         contact grn_equilibrium_solve() refuses), GRN_EVERSION or
 *         GRN_ENOMEM
 */
GRN_API int grn_equilibrium_stiffness(const grn_network *net, const grn_equilibrium_options *opts,
                                      const double *u, double *K);

/**
 * Normal modes of the network about the displacements u (an equilibrium):
 * the n_dof solutions of K x = omega^2 M x, K from
 * grn_equilibrium_stiffness() and M the diagonal of the dofs' grain
 * masses, by the dense symmetric eigensolver (grn_eigen_dense(): about
 * 2 n^3 operations without shapes, 10 n^3 with; a 2000-dof network in
 * seconds, a few thousand dofs at most). Frequencies ascend; a negative
 * omega^2 (an unstable direction) gives omega = -sqrt(-omega^2), and a
 * mechanism omega = 0 within round-off of ||M^(-1/2) K M^(-1/2)||.
 *
 * @param net, opts, u  as grn_equilibrium_stiffness()
 * @param omega   receives n_dof angular frequencies, rad/s
 * @param shapes  NULL or n_dof * n_dof doubles: mode j at shapes + j n_dof,
 *                M-orthonormal (units kg^(-1/2)), in dof coordinates
 * @return as grn_equilibrium_stiffness(); also GRN_EDOMAIN (a network
 *         without free dofs) and GRN_EUNSTABLE (the eigensolver did not
 *         converge)
 */
GRN_API int grn_equilibrium_modes(const grn_network *net, const grn_equilibrium_options *opts,
                                  const double *u, double *omega, double *shapes);

#ifdef __cplusplus
}
#endif

#endif
