# Section 3.2.3 of Lai, Wang & Hsu (2023), Figures 16-18: the four ARI-SRBs, each under the A_g
# its beta was read for (beta = 0.45 at 0.2 g, 0.24 at 0.3 g, 0.16 at 0.4 g, 0.1 at 0.6 g), and
# the IRM-SRB (beta = 0), for T_g = 0.1 ... 1 s and 1 ... 10 s; R_a, R_d by eqs (23), (24).
name: paper-ari-tg
title: "Section 3.2.3 (Figures 16-18): ARI-SRBs, varying T_g"
defaults:
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105,
            roller_mass_ratio: 0.005}
jobs:
  - name: ari-tg
    kind: sweep
    parameter: T_g
    values: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    series:
      - {label: "beta = 0.45, A_g = 0.2 g", beta: 0.45, A_g: 0.2}
      - {label: "beta = 0.24, A_g = 0.3 g", beta: 0.24, A_g: 0.3}
      - {label: "beta = 0.16, A_g = 0.4 g", beta: 0.16, A_g: 0.4}
      - {label: "beta = 0.1, A_g = 0.6 g", beta: 0.1, A_g: 0.6}
    baseline: {name: "IRM-SRB (beta = 0)", beta: 0}
    compare: r
    target: 0.0822
