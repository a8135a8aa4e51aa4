format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.055064
t_contact_thumb_s: 1.102253
contact_lag_s: 0.04719
t_liftoff_s: 1.49209
first_force_mean_N: 0.180991
first_force_sd_N: 0.052688
first_force_slope_N_per_s: 0.0095
disp_first_mm: 0
disp_lift_mm: 2.8131
disp_total_mm: 2.8131
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.964
peak_force_N: [1.0248, 1.0763]
grip_force_N: 1.0216
mass_g: 120
speed: slow
designated: none
frames: 74
frame_contact_index: 32
frame_contact_thumb: 34
frame_liftoff: 45
hidden_markers:
  - {marker: o5, first_frame: 32, last_frame: 73}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
