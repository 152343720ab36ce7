# A Curiosity-class rover that must climb 15 deg on two Mars soils.
id: mars-two-soils
vehicle: curiosity
soils: [marssim-sand, dry-sand-lll]
slopes: [0 deg, 10 deg]
# The closed form: this example is also the forward-sweep benchmark, whose millions of
# designs need it (the default wheel model is Wong-Reece; docs/models.md compares them).
model: bekker
variables:
  wheels.diameter: {min: 0.3 m, max: 1.0 m}
  wheels.width: {min: 0.15 m, max: 0.6 m}
constraints:
  sinkage: {max: 4 cm}
  max_slope: {min: 15 deg}
  energy_per_metre: {max: 3000 J/m}
objective: {minimize: wheel_volume}
