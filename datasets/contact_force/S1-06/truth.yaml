format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.918502
t_contact_thumb_s: 0.963836
contact_lag_s: 0.045333
t_liftoff_s: 1.362221
first_force_mean_N: 0.090569
first_force_sd_N: 0.041229
first_force_slope_N_per_s: 3.6073
disp_first_mm: 0
disp_lift_mm: 2.7293
disp_total_mm: 2.7293
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.987
peak_force_N: [2.4545, 2.4655]
grip_force_N: 2.4462
mass_g: 230
speed: natural
designated: index
frames: 64
frame_contact_index: 28
frame_contact_thumb: 29
frame_liftoff: 41
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
