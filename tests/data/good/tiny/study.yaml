# A tiny hand-written study exercising every optional part of FORMATS.md.
format: grasp-study/1
name: tiny
experiment: contact_force
object: {mass_g: 230, width_mm: 55, height_mm: 100, markers: [o1, o2, o3]}
forces:
  rate_hz: 100
  columns:
    time: t_s
    index: index_N
    thumb: {column: thumb_V, scale_N_per_V: 2.0, offset_V: 0.5}
    table: [load1_N, load2_N]
  lowpass_hz: 10
camera:
  fps: 10
  scale: {marker_spacing_mm: 20, between: [o1, o3]}
  leds:
    object_table: {x: 24, y: 20, r: 7}
    index_object: {x: 64, y: 20, r: 7}
    thumb_object: {x: 104, y: 20, r: 7}
  markers:
    object: [o1, o2, o3]
