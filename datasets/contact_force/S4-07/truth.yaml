format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.129686
t_contact_thumb_s: 1.043944
contact_lag_s: -0.085742
t_liftoff_s: 1.423098
first_force_mean_N: 0.207115
first_force_sd_N: 0.076203
first_force_slope_N_per_s: 1.048
disp_first_mm: 0
disp_lift_mm: 0.6329
disp_total_mm: 0.6329
ratio_index: ~
theta_range_deg: ~
max_height_mm: 45.6
peak_force_N: [2.0591, 2.0818]
grip_force_N: 2.0638
mass_g: 230
speed: natural
designated: none
frames: 67
frame_contact_index: 34
frame_contact_thumb: 32
frame_liftoff: 43
hidden_markers:
  - {marker: o5, first_frame: 33, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
