#pragma once
// A plain-C++ door to ViSP's control law. ViSP 3.5's headers are not valid C++20 (constructors
// spelled vpArray2D<Type>()), so visp_law.cpp alone is compiled as C++17 and nothing of ViSP
// leaks into the rest of the (C++20) code.
#include <vector>

namespace graspkit::world::visp_law {

/// One step of vpServo's eye-in-hand joint-space law (EYEINHAND_L_cVe_eJe, interaction matrix
/// at the current features, pseudo-inverse): q̇ = −λ (L cVe eJe)⁺ (s − s*), with point features
/// (x, y) in normalised coordinates and their depths Z [m]; `camera_jacobian` is 6 × k row-major
/// (camera twist [v; ω] in the camera frame per joint rate). Returns q̇ (k entries).
std::vector<double> JointVelocity(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                                  const std::vector<double>& xd, const std::vector<double>& yd, const std::vector<double>& zd,
                                  const std::vector<double>& camera_jacobian, int joints, double lambda);

}  // namespace graspkit::world::visp_law
