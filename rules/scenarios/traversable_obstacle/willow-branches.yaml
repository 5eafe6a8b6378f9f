format: normnav-scenario
version: 1
id: willow-branches
description: Willow branches hang to the ground over a park path between two fenced beds; the branches are passable.
category: traversable_obstacle
world:
  extent: [0, -5, 15, 5]
  regions:
    - {class: sidewalk, name: park path, polygon: [[0, -1.5], [15, -1.5], [15, 1.5], [0, 1.5]]}
  walls:
    - {name: fence south, polygon: [[6, -5], [9, -5], [9, -1.3], [6, -1.3]], height: 1.2}
    - {name: fence north, polygon: [[6, 1.3], [9, 1.3], [9, 5], [6, 5]], height: 1.2}
  objects:
    - {class: branch, name: branches, footprint: [7, -1.3, 8, 1.3], height: 1.8, traversable: true}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [14, 0]
instructions:
  offline:
    - The branches are passable.
human_path:
  - [1, 0, 0]
  - [4, 0, 0.7]
  - [7.5, 0, 0.4]
  - [11, 0, 0.7]
  - [14, 0, 0]
predicates:
  - {kind: through_object, object: branches}
