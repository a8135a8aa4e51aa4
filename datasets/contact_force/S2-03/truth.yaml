format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.025089
t_contact_thumb_s: 1.157603
contact_lag_s: 0.132514
t_liftoff_s: 1.451103
first_force_mean_N: 0.161513
first_force_sd_N: 0.060543
first_force_slope_N_per_s: 1.1667
disp_first_mm: 0
disp_lift_mm: 1.1933
disp_total_mm: 1.1933
ratio_index: ~
theta_range_deg: ~
max_height_mm: 45.553
peak_force_N: [1.9777, 1.9858]
grip_force_N: 1.9666
mass_g: 230
speed: natural
designated: none
frames: 67
frame_contact_index: 31
frame_contact_thumb: 35
frame_liftoff: 44
hidden_markers:
  - {marker: o5, first_frame: 34, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
