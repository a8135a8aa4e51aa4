format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.219037
t_contact_thumb_s: 1.132814
contact_lag_s: -0.086223
t_liftoff_s: 1.640651
first_force_mean_N: 0.159991
first_force_sd_N: 0.053766
first_force_slope_N_per_s: 1.0959
disp_first_mm: 0
disp_lift_mm: 1.4519
disp_total_mm: 1.4519
ratio_index: ~
theta_range_deg: ~
max_height_mm: 39.593
peak_force_N: [3.0611, 3.3125]
grip_force_N: 3.0564
mass_g: 300
speed: slow
designated: none
frames: 76
frame_contact_index: 37
frame_contact_thumb: 34
frame_liftoff: 50
hidden_markers:
  - {marker: o5, first_frame: 37, last_frame: 75}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
