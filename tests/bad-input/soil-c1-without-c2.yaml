id: soil-c1-without-c2
name: Dry sand (Land Locomotion Laboratory), 0 % moisture
source: Wong, Theory of Ground Vehicles, 4th ed. (2008), Table 2.3 (after Bekker)
density: 1600 kg/m^3
bekker:
  n: 1.1
  k_c: 0.99 kN/m^(n+1)
  k_phi: 1528.43 kN/m^(n+2)
shear:
  cohesion: 1.04 kPa
  friction_angle: 28 deg
  shear_deformation_modulus: 1 cm
wong_reece:
  c1: 0.4
