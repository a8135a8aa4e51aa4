# Shipped sweep for `grasp simulate --sweep` (format grasp-scenarios/1): each entry overlays the
# base scenario (and, under `gains:`, the base gains). Reproduces the thesis's comparisons:
# Fig. 6.8 (with/without synchronization, two start positions), Fig. 6.4 (pads, approach speed),
# Fig. 6.9 (force-only vs position+force grip), plus the mismatched motors and object offsets a
# tuner should see.
format: grasp-scenarios/1
scenarios:
  - {name: sync}
  - {name: no-sync, gains: {approach: {alpha_d: 0, alpha_v: 0}}}
  - {name: sync-20-10, start: {d1_mm: 20, d2_mm: 10}}
  - {name: no-sync-20-10, start: {d1_mm: 20, d2_mm: 10}, gains: {approach: {alpha_d: 0, alpha_v: 0}}}
  - {name: mismatch, motor_mismatch: {k_t_scale: 0.7}}
  - {name: offset-plus5, object: {offset_mm: 5}}
  - {name: offset-minus5, object: {offset_mm: -5}}
  - {name: pad-acrylic, duration_s: 4, start: {d1_mm: 10, d2_mm: 30}, pads: {finger1: acrylic, finger2: acrylic}, gains: {approach: {mode: constant_voltage}}}
  - {name: pad-rubber, duration_s: 4, start: {d1_mm: 10, d2_mm: 30}, pads: {finger1: rubber, finger2: rubber}, gains: {approach: {mode: constant_voltage}}}
  - {name: pad-gel, duration_s: 4, start: {d1_mm: 10, d2_mm: 30}, pads: {finger1: gel, finger2: gel}, gains: {approach: {mode: constant_voltage}}}
  - {name: rubber-3V, start: {d1_mm: 10, d2_mm: 30}, gains: {approach: {mode: constant_voltage, voltage_V: 3}}}
  - {name: grip-force-only, start: {d1_mm: 0.3, d2_mm: 0.3}, table: {mu_static: 0, mu_kinetic: 0}, pads: {finger2: gel}, motor_mismatch: {k_t_scale: 0.6}, duration_s: 2, gains: {grip: {beta_d: 0, target_N: 1.0}}}
  - {name: grip-position-force, start: {d1_mm: 0.3, d2_mm: 0.3}, table: {mu_static: 0, mu_kinetic: 0}, pads: {finger2: gel}, motor_mismatch: {k_t_scale: 0.6}, duration_s: 2, gains: {grip: {target_N: 1.0}}}
