format: grasp-truth/1
experiment: displacement
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.714718
t_contact_thumb_s: 0.757612
contact_lag_s: 0.042894
t_liftoff_s: 1.047082
first_force_mean_N: 0.102122
first_force_sd_N: 0.031258
first_force_slope_N_per_s: 0.1798
disp_first_mm: 0.4118
disp_lift_mm: 5.4648
disp_total_mm: 5.7988
ratio_index: ~
theta_range_deg: ~
max_height_mm: 48.823
peak_force_N: [0.8051, 0.7998]
grip_force_N: 0.8
mass_g: 30
speed: fast
designated: none
frames: 52
frame_contact_index: 22
frame_contact_thumb: 23
frame_liftoff: 32
hidden_markers:
  - {marker: o2, first_frame: 23, last_frame: 51}
  - {marker: o5, first_frame: 21, last_frame: 51}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
