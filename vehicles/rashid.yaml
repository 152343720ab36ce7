id: rashid
name: Rashid (Emirates Lunar Mission rover, lost with the Hakuto-R Mission 1 lander)
source: "GitHub Autonomous-Mission-Systems-Lab/roverdevkit, data/rovers.yaml (commit 8cbca973), entry Rashid, every value below marked as published: mass 10 kg, 4 wheels, wheel radius 100 mm, wheel width 80 mm, 14 grousers of 15 mm (flight grouser), all citing Hurrell et al. 2025, Space Science Reviews 221:37; wheelbase 0.50 m citing Els et al., LPSC 2021, abstract 1905 (footprint 0.535 x 0.539 m)."
gravity: moon
mass: 10 kg
locomotion: wheeled
wheels:
  count: 4
  diameter: 20 cm
  width: 8 cm
  grousers: {count: 14, height: 15 mm}
  per_rut: 2
geometry:
  wheelbase: 0.50 m
provenance:
  mass:
    stated: roverdevkit rovers.yaml (marked published, citing Hurrell et al. 2025; not checked against the paper)
  wheels.count:
    stated: roverdevkit rovers.yaml (marked published, citing Hurrell et al. 2025)
  wheels.diameter:
    derived: twice roverdevkit's wheel radius of 100 mm (marked published, citing Hurrell et al. 2025)
  wheels.width:
    stated: roverdevkit rovers.yaml, 80 mm (marked published, citing Hurrell et al. 2025)
  wheels.grousers.count:
    stated: roverdevkit rovers.yaml, 14 (flight grouser, marked published, citing Hurrell et al. 2025)
  wheels.grousers.height:
    stated: roverdevkit rovers.yaml, 15 mm (flight grouser, marked published, citing Hurrell et al. 2025)
  wheels.per_rut:
    derived: four wheels in two lines of two
  geometry.wheelbase:
    stated: roverdevkit rovers.yaml, 0.50 m (marked published, citing Els et al., LPSC 2021, abstract 1905)
notes: "PROVISIONAL. Every value comes from a GitHub data file (roverdevkit) that marks it as published and cites Hurrell et al. 2025 (Space Science Reviews 221:37) and Els et al. (LPSC 2021, #1905); those papers were not retrieved, so the values could not be checked against them. Diameter 20 cm is derived from the 100 mm radius. driven is left at the default (all). per_rut 2 follows from the four-wheel layout of two lines of two wheels. The footprint of 0.535 x 0.539 m is the chassis footprint, not the track width, so no track width is given. Ground clearance and CG height not found."
