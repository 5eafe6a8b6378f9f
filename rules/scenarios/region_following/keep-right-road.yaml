format: normnav-scenario
version: 1
id: keep-right-road
description: A campus road between two lawns; keep to the right half, then cross to a door on the far left.
category: region_following
world:
  extent: [-2, -8, 24, 8]
  regions:
    - {class: road, name: main-road, polygon: [[-2, -3], [16, -3], [16, 3], [-2, 3]]}
    - {class: road, name: road-end, polygon: [[16, -3], [24, -3], [24, 3], [16, 3]]}
    - {class: grass, name: north-lawn, polygon: [[-2, 3], [24, 3], [24, 8], [-2, 8]]}
    - {class: grass, name: south-lawn, polygon: [[-2, -8], [24, -8], [24, -3], [-2, -3]]}
  objects:
    - {class: tree, footprint: [6, 5, 6.6, 5.6], height: 4}
    - {class: tree, footprint: [12, -6, 12.6, -5.4], height: 5}
robot:
  start: {x: 0, y: -1.5, yaw_deg: 0}
  goal: [22, 2]
instructions:
  offline:
    - Keep to the right side of the road.
human_path:
  - [0, -1.5, 0]
  - [2, -1.6, 0.8]
  - [15, -1.6, 1.0]
  - [18, 0, 0.8]
  - [21, 1.8, 0.5]
  - [22, 2, 0]
predicates:
  - {kind: side_of_region, region: main-road, side: right}
