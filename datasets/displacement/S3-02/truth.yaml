format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.747294
t_contact_thumb_s: 0.793277
contact_lag_s: 0.045984
t_liftoff_s: 1.120047
first_force_mean_N: 0.125327
first_force_sd_N: 0.044805
first_force_slope_N_per_s: 2.404
disp_first_mm: 0
disp_lift_mm: 2.2367
disp_total_mm: 2.2367
ratio_index: ~
theta_range_deg: ~
max_height_mm: 52.216
peak_force_N: [1.1861, 1.1876]
grip_force_N: 1.1634
mass_g: 120
speed: fast
designated: none
frames: 53
frame_contact_index: 23
frame_contact_thumb: 24
frame_liftoff: 34
hidden_markers:
  - {marker: o5, first_frame: 23, last_frame: 52}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
