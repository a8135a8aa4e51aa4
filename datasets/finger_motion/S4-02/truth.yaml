format: grasp-truth/1
experiment: finger_motion
subject: S4
first_finger: ~
pattern: ~
t_contact_index_s: ~
t_contact_thumb_s: ~
t_liftoff_s: ~
first_force_mean_N: ~
disp_first_mm: ~
disp_lift_mm: ~
ratio_index: 0.788864
theta_range_deg: [-7.8349, 4.0894, 9.5368, 7.7725, -7.0164]
theta_release_deg: [7.8349, -4.0894, -9.5368, -7.7725, 7.0164]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 8.8264
thumb_tip_disp_mm: 2.3623
peak_force_N: 2.9223
compression_mm: 11.2
t_peak_s: 1.2335
frame_peak: 37
vision: true
frames: 80
hidden_markers:
  []
marker_plane_mm_per_px: 0.871915
files: {markers: truth_markers.csv, leds: truth_leds.csv}
