# The normnav object ontology: the classes rules may name.
#
# kind:               region | soft_obstacle | solid_obstacle | agent
#   region          ground the robot drives on or keeps off (road, grass); LiDAR sees it as free
#   soft_obstacle   LiDAR sees it, the robot can pass it (curtain, tall grass)
#   solid_obstacle  never passable (car, wall)
#   agent           moving beings (pedestrian, cyclist)
# never_traversable:  `traversable yes` on this class is an error no flag silences
# vulnerable:         `fast` near this class is a warning
# prompt:             Grounded-SAM-2 text prompt, lower case and dot-terminated
# synonyms / plurals: other words that resolve to the class; regular plurals (-s, -es,
#                     -y -> -ies) of the name and synonyms are added automatically
version: 1
classes:
  # regions
  - name: road
    kind: region
    prompt: "road."
    synonyms: [street, lane, roadway, driveway, asphalt, 马路, 道路, 公路, tarmac, blacktop]
  - name: sidewalk
    kind: region
    prompt: "sidewalk."
    synonyms: [pavement, footpath, walkway, pedestrian path, path, footway, 人行道]
  - name: crosswalk
    kind: region
    prompt: "crosswalk."
    synonyms: [zebra crossing, pedestrian crossing, crossing, 斑马线, 人行横道]
  - name: grass
    kind: region
    prompt: "grass."
    synonyms: [lawn, turf, grassland, meadow, 草坪, 草地]
    plurals: [grasses]
  - name: manhole cover
    kind: region
    prompt: "manhole cover."
    synonyms: [manhole, drain cover, sewer cover]
  - name: puddle
    kind: region
    prompt: "puddle."
    synonyms: [wet area, wet floor, spill, 水坑]
  - name: water
    kind: region
    prompt: "water."
    synonyms: [pond, lake, pool, fountain, river, canal, stream, 水池]
    plurals: [waters]
    never_traversable: true
  - name: construction zone
    kind: region
    prompt: "construction site."
    synonyms: [construction site, construction area, work zone, roadworks, road works, building site, 工地]
    never_traversable: true
  - name: loading bay
    kind: region
    prompt: "loading dock."
    synonyms: [loading dock, loading area, dock]
  - name: elevator
    kind: region
    prompt: "elevator."
    synonyms: [lift, 电梯]
  - name: parking lot
    kind: region
    prompt: "parking lot."
    synonyms: [parking area, car park, parking]
  - name: bike lane
    kind: region
    prompt: "bike lane."
    synonyms: [cycle lane, bicycle lane, bike path]
  - name: flower bed
    kind: region
    prompt: "flower bed."
    synonyms: [flowerbed, garden bed, flowers]
  - name: ramp
    kind: region
    prompt: "ramp."
    synonyms: [slope, wheelchair ramp]
  - name: corridor
    kind: region
    prompt: "corridor."
    synonyms: [hallway, hall, aisle, passage, passageway, 走廊]
  - name: carpet
    kind: region
    prompt: "carpet."
    synonyms: [rug, mat, doormat, floor mat, rubber mat]
  # soft obstacles
  - name: curtain
    kind: soft_obstacle
    prompt: "curtain."
    synonyms: [drape, drapes, bead curtain, curtains, 门帘, 帘子, 窗帘]
  - name: strip curtain
    kind: soft_obstacle
    prompt: "strip curtain."
    synonyms: [plastic curtain, pvc curtain, door strips, strip door]
  - name: tall grass
    kind: soft_obstacle
    prompt: "tall grass."
    synonyms: [long grass, high grass, weeds, reeds]
  - name: bush
    kind: soft_obstacle
    prompt: "bush."
    synonyms: [shrub, hedge, shrubbery]
    plurals: [bushes]
  - name: branch
    kind: soft_obstacle
    prompt: "branch."
    synonyms: [twig, foliage, leaves]
    plurals: [branches]
  # solid obstacles
  - name: car
    kind: solid_obstacle
    prompt: "car."
    synonyms: [vehicle, automobile, sedan, suv, parked car, 汽车, 车, 小汽车]
    never_traversable: true
  - name: bus
    kind: solid_obstacle
    prompt: "bus."
    synonyms: [coach, minibus]
    plurals: [buses]
    never_traversable: true
  - name: truck
    kind: solid_obstacle
    prompt: "truck."
    synonyms: [lorry, van, pickup, delivery van, 卡车, 货车]
    never_traversable: true
  - name: wall
    kind: solid_obstacle
    prompt: "wall."
    synonyms: [barrier]
    never_traversable: true
  - name: fence
    kind: solid_obstacle
    prompt: "fence."
    synonyms: [railing, guardrail]
    never_traversable: true
  - name: pole
    kind: solid_obstacle
    prompt: "pole."
    synonyms: [post, lamp post, bollard, pillar]
    never_traversable: true
  - name: tree
    kind: solid_obstacle
    prompt: "tree."
    synonyms: [trunk]
    never_traversable: true
  - name: bench
    kind: solid_obstacle
    prompt: "bench."
    synonyms: [seat]
    plurals: [benches]
    never_traversable: true
  - name: traffic cone
    kind: solid_obstacle
    prompt: "traffic cone."
    synonyms: [cone, pylon]
    never_traversable: true
  - name: door
    kind: solid_obstacle
    prompt: "door."
    synonyms: [doorway, gate]
    never_traversable: true
  - name: trash can
    kind: solid_obstacle
    prompt: "trash can."
    synonyms: [bin, garbage can, dustbin, rubbish bin]
    never_traversable: true
  - name: stairs
    kind: solid_obstacle
    prompt: "stairs."
    synonyms: [staircase, steps, stair]
    plurals: [stairs]
    never_traversable: true
  - name: table
    kind: solid_obstacle
    prompt: "table."
    synonyms: [desk]
    never_traversable: true
  - name: chair
    kind: solid_obstacle
    prompt: "chair."
    synonyms: [stool, 椅子]
    never_traversable: true
  - name: forklift
    kind: solid_obstacle
    prompt: "forklift."
    synonyms: [fork lift, forklift truck, pallet jack, 叉车]
    never_traversable: true
  - name: pallet
    kind: solid_obstacle
    prompt: "pallet."
    synonyms: [pallets, skid, crate, box, boxes, carton, 托盘]
    never_traversable: true
  - name: shelf
    kind: solid_obstacle
    prompt: "shelf."
    synonyms: [rack, shelving, shelves, racking, 货架]
    plurals: [shelves]
    never_traversable: true
  - name: cart
    kind: solid_obstacle
    prompt: "cart."
    synonyms: [trolley, trolleys, shopping cart, hand truck, 推车]
    never_traversable: true
  - name: bed
    kind: solid_obstacle
    prompt: "bed."
    synonyms: [stretcher, gurney, hospital bed]
    never_traversable: true
  # agents
  - name: pedestrian
    kind: agent
    prompt: "person."
    synonyms: [person, people, human, walker, passerby, crowd, crowds, jogger, runner, visitor, worker,
      wheelchair user, patient, man, woman, lady, gentleman, guy, elderly person, old man, old woman,
      old lady, elderly, senior, pensioner, nurse, doctor, staff, staff member, employee, shopper,
      customer, tourist, student, guard, security guard, cleaner, janitor, courier, postman,
      commuter, spectator, passenger, hiker, picker, operator, folk, folks, old folks,
      old people, resident, guest, traveller, traveler, porter, steward, attendant, teenager,
      adult, someone, somebody, anyone, anybody, 行人, 老人, 护士, 学生, 路人, ppl, peeps]
    plurals: [pedestrians, persons, humans, passersby, men, women, gentlemen, elderly people, staff members]
    never_traversable: true
    vulnerable: true
  - name: child
    kind: agent
    prompt: "child."
    synonyms: [kid, toddler, children, kids, baby, infant, schoolchild, schoolkid, pupil, boy, girl,
      youngster, 小孩, 孩子, 儿童, bairn, wean, kiddo]
    plurals: [children, schoolchildren]
    never_traversable: true
    vulnerable: true
  - name: cyclist
    kind: agent
    prompt: "cyclist."
    synonyms: [bicyclist, biker, rider, bicycle, bike, scooter, 自行车, 骑车的人]
    never_traversable: true
    vulnerable: true
  - name: dog
    kind: agent
    prompt: "dog."
    synonyms: [pet, animal, animals, cat, puppy, bird, pigeon, duck, goose, horse, 狗, 宠物, 猫]
    plurals: [geese, mice, sheep, deer, oxen]
    never_traversable: true
    vulnerable: true
