format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.982123
t_contact_thumb_s: 0.982134
contact_lag_s: 1.1e-05
t_liftoff_s: 1.278583
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.5854
disp_total_mm: 2.5854
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.742
peak_force_N: [2.0919, 2.0926]
grip_force_N: 2.0884
mass_g: 230
speed: natural
designated: none
frames: 61
frame_contact_index: 30
frame_contact_thumb: 30
frame_liftoff: 39
hidden_markers:
  - {marker: o2, first_frame: 28, last_frame: 60}
  - {marker: o5, first_frame: 27, last_frame: 60}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
