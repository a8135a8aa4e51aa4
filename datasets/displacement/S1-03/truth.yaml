format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.790096
t_contact_thumb_s: 0.789967
contact_lag_s: -0.000128
t_liftoff_s: 1.041268
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.217
disp_total_mm: 2.217
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.952
peak_force_N: [1.9138, 1.9167]
grip_force_N: 1.9068
mass_g: 210
speed: fast
designated: none
frames: 50
frame_contact_index: 24
frame_contact_thumb: 24
frame_liftoff: 32
hidden_markers:
  - {marker: o2, first_frame: 23, last_frame: 49}
  - {marker: o5, first_frame: 22, last_frame: 49}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
