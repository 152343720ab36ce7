id: huge-kphi
name: Dry sand (Land Locomotion Laboratory), 0 % moisture
source: Wong, Theory of Ground Vehicles, 4th ed. (2008), Table 2.3 (after Bekker)
density: 1600 kg/m^3
bekker:
  n: 1.1
  k_c: 0.99 kN/m^(n+1)
  k_phi: 1e300 kN/m^(n+2)
shear:
  cohesion: 1.04 kPa
  friction_angle: 28 deg
  shear_deformation_modulus: 1 cm
assumed:
  density: Wong's Table 2.3 gives no density; 1600 kg/m^3 is a typical bulk density of dry sand.
  shear.shear_deformation_modulus: Wong's Table 2.3 gives no K; 1 cm is of the order measured on dry sands (LETE sand 1.2 cm, Project Chrono SCM presets).
