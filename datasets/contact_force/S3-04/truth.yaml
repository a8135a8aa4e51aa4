format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 0.984851
t_contact_thumb_s: 0.891964
contact_lag_s: -0.092887
t_liftoff_s: 1.28225
first_force_mean_N: 0.143191
first_force_sd_N: 0.029277
first_force_slope_N_per_s: 0.8824
disp_first_mm: 0
disp_lift_mm: 0.2201
disp_total_mm: 0.2201
ratio_index: ~
theta_range_deg: ~
max_height_mm: 47.685
peak_force_N: [2.311, 2.3131]
grip_force_N: 2.3013
mass_g: 230
speed: natural
designated: thumb
frames: 62
frame_contact_index: 30
frame_contact_thumb: 27
frame_liftoff: 39
hidden_markers:
  - {marker: o5, first_frame: 28, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
