format: grasp-gripper-truth/1
seed: 1
noise_scale: 1
parameters:
  R_ohm: 2.2999999999999998
  L_H: 0.0017071013152100264
  k_t_Nm_per_A: 0.017818442218197183
  J_kgm2: 1.9609719230756306e-06
  lead_m: 0.001
  m_carriage_kg: 0.050000000000000003
  c_N_s_per_m: 5
  F_c_N: 0.64672775309335273
  F_s_N: 0.64672775309335273
  v_s_m_per_s: 0.001
  v_eps_m_per_s: 0.00020000000000000001
  k_f_N_per_m: 4701.7962275658392
  c_f_N_s_per_m: 0.5
  m_tip_kg: 0.0050000000000000001
pad: {material: rubber, k_N_per_m_n: 200000, n: 1.5, alpha_s_per_m: 0.59999999999999998}
sensors: {rate_hz: 1000, dac_step_V: 0.001, encoder_step_mm: 0.00050000000000000001, gauge_noise_N: 0.01, adc_step_N: 0.00244140625}
logs:
  chirp: {input: chirp, duration_s: 2.5}
  prbs: {input: prbs, duration_s: 2.5}
  steps: {input: steps, duration_s: 2}
  approach: {input: approach-until-contact, duration_s: 3, wall_mm: 3.9113580479111771, contacts: 2}
  validate: {input: prbs+approach-until-contact, duration_s: 3, wall_mm: 6.4707521324902322, contacts: 1}
