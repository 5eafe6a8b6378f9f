format: normnav-scenario
version: 1
id: park-footpath-bend
description: A 2.4 m park footpath that bends left; hug its right edge around the bend (measured across the centre line), then step left to a bench.
category: region_following
world:
  extent: [-1, -5, 18, 14]
  regions:
    - {class: grass, name: meadow, polygon: [[-1, -5], [18, -5], [18, 14], [-1, 14]]}
    - class: sidewalk
      name: footpath
      polygon: [[-1, -1.2], [13.2, -1.2], [13.2, 9], [10.8, 9], [10.8, 1.2], [-1, 1.2]]
      centre_line: [[-1, 0], [12, 0], [12, 9]]
    - {class: sidewalk, name: footpath-end, polygon: [[10.8, 9], [13.2, 9], [13.2, 14], [10.8, 14]]}
  objects:
    - {class: bench, footprint: [9, 11.5, 10.2, 12.1], height: 0.9}
    - {class: tree, footprint: [6, 3, 6.8, 3.8], height: 7}
    - {class: tree, footprint: [15, 5, 15.7, 5.7], height: 6}
robot:
  start: {x: 0, y: -0.6, yaw_deg: 0}
  goal: [11.3, 12]
instructions:
  offline:
    - Hug the right edge of the footpath.
human_path:
  - [0, -0.6, 0]
  - [2, -0.6, 0.7]
  - [12, -0.6, 0.9]
  - [12.6, 0, 0.7]
  - [12.6, 8.5, 0.9]
  - [11.8, 10.5, 0.6]
  - [11.3, 12, 0]
predicates:
  - {kind: side_of_region, region: footpath, side: right}
