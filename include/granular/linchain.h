/**
 * @file linchain.h
 * @brief Linear chains: grains joined by springs and dashpots, their normal
 *        modes and their steady response to a harmonic drive.
 *
 * A precompressed chain of Hertz grains moves, for displacements small next
 * to the static overlaps, like masses joined by linear springs: a contact
 * carrying the static force F0 has the stiffness dF/dz at its static
 * overlap z0 = (F0 / k)^(2/3),
 *
 *     K2 = (3/2) k z0^(1/2) = (3/2) k^(2/3) F0^(1/3)
 *
 * (grn_linchain_hertz_stiffness(); docs/precompressed.md). A grn_linchain
 * describes such a chain: n grains of masses m_i (kg) on a line, spring
 * K_i (N/m) and dashpot c_i (N s/m) in parallel between grains i and
 * i + 1, and at each end an optional spring and dashpot to a fixed wall.
 * With u_i the displacement of grain i from rest,
 *
 *     m_i u_i'' = K_i (u_i+1 - u_i) - K_i-1 (u_i - u_i-1)
 *               + c_i (u_i+1' - u_i') - c_i-1 (u_i' - u_i-1') + f_i(t),
 *
 * where at the ends the walls' springs act on u_0 and u_n-1 alone
 * (u_-1 = u_n = 0). A fixed grain is a wall: a chain "grain 0 fixed,
 * grains 1..N free" is the chain of the N free grains with the wall spring
 * K at its first end.
 *
 * The structs are read only during a call; their arrays are the caller's.
 * Every function is pure: no state, safe from any thread; outputs are
 * written only on success.
 */
#ifndef GRANULAR_LINCHAIN_H
#define GRANULAR_LINCHAIN_H

#include <stddef.h>

#include "granular/export.h"
#include "granular/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A linear chain. Start from GRN_LINCHAIN_INIT. */
typedef struct grn_linchain {
    size_t struct_size;       /**< sizeof(grn_linchain), set by the INIT macro */
    size_t n;                 /**< grains, >= 1 */
    const double *mass;       /**< n masses, kg, finite and > 0 */
    /** n - 1 spring constants, N/m, finite and >= 0: stiffness[i] joins
     * grains i and i + 1 (0: an open contact). NULL only when n = 1. */
    const double *stiffness;
    /** NULL (no dashpots) or n - 1 dashpot constants, N s/m, finite and
     * >= 0, in parallel with the springs. */
    const double *damping;
    /** Springs from grain 0 to a wall before it ([0]) and from grain n - 1
     * to a wall after it ([1]), N/m, finite and >= 0 (0: a free end). */
    double wall_stiffness[2];
    /** Dashpots in parallel with the wall springs, N s/m, finite and >= 0. */
    double wall_damping[2];
} grn_linchain;

/** No grains, free ends, no dashpots. */
#define GRN_LINCHAIN_INIT {sizeof(grn_linchain), 0u, NULL, NULL, NULL, {0.0, 0.0}, {0.0, 0.0}}

/** What drives a chain harmonically at the angular frequency omega. */
typedef enum grn_linchain_drive {
    /** The grain's displacement is prescribed, u_g(t) = A cos(omega t) (m):
     * a driver moves it, whatever its mass; the others respond. */
    GRN_LINCHAIN_DISPLACEMENT = 0,
    /** A force f_g(t) = A cos(omega t) (N) acts on the grain. */
    GRN_LINCHAIN_FORCE = 1
} grn_linchain_drive;

/**
 * The linear stiffness of a Hertz contact F = k z^(3/2) carrying the static
 * force f0: K2 = (3/2) k^(2/3) f0^(1/3), N/m (0 for f0 = 0: an unloaded
 * contact has no linear stiffness).
 * @param k    Hertz constant, N/m^(3/2), finite and > 0
 * @param f0   static force, N, finite and >= 0
 * @param k2   receives K2
 * @return GRN_OK, GRN_EINVAL (NULL, NaN or infinite) or GRN_EDOMAIN
 *         (k <= 0, f0 < 0, or K2 overflows)
 */
GRN_API int grn_linchain_hertz_stiffness(double k, double f0, double *k2);

/**
 * Normal modes first .. first + count - 1 of the undamped chain (its
 * dashpots are ignored), in increasing frequency: the solutions
 * u(t) = x cos(omega t) of K x = omega^2 M x, K the tridiagonal stiffness
 * matrix. Frequencies come from the tridiagonal eigensolver without
 * vectors, O(n^2) for any count (a 10^4-grain chain in about half a
 * second, bench_modes); shapes by inverse iteration, O(n) each
 * (grn_eigen_tridiagonal_vectors(); ask for nearly equal frequencies in one
 * call). omega_j^2 is accurate to a small multiple of n eps omega_max^2:
 * the lowest modes of a long chain lose relative accuracy as
 * n eps (omega_max / omega_j)^2 (docs/precompressed.md).
 *
 * @param chain   the chain
 * @param first   index of the first mode wanted (0: the lowest)
 * @param count   modes wanted, >= 1, first + count <= n
 * @param omega   receives count angular frequencies, rad/s (a round-off
 *                negative omega^2 of a chain free at both ends counts as 0)
 * @param shapes  NULL or count * n doubles: mode first + j at shapes + j * n,
 *                normalised to sum_i m_i x_i^2 = 1 (units kg^(-1/2)), its
 *                component of largest magnitude positive
 * @return GRN_OK; GRN_EINVAL (NULL chain, mass or omega, NULL stiffness
 *         with n > 1, n = 0, count = 0, a NaN or infinite value);
 *         GRN_EVERSION (struct_size); GRN_EDOMAIN (a mass <= 0, a spring or
 *         dashpot < 0, or the scaled matrix overflows); GRN_ERANGE
 *         (first + count > n); GRN_ENOMEM; GRN_EUNSTABLE (as
 *         grn_eigen_tridiagonal())
 */
