# The 12 values of same_series.AT2 as a YAML record (units g).
name: same_series
dt: 0.01
units: g
metadata:
  earthquake: "Synthetic Quake"
  station: "Test Station"
  component: "90"
  source: "srbdesign test data"
acceleration: [0.01, -0.02, 0.03, -0.04, 0.05, -0.06, 0.07, -0.08, 0.09, -0.1, 0.11, -0.12]
