# Section 2.3.4 of Lai, Wang & Hsu (2023), Figure 7: SRB (R_m = 0) and IRM-SRB (R_m = 0.2) for
# T_g = 0.1 ... 1 s and 1 ... 10 s, A_g = 0.3 g (Table 1); Err_a and Err_d by eqs (17), (18).
name: paper-irm-tg
title: "Section 2.3.4 (Figure 7): SRB and IRM-SRB, varying T_g"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105}
  amplitude: 0.3
jobs:
  - name: irm-tg
    kind: sweep
    roller_mass_ratio: 0.2
    parameter: T_g
    values: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    baseline: {name: "SRB (R_m = 0)", R_m: 0}
    compare: err
    loops_ranges: [[0.1, 1], [1, 10]]   # Figures 7(a) and 7(b)
