name: x
dt: 0.01
units: g
acceleration:
  - 0.1
  - 1.0e3
  - 0.2
