format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.975463
t_contact_thumb_s: 1.028951
contact_lag_s: 0.053487
t_liftoff_s: 1.313123
first_force_mean_N: 0.107379
first_force_sd_N: 0.044374
first_force_slope_N_per_s: 3.1453
disp_first_mm: 0
disp_lift_mm: 2.8348
disp_total_mm: 2.8348
ratio_index: ~
theta_range_deg: ~
max_height_mm: 48.761
peak_force_N: [2.2217, 2.2195]
grip_force_N: 2.2075
mass_g: 230
speed: natural
designated: none
frames: 62
frame_contact_index: 30
frame_contact_thumb: 31
frame_liftoff: 40
hidden_markers:
  - {marker: o2, first_frame: 31, last_frame: 61}
  - {marker: o5, first_frame: 28, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
