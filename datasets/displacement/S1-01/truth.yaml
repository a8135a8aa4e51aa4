format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.733552
t_contact_thumb_s: 0.790435
contact_lag_s: 0.056883
t_liftoff_s: 1.095045
first_force_mean_N: 0.099423
first_force_sd_N: 0.022749
first_force_slope_N_per_s: 0.494
disp_first_mm: 0.9808
disp_lift_mm: 8.0307
disp_total_mm: 8.7424
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.524
peak_force_N: [0.8037, 0.7994]
grip_force_N: 0.8
mass_g: 30
speed: fast
designated: none
frames: 53
frame_contact_index: 23
frame_contact_thumb: 24
frame_liftoff: 33
hidden_markers:
  - {marker: o5, first_frame: 23, last_frame: 52}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
