format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.770501
t_contact_thumb_s: 0.824655
contact_lag_s: 0.054154
t_liftoff_s: 1.110311
first_force_mean_N: 0.092909
first_force_sd_N: 0.047225
first_force_slope_N_per_s: 3.2082
disp_first_mm: 0
disp_lift_mm: 2.8476
disp_total_mm: 2.8476
ratio_index: ~
theta_range_deg: ~
max_height_mm: 43.585
peak_force_N: [1.161, 1.1604]
grip_force_N: 1.1458
mass_g: 120
speed: fast
designated: none
frames: 52
frame_contact_index: 24
frame_contact_thumb: 25
frame_liftoff: 34
hidden_markers:
  - {marker: o5, first_frame: 23, last_frame: 51}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
