#pragma once
// Human precision grasp (index finger + thumb) of an object standing on a table, as measured in
// thesis ch. 5 (§5.2 displacement, §5.3 contact force), and the squeeze of the deformable
// cylinder (§5.4). Used by the study generator (datasets/) to make trials with known truth.
//
// Model (all SI):
//  * Each digit is an independent minimum-jerk pointing movement to its contact point on the
//    object (Smeets & Brenner's view of grasping), x(τ) = S + (T − S)(10τ³ − 15τ⁴ + 6τ⁵), plus an
//    aperture bump b(τ) ∝ τ³(1−τ)² outward along the grasp axis (maximum grip aperture at ~60 % of
//    the reach) and a lift over the table. The two digits start at different times: that is the
//    subject- and speed-dependent contact lag (Table 5.1). A common "arm transport" keeps moving
//    after the first contact (§5.2.2: "when the index finger touched first, the arm continued on
//    moving horizontally"; less so when the thumb touched first).
//  * A fingertip is a point mass on a spring–damper (the finger's impedance) towards its planned
//    position; the pad touches the object's side through a Hunt–Crossley contact
//    F_n = k δ^1.5 (1 + 1.5 α δ̇) and a bristle (elasto-plastic Coulomb) tangential force
//    |F_t| ≤ μ_f F_n, so fingertips can drag and lift the object.
//  * Once a digit feels contact (after a neural delay) the plan along the surface normal is
//    driven by a force loop u̇ = k_a (F_ref − F): the first-contact reference is a small hold
//    force (0.1–0.2 N, Fig. 5.10) that ramps up (pattern I, mostly index-first) or is held with
//    physiological tremor (pattern III, mostly thumb-first); when both touch, both references rise
//    to the grip force (Fig. 5.8/5.9) and the lift starts (to ~50 mm).
//  * The object slides on the table with Coulomb stick–slip (μ_s, μ_k), is lifted when the
//    fingertips' vertical friction exceeds m·g, and stands on three load cells whose loads sum
//    to the table normal force N = m·g − Σ F_finger,z and whose split follows the moments.
// Forces, contacts and displacements come out of integrating these equations (semi-implicit
// Euler, dt = 0.1 ms); nothing is drawn by hand.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "graspkit/models/seeded_rng.hpp"

