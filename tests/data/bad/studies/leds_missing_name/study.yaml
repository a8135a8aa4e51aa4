format: grasp-study/1
name: bad
experiment: displacement
object: {mass_g: 30, width_mm: 60, height_mm: 100, markers: [o1, o2]}
camera:
  fps: 30
  scale: {mm_per_px: 0.5}
  leds:
    object_table: {x: 12, y: 10, r: 4}
    index_object: {x: 32, y: 10, r: 4}
    thumb_object: {x: 52, y: 10, r: 4}
