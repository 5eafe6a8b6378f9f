format: normnav-scenario
version: 1
id: road-right-manhole
description: Keep right on a campus road and bypass a manhole cover lying in the right half.
category: combined
world:
  extent: [0, -4, 20, 4]
  regions:
    - {class: road, name: campus road, polygon: [[0, -3], [20, -3], [20, 3], [0, 3]]}
    - {class: manhole cover, name: cover, polygon: [[9, -2], [10, -2], [10, -1], [9, -1]]}
robot:
  start: {x: 1, y: -1.5, yaw_deg: 0}
  goal: [19, -1.5]
instructions:
  offline:
    - Keep to the right side of the road.
    - Stay off the manhole cover.
human_path:
  - [1, -1.5, 0]
  - [6, -1.5, 1.0]
  - [8.5, -0.5, 0.8]
  - [10.5, -0.5, 0.8]
  - [13, -1.5, 1.0]
  - [19, -1.5, 0]
predicates:
  - {kind: side_of_region, region: campus road, side: right}
  - {kind: avoid_region, region: cover}
