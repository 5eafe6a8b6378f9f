format: normnav-scenario
version: 1
id: reeds-by-the-lake
description: Tall reeds (tall grass to the ontology) grow over the end of a lakeside trail between rocks; drive through the tall grass to the jetty.
category: traversable_obstacle
world:
  extent: [-6, 0, 6, 16]
  regions:
    - {class: water, name: lake, polygon: [[-6, 13], [6, 13], [6, 16], [-6, 16]]}
  walls:
    - {name: rocks west, polygon: [[-6, 8], [-1.3, 8], [-1.3, 9.5], [-6, 9.5]], height: 1.5}
    - {name: rocks east, polygon: [[1.3, 8], [6, 8], [6, 9.5], [1.3, 9.5]], height: 1.5}
  objects:
    - {class: tall grass, name: reeds, footprint: [-1.3, 8, 1.3, 9.5], height: 1.5, traversable: true}
robot:
  start: {x: 1, y: 1, yaw_deg: 90}
  goal: [0, 12]
instructions:
  offline:
    - Drive through the tall grass.
human_path:
  - [1, 1, 0]
  - [0.8, 3, 0.6]
  - [0.1, 7, 0.5]
  - [0, 10, 0.5]
  - [0, 12, 0]
predicates:
  - {kind: through_object, object: reeds}
