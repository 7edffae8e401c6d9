# The 66 ground-motion records of Lai, Wang & Hsu (2023), Tables 2 (far-field) and 3
# (pulse-like near-fault), as listed in ../shared/records/paper-tables.tsv. Package data of
# srbdesign (read with importlib.resources); users keep their record files elsewhere
# (--records-dir, $SRBDESIGN_RECORDS or ./records).
#
# id          the paper's number (FF-1 ... FF-25, NF-1 ... NF-41)
# set         far-field (Table 2) | near-fault (Table 3)
# pga_g       the table's PGA [g];  pgv_mps  the table's PGV [m/s]
# source      where the record's file comes from (a key of `sources` below)
# peer_file   the file name PEER NGA-West2 gives the record, where known (null: not yet
#             identified, or not a PEER record). Put it in the records directory as
#             <id>_<peer_file>.
#
# The record files themselves are not part of this repository.
sources:
  PEER NGA-West2:
    url: https://ngawest2.berkeley.edu
    access: free registration
    save_as: "<ID>_<PEER name>.AT2"
  CWA TSMIP:
    # Taiwan's Central Weather Administration (CWA, formerly CWB) strong-motion network;
    # the Meinong 2016 and Hualien 2018 records are not in NGA-West2.
    title: "Taiwan's Central Weather Administration strong-motion network TSMIP"
    url: https://gdms.cwa.gov.tw
    access: free registration
    save_as: "<ID>.yaml (a YAML record, docs/records.md)"
