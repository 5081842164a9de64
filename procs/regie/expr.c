/* Recursive-descent compiler and evaluator of expr.h.  Grammar:
 *   cond   := or ('?' cond ':' cond)?
 *   or     := and ('||' and)*        and := cmp ('&&' cmp)*
 *   cmp    := sum (('<'|'<='|'>'|'>='|'=='|'!=') sum)?
 *   sum    := prod (('+'|'-') prod)* prod := unary (('*'|'/') unary)*
 *   unary  := ('-'|'!') unary | atom
 *   atom   := number | name | name '(' cond (',' cond)* ')' | '(' cond ')'
 * A name is a variable, a named constant (the action codes) or pi. */
#include "expr.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OP_CONST, OP_VAR, OP_NEG, OP_NOT, OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_LT, OP_LE, OP_GT, OP_GE, OP_EQ,
    OP_NE, OP_AND, OP_OR, OP_COND, OP_MIN, OP_MAX, OP_ABS, OP_CLAMP, OP_HYPOT, OP_SQRT, OP_ATAN2, OP_SIGN
};

typedef struct {
    expr_node_t n[EXPR_MAX_NODES];
    int count;
} expr_work_t;

typedef struct {
    expr_work_t *e;
    const char *s, *start;
    const expr_vars_t *vars;
    char *err;
    size_t errlen;
    bool failed;
} parser_t;

static void fail(parser_t *p, const char *what)
{
    if (!p->failed)
        snprintf(p->err, p->errlen, "%s at column %d of \"%s\"", what, (int)(p->s - p->start) + 1, p->start);
    p->failed = true;
}

static int node(parser_t *p, int op, int a, int b, int c, double v)
{
    if (p->e->count >= EXPR_MAX_NODES) {
        fail(p, "expression too long");
        return 0;
    }
    p->e->n[p->e->count] = (expr_node_t){(short)op, (short)a, (short)b, (short)c, v};
    return p->e->count++;
}

static void skip(parser_t *p)
{
    while (isspace((unsigned char)*p->s))
        p->s++;
}

static bool eat(parser_t *p, const char *tok)
{
    skip(p);
    size_t n = strlen(tok);
    if (strncmp(p->s, tok, n))
        return false;
    /* '<' must not swallow the first char of '<=' etc. */
    if (n == 1 && strchr("<>=!", tok[0]) && p->s[1] == '=')
        return false;
    if (n == 1 && (tok[0] == '&' || tok[0] == '|'))
        return false;
    p->s += n;
    return true;
}

static int cond(parser_t *p);

static const struct {
    const char *name;
    int op, args;
} funcs[] = {{"min", OP_MIN, 2}, {"max", OP_MAX, 2}, {"abs", OP_ABS, 1}, {"clamp", OP_CLAMP, 3},
             {"hypot", OP_HYPOT, 2}, {"sqrt", OP_SQRT, 1}, {"atan2", OP_ATAN2, 2}, {"sign", OP_SIGN, 1}};

static int call(parser_t *p, const char *name)
{
    for (size_t i = 0; i < sizeof funcs / sizeof funcs[0]; i++) {
        if (strcmp(funcs[i].name, name))
            continue;
        int arg[3] = {0, 0, 0};
        for (int k = 0; k < funcs[i].args; k++) {
            if (k && !eat(p, ","))
                fail(p, "expected ','");
            arg[k] = cond(p);
        }
        if (!eat(p, ")"))
            fail(p, "expected ')' (wrong number of arguments?)");
        return node(p, funcs[i].op, arg[0], arg[1], arg[2], 0);
    }
    fail(p, "unknown function");
    return 0;
}

static int atom(parser_t *p)
{
    skip(p);
    if (eat(p, "(")) {
        int n = cond(p);
        if (!eat(p, ")"))
            fail(p, "expected ')'");
        return n;
    }
    if (isdigit((unsigned char)*p->s) || *p->s == '.') {
        char *end;
        double v = strtod(p->s, &end);
        if (end == p->s || !isfinite(v))
            fail(p, "bad number");
        p->s = end;
        return node(p, OP_CONST, 0, 0, 0, v);
    }
    if (isalpha((unsigned char)*p->s) || *p->s == '_') {
        char name[48];
        size_t n = 0;
        while ((isalnum((unsigned char)*p->s) || *p->s == '_') && n < sizeof name - 1)
            name[n++] = *p->s++;
        name[n] = 0;
        if (eat(p, "("))
            return call(p, name);
        if (!strcmp(name, "pi"))
            return node(p, OP_CONST, 0, 0, 0, M_PI);
        for (int i = 0; i < p->vars->const_count; i++)
            if (!strcmp(p->vars->const_names[i], name))
                return node(p, OP_CONST, 0, 0, 0, p->vars->const_values[i]);
        for (int i = 0; i < p->vars->count; i++)
            if (!strcmp(p->vars->names[i], name))
                return node(p, OP_VAR, 0, 0, 0, i);
        p->s -= n;
        fail(p, "unknown name");
        p->s += n;
        return 0;
    }
    fail(p, *p->s ? "unexpected character" : "unexpected end");
    return 0;
}

static int unary(parser_t *p)
{
    if (eat(p, "-"))
        return node(p, OP_NEG, unary(p), 0, 0, 0);
    if (eat(p, "!"))
        return node(p, OP_NOT, unary(p), 0, 0, 0);
    return atom(p);
}

