/* The shortest-augmenting-path form of the Hungarian method: rows are added
 * one at a time; for each, Dijkstra-like growth over columns with reduced
 * costs (cost - u[row] - v[col]) finds the cheapest augmenting path, and the
 * potentials keep every reduced cost >= 0. */
#include "hungarian.h"

#include <math.h>
#include <stdbool.h>

double hungarian_solve(int n, int m, const double *cost, int *col)
{
    /* 1-based work arrays; column 0 is the virtual start */
    double u[HUNGARIAN_MAX + 1] = {0}, v[HUNGARIAN_MAX + 1] = {0};
    int owner[HUNGARIAN_MAX + 1] = {0}, way[HUNGARIAN_MAX + 1] = {0};
    for (int row = 1; row <= n; row++) {
        owner[0] = row;
        int j0 = 0;
        double minv[HUNGARIAN_MAX + 1];
        bool used[HUNGARIAN_MAX + 1] = {false};
        for (int j = 0; j <= m; j++)
            minv[j] = INFINITY;
        do {
            used[j0] = true;
            int i0 = owner[j0], j1 = 0;
            double delta = INFINITY;
            for (int j = 1; j <= m; j++) {
                if (used[j])
                    continue;
                double cur = cost[(i0 - 1) * m + (j - 1)] - u[i0] - v[j];
                if (cur < minv[j])
                    minv[j] = cur, way[j] = j0;
                if (minv[j] < delta)
                    delta = minv[j], j1 = j;
            }
            for (int j = 0; j <= m; j++) {
                if (used[j])
                    u[owner[j]] += delta, v[j] -= delta;
                else
                    minv[j] -= delta;
            }
            j0 = j1;
        } while (owner[j0] != 0);
        do { /* flip the augmenting path */
            int j1 = way[j0];
            owner[j0] = owner[j1];
            j0 = j1;
        } while (j0);
    }
    double total = 0;
    for (int j = 1; j <= m; j++)
        if (owner[j]) {
            col[owner[j] - 1] = j - 1;
            total += cost[(owner[j] - 1) * m + (j - 1)];
        }
    return total;
}
