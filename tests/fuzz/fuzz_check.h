/*
 * How the fuzz targets report a broken contract: a message on stderr, then
 * abort(), which libFuzzer records as a crash together with its input.
 */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H

#include <stddef.h>
#include <stdint.h>

/** The entry point libFuzzer calls once per input. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/**
 * A value the library never produces, stored in out-parameters before a
 * call to see whether a failed call wrote them.
 */
#define FUZZ_UNSET 12345.678

/**
 * A non-NULL pointer stored in a constructor's *out before the call: a
 * failed constructor must set it to NULL.
 */
extern char fuzz_not_null[1];
#define FUZZ_NOT_NULL ((void *)fuzz_not_null)

/** Print "CONTRACT: <message>" and abort. */
__attribute__((noreturn, format(printf, 1, 2))) void fuzz_fail(const char *format, ...);

/**
 * Nonzero if the size bytes at object equal those at copy, taken with
 * memcpy() before a call: a failed call must not write its output at all.
 */
int fuzz_same_bytes(const void *object, const void *copy, size_t size);

/** Abort unless status is one of the n codes in allowed. */
void fuzz_expect_status(const char *function, int status, const int *allowed, size_t n);

/** FUZZ_EXPECT("grn_x", rc, GRN_OK, GRN_EINVAL): rc must be one of the codes listed. */
#define FUZZ_EXPECT(function, status, ...)                                               \
    fuzz_expect_status((function), (status), (const int[]){__VA_ARGS__},                 \
                       sizeof((const int[]){__VA_ARGS__}) / sizeof(int))

#endif
