format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.013437
t_contact_thumb_s: 0.917156
contact_lag_s: -0.096281
t_liftoff_s: 1.322116
first_force_mean_N: 0.180601
first_force_sd_N: 0.049839
first_force_slope_N_per_s: 0.9397
disp_first_mm: 0
disp_lift_mm: 0.4193
disp_total_mm: 0.4193
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.632
peak_force_N: [2.3863, 2.3878]
grip_force_N: 2.374
mass_g: 230
speed: natural
designated: none
frames: 62
frame_contact_index: 31
frame_contact_thumb: 28
frame_liftoff: 40
hidden_markers:
  - {marker: o2, first_frame: 37, last_frame: 40}
  - {marker: o2, first_frame: 42, last_frame: 51}
  - {marker: o5, first_frame: 29, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
