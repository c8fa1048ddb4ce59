/*
 * The formulas a Y measurement rests on, fuzzed for fuzz_scene: the
 * quasi-particle theory (quasiparticle.h) and the step-size advice
 * (stepsize.h).
 */
#ifndef FUZZ_THEORY_H
#define FUZZ_THEORY_H

#include "fuzz_input.h"

/**
 * Mass factor, collision transfer, gamma_T and gamma_R, evaluate: documented
 * statuses, nothing written on failure, results in their documented ranges,
 * T(beta) = T(1/beta) and gamma_T + gamma_R = 1; star partitions
 * (grn_quasiparticle_star_partition()): shares in [0, 1] summing to 1 and
 * mirror images (angles negated) giving the same shares.
 */
void fuzz_quasiparticle(fuzz_input *in);

/**
 * Step-size models, advice, stability limits and time units: documented
 * statuses, nothing written on failure, sensible models, and advice within
 * the model's range and error target.
 */
void fuzz_stepsize(fuzz_input *in);

#endif
