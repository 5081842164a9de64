/* libFuzzer target: any text through the play files' expression compiler;
 * what compiles is evaluated on extreme variable values. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "expr.h"
#include "regie_vars.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char text[512];
    size_t n = size < sizeof text - 1 ? size : sizeof text - 1;
    memcpy(text, data, n);
    text[n] = 0;
    expr_t e;
    char err[256];
    if (expr_compile(&e, text, &regie_vars, err, sizeof err) == 0) {
        double vals[V_COUNT];
        const double probe[] = {0, 1, -1, 1e308, -1e308, NAN, INFINITY};
        for (size_t p = 0; p < sizeof probe / sizeof probe[0]; p++) {
            for (int i = 0; i < V_COUNT; i++)
                vals[i] = probe[(p + (size_t)i) % (sizeof probe / sizeof probe[0])];
            double v = expr_eval(&e, vals);
            if (!isfinite(v))
                abort(); /* expr_eval promises a finite value */
        }
        expr_free(&e);
    }
    return 0;
}
