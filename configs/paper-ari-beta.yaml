# Section 3.2.1 of Lai, Wang & Hsu (2023), Figures 10-12: ARI-SRBs with beta = 0 ... 0.45
# (beta = 0 is the IRM-SRB, R_m = 0.005) under A_g = 0.2, 0.3, 0.4, 0.6 g, T_g = 1 s.
# Figure 11 read-out: the largest beta keeping the peak at or below the SRB's eq (10) constant
# acceleration 0.0822 g; the paper reads 0.45, 0.24, 0.16 and 0.1.
name: paper-ari-beta
title: "Section 3.2.1 (Figures 10-12): ARI-SRB, varying beta"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105,
            roller_mass_ratio: 0.005}
  period: 1.0
jobs:
  - name: ari-beta
    kind: sweep
    parameter: beta
    values: {start: 0.0, stop: 0.45, step: 0.05}
    series: {parameter: A_g, values: [0.2, 0.3, 0.4, 0.6]}
    target: 0.0822      # [g] eq (10) constant acceleration of the SRB
    max_beta: true      # Figure 11 read-out per A_g
