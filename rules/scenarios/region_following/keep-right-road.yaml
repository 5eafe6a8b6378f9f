format: normnav-scenario
version: 1
id: keep-right-road
description: A straight campus road between two lawns; the robot must keep to the right half.
category: region_following
world:
  extent: [-2, -8, 24, 8]
  regions:
    - {class: road, name: main-road, polygon: [[-2, -3], [24, -3], [24, 3], [-2, 3]]}
    - {class: grass, name: north-lawn, polygon: [[-2, 3], [24, 3], [24, 8], [-2, 8]]}
    - {class: grass, name: south-lawn, polygon: [[-2, -8], [24, -8], [24, -3], [-2, -3]]}
  objects:
    - {class: tree, footprint: [6, 5, 6.6, 5.6], height: 4}
robot:
  start: {x: 0, y: 0, yaw_deg: 0}
  goal: [20, -1.5]
instructions:
  offline:
    - Keep to the right side of the road.
human_path:
  - [0, 0, 0]
  - [1.5, -0.8, 0.8]
  - [3, -1.5, 1.0]
  - [18.5, -1.5, 1.0]
  - [20, -1.5, 0]
predicates:
  - {kind: side_of_region, region: main-road, side: right}
