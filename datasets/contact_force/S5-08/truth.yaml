format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 0.996377
t_contact_thumb_s: 0.908543
contact_lag_s: -0.087834
t_liftoff_s: 1.344409
first_force_mean_N: 0.193139
first_force_sd_N: 0.05785
first_force_slope_N_per_s: 1.4494
disp_first_mm: 0
disp_lift_mm: 0.4258
disp_total_mm: 0.4258
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.459
peak_force_N: [2.1585, 2.1646]
grip_force_N: 2.1596
mass_g: 230
speed: natural
designated: thumb
frames: 62
frame_contact_index: 30
frame_contact_thumb: 28
frame_liftoff: 41
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
