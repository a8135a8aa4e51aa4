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
ratio_index: 0.704084
theta_range_deg: [-7.0431, 5.1987, 5.5027, 2.447, -3.4553]
theta_release_deg: [7.0431, -5.1987, -5.5027, -2.447, 3.4553]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 5.5008
thumb_tip_disp_mm: 2.3119
peak_force_N: 2.1457
compression_mm: 7.8238
t_peak_s: 1.1826
frame_peak: 35
vision: false
frames: 81
hidden_markers:
  []
marker_plane_mm_per_px: 0.858011
files: {markers: truth_markers.csv, leds: truth_leds.csv}
