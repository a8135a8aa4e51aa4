#pragma once
// Minimum-cost assignment (the Hungarian / Kuhn–Munkres method) for marker identity tracking.
// Written by hand: OpenCV 4.6 exposes no assignment solver (its EMD code keeps one private), and
// the problem here is tiny (≤ a few dozen markers) so the O(n²m) potential-based version is plenty.
#include <limits>
#include <vector>

namespace graspkit::analysis {

/// Cost of a pair that must never be matched (outside the gate).
inline constexpr double kInfeasibleCost = std::numeric_limits<double>::infinity();

/// cost[i][j] = cost of giving row i (a track) column j (a detection); rows may outnumber columns
/// or the reverse. Returns, per row, the column it gets or −1 (unmatched, or only infeasible
/// columns were left for it). Minimises the total cost over feasible pairs, with the number of
/// matched feasible pairs maximised first (a feasible pair is never sacrificed to lower the sum).
std::vector<int> SolveAssignment(const std::vector<std::vector<double>>& cost);

}  // namespace graspkit::analysis
