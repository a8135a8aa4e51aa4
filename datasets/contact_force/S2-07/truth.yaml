format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 1.00554
t_contact_thumb_s: 1.00453
contact_lag_s: -0.00101
t_liftoff_s: 1.329811
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 3.9899
disp_total_mm: 3.9899
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.396
peak_force_N: [2.4182, 2.4645]
grip_force_N: 2.4098
mass_g: 230
speed: natural
designated: none
frames: 62
frame_contact_index: 31
frame_contact_thumb: 31
frame_liftoff: 40
hidden_markers:
  - {marker: o2, first_frame: 35, last_frame: 39}
  - {marker: o5, first_frame: 29, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
