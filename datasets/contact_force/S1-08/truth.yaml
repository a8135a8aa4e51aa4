format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.071952
t_contact_thumb_s: 0.933909
contact_lag_s: -0.138043
t_liftoff_s: 1.457619
first_force_mean_N: 0.22357
first_force_sd_N: 0.061583
first_force_slope_N_per_s: -0.3122
disp_first_mm: 0
disp_lift_mm: 0.8523
disp_total_mm: 0.8523
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.314
peak_force_N: [2.246, 2.246]
grip_force_N: 2.2346
mass_g: 230
speed: natural
designated: thumb
frames: 67
frame_contact_index: 33
frame_contact_thumb: 29
frame_liftoff: 44
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
