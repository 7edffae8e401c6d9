name: x
dt: 0.01
units: g
acceleration: [0.1, .nan, 0.2]
