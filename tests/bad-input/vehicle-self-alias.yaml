id: vehicle-self-alias
name: Bad input reproducer
source: tests/bad-input
gravity: moon
mass: 135 kg
locomotion: wheeled
wheels: &w
  count: 6
  diameter: 30 cm
  width: 15 cm
  more: *w
