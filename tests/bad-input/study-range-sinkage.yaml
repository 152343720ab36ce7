# A negative sinkage (accepted before: a study's limits had no range).
id: study-range-sinkage
vehicle: apollo-lrv
soils: [lunar-regolith]
slopes: [0 deg, 10 deg]
model: bekker
multipass: true
variables:
  wheels.diameter: {min: 0.3 m, max: 1.2 m}
  wheels.width: {min: 0.1 m, max: 0.5 m}
constraints:
  sinkage: {max: -3 cm}
  drawbar_pull_to_weight: {min: 0.15}
  torque_per_driven_wheel: {max: 120 N m}
objective: {minimize: wheel_volume}
algorithm: auto
