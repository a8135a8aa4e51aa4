format: grasp-study/1
name: bad
experiment: contact_force
forces:
  rate_hz: fast
  columns: {time: t_s, index: index_N, thumb: thumb_N}
