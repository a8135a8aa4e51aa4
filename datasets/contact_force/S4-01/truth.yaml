format: grasp-truth/1
experiment: contact_force
subject: S4
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.057776
t_contact_thumb_s: 0.972104
contact_lag_s: -0.085671
t_liftoff_s: 1.38571
first_force_mean_N: 0.166417
first_force_sd_N: 0.045333
first_force_slope_N_per_s: -0.6624
disp_first_mm: 0
disp_lift_mm: 1.0772
disp_total_mm: 1.0772
ratio_index: ~
theta_range_deg: ~
max_height_mm: 46.248
peak_force_N: [2.4808, 2.4782]
grip_force_N: 2.4645
mass_g: 230
speed: natural
designated: none
frames: 65
frame_contact_index: 32
frame_contact_thumb: 30
frame_liftoff: 42
hidden_markers:
  - {marker: o5, first_frame: 29, last_frame: 64}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
