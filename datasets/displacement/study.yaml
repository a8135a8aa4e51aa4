format: grasp-study/1
name: displacement
experiment: displacement
object: {mass_g: 30, width_mm: 66, height_mm: 115, markers: [o1, o2, o3, o4, o5]}
camera:
  fps: 30
  scale: {mm_per_px: 0.776}
  polarity: dark
  leds:
    object_table: {x: 12, y: 10, r: 4}
    index_object: {x: 32, y: 10, r: 4}
    thumb_object: {x: 52, y: 10, r: 4}
  markers:
    object: [o1, o2, o3, o4, o5]
generated_by: {tool: grasp generate, experiment: displacement, subjects: 3, trials: 8, seed: 1, fps: 30, noise_scale: 1, codec: mjpg, raw_volts: false, width_px: 320, height_px: 240, focal_px: 625, camera_height_mm: 600}
