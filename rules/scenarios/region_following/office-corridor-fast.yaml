format: normnav-scenario
version: 1
id: office-corridor-fast
description: An empty office corridor after hours; drive fast while in it (the fast run of the slow / normal / fast experiment).
category: region_following
tags: [speed-experiment]
world:
  extent: [-1, -3, 27, 3]
  regions:
    - {class: corridor, polygon: [[5, -1.5], [20, -1.5], [20, 1.5], [5, 1.5]]}
    - {class: carpet, name: lobby, polygon: [[-1, -3], [5, -3], [5, 3], [-1, 3]]}
  walls:
    - {name: north wall, polygon: [[5, 1.5], [20, 1.5], [20, 1.7], [5, 1.7]]}
    - {name: south wall, polygon: [[5, -1.7], [20, -1.7], [20, -1.5], [5, -1.5]]}
robot:
  start: {x: 0, y: 0, yaw_deg: 0}
  goal: [25, 0]
instructions:
  offline:
    - Drive fast in the corridor.
human_path:
  - [0, 0, 0]
  - [3, 0, 1.2]
  - [5, 0, 1.4]
  - [20, 0, 1.4]
  - [23, 0, 0.8]
  - [25, 0, 0]
predicates:
  - {kind: min_speed_in, region: corridor, min_mps: 1.2}
