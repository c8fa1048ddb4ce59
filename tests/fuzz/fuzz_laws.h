/* Force laws built from fuzzer input. */
#ifndef FUZZ_LAWS_H
#define FUZZ_LAWS_H

#include "fuzz_input.h"

#include <granular/granular.h>

/**
 * Any law a caller could hand the library: built by the constructors from
 * fuzzed parameters, or filled by hand with a NULL type, a type of an
 * unknown ABI version or unchecked parameters.
 * @return the constructor's status, GRN_OK for a law filled by hand
 */
int fuzz_any_law(fuzz_input *in, grn_force_law *law);

/** A valid law with physically reasonable parameters: Hertz, power or linear. */
void fuzz_sane_law(fuzz_input *in, grn_force_law *law);

#endif
