format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.040459
t_contact_thumb_s: 0.955637
contact_lag_s: -0.084822
t_liftoff_s: 1.364067
first_force_mean_N: 0.17374
first_force_sd_N: 0.049864
first_force_slope_N_per_s: 1.7258
disp_first_mm: 0
disp_lift_mm: 1.3598
disp_total_mm: 1.3598
ratio_index: ~
theta_range_deg: ~
max_height_mm: 49.523
peak_force_N: [2.2277, 2.2363]
grip_force_N: 2.2254
mass_g: 230
speed: natural
designated: none
frames: 65
frame_contact_index: 32
frame_contact_thumb: 29
frame_liftoff: 41
hidden_markers:
  - {marker: o2, first_frame: 30, last_frame: 64}
  - {marker: o5, first_frame: 29, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
