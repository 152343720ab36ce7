id: curiosity
name: Curiosity (Mars Science Laboratory)
source: NASA/JPL MSL Fast Facts (mass, 3.0 x 2.7 x 2.2 m); NASA, "Next NASA Mars Rover Gets Its Wheels" (17 Feb 2009; 0.50 m wheels, 2.2 m wheelbase, 0.60 m clearance); NASA, "Next Mars Rover Sports a Set of New Wheels" (2010, http://www.nasa.gov/news/media/audiofile/NEXT_MARS_ROVER_SPORTS_A_SET_OF_NEW_WHEELS.html; six wheels on a rocker-bogie, "Each wheel has its own drive motor"); E. Lakdawalla, "Diagram of a Curiosity wheel", The Planetary Society (0.40 m width, 24 grousers 7.5 mm high)
gravity: mars
mass: 899 kg
locomotion: wheeled
wheels:
  count: 6
  diameter: 50 cm
  width: 40 cm
  driven: 6
  grousers: {count: 24, height: 7.5 mm}
  per_rut: 3
geometry:
  wheelbase: 2.2 m
  ground_clearance: 60 cm
  length: 3.0 m
  width: 2.7 m
chassis:
  suspension: rocker-bogie
  rocker_pivot: 0 m
  bogie_pivot: -0.55 m
provenance:
  mass:
    stated: NASA/JPL MSL Fast Facts
  wheels.count:
    stated: NASA, "Next Mars Rover Sports a Set of New Wheels" (2010), "has six wheels and a rocker-bogie suspension system"
  wheels.diameter:
    stated: NASA, "Next NASA Mars Rover Gets Its Wheels" (2009)
  wheels.width:
    stated: Lakdawalla, "Diagram of a Curiosity wheel"
  wheels.driven:
    stated: NASA, "Next Mars Rover Sports a Set of New Wheels" (2010), "Each wheel has its own drive motor"
  wheels.grousers.count:
    stated: Lakdawalla, "Diagram of a Curiosity wheel"
  wheels.grousers.height:
    stated: Lakdawalla, "Diagram of a Curiosity wheel"
  wheels.per_rut:
    derived: six wheels on a rocker-bogie, in two lines of three (NASA 2010)
  geometry.wheelbase:
    stated: NASA, "Next NASA Mars Rover Gets Its Wheels" (2009)
  geometry.ground_clearance:
    stated: NASA, "Next NASA Mars Rover Gets Its Wheels" (2009)
  geometry.length:
    stated: NASA/JPL MSL Fast Facts
  geometry.width:
    stated: NASA/JPL MSL Fast Facts
  chassis.suspension:
    stated: NASA, "Next Mars Rover Sports a Set of New Wheels" (2010), "a rocker-bogie suspension system"
  chassis.rocker_pivot:
    assumed: "no source gives Curiosity's pivots. terramech's default: the rocker pivot where the front wheel carries a third of its side's load (0 m, with the wheels at +-1.1 m and 0 and the bogie pivot below), so that the six wheels carry alike on level ground. Perseverance's pivots (perseverance.yaml, from JPL's URDF; the same heritage) are not adopted as an analogue: Curiosity's own layout is not published (its 2.2 m wheelbase is not Perseverance's 2.26 m), so they would be an assumption too, and one that changes the loads"
  chassis.bogie_pivot:
    assumed: "no source gives it. terramech's default: midway between the middle and rear wheels (-0.55 m). Perseverance's bogie pivot stands at 42 % of that span, not 50 %, giving it a front/middle/rear split of 0.461/0.313/0.226 of a side's load against the 1/3 each assumed here"
notes: Rocker-bogie, six wheels in two lines of three. Track width and centre-of-gravity height were not found in the sources; terramech drive takes the track as the overall width less a wheel width (2.3 m) and says so. The pivots are assumed (see provenance); without a CG height the loads are the lever-arm shares of the pivots, a third of a side each.
