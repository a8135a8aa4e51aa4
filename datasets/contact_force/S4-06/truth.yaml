format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 1.032815
t_contact_thumb_s: 1.111398
contact_lag_s: 0.078583
t_liftoff_s: 1.455998
first_force_mean_N: 0.11684
first_force_sd_N: 0.062258
first_force_slope_N_per_s: 2.9629
disp_first_mm: 0
disp_lift_mm: 2.8025
disp_total_mm: 2.8025
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.414
peak_force_N: [2.1111, 2.1131]
grip_force_N: 2.1106
mass_g: 230
speed: natural
designated: index
frames: 67
frame_contact_index: 31
frame_contact_thumb: 34
frame_liftoff: 44
hidden_markers:
  - {marker: o5, first_frame: 31, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
