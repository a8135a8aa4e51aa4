format: grasp-truth/1
experiment: contact_force
subject: S1
first_finger: index
first_finger_video: index
pattern: I
t_contact_index_s: 0.905444
t_contact_thumb_s: 0.964041
contact_lag_s: 0.058597
t_liftoff_s: 1.356543
first_force_mean_N: 0.112386
first_force_sd_N: 0.040338
first_force_slope_N_per_s: 2.3404
disp_first_mm: 0
disp_lift_mm: 4.8635
disp_total_mm: 4.8635
ratio_index: ~
theta_range_deg: ~
max_height_mm: 42.747
peak_force_N: [2.425, 2.4221]
grip_force_N: 2.4198
mass_g: 230
speed: natural
designated: none
frames: 64
frame_contact_index: 28
frame_contact_thumb: 29
frame_liftoff: 41
hidden_markers:
  - {marker: o5, first_frame: 28, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
