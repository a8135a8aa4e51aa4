// Physics of the human grasp model against closed forms and the thesis tendencies (ch. 5).
#include "graspkit/models/human_grasp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace graspkit::models {
namespace {

constexpr double kG = 9.80665;

GraspSimulation Trial(int subject, double mass_kg, GraspSpeed speed, std::uint64_t seed, std::string designated = "none") {
  GraspObjectParams o;
  o.mass_kg = mass_kg;
  GraspCondition c;
  c.speed = speed;
  c.designated = designated;
  SeededRng rng(MixSeed(seed, static_cast<std::uint64_t>(subject)));
  return GenerateGraspTrial(MakeSubjectProfile(subject, 11), c, o, rng);
}

TEST(HumanGrasp, LoadCellsSumToWeightBeforeContactAndZeroAfterLiftoff) {
  for (double m : {0.03, 0.23, 0.30}) {
    const auto sim = Trial(1, m, GraspSpeed::kNatural, 3);
    const auto& tr = sim.truth;
    const double t1 = std::min(tr.t_contact_s[0], tr.t_contact_s[1]);
    ASSERT_TRUE(std::isfinite(tr.t_liftoff_s));
    for (const auto& s : sim.samples) {
      const double sum = s.load_N[0] + s.load_N[1] + s.load_N[2];
      if (s.t_s < t1) {
        EXPECT_NEAR(sum, m * kG, 1e-9) << "t=" << s.t_s;
      }
      if (s.t_s > tr.t_liftoff_s + 0.01) {
        EXPECT_NEAR(sum, 0.0, 1e-9) << "t=" << s.t_s;
      }
      // While on the table (quasi-static): N = m·g − Σ F_finger,z (thesis Fig. 5.8, F_floor).
      if (s.on_table) {
        const double fz = s.force_on_object_N[0].z() + s.force_on_object_N[1].z();
        EXPECT_NEAR(sum, m * kG - fz, 1e-9);
      }
    }
    // The table force falls to ~0 at lift-off: just before it, the fingers carry nearly all.
    EXPECT_LT(sim.At(tr.t_liftoff_s - 0.002).table_N, 0.1 * m * kG + 0.05);
    EXPECT_GT(tr.max_height_mm, 30.0);  // lifted to ~50 mm (less the sag in the fingers)
    EXPECT_LT(tr.max_height_mm, 60.0);
  }
}

TEST(HumanGrasp, ForcesNeverNegative) {
  const auto sim = Trial(2, 0.12, GraspSpeed::kFast, 5);
  for (const auto& s : sim.samples) {
    EXPECT_GE(s.force_N[0], 0.0);
    EXPECT_GE(s.force_N[1], 0.0);
    for (double l : s.load_N) EXPECT_GE(l, 0.0);
  }
}

TEST(HumanGrasp, ContactLagsKeepAwayFromTheTenMillisecondRule) {
  int n = 0;
  for (int subj = 1; subj <= 5; ++subj)
    for (auto sp : {GraspSpeed::kFast, GraspSpeed::kSlow})
      for (std::uint64_t seed = 0; seed < 4; ++seed) {
        const auto sim = Trial(subj, 0.23, sp, 100 + seed);
        const double lag = sim.truth.t_contact_s[kThumb] - sim.truth.t_contact_s[kIndex];
        EXPECT_TRUE(std::abs(lag) <= 0.003 || std::abs(lag) >= 0.020) << lag;
        EXPECT_EQ(sim.truth.first_finger, sim.plan.first_finger);
        EXPECT_FALSE(sim.truth.contact_lost);
        ++n;
      }
  EXPECT_EQ(n, 40);
}

// Table 5.1 / Fig. 5.10 / Fig. 5.12 tendencies over many trials.
TEST(HumanGrasp, ThesisTendencies) {
  std::map<std::string, int> count;
  double sum_fi = 0, sum_ft = 0, sum2_fi = 0, sum2_ft = 0;
  int n_fi = 0, n_ft = 0, same_frame_fast = 0, same_frame_slow = 0, n_fast = 0, n_slow = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed)
    for (auto sp : {GraspSpeed::kFast, GraspSpeed::kSlow}) {
      const auto sim = Trial(1 + static_cast<int>(seed % 3), 0.23, sp, 1000 + seed);
      const auto& tr = sim.truth;
      const std::string ff = ToString(tr.first_finger), pat = ToString(sim.plan.pattern);
      ++count[ff];
      ++count[ff + "/" + pat];
      const double lag = std::abs(tr.t_contact_s[1] - tr.t_contact_s[0]);
      // Same 30 Hz frame ⇔ lag under one frame interval (approximately; phase-dependent).
      (sp == GraspSpeed::kFast ? same_frame_fast : same_frame_slow) += lag < 1.0 / 30 ? 1 : 0;
      (sp == GraspSpeed::kFast ? n_fast : n_slow)++;
      if (tr.first_finger == FirstFinger::kIndex) {
        sum_fi += tr.first_force_mean_N, sum2_fi += tr.first_force_mean_N * tr.first_force_mean_N, ++n_fi;
      } else if (tr.first_finger == FirstFinger::kThumb) {
        sum_ft += tr.first_force_mean_N, sum2_ft += tr.first_force_mean_N * tr.first_force_mean_N, ++n_ft;
      }
    }
  EXPECT_GT(count["index"], count["thumb"]);               // index-first most common (S1–S3 pooled)
  EXPECT_GT(same_frame_fast * n_slow, same_frame_slow * n_fast);  // simultaneity grows with speed
  EXPECT_EQ(count["thumb/I"], 0);                           // pattern I only when index first
  EXPECT_GT(count["index/I"], count["index/III"]);          // ... and mostly then
  EXPECT_EQ(count["both/II"], count["both"]);               // II when both touch together
  ASSERT_GT(n_fi, 3);
  ASSERT_GT(n_ft, 3);
  const double mi = sum_fi / n_fi, mt = sum_ft / n_ft;
  EXPECT_GT(mi, 0.08);  // Fig. 5.10: about 0.1–0.2 N
  EXPECT_LT(mi, 0.22);
  EXPECT_GT(mt, 0.08);
  EXPECT_LT(mt, 0.25);
}

