format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.091022
t_contact_thumb_s: 1.136563
contact_lag_s: 0.045541
t_liftoff_s: 1.540566
first_force_mean_N: 0.097534
first_force_sd_N: 0.038553
first_force_slope_N_per_s: 2.9048
disp_first_mm: 0
disp_lift_mm: 2.8189
disp_total_mm: 2.8189
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.055
peak_force_N: [1.2732, 1.2898]
grip_force_N: 1.2763
mass_g: 120
speed: slow
designated: none
frames: 74
frame_contact_index: 33
frame_contact_thumb: 35
frame_liftoff: 47
hidden_markers:
  []
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
