#include "graspkit/world/render.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace graspkit::world {

void Mesh::Append(const Mesh& other, const Eigen::Isometry3d& pose) {
  const int base = static_cast<int>(positions.size());
  for (std::size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(pose * other.positions[i]);
    normals.push_back((pose.linear() * other.normals[i]).normalized());
    albedo.push_back(other.albedo[i]);
  }
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

Mesh MakeRevolved(const std::vector<Eigen::Vector2d>& profile, int segments, float albedo, double a0, double a1) {
  assert(profile.size() >= 2 && segments >= 3);
  Mesh m;
  const int np = static_cast<int>(profile.size());
  const bool closed = std::abs(a1 - a0 - 2 * 3.141592653589793) < 1e-9;
  const int nring = closed ? segments : segments + 1;
  for (int s = 0; s < nring; ++s) {
    const double a = a0 + (a1 - a0) * s / segments;
    const double ca = std::cos(a), sa = std::sin(a);
    for (int k = 0; k < np; ++k) {
      // Profile tangent by central difference; the outward normal is the tangent turned by -90 deg.
      const Eigen::Vector2d t = profile[static_cast<std::size_t>(std::min(k + 1, np - 1))] -
                                profile[static_cast<std::size_t>(std::max(k - 1, 0))];
      Eigen::Vector2d n(t.y(), -t.x());
      n.normalize();
      const Eigen::Vector2d& p = profile[static_cast<std::size_t>(k)];
      m.positions.emplace_back(p.x() * ca, p.x() * sa, p.y());
      m.normals.emplace_back(n.x() * ca, n.x() * sa, n.y());
      m.albedo.push_back(albedo);
    }
  }
  for (int s = 0; s < segments; ++s) {
    const int s1 = closed ? (s + 1) % segments : s + 1;
    for (int k = 0; k + 1 < np; ++k) {
      const int a = s * np + k, b = s * np + k + 1, c = s1 * np + k, d = s1 * np + k + 1;
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, d});
    }
  }
  return m;
}

Mesh MakeBox(const Eigen::Vector3d& size, float albedo) {
  Mesh m;
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(m.positions.size());
      for (int i = 0; i < 4; ++i) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[u] = ((i == 1 || i == 2) ? 1 : -1) * h[u];
        p[v] = (i >= 2 ? 1 : -1) * h[v];
        m.positions.push_back(p);
        m.normals.push_back(n);
        m.albedo.push_back(albedo);
      }
      m.triangles.push_back({base, base + 1, base + 2});
      m.triangles.push_back({base, base + 2, base + 3});
    }
  }
  return m;
}

void Scene::Prepare() {
  shade.resize(mesh.positions.size());
  const Eigen::Vector3d l = light.towards_light.normalized();
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const double lambert = std::max(0.0, mesh.normals[i].dot(l));
    shade[i] = static_cast<float>(255.0 * mesh.albedo[i] * (light.ambient + light.diffuse * lambert));
  }
}

namespace {
/// The sample grid of s×s samples per pixel: sample P of pixel u = floor(P / s) sits at
/// u − 1/2 + (P mod s + 1/2)/s, i.e. P = s (u + 1/2) − 1/2, so fx' = s fx, cx' = s (cx + 1/2) − 1/2.
Intrinsics SampleGrid(const Intrinsics& k, int s) {
  Intrinsics g = k;
  g.width = k.width * s;
  g.height = k.height * s;
  g.fx = k.fx * s;
  g.fy = k.fy * s;
  g.cx = s * (k.cx + 0.5) - 0.5;
  g.cy = s * (k.cy + 0.5) - 0.5;
  return g;
}
}  // namespace

Renderer::Renderer(Intrinsics k) : out_k_(k), k_(k), inv_depth_(static_cast<std::size_t>(k.width * k.height)) {}