TEST(HumanGrasp, ThumbFirstForceVariesMoreThanIndex) {
  // Fig. 5.10: the first-contact force varies more with the thumb. Trial-to-trial SD of the
  // phase mean for one subject, first finger designated (Fig. 5.13 experiment). (The SD over
  // time within a phase also holds the touch transient, so it is not compared here.)
  auto sd_of_means = [](int subj, const char* who) {
    double s = 0, s2 = 0;
    int n = 0;
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const auto sim = Trial(subj, 0.23, GraspSpeed::kNatural, 500 + seed, who);
      if (ToString(sim.truth.first_finger) != who) continue;
      const double m = sim.truth.first_force_mean_N;
      s += m, s2 += m * m, ++n;
    }
    return std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
  };
  for (int subj : {1, 2, 3}) EXPECT_GT(sd_of_means(subj, "thumb"), sd_of_means(subj, "index")) << "S" << subj;
}

TEST(HumanGrasp, DisplacementSmallForHeavyLargerForLightFast) {
  double heavy = 0, light_fast = 0, light_max = 0;
  const int n = 8;
  for (std::uint64_t seed = 0; seed < n; ++seed) {
    heavy += Trial(1 + static_cast<int>(seed % 5), 0.23, GraspSpeed::kNatural, 200 + seed).truth.disp_total_mm / n;
    const double d = Trial(1 + static_cast<int>(seed % 3), 0.03, GraspSpeed::kFast, 300 + seed).truth.disp_total_mm;
    light_fast += d / n;
    light_max = std::max(light_max, d);
  }
  EXPECT_LT(heavy, 3.2);             // Table 5.2: < 3 mm for the 230 g object
  EXPECT_GT(light_fast, heavy);      // Fig. 5.3: lighter and faster move it more
  EXPECT_LT(light_max, 13.0);        // "around 1.0 cm maximum"
}

TEST(HumanGrasp, SameRngSameTrial) {
  const auto a = Trial(3, 0.12, GraspSpeed::kFast, 9), b = Trial(3, 0.12, GraspSpeed::kFast, 9);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.truth.t_contact_s[0], b.truth.t_contact_s[0]);
  EXPECT_EQ(a.samples.back().object_m, b.samples.back().object_m);
}

TEST(FingerMotion, CylinderSpringIndexMovesMoreAndThetaSigns) {
  for (int subj = 1; subj <= 5; ++subj) {
    SeededRng rng(MixSeed(42, static_cast<std::uint64_t>(subj)));
    const auto plan = SampleFingerMotionPlan(MakeSubjectProfile(subj, 1), subj % 2 == 0, rng);
    const auto sim = SimulateFingerMotion(plan);
    const auto& tr = sim.truth;
    // Width shortened proportionally to force beyond the preload: 0.23 N/mm (§5.4.1).
    const DeformableCylinderParams cyl;
    EXPECT_NEAR(tr.compression_mm, (tr.peak_force_N - cyl.preload_N) / 0.23 + cyl.preload_N / 2.0e4 * 1e3, 0.05);
    EXPECT_LT(tr.compression_mm, 14.0 + 0.1);
    EXPECT_GT(tr.ratio_index, 0.5);  // Fig. 5.17/5.18: the index moves clearly more
    EXPECT_NEAR(tr.ratio_index, plan.ratio_index, 0.08);
    EXPECT_GT(tr.theta_range_deg[2], 0.0);  // θ3 (index proximal) flexes when force is applied
    EXPECT_GT(tr.theta_range_deg[3], 0.0);  // θ4 (thumb proximal) too
    EXPECT_LT(tr.theta_release_deg[2], 0.0);  // and comes back on release
    // Width at rest at the start: held "without shortening its width".
    EXPECT_NEAR(sim.samples.front().width_m, cyl.width_m, 2e-5);
  }
}

}  // namespace
}  // namespace graspkit::models
