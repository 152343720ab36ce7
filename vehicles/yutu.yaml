id: yutu
name: Yutu-2 (Chang'e-4 lunar rover; Yutu of Chang'e-3 is of the same design)
source: "Wheel size, wheel count and 135 kg mass: GitHub Autonomous-Mission-Systems-Lab/roverdevkit, data/rovers.yaml (commit 8cbca973), entry Yutu-2, wheel_radius 0.15 m (about 300 mm diameter) and wheel_width 0.15 m marked as published, citing Di et al. 2020, Icarus; mass 135 kg citing Di et al. 2020 and Ding et al. 2022, Acta Astronautica. The same repository's data/published_rovers.csv (Space-Systems-Autonomy-Lab/roverdevkit, commit 25530780) gives the same 0.15 m radius and 0.15 m width for Yutu-1 (140 kg), citing Jia et al. 2018, Acta Astronautica. Mass 135 kg (and 137 kg for the Chang'e-3 rover) also stated by Jia Yang, Chang'e-4 deputy chief designer, in a Xinhua-derived report reproduced at https://www.bkzs.com.cn/a/315167.html. Six-wheeled rocker-bogie layout: Space.com infographic, https://www.space.com/23855-how-china-change3-moon-rover-works-infographic.html."
gravity: moon
mass: 135 kg
locomotion: wheeled
wheels:
  count: 6
  diameter: 30 cm
  width: 15 cm
  per_rut: 3
provenance:
  mass:
    stated: roverdevkit rovers.yaml (citing Di et al. 2020 and Ding et al. 2022) and Jia Yang via Xinhua (bkzs.com.cn), 135 kg
  wheels.count:
    stated: Space.com infographic, a six-wheeled rocker-bogie
  wheels.diameter:
    derived: twice roverdevkit's wheel radius of 0.15 m (marked published, citing Di et al. 2020; not checked against the paper)
  wheels.width:
    stated: roverdevkit rovers.yaml, 0.15 m (marked published, citing Di et al. 2020; not checked against the paper)
  wheels.per_rut:
    derived: six wheels on a rocker-bogie, in two lines of three
notes: "PROVISIONAL. The wheel diameter and width come only from a GitHub data file (roverdevkit); its cited primary papers (Di et al. 2020, Icarus; Jia et al. 2018, Acta Astronautica) were not retrieved, so the values could not be checked against them. Diameter 30 cm is derived from the 0.15 m radius. The wheels are wire-mesh treads on fixed spokes with grousers, but the grouser count and height were not found (roverdevkit's 18 x 12 mm is marked imputed), so no grousers are modelled. driven is left at the default (all); the retrieved sources say only that the four corner wheels have steering motors, not how many wheels are driven. per_rut 3 follows from the rocker-bogie layout of two lines of three wheels. Yutu (Chang'e-3) is usually given as 140 kg (SASTIND design mass) or 120 kg (NSSDC/Britannica). Overall size 1.5 x 1.0 x 1.0 m (Wikipedia, order of axes not stated), so no geometry is given. Wheelbase, track, ground clearance and CG height not found."
