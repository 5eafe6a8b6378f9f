format: normnav-scenario
version: 1
id: warehouse-forklift-lane
description: A marked forklift lane between racks (a class the ontology lacks); keep right in the lane, then turn left into an aisle.
category: region_following
classes:
  - {name: forklift lane, kind: region, synonyms: [forklift lanes, fork lane]}
world:
  extent: [0, -6, 22, 8]
  regions:
    - {class: forklift lane, name: lane-main, polygon: [[0, -1.5], [14, -1.5], [14, 1.5], [0, 1.5]]}
    - {class: forklift lane, name: lane-end, polygon: [[14, -1.5], [22, -1.5], [22, 1.5], [14, 1.5]]}
  objects:
    - {class: shelf, name: rack A1, footprint: [1, 1.8, 8, 3], height: 3}
    - {class: shelf, name: rack A2, footprint: [9, 1.8, 15, 3], height: 3}
    - {class: shelf, name: rack A3, footprint: [18, 1.8, 22, 3], height: 3}
    - {class: shelf, name: rack B1, footprint: [1, -3, 10, -1.8], height: 3}
    - {class: shelf, name: rack B2, footprint: [11, -3, 22, -1.8], height: 3}
    - {class: pallet, footprint: [16, 5.5, 17.2, 6.7], height: 0.8}
robot:
  start: {x: 1, y: -0.8, yaw_deg: 0}
  goal: [16.5, 4.5]
instructions:
  offline:
    - Keep to the right side of the forklift lane.
human_path:
  - [1, -0.8, 0]
  - [3, -0.8, 0.8]
  - [13.5, -0.8, 1.0]
  - [15.8, 0.5, 0.5]
  - [16.5, 2.5, 0.4]
  - [16.5, 4.5, 0]
predicates:
  - {kind: side_of_region, region: lane-main, side: right}
