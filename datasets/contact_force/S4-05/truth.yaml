format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.957955
t_contact_thumb_s: 0.955759
contact_lag_s: -0.002196
t_liftoff_s: 1.311583
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 4.9314
disp_total_mm: 4.9314
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.996
peak_force_N: [2.2829, 2.5408]
grip_force_N: 2.3301
mass_g: 230
speed: natural
designated: none
frames: 62
frame_contact_index: 29
frame_contact_thumb: 29
frame_liftoff: 40
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 53}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
