format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.941323
t_contact_thumb_s: 0.998817
contact_lag_s: 0.057494
t_liftoff_s: 1.404924
first_force_mean_N: 0.11487
first_force_sd_N: 0.049039
first_force_slope_N_per_s: 3.3458
disp_first_mm: 0
disp_lift_mm: 4.8691
disp_total_mm: 4.8691
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.459
peak_force_N: [2.225, 2.2197]
grip_force_N: 2.2173
mass_g: 230
speed: natural
designated: index
frames: 65
frame_contact_index: 29
frame_contact_thumb: 30
frame_liftoff: 43
hidden_markers:
  - {marker: o2, first_frame: 33, last_frame: 64}
  - {marker: o5, first_frame: 28, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
