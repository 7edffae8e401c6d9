name: x
dt: 1e-2
units: g
acceleration: [0.1, 0.2]
