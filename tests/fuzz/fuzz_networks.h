/*
 * Small networks built from fuzzer input: one chain or two (attached, apart
 * or head-on), a Y junction, loose grains joined by contacts, or a long
 * chain of 250 to 300 grains (more than one block of contacts), perhaps
 * with a side chain attached in its middle.
 */
#ifndef FUZZ_NETWORKS_H
#define FUZZ_NETWORKS_H

#include "fuzz_input.h"

#include <granular/granular.h>

/** The largest network fuzz_build_network() builds. */
#define FUZZ_NETWORK_MAX_GRAINS 320

typedef struct fuzz_network {
    grn_network *net;
    int has_y;                   /* the network is a Y junction described by layout */
    grn_yjunction_layout layout;
    size_t n_grains, n_contacts, n_chains, n_regions;
} fuzz_network;

/**
 * Build a network. With sane nonzero, masses and diameters are physically
 * reasonable; otherwise a chain's may be anything fuzz_double() gives.
 * @return 0, or -1 when the library refused the network's first part
 *         (out->net is then NULL)
 */
int fuzz_build_network(fuzz_input *in, fuzz_network *out, int sane);

#endif
