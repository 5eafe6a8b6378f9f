format: normnav-scenario
version: 1
id: library-carpet-slow
description: Crossing a library's reading area, a carpet between tiled halls; move slowly on the carpet (the slow run of the slow / normal / fast experiment).
category: region_following
tags: [speed-experiment]
world:
  extent: [-1, -4, 23, 4]
  regions:
    - {class: carpet, name: reading carpet, polygon: [[8, -3], [15, -3], [15, 3], [8, 3]]}
  objects:
    - {class: table, footprint: [10, 1.6, 13, 2.8], height: 0.75}
    - {class: table, footprint: [10, -2.8, 13, -1.6], height: 0.75}
    - {class: shelf, footprint: [17, 2.5, 22, 3.5], height: 2}
robot:
  start: {x: 0, y: 0, yaw_deg: 0}
  goal: [21, 0]
instructions:
  offline:
    - Move slowly on the carpet.
human_path:
  - [0, 0, 0]
  - [2, 0, 0.8]
  - [6, 0, 1.0]
  - [7.8, 0, 0.4]
  - [15.2, 0, 0.3]
  - [18, 0, 0.9]
  - [21, 0, 0]
predicates:
  - {kind: max_speed_in, region: reading carpet, max_mps: 0.5}
