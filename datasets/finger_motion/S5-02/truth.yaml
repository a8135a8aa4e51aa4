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
ratio_index: 0.736354
theta_range_deg: [-6.3434, 4.4137, 5.8261, 4.7266, -4.6208]
theta_release_deg: [6.3434, -4.4137, -5.8261, -4.7266, 4.6208]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 6.1484
thumb_tip_disp_mm: 2.2014
peak_force_N: 2.2695
compression_mm: 8.3613
t_peak_s: 1.0918
frame_peak: 33
vision: true
frames: 82
hidden_markers:
  []
marker_plane_mm_per_px: 0.864286
files: {markers: truth_markers.csv, leds: truth_leds.csv}
