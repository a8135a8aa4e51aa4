format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.16262
t_contact_thumb_s: 1.230389
contact_lag_s: 0.067769
t_liftoff_s: 1.548513
first_force_mean_N: 0.095528
first_force_sd_N: 0.050371
first_force_slope_N_per_s: 3.1531
disp_first_mm: 0
disp_lift_mm: 2.3064
disp_total_mm: 2.3064
ratio_index: ~
theta_range_deg: ~
max_height_mm: 49.009
peak_force_N: [2.0217, 2.0206]
grip_force_N: 2.0155
mass_g: 210
speed: slow
designated: none
frames: 73
frame_contact_index: 35
frame_contact_thumb: 37
frame_liftoff: 47
hidden_markers:
  - {marker: o2, first_frame: 36, last_frame: 72}
  - {marker: o5, first_frame: 34, last_frame: 72}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
