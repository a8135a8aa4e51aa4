format: grasp-truth/1
experiment: contact_force
subject: S2
first_finger: thumb
first_finger_video: thumb
pattern: III
t_contact_index_s: 1.080021
t_contact_thumb_s: 0.997467
contact_lag_s: -0.082554
t_liftoff_s: 1.478966
first_force_mean_N: 0.124688
first_force_sd_N: 0.029638
first_force_slope_N_per_s: -0.5804
disp_first_mm: 0
disp_lift_mm: 1.4208
disp_total_mm: 1.4208
ratio_index: ~
theta_range_deg: ~
max_height_mm: 41.346
peak_force_N: [2.1795, 2.1729]
grip_force_N: 2.1618
mass_g: 230
speed: natural
designated: thumb
frames: 67
frame_contact_index: 33
frame_contact_thumb: 30
frame_liftoff: 45
hidden_markers:
  - {marker: o2, first_frame: 31, last_frame: 66}
  - {marker: o5, first_frame: 31, last_frame: 66}
marker_plane_mm_per_px: 0.8
files: {markers: truth_markers.csv, leds: truth_leds.csv, forces: truth_forces.csv}
