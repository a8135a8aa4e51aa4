#include "graspkit/analysis/assignment.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace graspkit::analysis {

namespace {
// Kuhn–Munkres with row/column potentials for an n×m matrix with n ≤ m (every row gets a column).
// a is 1-based internally: a[i][j], i in 1..n, j in 1..m.
std::vector<int> SolveRectangular(const std::vector<std::vector<double>>& a, int n, int m) {
  const double inf = std::numeric_limits<double>::max();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] != 0) row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}
}  // namespace

std::vector<int> SolveAssignment(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  if (rows == 0) return {};
  const int cols = static_cast<int>(cost[0].size());
  std::vector<int> result(rows, -1);
  if (cols == 0) return result;
  // Infeasible pairs get a cost larger than any sum of feasible ones, so the solver first
  // maximises the number of feasible matches, then minimises their total; they are dropped after.
  double finite_max = 0.0;
  for (const auto& r : cost) {
    assert(static_cast<int>(r.size()) == cols);
    for (double c : r)
      if (std::isfinite(c)) finite_max = std::max(finite_max, std::abs(c));
  }
  const double big = (finite_max + 1.0) * (std::min(rows, cols) + 1) * 2.0;
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows, m = transpose ? rows : cols;
  std::vector<std::vector<double>> a(n, std::vector<double>(m));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double c = std::isfinite(cost[i][j]) ? cost[i][j] : big;
      if (transpose)
        a[j][i] = c;
      else
        a[i][j] = c;
    }
  const auto match = SolveRectangular(a, n, m);
  for (int k = 0; k < n; ++k) {
    const int r = transpose ? match[k] : k;
    const int c = transpose ? k : match[k];
    if (r >= 0 && c >= 0 && std::isfinite(cost[r][c])) result[r] = c;
  }
  return result;
}

}  // namespace graspkit::analysis
