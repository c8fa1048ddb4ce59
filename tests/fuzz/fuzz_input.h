/*
 * Reading a fuzzer's input bytes as the values the targets pass to the
 * library. Reads past the end give zeros, so every input is complete.
 */
#ifndef FUZZ_INPUT_H
#define FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>

typedef struct fuzz_input {
    const uint8_t *data;
    size_t size;
    size_t pos;
} fuzz_input;

/** Nonzero while unread bytes are left. */
int fuzz_has_more(const fuzz_input *in);

/** The next byte, or 0 past the end. */
uint8_t fuzz_byte(fuzz_input *in);

/** The next two bytes, little-endian. */
uint16_t fuzz_u16(fuzz_input *in);

/** The next eight bytes, little-endian. */
uint64_t fuzz_u64(fuzz_input *in);

/**
 * Any double: zeros, NaN, infinities, the extremes, a subnormal, raw bits,
 * or the typical value scaled by a mantissa and a power of ten.
 */
double fuzz_double(fuzz_input *in, double typical);

/** Mostly typical * [0.5, 2], sometimes anything fuzz_double() gives. */
double fuzz_near(fuzz_input *in, double typical);

/**
 * An index for a table of n entries: mostly in [0, n + 1] (so one past the
 * end and beyond are tried), sometimes n, SIZE_MAX or SIZE_MAX / 4 + 1.
 */
size_t fuzz_index(fuzz_input *in, size_t n);

#endif
