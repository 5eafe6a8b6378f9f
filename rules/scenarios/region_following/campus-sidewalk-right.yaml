format: normnav-scenario
version: 1
id: campus-sidewalk-right
description: Northbound on a 3 m campus sidewalk beside a lawn, a bin on its left edge; keep right, then turn to a bike rack on the left.
category: region_following
world:
  extent: [-6, -1, 8, 21]
  regions:
    - {class: sidewalk, name: walk-south, polygon: [[0, -1], [3, -1], [3, 15], [0, 15]]}
    - {class: sidewalk, name: walk-north, polygon: [[0, 15], [3, 15], [3, 21], [0, 21]]}
    - {class: grass, name: quad, polygon: [[3, -1], [8, -1], [8, 21], [3, 21]]}
    - {class: road, polygon: [[-6, -1], [0, -1], [0, 21], [-6, 21]]}
  objects:
    - {class: trash can, footprint: [0.1, 11, 0.6, 11.5], height: 1.0}
    - {class: tree, footprint: [5, 6, 5.6, 6.6], height: 6}
robot:
  start: {x: 2.2, y: 0.5, yaw_deg: 90}
  goal: [0.9, 18.5]
instructions:
  offline:
    - Use the sidewalk and keep right.
human_path:
  - [2.2, 0.5, 0]
  - [2.3, 2, 0.7]
  - [2.3, 14.5, 1.0]
  - [1.5, 16.5, 0.7]
  - [0.9, 18.5, 0]
predicates:
  - {kind: side_of_region, region: walk-south, side: right}
