format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.898965
t_contact_thumb_s: 0.96581
contact_lag_s: 0.066845
t_liftoff_s: 1.340182
first_force_mean_N: 0.11167
first_force_sd_N: 0.046679
first_force_slope_N_per_s: 2.4915
disp_first_mm: 0
disp_lift_mm: 2.6715
disp_total_mm: 2.6715
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.977
peak_force_N: [2.1431, 2.1387]
grip_force_N: 2.1322
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 27
frame_contact_thumb: 29
frame_liftoff: 41
hidden_markers:
  - {marker: o2, first_frame: 31, last_frame: 63}
  - {marker: o5, first_frame: 27, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
