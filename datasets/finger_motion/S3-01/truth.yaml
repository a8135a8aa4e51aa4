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
ratio_index: 0.874546
theta_range_deg: [-7.4324, 4.8116, 7.3039, 3.3206, -2.8121]
theta_release_deg: [7.4324, -4.8116, -7.3039, -3.3206, 2.8121]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 6.7389
thumb_tip_disp_mm: 0.9667
peak_force_N: 2.1213
compression_mm: 7.7169
t_peak_s: 1.1014
frame_peak: 33
vision: false
frames: 77
hidden_markers:
  []
marker_plane_mm_per_px: 0.867422
files: {markers: truth_markers.csv, leds: truth_leds.csv}
