format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 1.203618
t_contact_thumb_s: 1.202673
contact_lag_s: -0.000945
t_liftoff_s: 1.48113
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.2058
disp_total_mm: 2.2058
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.811
peak_force_N: [0.7822, 0.8182]
grip_force_N: 0.8
mass_g: 30
speed: slow
designated: none
frames: 76
frame_contact_index: 37
frame_contact_thumb: 37
frame_liftoff: 45
hidden_markers:
  - {marker: o5, first_frame: 36, last_frame: 75}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
