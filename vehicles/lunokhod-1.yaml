id: lunokhod-1
name: Lunokhod 1 (Luna 17 lunar rover)
source: "A. Ellery, Planetary Rovers, Springer Praxis Books, 2016, ch. 3 'Survey of past rover missions', sec. 3.1 (doi:10.1007/978-3-642-03259-2_3; text as held at https://www.scribd.com/document/714511656/Survey-of-past-rover-missions): Lunokhod 1 mass 756 kg; both Lunokhods used eight rigid spoked wheels of 51 cm diameter and 20 cm width on a torsion-bar chassis. National Research Council, Box 3.1 'Lunokhod' (National Academies Press, http://www.nap.edu/openbook.php?record_id=6430&page=30): 756 kg; eight independently suspended and powered wheels, each of three wire rims with wire mesh and lugs. Same wheel size in GitHub Space-Systems-Autonomy-Lab/roverdevkit, data/published_rovers.csv (commit 25530780), wheel radius 0.255 m and width 0.2 m, citing Kemurjian 1992 and Heiken et al. 1991 (Lunar Sourcebook). Lunokhod 2 wheelbase and track from Jane's Pocket Book of Space Exploration p. 45, as quoted at https://usenet.trashworldnews.com/?thread=86225 (notes only)."
gravity: moon
mass: 756 kg
locomotion: wheeled
wheels:
  count: 8
  diameter: 51 cm
  width: 20 cm
  driven: 8
  per_rut: 4
provenance:
  mass:
    stated: Ellery 2016 sec. 3.1 and NRC Box 3.1, 756 kg
  wheels.count:
    stated: Ellery 2016 sec. 3.1 (eight wheels) and NRC Box 3.1 (eight independently suspended and powered wheels)
  wheels.diameter:
    stated: Ellery 2016 sec. 3.1, 51 cm (roverdevkit's radius 0.255 m agrees)
  wheels.width:
    stated: Ellery 2016 sec. 3.1, 20 cm (roverdevkit's 0.2 m agrees)
  wheels.driven:
    stated: NRC Box 3.1, "independently suspended and powered wheels"
  wheels.per_rut:
    derived: eight wheels in two sides of four (Jane's gives a single track width); not stated as such
notes: "Wheels are wire-mesh rims on spokes with lugs; the lug count and height are not given in the sources, so no grousers are modelled. Driven 8: the NAP box and Jane's say every wheel was independently powered (a motor in each hub); steering was by skid. per_rut 4 is inferred from the layout of two sides of four wheels (Jane's gives a single track width); it is not stated as such in the sources. Geometry is left out because the published figures are for Lunokhod 2, which Jane's calls similar to Lunokhod 1: wheelbase 7 ft 3 in (2.21 m, derived by unit conversion), track 5 ft 3 in (1.60 m, derived), wheel diameter 20 in (about 0.51 m, consistent with Ellery). Lunokhod 2 mass was 840 kg. Overall length figures conflict between sources (2.3 m for Lunokhod 1 on one Wikipedia-derived page, 1.70 m x 1.60 m for Lunokhod 2), so no length or width is given. Centre-of-gravity height and ground clearance not found. A trailing unpowered ninth wheel (odometer) is not counted."
