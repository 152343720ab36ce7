id: lunokhod-2
name: Lunokhod 2 (Luna 21 lunar rover)
source: "National Research Council, Box 3.1 'Lunokhod' (National Academies Press, http://www.nap.edu/openbook.php?record_id=6430&page=30): \"Weighing 756 and 840 kg, respectively, Lunokhods 1 and 2\". A. Ellery, Planetary Rovers, Springer Praxis Books, 2016, ch. 3 'Survey of past rover missions', sec. 3.1 (doi:10.1007/978-3-642-03259-2_3): both Lunokhods used eight rigid spoked wheels of 51 cm diameter and 20 cm width (as cited in lunokhod-1.yaml). NSSDC description of Lunokhod 2, as copied at http://fact-index.com/l/lu/lunokhod_2.html: \"had 8 wheels each with an independent suspension, motor and brake\". Jane's Pocket Book of Space Exploration p. 45, as quoted at https://usenet.trashworldnews.com/?thread=86225: \"Wheelbase: 7ft 3in. ... Track: 5ft 3 in. ... eight independently powered mesh each 20in in diameter\". Research notes: ../shared/reference/vehicles.md, Lunokhod-2."
gravity: moon
mass: 840 kg
locomotion: wheeled
wheels:
  count: 8
  diameter: 51 cm
  width: 20 cm
  driven: 8
  per_rut: 4
geometry:
  wheelbase: 87 in
  track_width: 63 in
provenance:
  mass:
    stated: NRC Box 3.1, "Weighing 756 and 840 kg, respectively, Lunokhods 1 and 2"
  wheels.count:
    stated: NSSDC (copied), "had 8 wheels each with an independent suspension, motor and brake"; Jane's, "eight independently powered mesh"
  wheels.diameter:
    stated: Ellery 2016 sec. 3.1, 51 cm for both Lunokhods; Jane's "each 20in in diameter" (0.508 m) agrees
  wheels.width:
    stated: Ellery 2016 sec. 3.1, 20 cm for both Lunokhods
  wheels.driven:
    stated: NSSDC (copied), each wheel with "an independent suspension, motor and brake"
  wheels.per_rut:
    derived: eight wheels in two sides of four (Jane's gives one track width, so two lines of wheels); not stated as such
  geometry.wheelbase:
    stated: Jane's p. 45 (as quoted), "Wheelbase 7ft 3in", written as 87 in
  geometry.track_width:
    stated: Jane's p. 45 (as quoted), "Track 5ft 3 in", written as 63 in (1.60 m)
notes: "PROVISIONAL: built like lunokhod-1.yaml from the same wheel source; the wheelbase and track come from Jane's as quoted in a usenet post. Wheels are wire-mesh rims on spokes with lugs; the lug count and height are not given in the sources, so no grousers are modelled. Steering was by skid (VSM, http://www.vsm.host.ru/r_lunhod.htm, secondary: \"turn in motion as well as on the spot\"), but the skid-steering input (the coefficient of lateral resistance) has no source, so no steering section is given. Overall size: the NSSDC text gives \"about 170 cm long and 160 cm wide\" and 135 cm high; these cannot be the overall size of a rover whose wheelbase is 2.21 m and whose 20 cm wheels stand on a 1.60 m track (at least 1.80 m wide), so they are probably the body's, and no length or width is given (Jane's \"Diameter: 7ft\" is not explained in the quote). Obstacles up to 0.4 m and holes up to 0.6 m (VSM, secondary). Ground clearance and CG height not found. Lead: Malenkov, \"Self-propelled automatic chassis of Lunokhod-1\", Front. Mech. Eng. 11(1):60-86 (2016), doi:10.1007/s11465-016-0370-5."
