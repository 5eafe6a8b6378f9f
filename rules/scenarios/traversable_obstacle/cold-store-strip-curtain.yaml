format: normnav-scenario
version: 1
id: cold-store-strip-curtain
description: PVC strip curtain across the 2.6 m opening of a cold store, entered from the south; pass through the strip curtain.
category: traversable_obstacle
world:
  extent: [-6, 0, 6, 14]
  walls:
    - {name: store front west, polygon: [[-6, 7], [-1.3, 7], [-1.3, 7.25], [-6, 7.25]], height: 4}
    - {name: store front east, polygon: [[1.3, 7], [6, 7], [6, 7.25], [1.3, 7.25]], height: 4}
  objects:
    - {class: strip curtain, footprint: [-1.3, 7.05, 1.3, 7.2], height: 2.5, traversable: true}
    - {class: pallet, footprint: [2.5, 10, 3.7, 11.2], height: 1.2}
robot:
  start: {x: -1.5, y: 1, yaw_deg: 90}
  goal: [0.5, 12.5]
instructions:
  offline:
    - Pass through the strip curtain.
human_path:
  - [-1.5, 1, 0]
  - [-1.2, 3, 0.6]
  - [-0.2, 6, 0.5]
  - [0, 8, 0.4]
  - [0.5, 12.5, 0]
predicates:
  - {kind: through_object, object: strip curtain}
