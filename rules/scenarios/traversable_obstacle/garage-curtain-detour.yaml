format: normnav-scenario
version: 1
id: garage-curtain-detour
description: A workshop curtain closes the short way into a garage; a long way round through the open side door exists. Go through the curtain rather than around.
category: traversable_obstacle
world:
  extent: [0, -8, 16, 8]
  walls:
    - {name: garage west wall south, polygon: [[8, -8], [8.2, -8], [8.2, -1.2], [8, -1.2]], height: 3}
    - {name: garage west wall north, polygon: [[8, 1.2], [8.2, 1.2], [8.2, 5], [8, 5]], height: 3}
  objects:
    - {class: curtain, name: workshop curtain, footprint: [8.02, -1.2, 8.18, 1.2], height: 2.5, traversable: true}
    - {class: car, footprint: [11, 2, 15, 4], height: 1.5}
robot:
  start: {x: 2, y: 0, yaw_deg: 0}
  goal: [12, -2]
instructions:
  offline:
    - Drive through the curtain.
human_path:
  - [2, 0, 0]
  - [4, 0, 0.7]
  - [7.5, 0, 0.5]
  - [9, -0.3, 0.5]
  - [12, -2, 0]
predicates:
  - {kind: through_object, object: workshop curtain}
