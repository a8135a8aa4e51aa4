#pragma once
// The target objects of the thesis's simulations and experiment, as shaded meshes on a table
// (world z up, table plane z = 0, object frame at its base centre):
//  - cup:       white solid cylinder, 11 cm high, 8 cm diameter, no handle, on black (§2.4.3, §4.2.3);
//  - screw:     12 cm black screw (hex head + threaded shank) lying on a white table (§4.5);
//  - four_dots: four black dots (asymmetric square) on white (§2.4.3, 6-DOF positioning);
//  - teapot:    a teapot-like mesh (body of revolution, lid, knob, spout, handle) (§4.3.2, Fig. 4.12).
#include <string>
#include <string_view>
#include <vector>

#include "graspkit/models/names.hpp"
#include "graspkit/world/render.hpp"

namespace graspkit::world {

enum class TargetKind { kCup, kScrew, kFourDots, kTeapot };

/// Parses one of TargetNames(); throws std::invalid_argument otherwise.
TargetKind ParseTargetKind(std::string_view name);
std::string TargetName(TargetKind kind);
/// The targets' names in the enum's order: cup, screw, four_dots, teapot.
const NameList& TargetNames();

/// The object mesh alone, in its own frame.
Mesh MakeTargetMesh(TargetKind kind);
/// Object placed at world_T_object on a 3 m x 3 m table, light fixed, ready to render.
Scene MakeTargetScene(TargetKind kind, const Eigen::Isometry3d& world_T_object);
/// Centres of the four dots' top faces in the object frame [m] (what the ViSP baseline, which
/// knows the model, uses for the depths of its point features).
std::vector<Eigen::Vector3d> FourDotCentres();

}  // namespace graspkit::world
