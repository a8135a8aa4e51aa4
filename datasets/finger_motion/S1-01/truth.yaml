format: grasp-truth/1
experiment: finger_motion
subject: S1
first_finger: ~
pattern: ~
t_contact_index_s: ~
t_contact_thumb_s: ~
t_liftoff_s: ~
first_force_mean_N: ~
disp_first_mm: ~
disp_lift_mm: ~
ratio_index: 0.891743
theta_range_deg: [-5.3641, 1.992, 9.0123, 4.0383, -3.224]
theta_release_deg: [5.3641, -1.992, -9.0123, -4.0383, 3.224]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 7.2206
thumb_tip_disp_mm: 0.8766
peak_force_N: 2.211
compression_mm: 8.1072
t_peak_s: 1.1434
frame_peak: 34
vision: false
frames: 78
hidden_markers:
  []
marker_plane_mm_per_px: 0.860999
files: {markers: truth_markers.csv, leds: truth_leds.csv}
