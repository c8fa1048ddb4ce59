/**
 * @file granular.h
 * @brief libgranular: solitary waves in chains and networks of Hertz spheres.
 *
 * Umbrella header; include this one. See docs/api.md for a tour.
 *
 * Units, in every header: SI (kg, m, s, m/s, J, N/m^1.5 for a Hertz
 * constant). A quantity in any other unit carries it in its name: angles
 * are alpha_deg (degrees: the Y builder and sweeps) or alpha_rad (radians:
 * the quasi-particle theory), times in the time unit tau end in _tau, and
 * ratios name what they are over (junction_disp_over_d).
 */
#ifndef GRANULAR_GRANULAR_H
#define GRANULAR_GRANULAR_H

#include "granular/version.h"
#include "granular/status.h"
#include "granular/force.h"
#include "granular/material.h"
#include "granular/network.h"
#include "granular/chain.h"
#include "granular/integrator.h"
#include "granular/sim.h"
#include "granular/probe.h"
#include "granular/quasiparticle.h"
#include "granular/yjunction.h"
#include "granular/junction.h"
#include "granular/scene.h"
#include "granular/stepsize.h"
#include "granular/sweep.h"
#include "granular/transmission.h"
#include "granular/restitution.h"
#include "granular/eigen.h"
#include "granular/bands.h"
#include "granular/spectrum.h"
#include "granular/linchain.h"
#include "granular/equilibrium.h"
#include "granular/solitary.h"

#endif