void Renderer::Render(const Scene& scene, const Eigen::Isometry3d& world_T_camera, cv::Mat& out_image) {
  assert(scene.shade.size() == scene.mesh.positions.size());
  if (const int s = std::clamp(scene.supersample, 1, 8); s != ss_) {
    ss_ = s;
    k_ = SampleGrid(out_k_, s);
    inv_depth_.assign(static_cast<std::size_t>(k_.width * k_.height), 0.0f);
    samples_.release();
  }
  const cv::Rect full(0, 0, k_.width, k_.height);
  if (ss_ == 1) {
    out_image.create(k_.height, k_.width, CV_8UC1);
    out_image.setTo(cv::Scalar(scene.background));
    std::fill(inv_depth_.begin(), inv_depth_.end(), 0.0f);
  } else if (samples_.empty() || scene.background != samples_background_) {
    samples_.create(k_.height, k_.width, CV_8UC1);
    samples_.setTo(cv::Scalar(scene.background));
    samples_background_ = scene.background;
    std::fill(inv_depth_.begin(), inv_depth_.end(), 0.0f);
  } else if (!dirty_.empty()) {
    // The sample grid is s² times larger: clear only what the last frame drew (the rest is still
    // background), so a frame costs in proportion to the object's image, not to s².
    samples_(dirty_).setTo(cv::Scalar(scene.background));
    for (int y = dirty_.y; y < dirty_.y + dirty_.height; ++y)
      std::fill_n(inv_depth_.begin() + static_cast<std::ptrdiff_t>(y) * k_.width + dirty_.x, dirty_.width, 0.0f);
  }
  dirty_ = cv::Rect();
  cv::Mat& image = ss_ > 1 ? samples_ : out_image;
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  cam_.resize(scene.mesh.positions.size());
  const Eigen::Matrix3d r = camera_T_world.linear();
  for (std::size_t i = 0; i < cam_.size(); ++i) {
    const Eigen::Vector3d p = camera_T_world * scene.mesh.positions[i];
    // A vertex faces the camera when its outward normal points back along the viewing ray.
    cam_[i] = {p, scene.shade[i], (r * scene.mesh.normals[i]).dot(p) < 0};
  }
  for (const auto& t : scene.mesh.triangles) {
    const ClipVertex* v[3] = {&cam_[static_cast<std::size_t>(t[0])], &cam_[static_cast<std::size_t>(t[1])],
                              &cam_[static_cast<std::size_t>(t[2])]};
    // Back-face culling by the vertex normals (every mesh here is closed with outward normals):
    // halves the pixels filled for the near-field teapot view.
    if (!v[0]->facing && !v[1]->facing && !v[2]->facing) continue;
    const int inside = (v[0]->p.z() >= k_.near_m) + (v[1]->p.z() >= k_.near_m) + (v[2]->p.z() >= k_.near_m);
    if (inside == 3) {
      DrawTriangle(*v[0], *v[1], *v[2], image.data);
      continue;
    }
    if (inside == 0) continue;
    // Near-plane clipping (Sutherland–Hodgman against z = near): at most a quad remains.
    ClipVertex poly[4];
    int n = 0;
    for (int e = 0; e < 3; ++e) {
      const ClipVertex& a = *v[e];
      const ClipVertex& b = *v[(e + 1) % 3];
      const bool ain = a.p.z() >= k_.near_m, bin = b.p.z() >= k_.near_m;
      if (ain) poly[n++] = a;
      if (ain != bin) {
        const double s = (k_.near_m - a.p.z()) / (b.p.z() - a.p.z());
        poly[n++] = {a.p + s * (b.p - a.p), static_cast<float>(a.shade + s * (b.shade - a.shade)), true};
      }
    }
    for (int k = 1; k + 1 < n; ++k) DrawTriangle(poly[0], poly[k], poly[k + 1], image.data);
  }
  if (ss_ > 1) {
    // Box average of each pixel's s×s samples (INTER_AREA at an integer factor is exactly that,
    // rounded to the nearest grey level), over the pixels the frame drew; the rest is background.
    out_image.create(out_k_.height, out_k_.width, CV_8UC1);
    out_image.setTo(cv::Scalar(scene.background));
    if (!dirty_.empty()) {
      const int x0 = dirty_.x / ss_, y0 = dirty_.y / ss_;
      const int x1 = (dirty_.x + dirty_.width - 1) / ss_, y1 = (dirty_.y + dirty_.height - 1) / ss_;
      dirty_ = cv::Rect(x0 * ss_, y0 * ss_, (x1 - x0 + 1) * ss_, (y1 - y0 + 1) * ss_) & full;
      cv::Mat px = out_image(cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1));
      cv::resize(samples_(dirty_), px, px.size(), 0, 0, cv::INTER_AREA);
    }
  }
}

