format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.806477
t_contact_thumb_s: 0.866714
contact_lag_s: 0.060237
t_liftoff_s: 1.129456
first_force_mean_N: 0.148415
first_force_sd_N: 0.046434
first_force_slope_N_per_s: 2.4814
disp_first_mm: 0
disp_lift_mm: 2.37
disp_total_mm: 2.37
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.357
peak_force_N: [2.7265, 2.7334]
grip_force_N: 2.7124
mass_g: 300
speed: fast
designated: none
frames: 52
frame_contact_index: 25
frame_contact_thumb: 27
frame_liftoff: 34
hidden_markers:
  - {marker: o2, first_frame: 28, last_frame: 51}
  - {marker: o5, first_frame: 25, last_frame: 51}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
