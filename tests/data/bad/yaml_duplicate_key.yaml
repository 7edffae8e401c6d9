name: x
dt: 0.01
units: g
dt: 0.02
acceleration: [0.1, 0.2]
