#pragma once
// A small z-buffered triangle rasterizer for grey-level eye-in-hand images.
//
// Why our own and not OSMesa: the scenes are a few thousand triangles, static, Lambert-shaded
// with one fixed light, so the per-vertex shading is computed once per scene and a frame is only
// "transform, clip, fill with depth test". That fits in well under a millisecond at 320x240 on
// one core, is bit-for-bit deterministic, and needs no GL context or extra package (OSMesa would
// add libosmesa6-dev and a software GL pipeline whose per-frame overhead alone is of that order).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace graspkit::world {

/// Pinhole camera: u = fx x/z + cx, v = fy y/z + cy (camera frame x right, y down, z forward).
struct Intrinsics {
  int width = 320;
  int height = 240;
  double fx = 380;  ///< ~46 deg horizontal field of view at 320 px
  double fy = 380;
  double cx = 159.5;
  double cy = 119.5;
  double near_m = 0.02;
};

/// Triangle mesh with per-vertex normals and albedo (0..1).
struct Mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<float> albedo;
  std::vector<std::array<int, 3>> triangles;

  /// Appends `other` transformed by `pose`.
  void Append(const Mesh& other, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
};

/// Surface of revolution about the z axis of a polyline profile (r_m, z_m), from angle a0 to a1,
/// with smooth normals along and around the profile (separate calls make hard edges).
Mesh MakeRevolved(const std::vector<Eigen::Vector2d>& profile, int segments, float albedo, double a0_rad = 0,
                  double a1_rad = 6.283185307179586);
/// Axis-aligned box centred on the origin.
Mesh MakeBox(const Eigen::Vector3d& size_m, float albedo);

struct Light {
  Eigen::Vector3d towards_light = Eigen::Vector3d(0.3, -0.4, 1.0).normalized();  ///< world frame
  double ambient = 0.3;
  double diffuse = 0.7;
};

/// A static scene: the mesh (table included) and its light; `shade` caches per-vertex intensity.
struct Scene {
  Mesh mesh;
  Light light;
  float background = 0;           ///< grey level (0..255) where nothing is drawn
  /// Samples per pixel along each axis (1..8). s > 1 renders s×s samples per pixel and
  /// box-averages them: an edge pixel's grey level is then its covered fraction (to 1/s²), as a
  /// real sensor integrates over the pixel area, and grey-level moments locate the edges to a
  /// fraction of a pixel. 1 = point-sampled (hard, binary edges).
  int supersample = 1;
  std::vector<float> shade;       ///< filled by Prepare()
  void Prepare();
};

/// Reusable renderer workspace (z-buffer, transformed vertices). Not thread-safe: one per thread.
class Renderer {
 public:
  explicit Renderer(Intrinsics intrinsics = {});
  const Intrinsics& intrinsics() const { return out_k_; }
  /// Renders `scene` seen from `world_T_camera` into `image` (CV_8UC1, width x height).
  void Render(const Scene& scene, const Eigen::Isometry3d& world_T_camera, cv::Mat& image);

 private:
  struct ClipVertex {
    Eigen::Vector3d p;  // camera frame
    float shade;
    bool facing;
  };
  void DrawTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, std::uint8_t* out);
  Intrinsics out_k_;  ///< the camera's
  Intrinsics k_;      ///< the sample grid's (out_k_ scaled by the scene's supersample)
  int ss_ = 1;
  cv::Mat samples_;   ///< the s×s-supersampled image before averaging
  float samples_background_ = -1;
  cv::Rect dirty_;    ///< sample-grid pixels the last frame drew (to clear)
  std::vector<float> inv_depth_;
  std::vector<ClipVertex> cam_;
};

}  // namespace graspkit::world
