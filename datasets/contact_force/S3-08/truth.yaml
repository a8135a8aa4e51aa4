format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.02569
t_contact_thumb_s: 0.938955
contact_lag_s: -0.086735
t_liftoff_s: 1.381165
first_force_mean_N: 0.172748
first_force_sd_N: 0.046898
first_force_slope_N_per_s: 1.012
disp_first_mm: 0
disp_lift_mm: 0.7428
disp_total_mm: 0.7428
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.761
peak_force_N: [2.3503, 2.3933]
grip_force_N: 2.3432
mass_g: 230
speed: natural
designated: thumb
frames: 65
frame_contact_index: 31
frame_contact_thumb: 29
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 30, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
