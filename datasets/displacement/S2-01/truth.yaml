format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.838455
t_contact_thumb_s: 0.837856
contact_lag_s: -6e-04
t_liftoff_s: 1.102603
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 6.263
disp_total_mm: 6.263
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.962
peak_force_N: [0.7991, 0.8034]
grip_force_N: 0.8
mass_g: 30
speed: fast
designated: none
frames: 53
frame_contact_index: 26
frame_contact_thumb: 26
frame_liftoff: 34
hidden_markers:
  - {marker: o5, first_frame: 24, last_frame: 52}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
