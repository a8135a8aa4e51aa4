format: grasp-truth/1
experiment: finger_motion
subject: S2
first_finger: ~
pattern: ~
t_contact_index_s: ~
t_contact_thumb_s: ~
t_liftoff_s: ~
first_force_mean_N: ~
disp_first_mm: ~
disp_lift_mm: ~
ratio_index: 0.583216
theta_range_deg: [-8.6526, 6.3263, 6.4274, 6.9332, -8.7667]
theta_release_deg: [8.6526, -6.3263, -6.4274, -6.9332, 8.7667]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 7.0993
thumb_tip_disp_mm: 5.0734
peak_force_N: 3.1487
compression_mm: 12.1835
t_peak_s: 1.1685
frame_peak: 35
vision: true
frames: 82
hidden_markers:
  []
marker_plane_mm_per_px: 0.86753
files: {markers: truth_markers.csv, leds: truth_leds.csv}
