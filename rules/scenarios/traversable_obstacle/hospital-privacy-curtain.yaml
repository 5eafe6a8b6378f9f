format: normnav-scenario
version: 1
id: hospital-privacy-curtain
description: In a ward, a privacy curtain is drawn across the 2.4 m gap between two partitions in front of the window bay; go through the curtain slowly.
category: traversable_obstacle
world:
  extent: [0, 0, 10, 12]
  walls:
    - {name: partition west, polygon: [[0, 6], [3.8, 6], [3.8, 6.15], [0, 6.15]], height: 2}
    - {name: partition east, polygon: [[6.2, 6], [10, 6], [10, 6.15], [6.2, 6.15]], height: 2}
  objects:
    - {class: curtain, name: privacy curtain, footprint: [3.8, 6.02, 6.2, 6.13], height: 2, traversable: true}
    - {class: bed, footprint: [0.5, 1, 2.5, 3], height: 0.7}
robot:
  start: {x: 5, y: 1.5, yaw_deg: 90}
  goal: [5.5, 10.5]
instructions:
  offline:
    - Go through the curtain slowly.
human_path:
  - [5, 1.5, 0]
  - [5, 3, 0.5]
  - [5, 5, 0.3]
  - [5.2, 7.5, 0.3]
  - [5.5, 10.5, 0]
predicates:
  - {kind: through_object, object: privacy curtain}
  - {kind: max_speed_near, object: privacy curtain, radius_m: 0.5, max_mps: 0.5}
