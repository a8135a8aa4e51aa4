format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.160537
t_contact_thumb_s: 1.221843
contact_lag_s: 0.061306
t_liftoff_s: 1.523989
first_force_mean_N: 0.081777
first_force_sd_N: 0.03129
first_force_slope_N_per_s: 1.3806
disp_first_mm: 0.0935
disp_lift_mm: 4.1846
disp_total_mm: 4.2544
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.117
peak_force_N: [0.8035, 0.8016]
grip_force_N: 0.8
mass_g: 30
speed: slow
designated: none
frames: 74
frame_contact_index: 35
frame_contact_thumb: 37
frame_liftoff: 46
hidden_markers:
  - {marker: o2, first_frame: 39, last_frame: 73}
  - {marker: o5, first_frame: 35, last_frame: 73}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