void Renderer::DrawTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, std::uint8_t* out) {
  const double iz[3] = {1.0 / a.p.z(), 1.0 / b.p.z(), 1.0 / c.p.z()};
  const double x[3] = {k_.fx * a.p.x() * iz[0] + k_.cx, k_.fx * b.p.x() * iz[1] + k_.cx, k_.fx * c.p.x() * iz[2] + k_.cx};
  const double y[3] = {k_.fy * a.p.y() * iz[0] + k_.cy, k_.fy * b.p.y() * iz[1] + k_.cy, k_.fy * c.p.y() * iz[2] + k_.cy};
  double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({x[0], x[1], x[2]}))));
  const int x1 = std::min(k_.width - 1, static_cast<int>(std::floor(std::max({x[0], x[1], x[2]}))));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({y[0], y[1], y[2]}))));
  const int y1 = std::min(k_.height - 1, static_cast<int>(std::floor(std::max({y[0], y[1], y[2]}))));
  if (x0 > x1 || y0 > y1) return;
  dirty_ |= cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  // Edge functions E_i(x, y) = A_i x + B_i y + C_i, normalised by the area so that they are the
  // barycentric weights; the sign flip makes both windings fill (no back-face culling: the
  // z-buffer resolves visibility, and the meshes need no consistent orientation).
  const double inv_area = 1.0 / area;
  double A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    A[i] = (y[j] - y[k]) * inv_area;
    B[i] = (x[k] - x[j]) * inv_area;
    C[i] = (x[j] * y[k] - x[k] * y[j]) * inv_area;
  }
  const float sh[3] = {a.shade, b.shade, c.shade};
  for (int py = y0; py <= y1; ++py) {
    // The covered span of this row, solved from w_i(x) = A_i x + (B_i y + C_i) >= 0 for the three
    // edges, so only covered pixels are visited (not the whole bounding box).
    double lo = x0, hi = x1;
    double row_c[3];
    for (int i = 0; i < 3; ++i) {
      row_c[i] = B[i] * py + C[i];
      if (A[i] > 1e-15) {
        lo = std::max(lo, -row_c[i] / A[i]);
      } else if (A[i] < -1e-15) {
        hi = std::min(hi, -row_c[i] / A[i]);
      } else if (row_c[i] < 0) {
        hi = -1;
      }
    }
    const int sx = std::max(x0, static_cast<int>(std::ceil(lo)));
    const int ex = std::min(x1, static_cast<int>(std::floor(hi)));
    if (sx > ex) continue;
    double w0 = A[0] * sx + row_c[0];
    double w1 = A[1] * sx + row_c[1];
    double w2 = A[2] * sx + row_c[2];
    const std::size_t row = static_cast<std::size_t>(py) * static_cast<std::size_t>(k_.width);
    for (int px = sx; px <= ex; ++px, w0 += A[0], w1 += A[1], w2 += A[2]) {
      if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
      const float inv_z = static_cast<float>(w0 * iz[0] + w1 * iz[1] + w2 * iz[2]);
      float& zb = inv_depth_[row + static_cast<std::size_t>(px)];
      if (inv_z <= zb) continue;
      zb = inv_z;
      // Perspective-correct shade (weights divided by depth).
      const double sh_v = (w0 * iz[0] * sh[0] + w1 * iz[1] * sh[1] + w2 * iz[2] * sh[2]) / inv_z;
      out[row + static_cast<std::size_t>(px)] = static_cast<std::uint8_t>(std::clamp(sh_v + 0.5, 0.0, 255.0));
    }
  }
}

}  // namespace graspkit::world
