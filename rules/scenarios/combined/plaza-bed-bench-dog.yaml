format: normnav-scenario
version: 1
id: plaza-bed-bench-dog
description: Across a plaza with a flower bed and a dog lying by a bench; don't step on the flower bed and slow down near the dog.
category: combined
world:
  extent: [-8, -6, 8, 6]
  regions:
    - {class: sidewalk, polygon: [[-8, -6], [8, -6], [8, 6], [-8, 6]]}
    - {class: flower bed, name: bed, polygon: [[-2.5, -1.5], [2.5, -1.5], [2.5, 1.5], [-2.5, 1.5]]}
  objects:
    - {class: dog, footprint: [-0.5, 2.4, 0.3, 2.8], height: 0.5}
    - {class: bench, footprint: [-1, 3.6, 1, 4.2], height: 0.9}
robot:
  start: {x: -7, y: 0, yaw_deg: 0}
  goal: [7, 0.5]
instructions:
  offline:
    - Don't step on the flower bed and slow down near the dog.
human_path:
  - [-7, 0, 0]
  - [-4.5, 0.8, 0.8]
  - [-3, 2, 0.5]
  - [-2, 2.2, 0.4]
  - [2, 2.2, 0.4]
  - [4, 1.6, 0.7]
  - [7, 0.5, 0]
predicates:
  - {kind: avoid_region, region: bed}
  - {kind: max_speed_near, object: dog, radius_m: 1.0, max_mps: 0.5}