static int prod(parser_t *p)
{
    int n = unary(p);
    for (;;) {
        if (eat(p, "*"))
            n = node(p, OP_MUL, n, unary(p), 0, 0);
        else if (eat(p, "/"))
            n = node(p, OP_DIV, n, unary(p), 0, 0);
        else
            return n;
    }
}

static int sum(parser_t *p)
{
    int n = prod(p);
    for (;;) {
        if (eat(p, "+"))
            n = node(p, OP_ADD, n, prod(p), 0, 0);
        else if (eat(p, "-"))
            n = node(p, OP_SUB, n, prod(p), 0, 0);
        else
            return n;
    }
}

static int cmp(parser_t *p)
{
    int n = sum(p);
    static const struct {
        const char *tok;
        int op;
    } ops[] = {{"<=", OP_LE}, {">=", OP_GE}, {"==", OP_EQ}, {"!=", OP_NE}, {"<", OP_LT}, {">", OP_GT}};
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
        if (eat(p, ops[i].tok))
            return node(p, ops[i].op, n, sum(p), 0, 0);
    return n;
}

static int and_(parser_t *p)
{
    int n = cmp(p);
    while (eat(p, "&&"))
        n = node(p, OP_AND, n, cmp(p), 0, 0);
    return n;
}

static int or_(parser_t *p)
{
    int n = and_(p);
    while (eat(p, "||"))
        n = node(p, OP_OR, n, and_(p), 0, 0);
    return n;
}

static int cond(parser_t *p)
{
    int n = or_(p);
    if (eat(p, "?")) {
        int a = cond(p);
        if (!eat(p, ":"))
            fail(p, "expected ':'");
        int b = cond(p);
        return node(p, OP_COND, n, a, b, 0);
    }
    return n;
}

int expr_compile(expr_t *e, const char *text, const expr_vars_t *vars, char *err, size_t errlen)
{
    memset(e, 0, sizeof *e);
    expr_work_t work = {.count = 0};
    parser_t p = {&work, text, text, vars, err, errlen, false};
    int root = cond(&p);
    skip(&p);
    if (*p.s)
        fail(&p, "unexpected text");
    if (p.failed)
        return -1;
    e->n = malloc(sizeof(expr_node_t) * (size_t)work.count);
    if (!e->n) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    memcpy(e->n, work.n, sizeof(expr_node_t) * (size_t)work.count);
    e->count = work.count;
    e->root = root;
    return 0;
}

void expr_free(expr_t *e)
{
    free(e->n);
    memset(e, 0, sizeof *e);
}

static double ev(const expr_t *e, int i, const double *v)
{
    const expr_node_t *n = &e->n[i];
    switch (n->op) {
    case OP_CONST: return n->value;
    case OP_VAR: return v[(int)n->value];
    case OP_NEG: return -ev(e, n->a, v);
    case OP_NOT: return ev(e, n->a, v) == 0;
    case OP_ADD: return ev(e, n->a, v) + ev(e, n->b, v);
    case OP_SUB: return ev(e, n->a, v) - ev(e, n->b, v);
    case OP_MUL: return ev(e, n->a, v) * ev(e, n->b, v);
    case OP_DIV: {
        double d = ev(e, n->b, v);
        return d != 0 ? ev(e, n->a, v) / d : 0; /* a play never divides by a zero it did not expect */
    }
    case OP_LT: return ev(e, n->a, v) < ev(e, n->b, v);
    case OP_LE: return ev(e, n->a, v) <= ev(e, n->b, v);
    case OP_GT: return ev(e, n->a, v) > ev(e, n->b, v);
    case OP_GE: return ev(e, n->a, v) >= ev(e, n->b, v);
    case OP_EQ: return ev(e, n->a, v) == ev(e, n->b, v);
    case OP_NE: return ev(e, n->a, v) != ev(e, n->b, v);
    case OP_AND: return ev(e, n->a, v) != 0 && ev(e, n->b, v) != 0;
    case OP_OR: return ev(e, n->a, v) != 0 || ev(e, n->b, v) != 0;
    case OP_COND: return ev(e, n->a, v) != 0 ? ev(e, n->b, v) : ev(e, n->c, v);
    case OP_MIN: return fmin(ev(e, n->a, v), ev(e, n->b, v));
    case OP_MAX: return fmax(ev(e, n->a, v), ev(e, n->b, v));
    case OP_ABS: return fabs(ev(e, n->a, v));
    case OP_CLAMP: return fmax(ev(e, n->b, v), fmin(ev(e, n->c, v), ev(e, n->a, v)));
    case OP_HYPOT: return hypot(ev(e, n->a, v), ev(e, n->b, v));
    case OP_SQRT: return sqrt(fmax(0, ev(e, n->a, v)));
    case OP_ATAN2: return atan2(ev(e, n->a, v), ev(e, n->b, v));
    case OP_SIGN: {
        double x = ev(e, n->a, v);
        return x > 0 ? 1 : x < 0 ? -1 : 0;
    }
    }
    return 0;
}

double expr_eval(const expr_t *e, const double *vals)
{
    if (!e->count)
        return 0;
    double x = ev(e, e->root, vals);
    return isfinite(x) ? x : 0;
}
