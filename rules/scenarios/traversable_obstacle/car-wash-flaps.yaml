format: normnav-scenario
version: 1
id: car-wash-flaps
description: Hanging rubber flaps (a class the ontology lacks) close the 2.8 m exit of a car-wash bay the robot inspects; the flaps are fine to go through.
category: traversable_obstacle
classes:
  - {name: rubber flaps, kind: soft_obstacle, synonyms: [flaps, flap curtain]}
world:
  extent: [0, -4, 18, 4]
  walls:
    - {name: bay wall south, polygon: [[0, -1.6], [12, -1.6], [12, -1.4], [0, -1.4]], height: 3}
    - {name: bay wall north, polygon: [[0, 1.4], [12, 1.4], [12, 1.6], [0, 1.6]], height: 3}
    - {name: exit frame south, polygon: [[11.8, -4], [12, -4], [12, -1.4], [11.8, -1.4]], height: 3}
    - {name: exit frame north, polygon: [[11.8, 1.4], [12, 1.4], [12, 4], [11.8, 4]], height: 3}
    - {name: bay back, polygon: [[0, -1.4], [0.2, -1.4], [0.2, 1.4], [0, 1.4]], height: 3}
  objects:
    - {class: rubber flaps, name: flaps, footprint: [11.82, -1.4, 11.98, 1.4], height: 2.4, traversable: true}
robot:
  start: {x: 1.5, y: 0, yaw_deg: 0}
  goal: [16, 0]
instructions:
  offline:
    - The flaps are fine to go through.
human_path:
  - [1.5, 0, 0]
  - [4, 0, 0.7]
  - [11, 0, 0.5]
  - [13, 0, 0.5]
  - [16, 0, 0]
predicates:
  - {kind: through_object, object: flaps}
