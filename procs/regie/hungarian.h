/* Minimum-cost assignment (Hungarian method with potentials, O(n^2 m)) of
 * n rows to m >= n columns: each row gets its own column, the sum of
 * cost[r][col[r]] is minimal.  Regie: rows = role slots, columns = robots. */
#ifndef REGIE_HUNGARIAN_H
#define REGIE_HUNGARIAN_H

#define HUNGARIAN_MAX 16

/* cost is row-major n x m (n <= m <= HUNGARIAN_MAX); col[r] receives the column
 * of row r.  Returns the total cost. */
double hungarian_solve(int n, int m, const double *cost, int *col);
#endif
