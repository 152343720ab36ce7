# How many wheels: four, six or eight, each of the smallest size that meets the requirements.
id: wheel-count-trade
vehicle: curiosity
soils: [marssim-sand]
slopes: [0 deg, 15 deg]
# The closed form: this example is also the forward-sweep benchmark, whose millions of
# designs need it (the default wheel model is Wong-Reece; docs/models.md compares them).
model: bekker
variables:
  wheels.count: {min: 4, max: 8}
  wheels.diameter: {min: 0.15 m, max: 1.0 m}
  wheels.width: {min: 0.05 m, max: 0.6 m}
constraints:
  sinkage: {max: 3 cm}
  drawbar_pull_to_weight: {min: 0.1}
objective: {minimize: wheel_volume}
