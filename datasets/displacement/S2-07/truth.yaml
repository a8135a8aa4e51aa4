format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.278649
t_contact_thumb_s: 1.183128
contact_lag_s: -0.095521
t_liftoff_s: 1.645739
first_force_mean_N: 0.210381
first_force_sd_N: 0.086023
first_force_slope_N_per_s: -0.0719
disp_first_mm: 0
disp_lift_mm: 0.591
disp_total_mm: 0.591
ratio_index: ~
theta_range_deg: ~
max_height_mm: 42.742
peak_force_N: [1.7397, 1.8007]
grip_force_N: 1.7483
mass_g: 210
speed: slow
designated: none
frames: 77
frame_contact_index: 39
frame_contact_thumb: 36
frame_liftoff: 50
hidden_markers:
  - {marker: o2, first_frame: 38, last_frame: 76}
  - {marker: o5, first_frame: 37, last_frame: 76}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
