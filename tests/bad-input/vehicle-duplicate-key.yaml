id: vehicle-duplicate-key
name: Bad input reproducer
source: tests/bad-input
gravity: moon
mass: 135 kg
mass: 1 kg
locomotion: wheeled
wheels:
  count: 6
  diameter: 30 cm
  width: 15 cm
