#include "graspkit/models/version.hpp"

#include <chrono>
#include <ctime>

#include <Eigen/Core>
#include <ceres/version.h>
#include <sundials/sundials_config.h>
#include <yaml-cpp/yaml.h>

#include "graspkit/models/git_hash.hpp"
#include "graspkit/models/version_info.hpp"

namespace graspkit {

std::string Version() { return GRASPKIT_VERSION_STRING; }
std::string GitHash() { return GRASPKIT_GIT_HASH_STRING; }
std::string ToolkitId() { return "graspkit " + Version() + " (git " + GitHash() + ")"; }

std::string UtcTimestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string LibraryVersions() {
  std::string s;
  s += "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
       "." + std::to_string(EIGEN_MINOR_VERSION) + "\n";
  s += std::string("Ceres ") + CERES_VERSION_STRING + "\n";
  s += std::string("SUNDIALS ") + SUNDIALS_VERSION + "\n";
  s += "yaml-cpp 0.7\n";
  return s;
}

}  // namespace graspkit
