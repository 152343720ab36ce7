id: two-documents
name: Bad input reproducer
source: tests/bad-input
density: 1600 kg/m^3
bekker:
  n: 1.1
  k_c: 0.99 kN/m^(n+1)
  k_phi: 1528.43 kN/m^(n+2)
shear:
  cohesion: 1.04 kPa
  friction_angle: 28 deg
  shear_deformation_modulus: 1 cm
---
id: other
