format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.14747
t_contact_thumb_s: 1.065935
contact_lag_s: -0.081536
t_liftoff_s: 1.558522
first_force_mean_N: 0.090335
first_force_sd_N: 0.023454
first_force_slope_N_per_s: 0.608
disp_first_mm: 0
disp_lift_mm: 2.2642
disp_total_mm: 2.2642
ratio_index: ~
theta_range_deg: ~
max_height_mm: 47.086
peak_force_N: [2.2387, 2.454]
grip_force_N: 2.2357
mass_g: 210
speed: slow
designated: none
frames: 74
frame_contact_index: 35
frame_contact_thumb: 32
frame_liftoff: 47
hidden_markers:
  []
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
