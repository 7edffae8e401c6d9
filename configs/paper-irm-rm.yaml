# Section 2.3.2 of Lai, Wang & Hsu (2023), Figure 5: the IRM-SRB against the SRB for roller mass
# ratios R_m = 0 ... 0.5 under eq (16) harmonic excitation with A_g = 0.3 g, T_g = 1 s (Table 1).
# Err_a and Err_d (eqs 17, 18) compare each IRM-SRB with the SRB (R_m = 0).
name: paper-irm-rm
title: "Section 2.3.2 (Figure 5): IRM-SRB, varying R_m"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105}
  amplitude: 0.3   # [g] A_g
  period: 1.0      # [s] T_g (T_0 = 25 T_g, T = 200 T_g)
jobs:
  - name: irm-rm
    kind: sweep
    parameter: R_m
    values: {start: 0.0, stop: 0.5, step: 0.05}
    baseline: {name: "SRB (R_m = 0)", R_m: 0}
    compare: err     # Err_a, Err_d: eqs (17), (18)
