#include "graspkit/analysis/results.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace graspkit::analysis {

std::string TrialResult::Condition(const std::string& key) const {
  for (const auto& [k, v] : condition)
    if (k == key) return v;
  return "";
}

std::size_t StudyResult::failed() const {
  return static_cast<std::size_t>(std::count_if(trials.begin(), trials.end(), [](const auto& t) { return !t.ok(); }));
}

std::vector<FirstFingerCount> CountFirstFingers(const StudyResult& r) {
  std::map<std::pair<std::string, std::vector<std::string>>, FirstFingerCount> groups;
  for (const auto& t : r.trials) {
    if (!t.ok() || t.first_finger.empty()) continue;
    std::vector<std::string> g;
    for (const auto& k : r.group_by) g.push_back(t.Condition(k));
    auto& c = groups[{t.subject, g}];
    c.subject = t.subject;
    c.group = g;
    c.index += t.first_finger == "index";
    c.thumb += t.first_finger == "thumb";
    c.both += t.first_finger == "both";
  }
  std::vector<FirstFingerCount> out;
  for (auto& [key, c] : groups) out.push_back(c);
  return out;
}

std::vector<PatternCount> CountPatterns(const StudyResult& r) {
  std::map<std::pair<std::string, std::string>, PatternCount> groups;
  for (const auto& t : r.trials) {
    if (!t.ok() || t.pattern.empty() || t.first_finger.empty()) continue;
    auto& c = groups[{t.subject, t.first_finger}];
    c.subject = t.subject;
    c.first_finger = t.first_finger;
    c.I += t.pattern == "I";
    c.II += t.pattern == "II";
    c.III += t.pattern == "III";
  }
  std::vector<PatternCount> out;
  for (auto& [key, c] : groups) out.push_back(c);
  return out;
}

std::vector<FirstForceStat> PoolFirstForce(const StudyResult& r) {
  struct Acc {
    std::vector<std::tuple<double, double, double>> parts;  // weight, mean, sd
  };
  std::map<std::pair<std::string, std::string>, Acc> groups;
  for (const auto& t : r.trials) {
    if (!t.ok() || !t.first_force_mean_N || (t.first_finger != "index" && t.first_finger != "thumb")) continue;
    const double w = static_cast<double>(std::max<std::size_t>(t.first_force_samples, 1));
    groups[{t.subject, t.first_finger}].parts.emplace_back(w, *t.first_force_mean_N, t.first_force_sd_N.value_or(0.0));
  }
  std::vector<FirstForceStat> out;
  for (const auto& [key, acc] : groups) {
    FirstForceStat s;
    s.subject = key.first;
    s.finger = key.second;
    std::tie(s.mean_N, s.sd_N) = PoolMeanSd(acc.parts);
    s.n = static_cast<int>(acc.parts.size());
    out.push_back(s);
  }
  return out;
}

std::pair<double, double> PoolMeanSd(const std::vector<std::tuple<double, double, double>>& parts) {
  double W = 0, S = 0;
  for (const auto& [w, m, sd] : parts) {
    W += w;
    S += w * m;
  }
  if (!(W > 0)) return {std::nan(""), std::nan("")};
  const double mean = S / W;
  // Pooled over all samples: within-part variance plus the spread of the part means.
  double ss = 0;
  for (const auto& [w, m, sd] : parts) ss += (w - 1) * sd * sd + w * (m - mean) * (m - mean);
  return {mean, W > 1 ? std::sqrt(ss / (W - 1)) : 0.0};
}

}  // namespace graspkit::analysis
