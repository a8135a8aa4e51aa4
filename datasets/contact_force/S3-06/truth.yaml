format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.879669
t_contact_thumb_s: 0.937951
contact_lag_s: 0.058283
t_liftoff_s: 1.293585
first_force_mean_N: 0.109343
first_force_sd_N: 0.035675
first_force_slope_N_per_s: 1.9792
disp_first_mm: 0
disp_lift_mm: 2.8422
disp_total_mm: 2.8422
ratio_index: ~
theta_range_deg: ~
max_height_mm: 48.996
peak_force_N: [2.0083, 2.0294]
grip_force_N: 2.0036
mass_g: 230
speed: natural
designated: index
frames: 62
frame_contact_index: 27
frame_contact_thumb: 29
frame_liftoff: 39
hidden_markers:
  - {marker: o5, first_frame: 26, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
