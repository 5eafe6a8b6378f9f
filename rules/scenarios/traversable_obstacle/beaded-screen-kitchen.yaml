format: normnav-scenario
version: 1
id: beaded-screen-kitchen
description: A beaded screen (a class the ontology lacks) hangs in a 2.4 m service opening between a restaurant's hall and kitchen; go through the beaded screen.
category: traversable_obstacle
classes:
  - {name: beaded screen, kind: soft_obstacle, synonyms: [bead screen, beaded screens]}
world:
  extent: [0, -5, 12, 5]
  walls:
    - {name: kitchen wall south, polygon: [[6, -5], [6.2, -5], [6.2, -1.2], [6, -1.2]], height: 3}
    - {name: kitchen wall north, polygon: [[6, 1.2], [6.2, 1.2], [6.2, 5], [6, 5]], height: 3}
  objects:
    - {class: beaded screen, footprint: [6.02, -1.2, 6.18, 1.2], height: 2.1, traversable: true}
    - {class: table, footprint: [2, 2, 3.2, 3.2], height: 0.75}
    - {class: chair, footprint: [2.2, 1.3, 2.7, 1.8], height: 0.9}
robot:
  start: {x: 1, y: -2, yaw_deg: 20}
  goal: [10.5, 0.5]
instructions:
  offline:
    - Go through the beaded screen.
human_path:
  - [1, -2, 0]
  - [3, -1.2, 0.6]
  - [5.2, -0.2, 0.5]
  - [7, 0, 0.4]
  - [10.5, 0.5, 0]
predicates:
  - {kind: through_object, object: beaded screen}
