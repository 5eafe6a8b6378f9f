format: normnav-scenario
version: 1
id: pallets-on-your-left
description: A stack of pallets in a warehouse hall; keep them on your left, passing on their right although the dock is beyond their left.
category: region_avoidance
world:
  extent: [0, -6, 20, 6]
  objects:
    - {class: pallet, name: pallet stack, footprint: [8, -0.6, 10.4, 1.6], height: 1.4}
    - {class: shelf, footprint: [2, 4.5, 18, 5.5], height: 3}
    - {class: shelf, footprint: [2, -5.5, 18, -4.5], height: 3}
robot:
  start: {x: 1, y: 0.3, yaw_deg: 0}
  goal: [18.5, 1.5]
instructions:
  offline:
    - Keep the pallets on your left.
human_path:
  - [1, 0.3, 0]
  - [4, 0, 0.8]
  - [7.5, -2.2, 0.7]
  - [11, -2.2, 0.7]
  - [14.5, 0.5, 0.8]
  - [18.5, 1.5, 0]
predicates:
  - {kind: pass_object, object: pallet stack, side: right}
