name: x
units: g
acceleration: [0.1, 0.2]
