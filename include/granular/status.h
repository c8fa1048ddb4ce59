/**
 * @file status.h
 * @brief Status codes returned by every fallible libgranular function.
 *
 * All codes come from the single X-macro list GRN_STATUS_LIST: GRN_OK is 0,
 * every error is negative. Functions return a status and deliver results
 * through out-parameters; on error, the objects they were given are left as
 * they were and keep a message describing the failure (see the
 * `*_last_error` function of each object). Functions that take their object
 * as const (getters, probes' energy functions) record no message: they never
 * write to it, so several threads may call them on one object at once.
 */
#ifndef GRANULAR_STATUS_H
#define GRANULAR_STATUS_H

#include "granular/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Marks a printf-like function so that compilers check its arguments. */
#if defined(__MINGW32__)
#define GRN_PRINTF_LIKE(fmt, args) __attribute__((format(gnu_printf, fmt, args)))
#elif defined(__GNUC__) || defined(__clang__)
#define GRN_PRINTF_LIKE(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define GRN_PRINTF_LIKE(fmt, args)
#endif

/** X(name, value, description) for every status code. */
#define GRN_STATUS_LIST(X)                                                     \
    X(GRN_OK, 0, "success")                                                    \
    X(GRN_EINVAL, -1, "invalid argument")                                      \
    X(GRN_ENOMEM, -2, "out of memory")                                         \
    X(GRN_ERANGE, -3, "index out of range")                                    \
    X(GRN_EUNSTABLE, -4, "unstable or non-finite state")                       \
    X(GRN_EVERSION, -5, "version or struct size mismatch")                     \
    X(GRN_EDOMAIN, -6, "argument outside the domain of the formula")           \
    X(GRN_ENOTFOUND, -7, "no such name")                                       \
    X(GRN_ENOEVENT, -8, "event not reached before the time limit")             \
    X(GRN_ESTATE, -9, "operation not valid in the object's current state")     \
    X(GRN_EUNSUPPORTED, -10, "combination not supported")

/** Status codes. */
typedef enum grn_status {
/* NOLINTNEXTLINE(bugprone-macro-parentheses): expands to enumerators */
#define GRN_STATUS_ENUM_(name, value, text) name = value,
    GRN_STATUS_LIST(GRN_STATUS_ENUM_)
#undef GRN_STATUS_ENUM_
    GRN_STATUS_END_ = 1 /**< not a status; keeps the list's trailing comma legal */
} grn_status;

/**
 * Human-readable description of a status code.
 * @return a static string; "unknown status" for a value not in the list.
 */
GRN_API const char *grn_strerror(int status);

/**
 * The enumerator's name of a status code, e.g. "GRN_EINVAL".
 * @return a static string; "GRN_UNKNOWN" for a value not in the list.
 */
GRN_API const char *grn_status_name(int status);

#ifdef __cplusplus
}
#endif

#endif
