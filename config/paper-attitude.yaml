# The paper's scenario (config/paper.yaml) with model errors that act on the attitude dynamics.
# In paper.yaml the single run's C_l, C_m, C_n x 1.2 and inertias x 1.2 cancel exactly in
# p, q, r dot (moment / inertia): only the mass factor changes anything (NOTES.md item 16). Here the
# coefficient and inertia factors are drawn independently, each wider than paper.yaml's, and the
# single run takes a corner that does not cancel: moment / inertia = 1.2/0.85 = 1.41 (roll),
# 0.8/1.15 = 0.70 (pitch), 1.15/0.85 = 1.35 (yaw).
# Only what differs from paper.yaml is here (`extends:`, as paper-realtime.yaml does it).
extends: paper.yaml

scenario:
  name: paper-attitude

uncertainty:                  # what the single run's plant flies (the controller stays nominal)
  Cl_factor: 1.2
  Cm_factor: 0.8
  Cn_factor: 1.15
  Ixx_factor: 0.85
  Iyy_factor: 1.15
  Izz_factor: 0.85
  mass_factor: 0.8

monte_carlo:                  # independent uniform draws per run, both controllers on the same draw
  dispersion:
    Cl_factor: [0.7, 1.3]
    Cm_factor: [0.7, 1.3]
    Cn_factor: [0.7, 1.3]
    Ixx_factor: [0.7, 1.3]
    Iyy_factor: [0.7, 1.3]
    Izz_factor: [0.7, 1.3]
    mass_factor: [0.8, 1.2]
