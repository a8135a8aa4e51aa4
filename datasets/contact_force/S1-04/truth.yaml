format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.080149
t_contact_thumb_s: 0.997385
contact_lag_s: -0.082763
t_liftoff_s: 1.327947
first_force_mean_N: 0.136761
first_force_sd_N: 0.040171
first_force_slope_N_per_s: 0.6135
disp_first_mm: 0
disp_lift_mm: 0.3993
disp_total_mm: 0.3993
ratio_index: ~
theta_range_deg: ~
max_height_mm: 48.677
peak_force_N: [2.0101, 2.0113]
grip_force_N: 2.0083
mass_g: 230
speed: natural
designated: thumb
frames: 62
frame_contact_index: 33
frame_contact_thumb: 30
frame_liftoff: 40
hidden_markers:
  - {marker: o2, first_frame: 39, last_frame: 39}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