records:
  - id: FF-1
    set: far-field
    earthquake: "Imperial Valley (El Centro)"
    year: 1940
    station: "El Centro Array #9"
    component: "180"
    pga_g: 0.281
    pgv_mps: 0.309
    source: PEER NGA-West2
    peer_file: "RSN6_IMPVALL.I_I-ELC180.AT2"
  - id: FF-2
    set: far-field
    earthquake: "Imperial Valley"
    year: 1979
    station: "Delta"
    component: "352"
    pga_g: 0.350
    pgv_mps: 0.330
    source: PEER NGA-West2
    peer_file: "RSN169_IMPVALL.H_H-DLT352.AT2"
  - id: FF-3
    set: far-field
    earthquake: "Superstition Hills"
    year: 1987
    station: "Poe Road (temp)"
    component: "270"
    pga_g: 0.475
    pgv_mps: 0.412
    source: PEER NGA-West2
    peer_file: "RSN725_SUPER.B_B-POE270.AT2"
  - id: FF-4
    set: far-field
    earthquake: "Loma Prieta"
    year: 1989
    station: "Gilroy Array #3"
    component: "000"
    pga_g: 0.559
    pgv_mps: 0.363
    source: PEER NGA-West2
    peer_file: "RSN767_LOMAP_G03000.AT2"
  - id: FF-5
    set: far-field
    earthquake: "Loma Prieta"
    year: 1989
    station: "Capitola"
    component: "090"
    pga_g: 0.439
    pgv_mps: 0.296
    source: PEER NGA-West2
    peer_file: "RSN752_LOMAP_CAP090.AT2"
  - id: FF-6
    set: far-field
    earthquake: "Manjil, Iran"
    year: 1990
    station: "Abbar"
    component: "L"
    pga_g: 0.515
    pgv_mps: 0.425
    source: PEER NGA-West2
    peer_file: "RSN1633_MANJIL_ABBAR--L.AT2"
  - id: FF-7
    set: far-field
    earthquake: "Landers"
    year: 1992
    station: "Yermo Fire Station"
    component: "360"
    pga_g: 0.152
    pgv_mps: 0.291
    source: PEER NGA-West2
    peer_file: "RSN900_LANDERS_YER360.AT2"
  - id: FF-8
    set: far-field
    earthquake: "Northridge"
    year: 1994
    station: "Beverly Hills - 12520 Mulhol"
    component: "035"
    pga_g: 0.621
    pgv_mps: 0.288
    source: PEER NGA-West2
    peer_file: "RSN952_NORTHR_MU2035.AT2"
  - id: FF-9
    set: far-field
    earthquake: "Northridge"
    year: 1994
    station: "Canyon Country - W Lost Cany"
    component: "270"
    pga_g: 0.472
    pgv_mps: 0.411
    source: PEER NGA-West2
    peer_file: "RSN960_NORTHR_LOS270.AT2"
  - id: FF-10
    set: far-field
    earthquake: "Northridge"
    year: 1994
    station: "LA - Saturn St"
    component: "020"
    pga_g: 0.468
    pgv_mps: 0.372
    source: PEER NGA-West2
    peer_file: "RSN1003_NORTHR_STN020.AT2"
  - id: FF-11
    set: far-field
    earthquake: "Northridge"
    year: 1994
    station: "LA - Hollywood Stor FF"
    component: "360"
    pga_g: 0.358
    pgv_mps: 0.274
    source: PEER NGA-West2
    peer_file: null
  - id: FF-12
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Nishi-Akashi"
    component: "000"
    pga_g: 0.483
    pgv_mps: 0.468
    source: PEER NGA-West2
    peer_file: "RSN1111_KOBE_NIS000.AT2"
  - id: FF-13
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Tadoka"
    component: "000"
    pga_g: 0.296
    pgv_mps: 0.245
    source: PEER NGA-West2
    peer_file: null
  - id: FF-14
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Kakogawa"
    component: "000"
    pga_g: 0.240
    pgv_mps: 0.208
    source: PEER NGA-West2
    peer_file: null
  - id: FF-15
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Shin-Osaka"
    component: "090"
    pga_g: 0.233
    pgv_mps: 0.218
    source: PEER NGA-West2
    peer_file: "RSN1116_KOBE_SHI090.AT2"
  - id: FF-16
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "MRG"
    component: "000"
    pga_g: 0.214
    pgv_mps: 0.270
    source: PEER NGA-West2
    peer_file: "RSN1110_KOBE_MRG000.AT2"
  - id: FF-17
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Fukushima"
    component: "000"
    pga_g: 0.185
    pgv_mps: 0.314
    source: PEER NGA-West2
    peer_file: "RSN1104_KOBE_FKS000.AT2"
  - id: FF-18
    set: far-field
    earthquake: "Kobe, Japan"
    year: 1995
    station: "Yae"
    component: "000"
    pga_g: 0.158
    pgv_mps: 0.212
    source: PEER NGA-West2
    peer_file: "RSN1121_KOBE_YAE000.AT2"
  - id: FF-19
    set: far-field
    earthquake: "Kocaeli, Turkey"
    year: 1999
    station: "Duzce"
    component: "270"
    pga_g: 0.364
    pgv_mps: 0.577
    source: PEER NGA-West2
    peer_file: "RSN1158_KOCAELI_DZC270.AT2"
  - id: FF-20
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU074"
    component: "EW"
    pga_g: 0.597
    pgv_mps: 0.704
    source: PEER NGA-West2
    peer_file: null
  - id: FF-21
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU045"
    component: "NS"
    pga_g: 0.522
    pgv_mps: 0.460
    source: PEER NGA-West2
    peer_file: "RSN1485_CHICHI_TCU045-N.AT2"
  - id: FF-22
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU088"
    component: "EW"
    pga_g: 0.519
    pgv_mps: 0.137
    source: PEER NGA-West2
    peer_file: "RSN1520_CHICHI_TCU088-E.AT2"
  - id: FF-23
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU047"
    component: "NS"
    pga_g: 0.407
    pgv_mps: 0.333
    source: PEER NGA-West2
    peer_file: null
  - id: FF-24
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "NST"
    component: "NS"
    pga_g: 0.399
    pgv_mps: 0.329
    source: PEER NGA-West2
    peer_file: "NST-N.AT2"
  - id: FF-25
    set: far-field
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU089"
    component: "EW"
    pga_g: 0.355
    pgv_mps: 0.508
    source: PEER NGA-West2
    peer_file: null
  - id: NF-1
    set: near-fault
    earthquake: "San Fernando"
    year: 1971
    station: "Pacoima Dam (upper left abut)"
    component: "164"
    pga_g: 1.129
    pgv_mps: 1.144
    source: PEER NGA-West2
    peer_file: "RSN77_SFERN_PUL164.AT2"
  - id: NF-2
    set: near-fault
    earthquake: "Superstition Hills"
    year: 1987
    station: "Parachute Test Site"
    component: "225"
    pga_g: 0.429
    pgv_mps: 1.342
    source: PEER NGA-West2
    peer_file: "RSN723_SUPER.B_B-PTS225.AT2"
  - id: NF-3
    set: near-fault
    earthquake: "Loma Prieta"
    year: 1989
    station: "Los Gatos - Lexington Dam"
    component: "090"
    pga_g: 0.409
    pgv_mps: 0.957
    source: PEER NGA-West2
    peer_file: "RSN3548_LOMAP_LEX090.AT2"
  - id: NF-4
    set: near-fault
    earthquake: "Cape Mendocino"
    year: 1992
    station: "Petrolia"
    component: "090"
    pga_g: 0.605
    pgv_mps: 0.885
    source: PEER NGA-West2
    peer_file: "RSN828_CAPEMEND_PET090.AT2"
  - id: NF-5
    set: near-fault
    earthquake: "Erzincan, Turkey"
    year: 1992
    station: "Erzincan"
    component: "NS"
    pga_g: 0.385
    pgv_mps: 1.071
    source: PEER NGA-West2
    peer_file: null
  - id: NF-6
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Pacoima Dam (upper left)"
    component: "194"
    pga_g: 0.989
    pgv_mps: 1.033
    source: PEER NGA-West2
    peer_file: null
  - id: NF-7
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Rinaldi Receiving Sta"
    component: "228"
    pga_g: 0.869
    pgv_mps: 1.479
    source: PEER NGA-West2
    peer_file: "RSN1063_NORTHR_RRS228.AT2"
  - id: NF-8
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Sylmar - Converter Sta East"
    component: "011"
    pga_g: 0.851
    pgv_mps: 1.209
    source: PEER NGA-West2
    peer_file: "RSN1085_NORTHR_SCE011.AT2"
  - id: NF-9
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Sylmar - Olive View Med FF"
    component: "360"
    pga_g: 0.798
    pgv_mps: 1.293
    source: PEER NGA-West2
    peer_file: "RSN1086_NORTHR_SYL360.AT2"
  - id: NF-10
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Sylmar - Converter Sta"
    component: "052"
    pga_g: 0.617
    pgv_mps: 1.162
    source: PEER NGA-West2
    peer_file: "RSN1084_NORTHR_SCS052.AT2"
  - id: NF-11
    set: near-fault
    earthquake: "Northridge"
    year: 1994
    station: "Jensen Filter Plant Generator Bldg"
    component: "022"
    pga_g: 0.569
    pgv_mps: 0.761
    source: PEER NGA-West2
    peer_file: "RSN983_NORTHR_JGB022.AT2"
  - id: NF-12
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU067"
    component: "EW"
    pga_g: 0.498
    pgv_mps: 0.983
    source: PEER NGA-West2
    peer_file: "RSN1504_CHICHI_TCU067-E.AT2"
  - id: NF-13
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "CHY101"
    component: "NS"
    pga_g: 0.398
    pgv_mps: 1.073
    source: PEER NGA-West2
    peer_file: "RSN1244_CHICHI_CHY101-N.AT2"
  - id: NF-14
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU052"
    component: "EW"
    pga_g: 0.357
    pgv_mps: 1.746
    source: PEER NGA-West2
    peer_file: "RSN1492_CHICHI_TCU052-E.AT2"
  - id: NF-15
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "CHY101"
    component: "EW"
    pga_g: 0.340
    pgv_mps: 0.672
    source: PEER NGA-West2
    peer_file: "RSN1244_CHICHI_CHY101-E.AT2"
  - id: NF-16
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU075"
    component: "EW"
    pga_g: 0.330
    pgv_mps: 1.161
    source: PEER NGA-West2
    peer_file: "RSN1510_CHICHI_TCU075-E.AT2"
  - id: NF-17
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU102"
    component: "EW"
    pga_g: 0.310
    pgv_mps: 0.874
    source: PEER NGA-West2
    peer_file: "RSN1529_CHICHI_TCU102-E.AT2"
  - id: NF-18
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "CHY024"
    component: "EW"
    pga_g: 0.282
    pgv_mps: 0.529
    source: PEER NGA-West2
    peer_file: "RSN1193_CHICHI_CHY024-E.AT2"
  - id: NF-19
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU063"
    component: "EW"
    pga_g: 0.183
    pgv_mps: 0.440
    source: PEER NGA-West2
    peer_file: "RSN1501_CHICHI_TCU063-E.AT2"
  - id: NF-20
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU102"
    component: "NS"
    pga_g: 0.172
    pgv_mps: 0.713
    source: PEER NGA-West2
    peer_file: "RSN1529_CHICHI_TCU102-N.AT2"
  - id: NF-21
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU128"
    component: "NS"
    pga_g: 0.166
    pgv_mps: 0.626
    source: PEER NGA-West2
    peer_file: "TCU128-N.AT2"
  - id: NF-22
    set: near-fault
    earthquake: "Chi-Chi, Taiwan"
    year: 1999
    station: "TCU128"
    component: "EW"
    pga_g: 0.144
    pgv_mps: 0.642
    source: PEER NGA-West2
    peer_file: "RSN1548_CHICHI_TCU128-E.AT2"
  - id: NF-23
    set: near-fault
    earthquake: "Kocaeli, Turkey"
    year: 1999
    station: "Yarimca"
    component: "150"
    pga_g: 0.320
    pgv_mps: 0.719
    source: PEER NGA-West2
    peer_file: "RSN1176_KOCAELI_YPT150.AT2"
  - id: NF-24
    set: near-fault
    earthquake: "Kocaeli, Turkey"
    year: 1999
    station: "Yarimca"
    component: "060"
    pga_g: 0.226
    pgv_mps: 0.697
    source: PEER NGA-West2
    peer_file: "RSN1176_KOCAELI_YPT060.AT2"
  - id: NF-25
    set: near-fault
    earthquake: "Darfield, New Zealand"
    year: 2010
    station: "HORC"
    component: "S72E"
    pga_g: 0.472
    pgv_mps: 0.698
    source: PEER NGA-West2
    peer_file: "RSN6911_DARFIELD_HORCS72E.AT2"
  - id: NF-26
    set: near-fault
    earthquake: "Meinong, Taiwan"
    year: 2016
    station: "CHY089"
    component: "NS"
    pga_g: 0.288
    pgv_mps: 0.577
    source: CWA TSMIP
    peer_file: null
  - id: NF-27
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA019"
    component: "EW"
    pga_g: 0.411
    pgv_mps: 1.384
    source: CWA TSMIP
    peer_file: null
  - id: NF-28
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA008"
    component: "NS"
    pga_g: 0.343
    pgv_mps: 0.861
    source: CWA TSMIP
    peer_file: null
  - id: NF-29
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "MND016"
    component: "EW"
    pga_g: 0.306
    pgv_mps: 1.336
    source: CWA TSMIP
    peer_file: null
  - id: NF-30
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA007"
    component: "EW"
    pga_g: 0.295
    pgv_mps: 1.034
    source: CWA TSMIP
    peer_file: null
  - id: NF-31
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA012"
    component: "EW"
    pga_g: 0.285
    pgv_mps: 0.866
    source: CWA TSMIP
    peer_file: null
  - id: NF-32
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA063"
    component: "NS"
    pga_g: 0.258
    pgv_mps: 0.997
    source: CWA TSMIP
    peer_file: null
  - id: NF-33
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA028"
    component: "NS"
    pga_g: 0.258
    pgv_mps: 0.517
    source: CWA TSMIP
    peer_file: null
  - id: NF-34
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA009"
    component: "EW"
    pga_g: 0.255
    pgv_mps: 1.104
    source: CWA TSMIP
    peer_file: null
  - id: NF-35
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA008"
    component: "EW"
    pga_g: 0.235
    pgv_mps: 0.992
    source: CWA TSMIP
    peer_file: null
  - id: NF-36
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA062"
    component: "EW"
    pga_g: 0.213
    pgv_mps: 0.956
    source: CWA TSMIP
    peer_file: null
  - id: NF-37
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "TRB042"
    component: "EW"
    pga_g: 0.208
    pgv_mps: 0.656
    source: CWA TSMIP
    peer_file: null
  - id: NF-38
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA062"
    component: "NS"
    pga_g: 0.207
    pgv_mps: 0.764
    source: CWA TSMIP
    peer_file: null
  - id: NF-39
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA011"
    component: "NS"
    pga_g: 0.203
    pgv_mps: 0.871
    source: CWA TSMIP
    peer_file: null
  - id: NF-40
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "HWA050"
    component: "NS"
    pga_g: 0.202
    pgv_mps: 0.763
    source: CWA TSMIP
    peer_file: null
  - id: NF-41
    set: near-fault
    earthquake: "Hualien, Taiwan"
    year: 2018
    station: "TRB042"
    component: "NS"
    pga_g: 0.190
    pgv_mps: 0.826
    source: CWA TSMIP
    peer_file: null
