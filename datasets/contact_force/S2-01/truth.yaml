format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 1.036847
t_contact_thumb_s: 1.03477
contact_lag_s: -0.002077
t_liftoff_s: 1.383298
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 3.5948
disp_total_mm: 3.5948
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.35
peak_force_N: [1.9, 1.9598]
grip_force_N: 1.8973
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 32
frame_contact_thumb: 32
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 31, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
