format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.022923
t_contact_thumb_s: 0.936169
contact_lag_s: -0.086754
t_liftoff_s: 1.381138
first_force_mean_N: 0.154021
first_force_sd_N: 0.039795
first_force_slope_N_per_s: -1.2045
disp_first_mm: 0
disp_lift_mm: 0.7342
disp_total_mm: 0.7342
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.456
peak_force_N: [2.4467, 2.4505]
grip_force_N: 2.4439
mass_g: 230
speed: natural
designated: none
frames: 65
frame_contact_index: 31
frame_contact_thumb: 29
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 31, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
