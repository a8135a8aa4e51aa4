format: grasp-truth/1
experiment: contact_force
subject: S3
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.917555
t_contact_thumb_s: 0.916867
contact_lag_s: -0.000688
t_liftoff_s: 1.285524
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.468
disp_total_mm: 2.468
ratio_index: ~
theta_range_deg: ~
max_height_mm: 43.877
peak_force_N: [2.2929, 2.2947]
grip_force_N: 2.2886
mass_g: 230
speed: natural
designated: none
frames: 61
frame_contact_index: 28
frame_contact_thumb: 28
frame_liftoff: 39
hidden_markers:
  []
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
