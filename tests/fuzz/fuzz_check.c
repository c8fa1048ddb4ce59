/* Reporting broken contracts (fuzz_check.h). */
#include "fuzz_check.h"

#include <granular/status.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char fuzz_not_null[1];

void fuzz_fail(const char *format, ...)
{
    va_list args;
    va_start(args, format);
    fputs("CONTRACT: ", stderr);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
    abort();
}

int fuzz_same_bytes(const void *object, const void *copy, size_t size)
{
    return memcmp(object, copy, size) == 0;
}

void fuzz_expect_status(const char *function, int status, const int *allowed, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (status == allowed[k])
            return;
    fuzz_fail("%s returned undocumented status %d (%s)", function, status,
              grn_status_name(status));
}
