// Compiled as C++17 (see visp_law.hpp).
#include "visp_law.hpp"

#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

namespace graspkit::world::visp_law {

std::vector<double> JointVelocity(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
                                  const std::vector<double>& xd, const std::vector<double>& yd, const std::vector<double>& zd,
                                  const std::vector<double>& camera_jacobian, int joints, double lambda) {
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(lambda);
  task.set_cVe(vpVelocityTwistMatrix());  // e = c: the Jacobian given is already the camera's
  vpMatrix eje(6, static_cast<unsigned>(joints));
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned c = 0; c < static_cast<unsigned>(joints); ++c) eje[r][c] = camera_jacobian[r * static_cast<unsigned>(joints) + c];
  task.set_eJe(eje);
  std::vector<vpFeaturePoint> s(x.size()), sd(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    s[i].buildFrom(x[i], y[i], z[i]);
    sd[i].buildFrom(xd[i], yd[i], zd[i]);
    task.addFeature(s[i], sd[i]);
  }
  const vpColVector qdot = task.computeControlLaw();
  std::vector<double> out(static_cast<std::size_t>(joints));
  for (unsigned k = 0; k < static_cast<unsigned>(joints); ++k) out[k] = qdot[k];
  return out;
}

}  // namespace graspkit::world::visp_law
