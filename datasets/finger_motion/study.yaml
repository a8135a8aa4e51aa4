format: grasp-study/1
name: finger-motion
experiment: finger_motion
object: {mass_g: 15, width_mm: 55, height_mm: 12, markers: []}
camera:
  fps: 30
  scale: {mm_per_px: 0.864}
  polarity: dark
  leds:
    object_table: {x: 12, y: 10, r: 4}
    index_object: {x: 32, y: 10, r: 4}
    thumb_object: {x: 52, y: 10, r: 4}
  markers:
    object: []
    index: [index_mcp, index_pip, index_dip, index_tip]
    thumb: [thumb_mcp, thumb_ip, thumb_tip]
generated_by: {tool: grasp generate, experiment: finger_motion, subjects: 5, trials: 2, seed: 1, fps: 30, noise_scale: 1, codec: mjpg, raw_volts: false, width_px: 320, height_px: 240, focal_px: 625, camera_height_mm: 600}
