format: grasp-study/1
name: bad
experiment: finger_motion
camera:
  fps: 30
  scale: {mm_per_px: 0.864}
  markers:
    index: [index_mcp, index_pip, index_dip, index_tip]
    thumb: [thumb_mcp, thumb_ip, thumb_tip]
