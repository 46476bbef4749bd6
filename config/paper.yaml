# The paper's scenario (Yu, Li, Zhang, IEEE TIE 2017, section V) with the defaults of
# shared/paper/NOTES.md where the paper is silent. Degrees at this edge; radians inside.
scenario:
  name: paper
  duration_s: 20.0
  seed: 1                     # noise seed of the single run; Monte Carlo seeds derive from --seed

initial_state:                # section V.A, with H(0) = 30 km (NOTES.md erratum 2)
  x_m: 0.0
  y_m: 0.0
  altitude_m: 30000.0
  V_mps: 3000.0
  gamma_deg: 0.0
  chi_deg: 0.0
  mu_deg: 0.0
  alpha_deg: 2.0
  beta_deg: 0.0
  p_degps: 0.0
  q_degps: 0.0
  r_degps: 0.0

vehicle:                      # section V.A: the nominal vehicle the controller knows
  mass_kg: 641.7
  span_m: 0.8
  chord_m: 0.8
  ref_area_m2: 0.5024
  Ixx_kgm2: 65.12
  Iyy_kgm2: 247.26
  Izz_kgm2: 247.26
  gravity_mps2: 9.80665

uncertainty:                  # section V.B(2): what the plant flies (controller stays nominal)
  Cl_factor: 1.2
  Cm_factor: 1.2
  Cn_factor: 1.2
  Ixx_factor: 1.2
  Iyy_factor: 1.2
  Izz_factor: 1.2
  mass_factor: 0.8

aero_validity:                # winged-cone hypersonic fits; inputs are clamped to this range
  mach_min: 4.0
  mach_max: 24.0
  alpha_min_deg: -4.0
  alpha_max_deg: 12.0
  deflection_max_deg: 20.0

steps:
  plant_step_s: 0.001         # RK4
  control_period_s: 0.001     # observers and law; 0.002 and 0.005 work too

reference:                    # piecewise-constant commands [t_s, value_deg] through a critically
  omega_n_radps: 2.0          # damped second-order filter
  mu_deg: [[0.0, 0.0], [2.0, 10.0], [10.0, -10.0], [16.0, 0.0]]
  alpha_deg: [[0.0, 2.0], [1.0, 6.0], [12.0, 4.0]]
  beta_deg: [[0.0, 0.0]]

actuators:                    # 40/(s+40) per surface, driven by u_F = Lambda u + rho (eq. 14)
  bandwidth_radps: 40.0
  position_limit_deg: 30.0
  rate_limit_degps: 200.0

faults:                       # eqs. (41)-(43): jump at 4 s, ramp to 9 s, hold; rho in degrees
  aileron:
    mode: gain_bias
    gain:     {before: 1.0, start: 0.7, end: 0.4, t_start_s: 4.0, t_end_s: 9.0}
    bias_deg: {before: 0.0, start: 5.0, end: 9.0, t_start_s: 4.0, t_end_s: 9.0}
  elevator:
    mode: gain_bias
    gain:     {before: 1.0, start: 0.7, end: 0.5, t_start_s: 4.0, t_end_s: 9.0}
    bias_deg: {before: 0.0, start: -9.0, end: 9.0, t_start_s: 4.0, t_end_s: 9.0}
  rudder:
    mode: gain_bias
    gain:     {before: 1.0, start: 0.7, end: 0.5, t_start_s: 4.0, t_end_s: 9.0}
    bias_deg: {before: 0.0, start: 9.0, end: -10.0, t_start_s: 4.0, t_end_s: 9.0}

noise:                        # NOTES.md erratum 11: std 0.1 deg and 0.1 deg/s
  enabled: true
  attitude_std_deg: 0.1
  rate_std_degps: 0.1
  dynamic_pressure_std_Pa: 0.0
  mach_std: 0.0
  V_std_mps: 0.0
  gamma_std_deg: 0.0

controller:                   # shared by both controllers: the comparison is fair
  k1: 4.0
  k2: 4.0
  r2: 0.8
  r1_rule: homogeneous        # homogeneous: r1 = r2/(2 - r2), the exponent for which (37) is
                              # homogeneous, hence finite-time (NOTES.md erratum 13); paper:
                              # r1 = 2 r2/(2 - r2) as printed, accepted only for r2 < 2/3 (r1 < 1)
  eta1: 2.0
  eta2: 0.5
  r3: 0.8
  dz2_source: fixed_time_differentiator   # fixed_time_differentiator | filtered_derivative | observer_direct
  observer:                   # eqs. (21)-(23); L1, L2 bound ||dDelta/dt|| (NOTES.md erratum 6)
    l1: 8.0
    l2: 5.0
    l3: 5.0
    l4: 6.0
    l5: 2.0
    l6: 4.0
    p: 1.5
    L1: 1.0
    L2: 0.9
    max_substep_s: 0.00025    # Euler substeps of the observers (0: one step per control period).
                              # Chosen on the observer/effort metrics (README, "Observer
                              # discretisation"): 4 substeps cut the noise-free Delta_1 error 7x
                              # and the elevator chatter 13x; with noise they equal 10 substeps
  differentiator:             # Remark 13
    k1: 15.0
    k2: 60.0
    mu: 1.0
    filter_tau_s: 0.02        # for dz2_source: filtered_derivative
    max_substep_s: 0.0002     # internal Euler substeps of the differentiator

controllers: [proposed, baseline]

monte_carlo:                  # the headline: paired runs, each factor drawn uniformly in its range
  runs: 200                   # the default report's count (--monte-carlo N overrides, 0 skips)
  dispersion:
    Cl_factor: [0.8, 1.2]
    Cm_factor: [0.8, 1.2]
    Cn_factor: [0.8, 1.2]
    Ixx_factor: [0.8, 1.2]
    Iyy_factor: [0.8, 1.2]
    Izz_factor: [0.8, 1.2]
    mass_factor: [0.8, 1.2]
