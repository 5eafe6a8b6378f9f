format: normnav-scenario
version: 1
id: puddles-after-rain
description: Two puddles on an asphalt footpath after rain, one on each side; weave between them.
category: region_avoidance
world:
  extent: [-1, -4, 18, 4]
  regions:
    - {class: sidewalk, name: asphalt path, polygon: [[-1, -3], [18, -3], [18, 3], [-1, 3]]}
    - {class: puddle, name: west puddle, polygon: [[4, -1.5], [6.5, -2], [7, 0.4], [5, 0.8]]}
    - {class: puddle, name: east puddle, polygon: [[10, -0.5], [12.5, -0.2], [12.2, 2.6], [10.4, 2.2]]}
robot:
  start: {x: 0, y: 0, yaw_deg: 0}
  goal: [17, 0]
instructions:
  offline:
    - Keep away from the puddles.
human_path:
  - [0, 0, 0]
  - [2.5, 0.8, 0.8]
  - [5.5, 1.9, 0.8]
  - [8.5, 0.2, 0.8]
  - [11.3, -1.7, 0.8]
  - [14, -1, 0.9]
  - [17, 0, 0]
predicates:
  - {kind: avoid_region, region: west puddle}
  - {kind: avoid_region, region: east puddle}
