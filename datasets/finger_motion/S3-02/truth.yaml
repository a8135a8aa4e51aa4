format: grasp-truth/1
experiment: finger_motion
subject: S3
first_finger: ~
pattern: ~
t_contact_index_s: ~
t_contact_thumb_s: ~
t_liftoff_s: ~
first_force_mean_N: ~
disp_first_mm: ~
disp_lift_mm: ~
ratio_index: 0.918684
theta_range_deg: [-5.5757, 2.4584, 8.5123, 2.4512, -1.9729]
theta_release_deg: [5.5757, -2.4584, -8.5123, -2.4512, 1.9729]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 7.1146
thumb_tip_disp_mm: 0.6297
peak_force_N: 2.1305
compression_mm: 7.7577
t_peak_s: 1.235
frame_peak: 37
vision: true
frames: 79
hidden_markers:
  []
marker_plane_mm_per_px: 0.859001
files: {markers: truth_markers.csv, leds: truth_leds.csv}
