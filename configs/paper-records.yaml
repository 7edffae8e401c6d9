# Section 3.3 of Lai, Wang & Hsu (2023), Figures 19-23: the four ARI-SRBs (beta = 0.45, 0.24,
# 0.16, 0.1) against the IRM-SRB (beta = 0, R_m = 0.005) under the far-field (Table 2) and
# pulse-like near-fault (Table 3) records: R_a, R_d (eqs 23, 24) per record ordered by No., PGA
# and PGV; response spectra (Figure 19); loops under six records (Figure 22).
# Records missing from the records folder are reported in the results, not an error.
name: paper-records
title: "Section 3.3 (Figures 19-23): ARI-SRBs and IRM-SRB under ground motion"
defaults:
  records_dir: ../../shared/records/peer   # the shared folder beside the clone
  bearing: {mass: 1000, theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105,
            roller_mass_ratio: 0.005}
jobs:
  - name: records
    kind: sweep
    records: [far-field, near-fault]
    on_missing: skip
    parameter: beta
    values: [0.45, 0.24, 0.16, 0.1]
    baseline: {name: "IRM-SRB (beta = 0)", beta: 0}
    compare: r
    pga_lines: [0.2, 0.3, 0.4, 0.6]        # the A_g the betas were read for (Figures 20b, 21b)
    loops_records: [FF-7, FF-24, FF-4, NF-34, NF-16, NF-9]   # Figure 22
    spectra: true                           # Figure 19(a)
    spectra_records: [FF-7, FF-24, FF-4, NF-34, NF-16, NF-9] # Figure 19(b)