namespace graspkit::models {

using Vec3 = Eigen::Vector3d;

enum class FirstFinger { kIndex, kThumb, kBoth };
enum class ContactPattern { kI, kII, kIII };
enum class GraspSpeed { kFast, kNatural, kSlow };

std::string ToString(FirstFinger f);     ///< "index" | "thumb" | "both"
std::string ToString(ContactPattern p);  ///< "I" | "II" | "III"
std::string ToString(GraspSpeed s);      ///< "fast" | "natural" | "slow"

inline constexpr int kIndex = 0;  ///< digit subscript
inline constexpr int kThumb = 1;

/// The object on the table. Default: the 230 g object of §5.3 (Fig. 5.7).
struct GraspObjectParams {
  double mass_kg = 0.230;
  double radius_m = 0.0275;          ///< side-to-side half width (55 mm object)
  double height_m = 0.100;
  double grip_height_m = 0.060;      ///< height of the pinch above the base
  double mu_table_static = 0.45;     ///< object base on the table
  double mu_table_kinetic = 0.35;
  double mu_finger = 0.9;            ///< skin on the object's side
  double load_cell_radius_m = 0.025; ///< three cells at 90°, 210°, 330° under the base
};

/// Mechanics of a human fingertip and the force loop (one set for all subjects).
struct FingertipParams {
  double mass_kg = 0.010;         ///< effective fingertip mass
  double stiffness_N_per_m = 300; ///< finger impedance towards the plan
  double damping_N_s_per_m = 3.0;
  double pad_k = 3.4e4;           ///< Hunt–Crossley k [N/m^1.5]: 2 N at 1.5 mm
  double pad_alpha_s_per_m = 0.3;
  double bristle_N_per_m = 1000;  ///< tangential (skin shear) stiffness
  double bristle_damping = 1.0;   ///< [N s/m]
  double admittance_m_per_N_s = 0.3;  ///< force loop gain k_a: ~15 ms time constant
  double neural_delay_s = 0.025;  ///< contact felt → plan switches to force control
  double dt_s = 1.0e-4;           ///< integration step
};

/// A subject's habits. S1–S3 follow Table 5.1 (first finger by speed), S5 is the thumb-first
/// subject of Fig. 5.12; others are drawn from the population ranges.
struct SubjectProfile {
  std::string id;
  std::array<double, 3> p_both{};   ///< P(true simultaneity ≤ 3 ms) for fast, natural, slow
  std::array<double, 3> p_index{};  ///< P(index first | not simultaneous)
  double lag_fraction = 0.07;       ///< median |lag| / reach duration (lag grows with slowness)
  double p_pattern_I = 0.75;        ///< P(pattern I | index first); else III. Thumb first → III
  std::array<double, 2> hold_force_N{0.15, 0.15};  ///< mean first-contact force, index / thumb
  std::array<double, 2> hold_sd_N{0.025, 0.05};    ///< trial-to-trial SD (thumb larger, Fig. 5.10)
  std::array<double, 2> tremor_N{0.010, 0.030};    ///< within-trial oscillation amplitude
  double reach_fast_s = 0.55, reach_slow_s = 1.0;
  double transport_fast_m = 0.008, transport_slow_m = 0.0025;  ///< arm motion after first contact
  double grasp_axis_deg = 25;       ///< thumb→index axis direction from the table x axis
};
SubjectProfile MakeSubjectProfile(int number, std::uint64_t seed);

/// Everything the simulated human decides for one trial (sampled by SampleGraspPlan).
struct GraspPlan {
  FirstFinger first_finger = FirstFinger::kIndex;
  ContactPattern pattern = ContactPattern::kI;
  double lag_s = 0.05;                 ///< wanted t_contact_thumb − t_contact_index
  double reach_start_s = 0.25;
  double reach_duration_s = 0.8;
  double t_first_contact_s = 1.0;      ///< wanted
  Vec3 object_start_m = Vec3::Zero();  ///< base centre at t = 0
  double axis_rad = 0.4;
  Vec3 hand_start_m{0, -0.2, 0.04};
  double aperture_bump_m = 0.03;
  double lift_over_m = 0.03;
  double preload_depth_m = 0.002;
  std::array<double, 2> hold_force_N{0.15, 0.15};
  std::array<double, 2> tremor_N{0.01, 0.03};
  std::array<double, 2> tremor_phase{0, 0};
  double tremor_hz = 9.0;
  double ramp_N_per_s = 1.5;           ///< pattern I
  double droop_N_per_s = 0.3;          ///< pattern III: slight decline under the oscillation
  double grip_force_N = 2.0;
  double grip_rise_s = 0.25;
  Vec3 transport_m{0, 0.005, 0};
  double transport_lead_s = 0.05;      ///< transport starts this long before the first contact
  double transport_duration_s = 0.35;
  double lift_delay_s = 0.2;           ///< after the second contact is felt
  double lift_duration_s = 0.5;
  Vec3 lift_m{0, -0.004, 0.05};
  double hold_after_s = 0.3;
  double duration_s = 2.5;
  std::array<double, 2> digit_start_s{0.25, 0.25};  ///< derived: start of each digit's reach
};

struct GraspCondition {
  GraspSpeed speed = GraspSpeed::kNatural;
  std::string designated = "none";  ///< none | index | thumb (Fig. 5.13 experiment)
};

/// Samples a plan from the subject's tendencies; digit start times are solved so that the
/// planned paths cross the object surface at the wanted contact instants.
GraspPlan SampleGraspPlan(const SubjectProfile& subject, const GraspCondition& condition,
                          const GraspObjectParams& object, SeededRng& rng);

/// State at one integration step.
struct GraspSample {
  double t_s = 0;
  std::array<Vec3, 2> tip_m{Vec3::Zero(), Vec3::Zero()};   ///< fingertip positions
  std::array<double, 2> force_N{0, 0};                     ///< normal (pad) force, ≥ 0
  std::array<Vec3, 2> force_on_object_N{Vec3::Zero(), Vec3::Zero()};
  std::array<bool, 2> contact{false, false};
  Vec3 object_m = Vec3::Zero();  ///< base centre
  bool on_table = true;
  double table_N = 0;
  std::array<double, 3> load_N{0, 0, 0};
};

struct GraspTruth {
  double t_contact_s[2] = {NAN, NAN};  ///< index, thumb (interpolated within a step)
  double t_liftoff_s = NAN;            ///< table normal force reaches 0
  FirstFinger first_finger = FirstFinger::kBoth;  ///< by the 10 ms rule on the true lag
  double first_force_mean_N = NAN;     ///< first digit's mean normal force over [t1, t2]
  double first_force_sd_N = NAN;
  double first_force_slope_N_per_s = NAN;  ///< least-squares slope over the second half of [t1, t2]
  double disp_first_mm = 0, disp_lift_mm = 0, disp_total_mm = 0;
  double max_height_mm = 0;
  double peak_force_N[2] = {0, 0};
  bool contact_lost = false;  ///< a digit left the object after touching (trial rejected)
};

struct GraspSimulation {
  GraspPlan plan;
  GraspObjectParams object;
  double dt_s = 1e-4;
  std::vector<GraspSample> samples;  ///< one per integration step, t = k·dt
  GraspTruth truth;
  /// The sample at or just before t (the state a sensor sampling at t sees).
  const GraspSample& At(double t) const;
};

GraspSimulation SimulateGrasp(const GraspObjectParams& object, const GraspPlan& plan,
                              const FingertipParams& hand = {});

/// Samples, simulates and corrects the plan until the true contact lag keeps away from the
/// 10 ms boundary (simultaneous ≤ 3 ms, otherwise ≥ 20 ms), both digits hold contact and the
/// object is lifted. Deterministic for a given rng state.
GraspSimulation GenerateGraspTrial(const SubjectProfile& subject, const GraspCondition& condition,
                                   const GraspObjectParams& object, SeededRng& rng,
                                   const FingertipParams& hand = {});

// ---------------------------------------------------------------------------------------------
// §5.4: squeezing the deformable cylinder (spring inside: 0.23 N/mm, 14 mm travel, 55 mm wide,
// 15 g). The object is held in the air between the pads; the index finger presses actively, the
// thumb mostly supports (Fig. 5.16–5.18). Both digits are impedances towards their plans along
// the pinch axis; the cylinder is a preloaded spring with an end stop. Finger postures follow by
// inverse kinematics of planar chains (index MCP–PIP–DIP–tip, thumb MCP–IP–tip) with the DIP/IP
// joint partly coupled (active) and partly yielding to the load (passive), which is why θ1 and θ5
// change sign between subjects (§5.4.2).

struct DeformableCylinderParams {
  double width_m = 0.055;
  double stiffness_N_per_m = 230;  ///< 0.23 N/mm
  double travel_m = 0.014;
  double preload_N = 0.35;         ///< below this it is held "without shortening its width"
  double mass_kg = 0.015;
};

struct FingerMotionPlan {
  double ratio_index = 0.8;       ///< share of the squeeze the index finger makes
  double hold_force_N = 0.25;
  double peak_force_N = 2.5;
  double t_hold_s = 0.4, squeeze_s = 0.8, top_s = 0.3, release_s = 0.8, end_s = 0.4;
  double finger_plane_height_m = 0.06;
  Vec3 object_centre_m = Vec3::Zero();
  double yaw_rad = 0;
  std::array<double, 3> index_len_m{0.045, 0.026, 0.020};  ///< proximal, middle, distal
  std::array<double, 2> thumb_len_m{0.034, 0.028};         ///< proximal, distal
  double dip_coupling = 0.5;     ///< active DIP flexion per PIP flexion
  double dip_passive_rad_per_N = -0.05;  ///< passive DIP extension under load
  double ip_coupling = 0.4;
  double ip_passive_rad_per_N = -0.06;
  double index_stiffness_N_per_m = 400, thumb_stiffness_N_per_m = 1200;
  double duration_s() const { return t_hold_s + squeeze_s + top_s + release_s + end_s; }
};
FingerMotionPlan SampleFingerMotionPlan(const SubjectProfile& subject, bool vision, SeededRng& rng);

struct FingerMotionSample {
  double t_s = 0;
  double force_N = 0;
  double width_m = 0;
  std::array<Vec3, 7> markers_m;  ///< index_mcp, index_pip, index_dip, index_tip, thumb_mcp, thumb_ip, thumb_tip
  std::array<double, 5> theta_rad{};  ///< θ1..θ5 (see FingerMotionThetaDefinition)
};

/// θ1 = index distal segment (DIP→tip), θ2 = index middle (PIP→DIP), θ3 = index proximal
/// (MCP→PIP), θ4 = thumb proximal (MCP→IP), θ5 = thumb distal (IP→tip): the direction of each
/// segment's line in the table plane, positive when the segment turns so that its distal end moves
/// towards the other digit (flexion).
inline constexpr const char* kFingerMotionThetaDefinition =
    "theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, "
    "theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion "
    "(distal end turns towards the other digit)";

struct FingerMotionTruth {
  double ratio_index = 0;          ///< |Δ index tip| / (|Δ index tip| + |Δ thumb tip|) at peak
  double index_tip_disp_mm = 0, thumb_tip_disp_mm = 0;
  std::array<double, 5> theta_range_deg{};    ///< start → peak squeeze (signed)
  std::array<double, 5> theta_release_deg{};  ///< peak → end (signed)
  double peak_force_N = 0, compression_mm = 0;
  double t_peak_s = 0;
};

struct FingerMotionSimulation {
  FingerMotionPlan plan;
  double dt_s = 1e-4;
  std::vector<FingerMotionSample> samples;
  FingerMotionTruth truth;
  const FingerMotionSample& At(double t) const;
};

FingerMotionSimulation SimulateFingerMotion(const FingerMotionPlan& plan,
                                            const DeformableCylinderParams& object = {},
                                            double dt_s = 1e-4);

}  // namespace graspkit::models
