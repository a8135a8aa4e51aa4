format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.97494
t_contact_thumb_s: 1.02555
contact_lag_s: 0.050611
t_liftoff_s: 1.368879
first_force_mean_N: 0.104263
first_force_sd_N: 0.037065
first_force_slope_N_per_s: 1.767
disp_first_mm: 0
disp_lift_mm: 4.1159
disp_total_mm: 4.1159
ratio_index: ~
theta_range_deg: ~
max_height_mm: 42.185
peak_force_N: [2.0377, 2.0448]
grip_force_N: 2.0373
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 30
frame_contact_thumb: 31
frame_liftoff: 42
hidden_markers:
  - {marker: o2, first_frame: 33, last_frame: 63}
  - {marker: o5, first_frame: 30, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
