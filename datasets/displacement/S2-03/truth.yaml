format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.759204
t_contact_thumb_s: 0.758687
contact_lag_s: -0.000518
t_liftoff_s: 1.01606
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 3.3785
disp_total_mm: 3.3785
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.617
peak_force_N: [2.1553, 2.1544]
grip_force_N: 2.1397
mass_g: 210
speed: fast
designated: none
frames: 49
frame_contact_index: 23
frame_contact_thumb: 23
frame_liftoff: 31
hidden_markers:
  - {marker: o5, first_frame: 22, last_frame: 48}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
