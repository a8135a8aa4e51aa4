format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.958704
t_contact_thumb_s: 0.957062
contact_lag_s: -0.001641
t_liftoff_s: 1.325309
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 3.3861
disp_total_mm: 3.3861
ratio_index: ~
theta_range_deg: ~
max_height_mm: 45.132
peak_force_N: [2.4332, 2.4345]
grip_force_N: 2.4248
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 29
frame_contact_thumb: 29
frame_liftoff: 40
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
