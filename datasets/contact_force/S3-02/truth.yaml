format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.944598
t_contact_thumb_s: 0.990895
contact_lag_s: 0.046297
t_liftoff_s: 1.372109
first_force_mean_N: 0.086363
first_force_sd_N: 0.035004
first_force_slope_N_per_s: 2.1379
disp_first_mm: 0
disp_lift_mm: 3.0951
disp_total_mm: 3.0951
ratio_index: ~
theta_range_deg: ~
max_height_mm: 49.553
peak_force_N: [2.2468, 2.2425]
grip_force_N: 2.2299
mass_g: 230
speed: natural
designated: index
frames: 64
frame_contact_index: 29
frame_contact_thumb: 30
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
