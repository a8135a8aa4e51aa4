format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.225196
t_contact_thumb_s: 1.301544
contact_lag_s: 0.076348
t_liftoff_s: 1.546353
first_force_mean_N: 0.085325
first_force_sd_N: 0.048713
first_force_slope_N_per_s: 2.5799
disp_first_mm: 0
disp_lift_mm: 1.6898
disp_total_mm: 1.6898
ratio_index: ~
theta_range_deg: ~
max_height_mm: 43.7
peak_force_N: [1.1678, 1.1834]
grip_force_N: 1.1741
mass_g: 120
speed: slow
designated: none
frames: 73
frame_contact_index: 37
frame_contact_thumb: 40
frame_liftoff: 47
hidden_markers:
  - {marker: o5, first_frame: 38, last_frame: 72}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
