format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.718511
t_contact_thumb_s: 0.715699
contact_lag_s: -0.002812
t_liftoff_s: 0.982788
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 1.7731
disp_total_mm: 1.7731
ratio_index: ~
theta_range_deg: ~
max_height_mm: 45.736
peak_force_N: [2.6712, 2.6768]
grip_force_N: 2.6466
mass_g: 300
speed: fast
designated: none
frames: 49
frame_contact_index: 22
frame_contact_thumb: 22
frame_liftoff: 30
hidden_markers:
  - {marker: o5, first_frame: 20, last_frame: 48}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
