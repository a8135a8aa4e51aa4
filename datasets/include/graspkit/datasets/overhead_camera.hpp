#pragma once
// The overhead camera of thesis §5.2.1 (Fig. 5.1/5.6): a pinhole 600 mm above the table looking
// straight down. World frame: x right, y away from the subject, z up, table at z = 0. The image
// u axis follows x and v grows towards the subject (−y), so the camera frame is a proper rotation
// (180° about x) of the world frame:
//   u = c_u + f (X − C_x) / (C_z − Z),   v = c_v − f (Y − C_y) / (C_z − Z).
// A plane at height Z is imaged at (C_z − Z) / f metres per pixel.
#include <Eigen/Core>

namespace graspkit::datasets {

struct OverheadCamera {
  int width_px = 640;
  int height_px = 480;
  double focal_px = 1250.0;          ///< 0.40 mm/px on a plane 100 mm above the table
  double cu_px = 319.5, cv_px = 239.5;
  Eigen::Vector3d centre_m{0.0, 0.0, 0.6};

  /// Projected position (pixel centres at integer coordinates, (0,0) = centre of the top-left pixel).
  Eigen::Vector2d Project(const Eigen::Vector3d& X) const {
    const double depth = centre_m.z() - X.z();
    return {cu_px + focal_px * (X.x() - centre_m.x()) / depth, cv_px - focal_px * (X.y() - centre_m.y()) / depth};
  }
  /// Image size of a length lying in the plane at height z [px per m].
  double PxPerMetreAt(double z_m) const { return focal_px / (centre_m.z() - z_m); }
  double MmPerPxAt(double z_m) const { return 1e3 / PxPerMetreAt(z_m); }

  /// A camera whose image is width × height with the field of view of the 640 × 480 default.
  static OverheadCamera WithSize(int width, int height) {
    OverheadCamera c;
    c.width_px = width;
    c.height_px = height;
    c.focal_px = 1250.0 * width / 640.0;
    c.cu_px = 0.5 * (width - 1);
    c.cv_px = 0.5 * (height - 1);
    return c;
  }
};

}  // namespace graspkit::datasets
