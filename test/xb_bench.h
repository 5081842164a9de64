/* Helpers of the C benchmarks: a monotonic clock in microseconds and one
 * line of median / p99 / max of a sample of times (sorted in place). */
#ifndef XB_BENCH_H
#define XB_BENCH_H
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static inline double xb_bench_now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

static inline int xb_bench_cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static inline void xb_bench_report(const char *what, double *t, int n)
{
    if (n <= 0) {
        printf("%-58s no samples\n", what);
        return;
    }
    qsort(t, (size_t)n, sizeof *t, xb_bench_cmp);
    printf("%-58s n %5d  median %8.2f us  p99 %8.2f us  max %8.2f us\n", what, n, t[n / 2], t[n * 99 / 100],
           t[n - 1]);
}
#endif
