# Section 2.3.3 of Lai, Wang & Hsu (2023), Figure 6: SRB (R_m = 0) and IRM-SRB (R_m = 0.2) for
# A_g = 0.1 ... 1 g, T_g = 1 s (Table 1); Err_a and Err_d by eqs (17), (18).
name: paper-irm-ag
title: "Section 2.3.3 (Figure 6): SRB and IRM-SRB, varying A_g"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105}
  period: 1.0
jobs:
  - name: irm-ag
    kind: sweep
    roller_mass_ratio: 0.2
    parameter: A_g
    values: {start: 0.1, stop: 1.0, step: 0.1}
    baseline: {name: "SRB (R_m = 0)", R_m: 0}
    compare: err
