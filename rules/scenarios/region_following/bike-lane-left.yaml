format: normnav-scenario
version: 1
id: bike-lane-left
description: Westbound in a 2 m bike lane between a road and a sidewalk; keep to the left half, then move right to a stop.
category: region_following
world:
  extent: [0, -5, 20, 5]
  regions:
    - {class: bike lane, name: lane-east, polygon: [[6, 0], [20, 0], [20, 2], [6, 2]]}
    - {class: bike lane, name: lane-west, polygon: [[0, 0], [6, 0], [6, 2], [0, 2]]}
    - {class: road, polygon: [[0, -5], [20, -5], [20, 0], [0, 0]]}
    - {class: sidewalk, polygon: [[0, 2], [20, 2], [20, 5], [0, 5]]}
  objects:
    - {class: pole, name: lamp post, footprint: [10, 3.2, 10.3, 3.5], height: 5}
robot:
  start: {x: 18.5, y: 0.6, yaw_deg: 180}
  goal: [1.5, 1.6]
instructions:
  offline:
    - Stay on the left half of the bike lane.
human_path:
  - [18.5, 0.6, 0]
  - [17, 0.6, 0.8]
  - [6.5, 0.6, 1.0]
  - [3.5, 1.3, 0.6]
  - [1.5, 1.6, 0]
predicates:
  - {kind: side_of_region, region: lane-east, side: left}
