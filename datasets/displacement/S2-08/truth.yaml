format: grasp-truth/1
experiment: displacement
subject: S2
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.22066
t_contact_thumb_s: 1.103521
contact_lag_s: -0.117139
t_liftoff_s: 1.617851
first_force_mean_N: 0.095403
first_force_sd_N: 0.019901
first_force_slope_N_per_s: 0.5537
disp_first_mm: 0
disp_lift_mm: 0.0968
disp_total_mm: 0.0968
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.528
peak_force_N: [3.2383, 3.2334]
grip_force_N: 3.2225
mass_g: 300
speed: slow
designated: none
frames: 74
frame_contact_index: 37
frame_contact_thumb: 34
frame_liftoff: 49
hidden_markers:
  - {marker: o2, first_frame: 36, last_frame: 73}
  - {marker: o5, first_frame: 35, last_frame: 73}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
