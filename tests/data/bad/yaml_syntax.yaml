name: x
dt: [0.01
units: g
