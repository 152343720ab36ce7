id: m113
name: M113 armoured personnel carrier (original M113), tracked reference vehicle
source: "AFV Database, M113, http://afvdatabase.com/usa/m113.html (combat weight 10,400 kg / 22,900 lb; T130E1 track 0.38 m / 15 in wide, 0.15 m pitch, 63 shoes left and 64 right; ground contact length 2.67 m / 105 in; tread 2.16 m / 85 in; ground clearance 0.409 m / 16.1 in; 4.864 x 2.686 x 2.496 m; nominal ground pressure 0.51 kg/cm^2), as compiled in the cited vehicle research notes"
gravity: earth
mass: 10400 kg
locomotion: tracked
tracks:
  count: 2
  contact_length: 2.67 m
  width: 38 cm
geometry:
  track_width: 2.16 m
  ground_clearance: 40.9 cm
  length: 4.864 m
  width: 2.686 m
provenance:
  mass:
    stated: AFV Database, combat weight 10,400 kg
  tracks.count:
    stated: AFV Database, 63 shoes left and 64 right (a track a side)
  tracks.contact_length:
    stated: AFV Database, ground contact length 2.67 m
  tracks.width:
    stated: AFV Database, T130E1 track 0.38 m wide
  geometry.track_width:
    stated: AFV Database, tread 2.16 m
  geometry.ground_clearance:
    stated: AFV Database, 0.409 m
  geometry.length:
    stated: AFV Database, 4.864 m
  geometry.width:
    stated: AFV Database, 2.686 m
notes: "Secondary source (AFV Database), not a US Army technical manual. Torsion-bar suspension, 5 dual road wheels per side, front drive sprocket, rear idler, no return rollers. Track width is the shoe width; geometry track_width is the tread (centre-to-centre spacing of the tracks). Check (derived): 10,400 kg / (2 x 0.38 m x 2.67 m) = 5.13 t/m^2 = 0.51 kg/cm^2, consistent with the published nominal ground pressure. No grousers are modelled: the shoe grouser height was not found. Later variants are heavier (M113A3 about 12,338 kg, ground clearance 0.434 m, power-projection.com). Centre-of-gravity height not found."
