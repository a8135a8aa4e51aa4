#include "graspkit/world/targets.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace graspkit::world {
namespace {
using V2 = Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

Mesh Cylinder(double r, double h, int seg, float albedo) {
  Mesh m = MakeRevolved({V2(r, 0), V2(r, h)}, seg, albedo);
  m.Append(MakeRevolved({V2(r, h), V2(0, h)}, seg, albedo));  // top cap (profile inwards: normal +z)
  return m;
}

Mesh Cup() { return Cylinder(0.04, 0.11, 64, 0.92f); }

Mesh Screw() {
  // Shank along +x: the revolve axis is z, so build along z and rotate.
  Mesh s;
  const float black = 0.08f;
  // Hex head 2 cm long, 2.4 cm across corners: a 6-segment revolve has flat faces; its profile is
  // split into separate strips so the end faces and the flanks have hard edges.
  s.Append(MakeRevolved({V2(0.012, 0), V2(0.012, 0.02)}, 6, black));
  s.Append(MakeRevolved({V2(0, 0.0), V2(0.012, 0.0)}, 6, black));
  s.Append(MakeRevolved({V2(0.012, 0.02), V2(0, 0.02)}, 6, black));
  // Threaded shank 10 cm, radius 6 mm with 1.5 mm thread pitch drawn as ridges.
  std::vector<V2> prof;
  const double pitch = 0.0025;
  for (double z = 0.02; z < 0.12 - 1e-9; z += pitch) {
    prof.emplace_back(0.0055, z);
    prof.emplace_back(0.0065, z + pitch / 2);
  }
  prof.emplace_back(0.0055, 0.12);
  prof.emplace_back(0.0, 0.1215);
  s.Append(MakeRevolved(prof, 24, black));
  Mesh m;
  // Lying on the table: axis along world x, resting on the head's flat (centre 1.04 cm up).
  const Eigen::Isometry3d pose = Eigen::Translation3d(-0.06, 0, 0.0104) * Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
  m.Append(s, pose);
  return m;
}

Mesh FourDots() {
  Mesh m;
  const float black = 0.06f;
  for (const Eigen::Vector3d& p : FourDotCentres()) {
    Mesh d = MakeRevolved({V2(0.012, 0.001), V2(0, 0.001)}, 32, black);
    m.Append(d, Eigen::Translation3d(p.x(), p.y(), 0) * Eigen::Isometry3d::Identity());
  }
  return m;
}

}  // namespace

std::vector<Eigen::Vector3d> FourDotCentres() {
  // Asymmetric layout so that a view fixes all 6 DOF (one dot is farther out).
  return {{0.05, 0.05, 0.001}, {-0.05, 0.05, 0.001}, {-0.05, -0.05, 0.001}, {0.075, -0.06, 0.001}};
}

namespace {

Mesh Teapot() {
  Mesh m;
  const float albedo = 0.85f;
  // Body: squashed sphere-like profile, 16 cm wide, 11 cm high, flat base.
  std::vector<V2> body;
  body.emplace_back(0.0, 0.0);
  for (int i = 0; i <= 16; ++i) {
    const double t = -kPi / 2 + kPi * i / 16.0;
    body.emplace_back(0.055 + 0.025 * std::cos(t) * (i > 0 && i < 16 ? 1.0 : 1.0), 0.055 + 0.055 * std::sin(t));
  }
  body.front() = V2(0.0, 0.0);
  m.Append(MakeRevolved(body, 48, albedo));
  // Lid and knob.
  m.Append(MakeRevolved({V2(0.055, 0.11), V2(0.045, 0.118), V2(0.02, 0.124), V2(0.008, 0.126)}, 48, albedo));
  m.Append(MakeRevolved({V2(0.008, 0.126), V2(0.012, 0.132), V2(0.010, 0.14), V2(0.0, 0.142)}, 24, albedo));
  // Spout: a tapered tube leaving the body at +x, rising at 45 deg.
  Mesh spout = MakeRevolved({V2(0.018, 0.0), V2(0.012, 0.05), V2(0.008, 0.09)}, 20, albedo);
  m.Append(spout, Eigen::Translation3d(0.065, 0, 0.04) * Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitY()) *
                      Eigen::Isometry3d::Identity());
  // Handle: half a torus at -x (circle of radius 7 mm swept over a 4 cm radius).
  std::vector<V2> circle;
  for (int i = 0; i <= 12; ++i) {
    const double t = 2 * kPi * i / 12.0;
    circle.emplace_back(0.035 + 0.007 * std::cos(t), 0.007 * std::sin(t));
  }
  Mesh handle = MakeRevolved(circle, 20, albedo, -kPi / 2, kPi / 2);
  m.Append(handle, Eigen::Translation3d(-0.07, 0, 0.06) * Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity());
  return m;
}

float TableAlbedo(TargetKind k) {
  switch (k) {
    case TargetKind::kCup: return 0.04f;       // black background
    case TargetKind::kScrew: return 0.9f;      // white table
    case TargetKind::kFourDots: return 0.9f;   // white sheet
    case TargetKind::kTeapot: return 0.12f;    // dark table
  }
  return 0.5f;
}
}  // namespace

namespace {
constexpr TargetKind kTargets[] = {TargetKind::kCup, TargetKind::kScrew, TargetKind::kFourDots,
                                   TargetKind::kTeapot};
}  // namespace

const NameList& TargetNames() {
  static const NameList names = NamesOf(kTargets, TargetName);
  return names;
}

TargetKind ParseTargetKind(std::string_view name) {
  for (TargetKind k : kTargets)
    if (name == TargetName(k)) return k;
  throw std::invalid_argument("unknown target '" + std::string(name) + "' (expected " +
                              JoinNames(TargetNames()) + ")");
}

std::string TargetName(TargetKind kind) {
  switch (kind) {
    case TargetKind::kCup: return "cup";
    case TargetKind::kScrew: return "screw";
    case TargetKind::kFourDots: return "four_dots";
    case TargetKind::kTeapot: return "teapot";
  }
  return "?";
}

Mesh MakeTargetMesh(TargetKind kind) {
  switch (kind) {
    case TargetKind::kCup: return Cup();
    case TargetKind::kScrew: return Screw();
    case TargetKind::kFourDots: return FourDots();
    case TargetKind::kTeapot: return Teapot();
  }
  return {};
}

constexpr int kSupersample = 4;

Scene MakeTargetScene(TargetKind kind, const Eigen::Isometry3d& world_T_object) {
  Scene s;
  s.mesh.Append(MakeTargetMesh(kind), world_T_object);
  s.Prepare();
  // The table is a Lambertian plane (normal +z) under a directional light: its image is uniform,
  // so it is drawn as the cleared background rather than as two screen-filling triangles (the
  // same pixels, at a third of the cost). Nothing lies below it that it would have to hide.
  const double lambert = std::max(0.0, s.light.towards_light.normalized().z());
  s.background = static_cast<float>(255.0 * TableAlbedo(kind) * (s.light.ambient + s.light.diffuse * lambert));
  // Area-integrating pixels (4×4 samples each) for the objects seen whole from 40 cm, whose
  // features are sub-pixel moments of their silhouettes; the near-field teapot view, compared by
  // SSD on 40×30 block means, stays point-sampled (its full-frame fill at 16 samples per pixel
  // would exceed the 1 ms frame budget).
  s.supersample = kind == TargetKind::kTeapot ? 1 : kSupersample;
  return s;
}

}  // namespace graspkit::world