GRN_API int grn_linchain_modes(const grn_linchain *chain, size_t first, size_t count,
                               double *omega, double *shapes);

/**
 * Steady response to a harmonic drive at the angular frequency omega: the
 * complex amplitudes U_i with u_i(t) = Re(U_i e^(i omega t))
 * = |U_i| cos(omega t + arg U_i), from the tridiagonal complex system
 *
 *     (K - omega^2 M + i omega C) U = F,
 *
 * C the damping matrix (built like K from the dashpots), solved by
 * Gaussian elimination with partial pivoting, O(n). A displacement drive
 * at grain g fixes U_g = A and moves its couplings to the right-hand side;
 * a force drive sets F_g = A. Phases are measured from the drive's
 * (a drive A sin(omega t) shifts every phase by -pi/2). Amplitude
 * |U_i| = hypot(re, im), phase arg U_i = atan2(im, re).
 *
 * Below the cutoff omega_c = 2 sqrt(K / m) of a monatomic chain waves pass;
 * above it the amplitude falls by e^(-kappa) per grain,
 * kappa = 2 arccosh(omega / omega_c) (docs/precompressed.md).
 *
 * @param chain      the chain
 * @param omega      angular frequency, rad/s, finite and >= 0
 * @param drive      GRN_LINCHAIN_DISPLACEMENT or GRN_LINCHAIN_FORCE
 * @param grain      driven grain, < n
 * @param amplitude  A, m or N, finite
 * @param re, im     receive n doubles each: Re U_i and Im U_i, m
 * @return GRN_OK; GRN_EINVAL (NULL, an unknown drive, NaN or infinite
 *         arguments, as grn_linchain_modes() for the chain); GRN_EVERSION;
 *         GRN_EDOMAIN (invalid chain values as grn_linchain_modes(),
 *         omega < 0, or omega a resonance of the undamped system: the
 *         system is singular or its solution not finite); GRN_ERANGE
 *         (grain >= n); GRN_ENOMEM
 */
GRN_API int grn_linchain_response(const grn_linchain *chain, double omega,
                                  grn_linchain_drive drive, size_t grain, double amplitude,
                                  double *re, double *im);

/**
 * How wrong grn_linchain_response() is for a chain of precompressed Hertz
 * contacts driven at a finite amplitude: an estimate of the relative error
 * of its amplitudes, from the strain the drive makes. With U the linear
 * response, the strain of a spring is |Delta U_c| / delta_c, delta_c the
 * contact's static overlap (|U_i - U_i-1| between grains, |U_0| and
 * |U_n-1| for the wall springs), and eps its largest value. Expanding
 * F = k z^(3/2) about delta_c, the quadratic term makes the contact's mean
 * overlap shrink by eps^2 delta_c / 8 under the fixed static load (which
 * softens it by eps^2 / 16) and the cubic term softens it by eps^2 / 32
 * more: every spring acts as K (1 - (3/32) eps^2). The estimate is what
 * that does to the response,
 *
 *     E = (3/32) eps^2 S,   S = max_i |U_i(K (1 + h)) - U_i(K)| / (h max_i |U_i|),
 *
 * S the sensitivity of the response to a uniform change of the springs
 * (from a second solve, h = 1e-6: large near a resonance). The second
 * harmonic (of relative size eps / 4 in the traces) and its mixing back
 * to the drive frequency, of the same order eps^2, are not counted: E is
 * an estimate, not a bound (docs/precompressed.md compares it with driven
 * runs). Contacts open when eps reaches 1: there the linear answer is void.
 *
 * @param chain, omega, drive, grain, amplitude  as grn_linchain_response()
 * @param overlap   n + 1 static overlaps, m: overlap[0] of the wall spring
 *                  before grain 0, overlap[i] (1 <= i <= n - 1) of the
 *                  spring between grains i - 1 and i, overlap[n] of the
 *                  wall spring after grain n - 1; finite and > 0 where the
 *                  spring is > 0 (read only there)
 * @param strain    receives eps (may be NULL)
 * @param estimate  receives E (may be NULL)
 * @return as grn_linchain_response(); also GRN_EINVAL for a NULL overlap
 *         or a NaN or infinite one where read, GRN_EDOMAIN for one <= 0
 *         there
 */
GRN_API int grn_linchain_nonlinear_error(const grn_linchain *chain, double omega,
                                         grn_linchain_drive drive, size_t grain,
                                         double amplitude, const double *overlap,
                                         double *strain, double *estimate);

#ifdef __cplusplus
}
#endif

#endif
