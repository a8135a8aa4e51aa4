format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 1.014953
t_contact_thumb_s: 1.013816
contact_lag_s: -0.001137
t_liftoff_s: 1.339471
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.9598
disp_total_mm: 2.9598
ratio_index: ~
theta_range_deg: ~
max_height_mm: 42.914
peak_force_N: [2.0348, 2.0378]
grip_force_N: 2.0304
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 31
frame_contact_thumb: 31
frame_liftoff: 41
hidden_markers:
  - {marker: o2, first_frame: 37, last_frame: 40}
  - {marker: o2, first_frame: 43, last_frame: 44}
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
