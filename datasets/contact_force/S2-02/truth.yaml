format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.942657
t_contact_thumb_s: 0.998072
contact_lag_s: 0.055415
t_liftoff_s: 1.341573
first_force_mean_N: 0.096906
first_force_sd_N: 0.03988
first_force_slope_N_per_s: 2.769
disp_first_mm: 0
disp_lift_mm: 4.2429
disp_total_mm: 4.2429
ratio_index: ~
theta_range_deg: ~
max_height_mm: 40.925
peak_force_N: [2.2017, 2.2228]
grip_force_N: 2.1962
mass_g: 230
speed: natural
designated: index
frames: 62
frame_contact_index: 29
frame_contact_thumb: 30
frame_liftoff: 41
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
