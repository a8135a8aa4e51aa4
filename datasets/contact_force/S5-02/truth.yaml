format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: index
first_finger_video: index
pattern: III
t_contact_index_s: 0.907326
t_contact_thumb_s: 1.003331
contact_lag_s: 0.096005
t_liftoff_s: 1.342695
first_force_mean_N: 0.141376
first_force_sd_N: 0.043453
first_force_slope_N_per_s: 0.1433
disp_first_mm: 0
disp_lift_mm: 2.0408
disp_total_mm: 2.0408
ratio_index: ~
theta_range_deg: ~
max_height_mm: 49.884
peak_force_N: [2.2192, 2.2178]
grip_force_N: 2.2116
mass_g: 230
speed: natural
designated: index
frames: 64
frame_contact_index: 28
frame_contact_thumb: 31
frame_liftoff: 41
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
