format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 1.104922
t_contact_thumb_s: 1.10414
contact_lag_s: -0.000782
t_liftoff_s: 1.42849
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 1.4445
disp_total_mm: 1.4445
ratio_index: ~
theta_range_deg: ~
max_height_mm: 47.928
peak_force_N: [0.7929, 0.8076]
grip_force_N: 0.8
mass_g: 30
speed: slow
designated: none
frames: 73
frame_contact_index: 34
frame_contact_thumb: 34
frame_liftoff: 43
hidden_markers:
  []
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
