id: apollo-lrv
name: Apollo Lunar Roving Vehicle (LRV), fully loaded
source: "NASA, LRV Operations Handbook (Boeing LS006-002-2H, 1971), as summarised by NASA NSSDC and the MIT Mission 2004 rover study (http://web.mit.edu/12.000/www/finalpresentation/rover/lunar%20rover.htm); wheel 32 in x 9 in. Apollo Moonships, p. 81 (http://online.flipbuilder.com/hfqa/xjhd/files/basic-html/page81.html, secondary): the labels \"Length: Width (to center of wheels): Wheel base: Ground clearance: Mass: Total loaded weight: Turning radius:\" followed by the values \"10.17 feet 6 feet 7.5 feet 1.17 feet (14 inches) 462 pounds 1 080 pounds 10 feet\", and \"The front and rear steering motors mounted in the LRV suspension, allowed both sets of wheels turn in opposite directions.\" Research notes: ../shared/reference/vehicles.md, Apollo LRV."
gravity: moon
mass: 700 kg
locomotion: wheeled
wheels:
  count: 4
  diameter: 81.3 cm
  width: 23 cm
  driven: all
  per_rut: 2
geometry:
  wheelbase: 2.3 m
  track_width: 6 ft
  ground_clearance: 36 cm
  length: 3.1 m
steering:
  type: four-wheel
  max_steer_angle: 28.3 deg
provenance:
  mass:
    derived: the empty mass of 210 kg plus the rated payload of 490 kg (NASA handbook via NSSDC and MIT)
  wheels.count:
    stated: NASA handbook via NSSDC and MIT
  wheels.diameter:
    stated: NASA handbook via NSSDC and MIT, 32 in (81.28 cm, written as 81.3 cm)
  wheels.width:
    stated: NASA handbook via NSSDC and MIT, 9 in (22.86 cm, written as 23 cm)
  wheels.per_rut:
    derived: four wheels in two lines of two
  geometry.wheelbase:
    stated: NASA handbook via NSSDC and MIT (Apollo Moonships gives 7.5 ft, 2.29 m)
  geometry.track_width:
    stated: "Apollo Moonships p. 81 (secondary), 6 ft \"to center of wheels\": the page lists its labels and then its values, and pairing them in order (length 10.17 ft, width 6 ft, wheel base 7.5 ft, ...) is this file's reading"
  geometry.ground_clearance:
    stated: MIT Mission 2004, "a 14 inch clearance when fully loaded" (35.6 cm, written as 36 cm)
  geometry.length:
    stated: NASA handbook via NSSDC and MIT (Apollo Moonships gives 10.17 ft, 3.10 m)
  steering.type:
    stated: Apollo Moonships p. 81, "both sets of wheels turn in opposite directions" (front and rear steered)
  steering.max_steer_angle:
    derived: "not published (the handbook's steering data were not reached). From the turning radius of 10 ft (3.048 m, Apollo Moonships p. 81, paired as the track) by the model's four-wheel radius to the centre line R = L/(2 tan d) + B/2 (docs/models.md section 11) with L = 2.3 m and B = 1.8288 m: tan d = 2.3/(2 (3.048 - 0.9144)) = 0.539, d = 28.3 deg. This reads the 10 ft as the radius to the centre line, which the page does not say; read as the outer wheel's radius it would give 43.3 deg"
notes: "Mass is the empty mass of 210 kg plus the rated payload of 490 kg (derived). The titanium chevron tread covers 50 % of the contact area; its count and height are not given in the sources, so no grousers are modelled. The track width (6 ft), the steering (front and rear, in opposite directions) and the turning radius (10 ft) from which the steering limit is derived come from a secondary book whose table is read by pairing labels and values in order (see provenance). Overall width not found; ground clearance empty 17 in (MIT). Lead for the steering limit and CG height: LRV Operations Handbook Appendix A, NASA-TM-X-66816."
