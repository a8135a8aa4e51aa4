format: grasp-truth/1
experiment: displacement
subject: S1
first_finger: both
first_finger_video: both
pattern: II
t_contact_index_s: 0.770336
t_contact_thumb_s: 0.769492
contact_lag_s: -0.000844
t_liftoff_s: 1.083127
first_force_mean_N: ~
first_force_sd_N: ~
first_force_slope_N_per_s: ~
disp_first_mm: 0
disp_lift_mm: 2.5643
disp_total_mm: 2.5643
ratio_index: ~
theta_range_deg: ~
max_height_mm: 52.609
peak_force_N: [1.06, 1.0588]
grip_force_N: 1.0575
mass_g: 120
speed: fast
designated: none
frames: 52
frame_contact_index: 24
frame_contact_thumb: 24
frame_liftoff: 33
hidden_markers:
  - {marker: o2, first_frame: 23, last_frame: 51}
  - {marker: o5, first_frame: 22, last_frame: 51}
marker_plane_mm_per_px: 0.776
files: {markers: truth_markers.csv, leds: truth_leds.csv}
