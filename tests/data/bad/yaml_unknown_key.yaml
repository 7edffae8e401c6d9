name: x
dt: 0.01
unit: g
acceleration: [0.1, 0.2]
