# Shipped controller gains for `grasp simulate` (format grasp-gains/1, see FORMATS.md).
# Synchronization weights, threshold/hold and grip force are the thesis's hand-set values
# (§6.2.3, §6.3.3); the PID gains were set by hand on the default finger model (README,
# "Grasp simulation"). Identical to graspkit::control::Gains{}; `grasp tune` writes better ones.
format: grasp-gains/1
provenance: {source: thesis hand-set values (graspkit defaults)}
controller: {period_s: 0.01, u_max_V: 12}       # §6.2.3: period 0.01 s
approach:
  mode: sync_pid        # sync_pid (eq. 6.7) | constant_voltage
  kp: 400               # V/m on e_s
  ki: 20                # V/(m s)
  kd: 0                 # V s/m (derivative on the measurement)
  alpha_d: 0.75         # §6.3.3
  alpha_v: 0.1          # s, §6.3.3
  aim_mm: 2             # set-point this far inside the object face: arrive at ~6 mm/s
  voltage_V: 1.5        # constant_voltage mode only
first_contact:
  threshold_N: 0.16     # §6.2.3: contact detection threshold
  hold_N: 0.16          # §6.2.1: human first-contact mean force
  kp: 0.5               # V/N
  ki: 1                 # V/(N s)
  kd: 0
grip:
  kp: 0.5               # V/N on e_f of eq. 6.8
  ki: 1
  kd: 0
  beta_d: 500           # N/m
  beta_f: 1
  position: differential  # differential (object motion from the camera) | absolute (literal §6.3.2)
  target_N: 1.6         # §6.2.3
  tolerance: 0.1        # |f - target| <= 10 % counts as gripped ...
  settle_s: 0.1         # ... on both fingers for 0.1 s
positioning:            # read by the positioning module (simplex visual servoing, ch. 3-4)
  centering_gain: 0.8
  # method: S | M | Si | Mi | GN | H | Hi | B | MB | MiB; B (Broyden Gauss-Newton servo, ch. 2) is
  # the one that reaches <= 2 mm / 0.5 deg within 40 moves from every Table 4.3 start
  simplex: {method: B, reflection: 1, expansion: 2, contraction: 0.5, shrink: 0.5}
  # servo: {max_step_rad: 0.25, ...}   # B's settings (README: positioning); absent = the defaults
  max_moves: 100
  handoff_tolerance_mm: 10   # §6.3.1: positioning leaves up to 10 mm
