/* Checked command-line numbers (xb_opt.h). */
#include "xb_opt.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int xb_parse_double(const char *text, double lo, double hi, double *out)
{
    if (!text || !*text)
        return -1;
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (*end || errno == ERANGE || !isfinite(v) || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

int xb_parse_long(const char *text, long lo, long hi, long *out)
{
    if (!text || !*text)
        return -1;
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (*end || errno == ERANGE || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

int xb_opt_double(const char *prog, const char *option, const char *text, double lo, double hi, double *out)
{
    if (xb_parse_double(text, lo, hi, out) == 0)
        return 0;
    fprintf(stderr, "%s: %s '%s' is not a number in %g..%g\n", prog, option, text ? text : "", lo, hi);
    return -1;
}

int xb_opt_long(const char *prog, const char *option, const char *text, long lo, long hi, long *out)
{
    if (xb_parse_long(text, lo, hi, out) == 0)
        return 0;
    fprintf(stderr, "%s: %s '%s' is not an integer in %ld..%ld\n", prog, option, text ? text : "", lo, hi);
    return -1;
}

int xb_opt_int(const char *prog, const char *option, const char *text, int lo, int hi, int *out)
{
    long v;
    if (xb_opt_long(prog, option, text, lo, hi, &v))
        return -1;
    *out = (int)v;
    return 0;
}
