format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.110929
t_contact_thumb_s: 1.284019
contact_lag_s: 0.173091
t_liftoff_s: 1.74968
first_force_mean_N: 0.151963
first_force_sd_N: 0.060341
first_force_slope_N_per_s: 0.8446
disp_first_mm: 0
disp_lift_mm: 0.8872
disp_total_mm: 0.8872
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.122
peak_force_N: [2.52, 2.5144]
grip_force_N: 2.5111
mass_g: 300
speed: slow
designated: none
frames: 80
frame_contact_index: 34
frame_contact_thumb: 39
frame_liftoff: 53
hidden_markers:
  []
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
