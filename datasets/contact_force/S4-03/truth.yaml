format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.018326
t_contact_thumb_s: 1.081783
contact_lag_s: 0.063457
t_liftoff_s: 1.436102
first_force_mean_N: 0.10076
first_force_sd_N: 0.044064
first_force_slope_N_per_s: 2.538
disp_first_mm: 0
disp_lift_mm: 4.8642
disp_total_mm: 4.8642
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.273
peak_force_N: [2.2687, 2.2665]
grip_force_N: 2.2613
mass_g: 230
speed: natural
designated: none
frames: 67
frame_contact_index: 31
frame_contact_thumb: 33
frame_liftoff: 44
hidden_markers:
  - {marker: o5, first_frame: 30, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
