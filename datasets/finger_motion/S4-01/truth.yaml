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
ratio_index: 0.874122
theta_range_deg: [-12.5108, 7.5836, 11.0493, 5.4921, -4.6866]
theta_release_deg: [12.5108, -7.5836, -11.0493, -5.4921, 4.6866]
theta_definition: theta1 index DIP->tip, theta2 index PIP->DIP, theta3 index MCP->PIP, theta4 thumb MCP->IP, theta5 thumb IP->tip; segment line angle in the table/image plane, positive = flexion (distal end turns towards the other digit)
index_tip_disp_mm: 10.7383
thumb_tip_disp_mm: 1.5464
peak_force_N: 3.1744
compression_mm: 12.2956
t_peak_s: 1.2431
frame_peak: 37
vision: false
frames: 81
hidden_markers:
  []
marker_plane_mm_per_px: 0.87134
files: {markers: truth_markers.csv, leds: truth_leds.csv}
