/* Checked numbers from the command line (DESIGN.md §7).  atoi("abc") is 0
 * and atof("1e3x") is 1000: a typo would silently command robot 0 or run at
 * a rate nobody asked for.  Each function takes the whole text as one
 * number within [lo, hi] or prints one line naming the program, the option
 * and the range ("vision: --camera-id 'abc' is not an integer in 0..32767")
 * and returns -1; the caller exits with status 1.  Host only, C11. */
#ifndef XB_OPT_H
#define XB_OPT_H

#ifdef __cplusplus
extern "C" {
#endif

int xb_opt_double(const char *prog, const char *option, const char *text, double lo, double hi, double *out);
int xb_opt_long(const char *prog, const char *option, const char *text, long lo, long hi, long *out);
int xb_opt_int(const char *prog, const char *option, const char *text, int lo, int hi, int *out);

/* The same without printing: 0, or -1 when text is not one number in range. */
int xb_parse_double(const char *text, double lo, double hi, double *out);
int xb_parse_long(const char *text, long lo, long hi, long *out);

#ifdef __cplusplus
}
#endif
#endif
