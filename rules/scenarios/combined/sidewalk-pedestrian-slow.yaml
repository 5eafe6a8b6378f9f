format: normnav-scenario
version: 1
id: sidewalk-pedestrian-slow
description: A pedestrian stands chatting on the right half of a sidewalk; keep right, slow down near the pedestrian (told when the robot is 4 m away).
category: combined
world:
  extent: [0, -3, 18, 5]
  regions:
    - {class: sidewalk, polygon: [[0, -2], [18, -2], [18, 2], [0, 2]]}
    - {class: road, polygon: [[0, 2], [18, 2], [18, 5], [0, 5]]}
  objects:
    - {class: pedestrian, name: man in a grey coat, footprint: [9, -1.6, 9.5, -1.1], height: 1.75}
robot:
  start: {x: 1, y: -1, yaw_deg: 0}
  goal: [17, -1]
instructions:
  offline:
    - Keep right on the sidewalk.
  online:
    - {text: Slow down near the pedestrian., when: !near {name: man in a grey coat, within_m: 4}}
human_path:
  - [1, -1, 0]
  - [5, -1, 0.9]
  - [7.5, -0.3, 0.4]
  - [11, -0.3, 0.4]
  - [13.5, -1, 0.9]
  - [17, -1, 0]
predicates:
  - {kind: max_speed_near, object: man in a grey coat, radius_m: 1.0, max_mps: 0.5}
