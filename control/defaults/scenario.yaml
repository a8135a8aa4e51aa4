# Shipped scenario for `grasp simulate` (format grasp-scenario/1): the thesis's §6.3.3 set-up —
# fingertips 30 mm and 10 mm from a 50 mm object, here the 50 g can of §6.2.3 with rubber pads.
# Identical to graspkit::control::Scenario{}.
format: grasp-scenario/1
name: default
object: {width_mm: 50, mass_g: 50, height_mm: 100, contact_height_mm: 30, offset_mm: 0}
table: {mu_static: 0.5, mu_kinetic: 0.4}
start: {d1_mm: 30, d2_mm: 10}
pads: {finger1: rubber, finger2: rubber}            # acrylic | rubber | gel | model
motor_mismatch: {k_t_scale: 1, R_scale: 1, friction_scale: 1}   # finger 2 vs its model
sensors: {gauge_lowpass_hz: 10, gauge_noise_N: 0.003, vision_rate_hz: 25,
          vision_latency_s: 0.04, vision_noise_mm: 0.1}
seed: 1
duration_s: 3
