/* The small expression language of play and strategy files: numbers,
 * variables of the regie's world (regie_vars.h), + - * /, comparisons,
 * && || !, a ? b : c, and min max abs clamp hypot sqrt atan2 sign.
 * Compiled once when a file is loaded (unknown names and syntax errors are
 * reported there with the column), evaluated each cycle without allocation.
 * Truth is a value != 0; comparisons give 1 or 0. */
#ifndef REGIE_EXPR_H
#define REGIE_EXPR_H
#include <stdbool.h>
#include <stddef.h>

#define EXPR_MAX_NODES 96

typedef struct {
    short op, a, b, c;   /* operator and child node indices */
    double value;        /* constant, or variable index */
} expr_node_t;

typedef struct {
    expr_node_t *n;      /* allocated by expr_compile, freed by expr_free */
    int count, root;     /* count 0 = no expression */
} expr_t;

/* Names of the variables an expression may use (index = position in vals[])
 * and of named constants. */
typedef struct {
    const char *const *names;
    int count;
    const char *const *const_names;
    const double *const_values;
    int const_count;
} expr_vars_t;

/* Compiles text; 0, or -1 with the reason (and column) in err. */
int expr_compile(expr_t *e, const char *text, const expr_vars_t *vars, char *err, size_t errlen);
double expr_eval(const expr_t *e, const double *vals);
void expr_free(expr_t *e);
static inline bool expr_defined(const expr_t *e) { return e->count > 0; }
#endif
