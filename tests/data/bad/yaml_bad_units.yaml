name: x
dt: 0.01
units: ft/s2
acceleration: [0.1, 0.2]
