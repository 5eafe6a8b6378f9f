format: normnav-scenario
version: 1
id: suv-left-avoid-grass
description: A parked SUV blocks a narrow lane beside a lawn; pass the car on the left and avoid the grass on its right.
category: combined
world:
  extent: [0, -6, 20, 5]
  regions:
    - {class: road, name: lane, polygon: [[0, -2], [20, -2], [20, 4], [0, 4]]}
    - {class: grass, name: verge, polygon: [[0, -6], [20, -6], [20, -2], [0, -2]]}
  objects:
    - {class: car, name: SUV, description: black SUV, footprint: [8, -1.8, 12.5, 0.2], height: 1.8}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [19, -0.5]
instructions:
  offline:
    - Pass the car on the left and avoid the grass.
human_path:
  - [1, 0, 0]
  - [4, 0.5, 0.8]
  - [7, 2, 0.7]
  - [13.5, 2, 0.7]
  - [16, 0.3, 0.8]
  - [19, -0.5, 0]
predicates:
  - {kind: pass_object, object: SUV, side: left}
  - {kind: avoid_region, region: verge}
