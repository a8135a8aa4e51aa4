format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.028876
t_contact_thumb_s: 0.935177
contact_lag_s: -0.093699
t_liftoff_s: 1.367789
first_force_mean_N: 0.10417
first_force_sd_N: 0.024097
first_force_slope_N_per_s: 0.5467
disp_first_mm: 0
disp_lift_mm: 0.7852
disp_total_mm: 0.7852
ratio_index: ~
theta_range_deg: ~
max_height_mm: 47.991
peak_force_N: [2.4887, 2.4817]
grip_force_N: 2.4706
mass_g: 230
speed: natural
designated: thumb
frames: 64
frame_contact_index: 31
frame_contact_thumb: 29
frame_liftoff: 42
hidden_markers:
  - {marker: o2, first_frame: 35, last_frame: 63}
  - {marker: o5, first_frame: 29, last_frame: 63}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
