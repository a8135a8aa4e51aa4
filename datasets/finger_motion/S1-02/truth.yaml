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
ratio_index: 0.796597
theta_range_deg: [-6.772, 2.5049, 10.5461, 1.8643, -2.9815]
theta_release_deg: [6.772, -2.5049, -10.5461, -1.8643, 2.9815]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 9.1794
thumb_tip_disp_mm: 2.3439
peak_force_N: 2.9994
compression_mm: 11.5347
t_peak_s: 1.1815
frame_peak: 35
vision: true
frames: 81
hidden_markers:
  []
marker_plane_mm_per_px: 0.864341
files: {markers: truth_markers.csv, leds: truth_leds.csv}
