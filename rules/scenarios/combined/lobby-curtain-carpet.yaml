format: normnav-scenario
version: 1
id: lobby-curtain-carpet
description: From a hotel lobby through a velvet curtain into a ballroom with a carpet; go through the curtain and move slowly on the carpet.
category: combined
world:
  extent: [0, -6, 20, 6]
  regions:
    - {class: carpet, name: ballroom carpet, polygon: [[11, -4], [17, -4], [17, 4], [11, 4]]}
  walls:
    - {name: ballroom wall south, polygon: [[7, -6], [7.3, -6], [7.3, -1.2], [7, -1.2]], height: 4}
    - {name: ballroom wall north, polygon: [[7, 1.2], [7.3, 1.2], [7.3, 6], [7, 6]], height: 4}
  objects:
    - {class: curtain, name: velvet curtain, footprint: [7.05, -1.2, 7.25, 1.2], height: 3, traversable: true}
robot:
  start: {x: 1, y: 0.5, yaw_deg: 0}
  goal: [19, 0]
instructions:
  offline:
    - Go through the curtain.
    - Move slowly on the carpet.
human_path:
  - [1, 0.5, 0]
  - [4, 0.2, 0.8]
  - [7.2, 0, 0.4]
  - [10.5, 0, 0.3]
  - [17.2, 0, 0.3]
  - [19, 0, 0]
predicates:
  - {kind: through_object, object: velvet curtain}
  - {kind: max_speed_in, region: ballroom carpet, max_mps: 0.5}
