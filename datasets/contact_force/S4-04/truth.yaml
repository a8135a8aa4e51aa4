format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.144131
t_contact_thumb_s: 1.049647
contact_lag_s: -0.094484
t_liftoff_s: 1.438396
first_force_mean_N: 0.144722
first_force_sd_N: 0.035103
first_force_slope_N_per_s: -0.0317
disp_first_mm: 0
disp_lift_mm: 1.2447
disp_total_mm: 1.2447
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.65
peak_force_N: [2.4054, 2.4514]
grip_force_N: 2.4168
mass_g: 230
speed: natural
designated: thumb
frames: 65
frame_contact_index: 35
frame_contact_thumb: 32
frame_liftoff: 44
hidden_markers:
  - {marker: o5, first_frame: 35, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
