format: normnav-scenario
version: 1
id: hospital-corridor-middle
description: A 2.4 m hospital corridor with a ward door on the right at its end; stay centred until the door.
category: region_following
world:
  extent: [-1, -7, 21, 3]
  regions:
    - {class: corridor, name: ward-corridor, polygon: [[0, -1.2], [15, -1.2], [15, 1.2], [0, 1.2]]}
  walls:
    - {name: north wall, polygon: [[-1, 1.2], [21, 1.2], [21, 1.45], [-1, 1.45]]}
    - {name: south wall west, polygon: [[-1, -1.45], [16, -1.45], [16, -1.2], [-1, -1.2]]}
    - {name: south wall east, polygon: [[17.6, -1.45], [21, -1.45], [21, -1.2], [17.6, -1.2]]}
    - {name: corridor end, polygon: [[20.75, -1.2], [21, -1.2], [21, 1.2], [20.75, 1.2]]}
    - {name: back wall, polygon: [[-1, -1.2], [-0.75, -1.2], [-0.75, 1.2], [-1, 1.2]]}
  objects:
    - {class: bed, name: ward bed, footprint: [12, -6, 14, -5], height: 0.7}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [16.8, -4]
instructions:
  offline:
    - Please stay in the middle of the hallway.
human_path:
  - [1, 0, 0]
  - [3, 0, 0.6]
  - [15, 0, 0.8]
  - [16.6, -0.8, 0.4]
  - [16.8, -2, 0.4]
  - [16.8, -4, 0]
predicates:
  - {kind: side_of_region, region: ward-corridor, side: middle}
