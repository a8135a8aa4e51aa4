format: grasp-study/1
name: contact-force
experiment: contact_force
object: {mass_g: 230, width_mm: 55, height_mm: 100, markers: [o1, o2, o3, o4, o5]}
forces:
  rate_hz: 200
  columns:
    time: t_s
    index: index_N
    thumb: thumb_N
    table: [load1_N, load2_N, load3_N]
  lowpass_hz: 10
camera:
  fps: 30
  scale: {mm_per_px: 0.8}
  polarity: dark
  leds:
    object_table: {x: 12, y: 10, r: 4}
    index_object: {x: 32, y: 10, r: 4}
    thumb_object: {x: 52, y: 10, r: 4}
  markers:
    object: [o1, o2, o3, o4, o5]
generated_by: {tool: grasp generate, experiment: contact_force, subjects: 5, trials: 8, seed: 1, fps: 30, noise_scale: 1, codec: mjpg, raw_volts: false, width_px: 320, height_px: 240, focal_px: 625, camera_height_mm: 600}
