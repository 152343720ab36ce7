default: lunar-regolith
rules:
  - soil: ../../etc/passwd
    slope_above: 20 deg
