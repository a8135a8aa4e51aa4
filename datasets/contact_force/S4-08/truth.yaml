format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.101782
t_contact_thumb_s: 1.011544
contact_lag_s: -0.090239
t_liftoff_s: 1.381158
first_force_mean_N: 0.191343
first_force_sd_N: 0.062594
first_force_slope_N_per_s: -0.6599
disp_first_mm: 0
disp_lift_mm: 1.4052
disp_total_mm: 1.4052
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.741
peak_force_N: [2.189, 2.279]
grip_force_N: 2.2262
mass_g: 230
speed: natural
designated: thumb
frames: 65
frame_contact_index: 34
frame_contact_thumb: 31
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 34, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
