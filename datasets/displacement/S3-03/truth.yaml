format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.735299
t_contact_thumb_s: 0.734918
contact_lag_s: -0.00038
t_liftoff_s: 1.048926
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 1.8574
disp_total_mm: 1.8574
ratio_index: ~
theta_range_deg: ~
max_height_mm: 43.629
peak_force_N: [2.2171, 2.2231]
grip_force_N: 2.2133
mass_g: 210
speed: fast
designated: none
frames: 50
frame_contact_index: 23
frame_contact_thumb: 23
frame_liftoff: 32
hidden_markers:
  - {marker: o5, first_frame: 23, last_frame: 49}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
