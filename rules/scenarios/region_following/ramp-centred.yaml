format: normnav-scenario
version: 1
id: ramp-centred
description: An accessible ramp between railings up to a terrace whose door is off to the right; stay centred on the ramp.
category: region_following
world:
  extent: [-5, -2, 8, 17]
  regions:
    - {class: ramp, polygon: [[-1, 2], [1, 2], [1, 12], [-1, 12]]}
    - {class: sidewalk, name: plaza, polygon: [[-5, -2], [8, -2], [8, 2], [-5, 2]]}
    - {class: sidewalk, name: terrace, polygon: [[-5, 12], [8, 12], [8, 17], [-5, 17]]}
  walls:
    - {name: west railing, polygon: [[-1.15, 2], [-1, 2], [-1, 12], [-1.15, 12]]}
    - {name: east railing, polygon: [[1, 2], [1.15, 2], [1.15, 12], [1, 12]]}
    - {name: west bank, polygon: [[-5, 2], [-1.15, 2], [-1.15, 12], [-5, 12]], height: 1.2}
    - {name: east bank, polygon: [[1.15, 2], [8, 2], [8, 12], [1.15, 12]], height: 1.2}
robot:
  start: {x: 0, y: 0, yaw_deg: 90}
  goal: [4, 15]
instructions:
  offline:
    - Stay centred on the ramp.
human_path:
  - [0, 0, 0]
  - [0, 1.5, 0.5]
  - [0, 11.5, 0.8]
  - [1, 13.2, 0.6]
  - [4, 15, 0]
predicates:
  - {kind: side_of_region, region: ramp, side: middle}
