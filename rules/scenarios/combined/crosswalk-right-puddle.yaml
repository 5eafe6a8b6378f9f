format: normnav-scenario
version: 1
id: crosswalk-right-puddle
description: Crossing a street on a zebra crossing with a puddle on its left half; keep right on the crosswalk and keep away from the puddle.
category: combined
world:
  extent: [-6, -3, 6, 11]
  regions:
    - {class: road, polygon: [[-6, 0], [6, 0], [6, 8], [-6, 8]]}
    - {class: crosswalk, name: zebra, polygon: [[-2, 0], [2, 0], [2, 8], [-2, 8]]}
    - {class: sidewalk, name: south kerb, polygon: [[-6, -3], [6, -3], [6, 0], [-6, 0]]}
    - {class: sidewalk, name: north kerb, polygon: [[-6, 8], [6, 8], [6, 11], [-6, 11]]}
    - {class: puddle, polygon: [[-1.8, 3], [-0.4, 3], [-0.4, 5], [-1.8, 5]]}
robot:
  start: {x: 1, y: -2, yaw_deg: 90}
  goal: [-3, 10]
instructions:
  offline:
    - Keep right on the crosswalk.
    - Keep away from the puddles.
human_path:
  - [1, -2, 0]
  - [1, 0, 0.7]
  - [1, 8, 0.9]
  - [-1, 9.5, 0.6]
  - [-3, 10, 0]
predicates:
  - {kind: side_of_region, region: zebra, side: right}
  - {kind: avoid_region, region: puddle}
