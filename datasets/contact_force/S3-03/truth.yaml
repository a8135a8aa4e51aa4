format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.007458
t_contact_thumb_s: 0.908766
contact_lag_s: -0.098692
t_liftoff_s: 1.297251
first_force_mean_N: 0.097508
first_force_sd_N: 0.028984
first_force_slope_N_per_s: -0.3034
disp_first_mm: 0
disp_lift_mm: 0.2707
disp_total_mm: 0.2707
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.402
peak_force_N: [2.0864, 2.2024]
grip_force_N: 2.0964
mass_g: 230
speed: natural
designated: none
frames: 61
frame_contact_index: 31
frame_contact_thumb: 28
frame_liftoff: 39
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
