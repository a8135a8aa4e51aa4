format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.979887
t_contact_thumb_s: 1.030292
contact_lag_s: 0.050404
t_liftoff_s: 1.34241
first_force_mean_N: 0.079107
first_force_sd_N: 0.037537
first_force_slope_N_per_s: 2.8012
disp_first_mm: 0
disp_lift_mm: 5.4436
disp_total_mm: 5.4436
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.177
peak_force_N: [2.5097, 2.5061]
grip_force_N: 2.5023
mass_g: 230
speed: natural
designated: index
frames: 64
frame_contact_index: 30
frame_contact_thumb: 31
frame_liftoff: 41
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
