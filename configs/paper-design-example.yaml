# Section 4 of Lai, Wang & Hsu (2023): the design example.
# 4 t on four SRBs (one of them an ARI-SRB), PGA demand 0.4 g, target 0.1 g:
# eq (10) gives theta_u = 0, theta_l = 5 deg and F_D = 550 N per SRB; the harmonic check
# (A_g = 0.4 g, T_g = 0.5 s) gives beta = 0.295; FF-7 and NF-34 verify it.
name: paper-design-example
title: "Section 4: design example (4 t, PGA 0.4 g, target 0.1 g)"
defaults:
  records_dir: ../../shared/records/peer   # the shared folder beside the clone
jobs:
  - name: size
    kind: size
    pga: 0.4          # [g] PGA demand = A_g of the harmonic check
    target: 0.1       # [g] acceleration target
    mass: 4000        # [kg]
    srbs: 4           # friction bearings sharing F_D
    theta_u: 0        # [deg] flat upper plate
    period: 0.5       # [s] "a sufficiently larger period (e.g., 0.5 s)"
  - name: verify
    kind: verify
    design: size      # the size job above
    records: [FF-7, NF-34]
    on_missing: skip  # NF-34 is reported missing where its file is absent
