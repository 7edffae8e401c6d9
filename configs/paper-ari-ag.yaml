# Section 3.2.2 of Lai, Wang & Hsu (2023), Figures 13-15: the four ARI-SRBs of Section 3.2.1
# (beta = 0.45, 0.24, 0.16, 0.1) and the IRM-SRB (beta = 0, R_m = 0.005) for A_g = 0.1 ... 1 g,
# T_g = 1 s. R_a and R_d (eqs 23, 24) compare each ARI-SRB with the IRM-SRB.
name: paper-ari-ag
title: "Section 3.2.2 (Figures 13-15): ARI-SRBs, varying A_g"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105,
            roller_mass_ratio: 0.005}
  period: 1.0
jobs:
  - name: ari-ag
    kind: sweep
    parameter: A_g
    values: {start: 0.1, stop: 1.0, step: 0.1}
    series: {parameter: beta, values: [0.45, 0.24, 0.16, 0.1]}
    baseline: {name: "IRM-SRB (beta = 0)", beta: 0}
    compare: r
    target: 0.0822
