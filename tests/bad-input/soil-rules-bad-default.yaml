default: Lunar Regolith
rules:
  - soil: dry-sand-lll
    slope_above: 20 deg
