#pragma once
// finger_model.yaml (FORMATS.md): written by `grasp identify`, read by `simulate`, `tune`, `demo`.
//   format: grasp-finger-model/1
//   parameters: {R_ohm: {value: 2.3, std: 0.02}, ...}     SI units; std = 0 for fixed parameters
//   fixed: [lead_m, ...]                                   parameters not fitted (known/datasheet)
//   pad: {material: rubber, k_N_per_m_n: ..., n: ..., alpha_s_per_m: ...}
//   fit: {x_percent: 98.7, f_percent: 95.1, samples: 20000}
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "graspkit/models/finger.hpp"

namespace graspkit::models {

struct FingerModelFile {
  FingerParams params;
  std::map<std::string, double> std;   ///< standard deviation per parameter name (SI)
  std::vector<std::string> fixed;      ///< names not fitted
  std::map<std::string, double> fit;   ///< x_percent, f_percent, samples, validation_x_percent...
  std::map<std::string, std::string> provenance;  ///< logs, created, toolkit version
};

/// Names of the FingerParams fields as used in the file, in a fixed order.
const std::vector<std::string>& FingerParamNames();
/// Pointer to the field called `name` in p (nullptr if unknown).
double* FingerParamByName(FingerParams& p, const std::string& name);
double FingerParamValue(const FingerParams& p, const std::string& name);

/// Reads finger_model.yaml; unknown parameter names and missing values are InputErrors
/// naming the file, line and field. Parameters absent from the file keep their defaults.
FingerModelFile LoadFingerModel(const std::filesystem::path& path);
/// Writes it atomically.
void WriteFingerModel(const std::filesystem::path& path, const FingerModelFile& model);

}  // namespace graspkit::models
