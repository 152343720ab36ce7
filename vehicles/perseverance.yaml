id: perseverance
name: Perseverance (Mars 2020)
source: "NASA, Mars 2020 rover wheels page, https://mars.nasa.gov/mars2020/spacecraft/rover/wheels/ (six wheels each with its own motor; 20.7 in / 52.5 cm diameter; the four corner wheels steered). JPL news release of 2 Apr 2020, reprinted at https://nation.com.pk/05-Apr-2020/amazing-new-wheels-air-brakes-installed-on-nasa-s-perseverance (48 curved grousers; wheels narrower than Curiosity's). Astronomy Now, 6 Apr 2020, https://astronomynow.com/2020/04/06/perseverance-mars-rover-gets-its-wheels-as-launch-preps-continue/ (\"The 1,025-kilogram (2,260-pound) rover\", secondary). NASA/JPL Mars 2020 rover page, http://mars.jpl.nasa.gov/m2020/mission/rover/ (\"about 3 meters long, 2.7 meters wide, and 2.2 meters tall\", pre-launch). NASA/JPL m2020-urdf-models, https://github.com/nasa-jpl/m2020-urdf-models, commit c422fc6d96f2684521fb64049448d611e670f140: rover/m2020.urdf (joint origins) and rover/meshes/Wheel_*.gltf (wheel meshes), JPL's public model for operations visualization; the derivations are in provenance. Research notes: ../shared/reference/vehicles.md, Perseverance."
gravity: mars
mass: 1025 kg
locomotion: wheeled
wheels:
  count: 6
  diameter: 52.5 cm
  width: 33 cm
  driven: 6
  grousers: {count: 48}
  per_rut: 3
geometry:
  wheelbase: 2.26 m
  length: 3 m
  width: 2.7 m
chassis:
  suspension: rocker-bogie
  wheel_positions: [[1.13 m, 1.0625 m], [-0.05502 m, 1.1845 m], [-1.13 m, 1.0625 m], [1.13 m, -1.0625 m], [-0.05502 m, -1.1845 m], [-1.13 m, -1.0625 m]]
  rocker_pivot: 0.249 m
  bogie_pivot: -0.505 m
provenance:
  mass:
    stated: Astronomy Now, 6 Apr 2020 (secondary), "The 1,025-kilogram (2,260-pound) rover"; JPL's pre-launch "2,300-pound Mars 2020 rover" (1,043 kg) agrees within 2 %
  wheels.count:
    stated: NASA wheels page, "The Perseverance rover has six wheels, each with its own individual motor."
  wheels.diameter:
    stated: NASA wheels page, "Size 20.7 inches (52.5 centimeters) in diameter" (its 1.65 m a turn gives 1.65/pi = 0.525 m, the same)
  wheels.width:
    derived: "not published. The lateral extent of each of the six wheel meshes of JPL's m2020-urdf-models (rover/meshes/Wheel_*.gltf, glTF accessor min/max) is 0.3306 m, rounded to 33 cm. A visualization mesh, not a drawing, so provisional; consistent with JPL's \"narrower than Curiosity's\" (0.40 m)"
  wheels.driven:
    stated: NASA wheels page, "six wheels, each with its own individual motor"
  wheels.grousers.count:
    stated: JPL news 2 Apr 2020, "In place of Curiosity's 24 chevron-pattern treads are 48 gently curved ones." (their height was not found)
  wheels.per_rut:
    derived: "two lines of three wheels in m2020.urdf (left wheels at y = 1.0625, 1.1845, 1.0625 m). The middle wheels stand 0.122 m outboard of the corner wheels, so they run 0.21 m of their 0.33 m width in the corner wheels' ruts; per_rut 3 takes them as in one rut"
  geometry.wheelbase:
    derived: "m2020.urdf, x forward from Body_Chassis: front axle (LF_STEER) at 0.30402 + 0.881 = 1.18502 m, rear (LR_STEER) at 0.30402 - 0.754 - 0.625 = -1.07498 m; 1.18502 + 1.07498 = 2.26 m"
  geometry.length:
    stated: NASA/JPL Mars 2020 rover page (pre-launch), "about 3 meters long"
  geometry.width:
    stated: NASA/JPL Mars 2020 rover page (pre-launch), "2.7 meters wide" (the URDF's middle track 2.369 m plus a 0.33 m wheel gives 2.70 m)
  chassis.suspension:
    derived: m2020.urdf joints LEFT_DIFFERENTIAL, LEFT_BOGIE (and the right ones), a rocker and a bogie a side as on Curiosity, whose configuration the rover is "based on" (NASA/JPL rover page)
  chassis.wheel_positions:
    derived: "m2020.urdf, frame Body_Chassis x forward, y right, z down; terramech's x forward, y left from mid-wheelbase (docs/vehicles.md), so x less 0.05502 m and y negated. Left rocker LEFT_DIFFERENTIAL at (0.30402, -0.79959); front LF_STEER at (0.30402 + 0.881, -0.79959 - 0.26291) = (1.18502, -1.0625); bogie LEFT_BOGIE at (0.30402 - 0.754, -0.79959 - 0.12) = (-0.44998, -0.91959); middle LM_DRIVE at (-0.44998 + 0.44998, -0.91959 - 0.26491) = (0, -1.1845); rear LR_STEER at (-0.44998 - 0.625, -0.91959 - 0.14291) = (-1.07498, -1.0625). Mid-wheelbase at (1.18502 - 1.07498)/2 = 0.05502: front (1.13, 1.0625), middle (-0.05502, 1.1845), rear (-1.13, 1.0625) m; the right side mirrored. Every axle is at z = -0.26288 m, the wheel radius above the URDF's root"
  chassis.rocker_pivot:
    derived: "m2020.urdf LEFT_DIFFERENTIAL <origin xyz=\"0.30402 -0.79959 -0.89288\"/> in Body_Chassis: x = 0.30402 - 0.05502 = 0.249 m from mid-wheelbase. It stands 0.630 m above the axles (-0.89288 + 0.26288), which the model does not represent: it puts the pivots on the axle line, and without a CG height the lever-arm shares do not depend on the heights"
  chassis.bogie_pivot:
    derived: "m2020.urdf LEFT_BOGIE <origin xyz=\"-0.754 -0.12 0.23\"/> from the rocker: x = 0.30402 - 0.754 - 0.05502 = -0.505 m from mid-wheelbase, 0.450 m behind the middle axle and 0.625 m ahead of the rear one (42 % of the span), 0.400 m above the axles (not represented, as the rocker's)"
notes: "PROVISIONAL: the wheel width and the whole chassis geometry are derived from JPL's public operations-visualization model (m2020-urdf-models), not from a drawing or a paper; the mass is a press figure. Grousers: 48 are stated, their height was not found, so the file gives the count alone and the models take the wheel as smooth (no grouser thrust, no added radius; every output warns of it). Steering: the four corner wheels are steered (NASA wheels page) but their limit was not found; to turn in place about mid-wheelbase a corner wheel must steer square to its radius from the centre, atan(1.13/1.0625) = 46.8 deg (derived; a lower bound of the limit, not the limit), so no steering section is given. Without a CG height (not found) the rocker-bogie's loads are the lever-arm shares of the pivots on every slope: front/middle/rear 0.461/0.313/0.226 of a side (docs/traverse.md, \"Rocker-bogie loads\"). Obstacle capability 40 cm (NASA wheels page). Ground clearance and CG height not found."
