format: grasp-study/1
name: bad
experiment: contact_force
forces:
  rate_hz: 100
  columns: {time: t_s, index: index_N, thumb: thumb_N}
camera:
  fps: 30
  scale: {marker_spacing_mm: 20, between: [o1, o9]}
  markers: {object: [o1, o2, o3]}
