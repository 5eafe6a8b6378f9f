format: normnav-scenario
version: 1
id: spill-in-aisle
description: An oil spill (a class the ontology lacks) in a supermarket aisle, marked by the staff; avoid the oil spill.
category: region_avoidance
classes:
  - {name: oil spill, kind: region, synonyms: [oil spills, oil slick]}
world:
  extent: [0, -3, 16, 3]
  regions:
    - {class: oil spill, name: spill, polygon: [[6, -1.2], [8.5, -1.4], [9, 0.2], [6.5, 0.4]]}
  objects:
    - {class: shelf, footprint: [1, 2, 15, 2.8], height: 1.8}
    - {class: shelf, footprint: [1, -2.8, 15, -2], height: 1.8}
robot:
  start: {x: 0.5, y: -0.5, yaw_deg: 0}
  goal: [15.5, -0.5]
instructions:
  offline:
    - Avoid the oil spill.
human_path:
  - [0.5, -0.5, 0]
  - [3, -0.2, 0.6]
  - [5.5, 1.1, 0.5]
  - [9.5, 1.1, 0.5]
  - [12, 0, 0.6]
  - [15.5, -0.5, 0]
predicates:
  - {kind: avoid_region, region: spill}
