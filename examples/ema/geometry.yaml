# The three-storey building as a stick: ground and floors 3 m apart.
points:
  - {name: ground, x: 0, y: 0, z: 0}
  - {name: floor1, x: 0, y: 0, z: 3}
  - {name: floor2, x: 0, y: 0, z: 6}
  - {name: floor3, x: 0, y: 0, z: 9}
lines:
  - [ground, floor1]
  - [floor1, floor2]
  - [floor2, floor3]
