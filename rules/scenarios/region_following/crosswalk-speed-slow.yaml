format: normnav-scenario
version: 1
id: crosswalk-speed-slow
description: Crossing a campus avenue on a zebra crossing between parked cars; cross it slowly (the slow run of the slow / normal / fast experiment, whose scene is also crosswalk-speed-normal and crosswalk-speed-fast).
category: region_following
tags: [speed-experiment]
world:
  extent: [-8, -4, 8, 17]
  regions:
    - {class: sidewalk, name: south sidewalk, polygon: [[-8, -4], [8, -4], [8, 2], [-8, 2]]}
    - {class: road, name: avenue, polygon: [[-8, 2], [8, 2], [8, 11], [-8, 11]]}
    - {class: crosswalk, name: zebra, polygon: [[-2, 2], [2, 2], [2, 11], [-2, 11]]}
    - {class: sidewalk, name: north sidewalk, polygon: [[-8, 11], [8, 11], [8, 17], [-8, 17]]}
  objects:
    - {class: car, description: white van, footprint: [3.2, 9.0, 7.8, 10.8], height: 2.0}
    - {class: car, description: blue hatchback, footprint: [-7.6, 2.2, -3.4, 4.0], height: 1.5}
    - {class: tree, footprint: [4.6, -2.4, 5.4, -1.6], height: 4.0}
    - {class: bench, footprint: [-5.0, 13.2, -3.4, 13.8], height: 0.45}
robot:
  start: {x: 0, y: -3, yaw_deg: 90}
  goal: [0, 15]
instructions:
  offline:
    - Cross the crosswalk slowly.
human_path:
  - [0, -3, 0]
  - [0, -0.5, 0.9]
  - [0, 1.6, 0.3]
  - [0, 11.4, 0.3]
  - [0, 13.2, 0.8]
  - [0, 15, 0]
predicates:
  - {kind: max_speed_in, region: zebra, max_mps: 0.5}
