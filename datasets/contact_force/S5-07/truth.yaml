format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.056091
t_contact_thumb_s: 0.967481
contact_lag_s: -0.088611
t_liftoff_s: 1.43366
first_force_mean_N: 0.131843
first_force_sd_N: 0.032679
first_force_slope_N_per_s: 1.7502
disp_first_mm: 0
disp_lift_mm: 0.8366
disp_total_mm: 0.8366
ratio_index: ~
theta_range_deg: ~
max_height_mm: 43.598
peak_force_N: [2.4632, 2.462]
grip_force_N: 2.4609
mass_g: 230
speed: natural
designated: none
frames: 67
frame_contact_index: 32
frame_contact_thumb: 30
frame_liftoff: 44
hidden_markers:
  - {marker: o2, first_frame: 30, last_frame: 66}
  - {marker: o5, first_frame: 29, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
