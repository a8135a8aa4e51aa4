format: grasp-truth/1
experiment: finger_motion
subject: S5
first_finger: ~
pattern: ~
t_contact_index_s: ~
t_contact_thumb_s: ~
t_liftoff_s: ~
first_force_mean_N: ~
disp_first_mm: ~
disp_lift_mm: ~
ratio_index: 0.71398
theta_range_deg: [-9.0954, 5.7121, 8.6841, 6.5955, -7.0236]
theta_release_deg: [9.0954, -5.7121, -8.6841, -6.5955, 7.0236]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 7.9355
thumb_tip_disp_mm: 3.179
peak_force_N: 2.9056
compression_mm: 11.1275
t_peak_s: 1.2781
frame_peak: 38
vision: false
frames: 82
hidden_markers:
  []
marker_plane_mm_per_px: 0.865502
files: {markers: truth_markers.csv, leds: truth_leds.csv}
