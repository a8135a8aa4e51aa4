format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.032473
t_contact_thumb_s: 0.950154
contact_lag_s: -0.082318
t_liftoff_s: 1.39052
first_force_mean_N: 0.111284
first_force_sd_N: 0.02551
first_force_slope_N_per_s: 0.7023
disp_first_mm: 0
disp_lift_mm: 0.793
disp_total_mm: 0.793
ratio_index: ~
theta_range_deg: ~
max_height_mm: 45.512
peak_force_N: [2.2592, 2.2611]
grip_force_N: 2.2586
mass_g: 230
speed: natural
designated: thumb
frames: 64
frame_contact_index: 31
frame_contact_thumb: 29
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
