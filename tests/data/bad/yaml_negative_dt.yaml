name: x
dt: -0.01
units: g
acceleration: [0.1, 0.2]
