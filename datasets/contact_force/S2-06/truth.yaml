format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.032493
t_contact_thumb_s: 1.093442
contact_lag_s: 0.060948
t_liftoff_s: 1.333228
first_force_mean_N: 0.094274
first_force_sd_N: 0.041977
first_force_slope_N_per_s: 2.7617
disp_first_mm: 0
disp_lift_mm: 3.3569
disp_total_mm: 3.3569
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.488
peak_force_N: [2.251, 2.2514]
grip_force_N: 2.2503
mass_g: 230
speed: natural
designated: index
frames: 62
frame_contact_index: 31
frame_contact_thumb: 33
frame_liftoff: 40
hidden_markers:
  - {marker: o5, first_frame: 32, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
