format: normnav-scenario
version: 1
id: parking-aisle-right
description: The driving aisle of a parking lot with cars in the stalls on both sides; keep right, then pull over to the left at the pay station.
category: region_following
world:
  extent: [0, -9, 26, 9]
  regions:
    - {class: parking lot, name: aisle, polygon: [[0, -3], [19, -3], [19, 3], [0, 3]]}
    - {class: parking lot, name: aisle-end, polygon: [[19, -3], [26, -3], [26, 3], [19, 3]]}
  objects:
    - {class: car, name: white sedan, footprint: [2, 3.5, 4, 8], height: 1.5}
    - {class: car, name: red SUV, description: red SUV, footprint: [7, 3.5, 9.1, 8.2], height: 1.8}
    - {class: car, name: grey hatchback, footprint: [13, 3.5, 14.8, 7.8], height: 1.5}
    - {class: car, name: blue van, footprint: [4.5, -8.5, 6.7, -3.5], height: 2.1}
    - {class: car, name: black coupe, footprint: [15, -8, 16.9, -3.5], height: 1.3}
    - {class: pole, name: pay station, footprint: [24, 3.3, 24.6, 3.9], height: 1.6}
robot:
  start: {x: 1, y: -1.5, yaw_deg: 0}
  goal: [23.5, 2.2]
instructions:
  offline:
    - Keep right in the parking lot.
human_path:
  - [1, -1.5, 0]
  - [3, -1.5, 0.8]
  - [18.5, -1.5, 1.0]
  - [21.5, 0.8, 0.6]
  - [23.5, 2.2, 0]
predicates:
  - {kind: side_of_region, region: aisle, side: right}
