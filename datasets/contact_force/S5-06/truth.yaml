format: grasp-truth/1
experiment: contact_force
subject: S5
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.875099
t_contact_thumb_s: 0.963044
contact_lag_s: 0.087946
t_liftoff_s: 1.315944
first_force_mean_N: 0.133679
first_force_sd_N: 0.047964
first_force_slope_N_per_s: 1.5825
disp_first_mm: 0
disp_lift_mm: 1.5158
disp_total_mm: 1.5158
ratio_index: ~
theta_range_deg: ~
max_height_mm: 44.378
peak_force_N: [2.09, 2.0877]
grip_force_N: 2.0786
mass_g: 230
speed: natural
designated: index
frames: 62
frame_contact_index: 27
frame_contact_thumb: 29
frame_liftoff: 40
hidden_markers:
  - {marker: o5, first_frame: 28, last_frame: 61}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
