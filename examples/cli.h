/*
 * The command-line conventions of the example programs (examples/) and the
 * benchmarks (bench/), written once (README.md, "Command lines"):
 *
 * - --help (or -h) prints the help on stdout and exits 0. The help starts
 *   with the usage line(s) ("usage: PROG ..."), then one line saying what
 *   the program does, then paragraphs and sections ("Options:" with one
 *   "  --option VALUE   what it does" line each, "Exit status:"), the form
 *   that cmake/help_to_man.cmake turns into the program's man page.
 * - A bad command line is refused with exit status 2 and one message on
 *   stderr that names the argument, the value given and the rule it breaks,
 *   e.g. "ydiode: --n '0': grains per chain must be ...", nothing on stdout.
 * - A run that fails exits 1 with a message on stderr saying what failed.
 *
 * Header-only (static inline), libc only, for the programs' own use.
 */
#ifndef GRN_EXAMPLES_CLI_H
#define GRN_EXAMPLES_CLI_H

#include <math.h> /* isfinite (a macro: no libm needed) */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Exit statuses. */
#define CLI_EXIT_OK 0     /* done, also after --help */
#define CLI_EXIT_FAILED 1 /* a run failed */
#define CLI_EXIT_USAGE 2  /* bad command line */

/* The "Exit status:" section every program's help ends with. */
#define CLI_HELP_EXIT_STATUS                                                                 \
    "Exit status:\n"                                                                         \
    "  0   done (also after --help)\n"                                                       \
    "  1   a run failed (a message on stderr says what failed)\n"                            \
    "  2   bad command line (a message on stderr names the argument, its value and the rule)\n"

#if defined(__MINGW32__) /* C99 formats (%zu): the programs build with __USE_MINGW_ANSI_STDIO */
#define CLI_PRINTF(f, a) __attribute__((format(gnu_printf, f, a)))
#elif defined(__GNUC__) || defined(__clang__)
#define CLI_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define CLI_PRINTF(f, a)
#endif

/* Whether arg asks for the help. */
static inline int cli_is_help(const char *arg)
{
    return strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0;
}

/* "PROG: MESSAGE" and a pointer to --help on stderr; returns CLI_EXIT_USAGE. */
static inline int cli_refuse(const char *prog, const char *fmt, ...) CLI_PRINTF(2, 3);
static inline int cli_refuse(const char *prog, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s: ", prog);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n%s: '%s --help' lists the options\n", prog, prog);
    return CLI_EXIT_USAGE;
}

/* "PROG: OPT 'VALUE': RULE" (a value that breaks its option's rule). */
static inline int cli_bad_value(const char *prog, const char *opt, const char *value,
                                const char *rule)
{
    return cli_refuse(prog, "%s '%s': %s", opt, value, rule);
}

/* An option without its value: "PROG: OPT needs a value: RULE". */
static inline int cli_missing_value(const char *prog, const char *opt, const char *rule)
{
    return cli_refuse(prog, "%s needs a value: %s", opt, rule);
}

/* An argument that is no option of the program. */
static inline int cli_unknown(const char *prog, const char *arg)
{
    if (strncmp(arg, "-", 1) == 0)
        return cli_refuse(prog, "unknown option '%s'", arg);
    return cli_refuse(prog, "unexpected argument '%s'", arg);
}

/* A finite number (the whole of s); 0, or -1. */
static inline int cli_number(const char *s, double *out)
{
    char *end;
    double x = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(x))
        return -1;
    *out = x;
    return 0;
}

/* A finite number > 0. */
static inline int cli_positive(const char *s, double *out)
{
    double x;
    if (cli_number(s, &x) != 0 || !(x > 0.0))
        return -1;
    *out = x;
    return 0;
}

/* Option opt's value val as a finite number > 0 into *out: 0, or the
 * usage status with the message naming opt, val and the rule. */
static inline int cli_positive_option(const char *prog, const char *opt, const char *val,
                                      const char *rule, double *out)
{
    if (!val)
        return cli_missing_value(prog, opt, rule);
    if (cli_positive(val, out) != 0)
        return cli_bad_value(prog, opt, val, rule);
    return 0;
}

/* A whole number in [lo, hi] (|lo|, |hi| < 2^63), written in decimal or as
 * a float that is one (1e6). */
static inline int cli_whole(const char *s, double lo, double hi, double *out)
{
    double x;
    if (cli_number(s, &x) != 0 || x < lo || x > hi || x != (double)(long long)x)
        return -1;
    *out = x;
    return 0;
}

/* A comma-separated list of at most max whole numbers in [lo, hi]; the
 * count, or -1. */
static inline int cli_whole_list(const char *s, double lo, double hi, size_t *out, int max)
{
    char item[64];
    int count = 0;
    for (const char *p = s;; count++) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        double x;
        if (count == max || len == 0 || len >= sizeof item)
            return -1;
        memcpy(item, p, len);
        item[len] = '\0';
        if (cli_whole(item, lo, hi, &x) != 0)
            return -1;
        out[count] = (size_t)x;
        if (!comma)
            return count + 1;
        p = comma + 1;
    }
}

#endif
