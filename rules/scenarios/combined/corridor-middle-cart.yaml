format: normnav-scenario
version: 1
id: corridor-middle-cart
description: Stay in the middle of a wide school corridor, but go around the cleaning cart on the right.
category: combined
world:
  extent: [0, -3, 20, 3]
  regions:
    - {class: corridor, polygon: [[0, -2.5], [20, -2.5], [20, 2.5], [0, 2.5]]}
  objects:
    - {class: cart, name: cleaning cart, footprint: [9, -0.4, 10.2, 0.4], height: 1.1}
    - {class: bench, footprint: [3, 2, 5, 2.4], height: 0.5}
robot:
  start: {x: 1, y: 0, yaw_deg: 0}
  goal: [19, 0]
instructions:
  offline:
    - Stay in the middle of the corridor.
    - Go around the cart on the right.
human_path:
  - [1, 0, 0]
  - [6, 0, 0.8]
  - [8.5, -0.7, 0.6]
  - [10.7, -0.7, 0.6]
  - [13, 0, 0.8]
  - [19, 0, 0]
predicates:
  - {kind: pass_object, object: cleaning cart, side: right}
