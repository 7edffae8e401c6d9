# The 12 values of same_series.AT2 in cm/s2 (x 981).
name: same_series_cms2
dt: 0.01
units: cm/s2
acceleration: [9.81, -19.62, 29.43, -39.24, 49.05, -58.86, 68.67, -78.48, 88.29, -98.1, 107.91, -117.72]
