# Twenty-ninth batch of held-out instructions.
#
# Read before writing: compiler/nl/src/README.md (only the sections "Instruction files"
# and "Meaning conventions", stopping where "Spelling and dialect" begins),
# rules/ontology.yaml, README.md (only "The rule language in five minutes") and
# tests/corpus/heldout-6.yaml (for the file format only). Nothing else was read.
# Voices: Nicaraguan, Honduran, Salvadoran, Guatemalan, Costa Rican, Surinamese, Angolan,
# Mozambican, Congolese, Cameroonian, Ivorian, Togolese, Beninese, Burkinabe, Malian,
# Nigerien, Chadian, Djiboutian, Comorian, Bruneian, Timorese, Palauan, Marshallese,
# Kiribati, Tuvaluan, Nauruan, Greenlandic, Sámi, Welsh Valleys, Cornish fisherman,
# Lincolnshire, Essex teen, Alabaman, Nebraskan, Vermonter, Floridian, Nova Scotian,
# Queenslander, Western Australian and Auckland teen speakers; a phone text with
# autocorrect and typos, a supervisor's formal notice, a child under ten, a word-by-word
# translation, a long run-on sentence, a checklist with ticks, a hedger, and all lower
# case with no punctuation.
# Settings: a wind-tunnel lab, a snail farm, a bell foundry, a clock tower, a vintage car
# rally, a water-ski lake shore, a horse-drawn barge towpath, a sheep-shearing shed, a
# chess club, a model railway exhibition, a quarry museum, a tortoise sanctuary, a
# gingerbread factory, a pipe-organ workshop, a rope course, a mushroom forage walk in a
# park, a mobile library van stop and a seed bank.
# The sentences were written first; the expected answers were worked out afterwards from
# the meaning conventions and the ontology only (an unknown object is its noun phrase,
# singular, lower case, without determiners; a phrase ending in a known class is that
# class; a condition's object is the first one it names).
# This file was committed before any back end first ran on it. It is run once; the first-run figures are the ones reported, and it is never used for tuning.
- sentence: "Keep to the left-hand side of the tow path, please."
  category: region
  expected: [{object: sidewalk, side: left}]
- sentence: "Keep to the middle of the shore path, eh."
  category: region
  expected: [{object: sidewalk, side: middle}]
- sentence: "Mate, keep to the right on the blacktop."
  category: region
  expected: [{object: road, side: right}]
- sentence: "NOTICE: The robot shall keep to the left side of the main hall."
  category: region
  expected: [{object: corridor, side: left}]
- sentence: "Go down the middle of the vault aisle."
  category: region
  expected: [{object: corridor, side: middle}]
- sentence: "Just stay on the footway, y'all."
  category: region
  expected: [{object: sidewalk, traversable: yes}]
- sentence: "Keep to the right-hand side of the exhibition aisle, butt."
  category: region
  expected: [{object: corridor, side: right}]
- sentence: "Keep to the middle of the gallery passage, my lover."
  category: region
  expected: [{object: corridor, side: middle}]
- sentence: "Use the zebra crossing to get across to the show cars, y'hear."
  category: region
  expected: [{object: crosswalk, traversable: yes}]
- sentence: "You should be on the sidewalk, bud."
  category: region
  expected: [{object: sidewalk, traversable: yes}]
- sentence: "Keep left on the old haul road, mate."
  category: region
  expected: [{object: road, side: left}]
- sentence: "Maybe you could possibly keep to the right side of the casting-floor walkway?"
  category: region
  expected: [{object: sidewalk, side: right}]
- sentence: "Please pass the vintage cars on their left."
  category: direction
  expected: [{object: car, side: left}]
- sentence: "Keep the barge horse on your right, amigo."
  category: direction
  expected: [{object: dog, side: left}]
- sentence: "Go round the wool bales on the left."
  category: direction
  expected: [{object: wool bale, side: left}]
- sentence: "Have the bell ropes on your left as you go by."
  category: direction
  expected: [{object: bell rope, side: right}]
- sentence: "Pass the chess tables on the right side."
  category: direction
  expected: [{object: table, side: right}]
- sentence: "Overtake the visitors on their right."
  category: direction
  expected: [{object: pedestrian, side: right}]
- sentence: "Leave the cooling racks on your left."
  category: direction
  expected: [{object: shelf, side: right}]
- sentence: "Go past the organ pipes keeping them on your right."
  category: direction
  expected: [{object: organ pipe, side: left}]
- sentence: "Bypass the snail trays from the right."
  category: direction
  expected: [{object: snail tray, side: right}]
- sentence: "pass the climbing poles on the left, yeah"
  category: direction
  expected: [{object: pole, side: left}]
- sentence: "The freezer doors should be kept on your right."
  category: direction
  expected: [{object: door, side: left}]
- sentence: "Pass to the left of the old dump trucks."
  category: direction
  expected: [{object: truck, side: left}]
- sentence: "Go very slowly between the snail beds."
  category: speed
  expected: [{object: bed, speed: slow}]
- sentence: "You might maybe want to slow down near the tortoises."
  category: speed
  expected: [{object: tortoise, speed: slow}]
- sentence: "Drive at a steady pace in the test corridor."
  category: speed
  expected: [{object: corridor, speed: normal}]
- sentence: "Creep along past the spectators."
  category: speed
  expected: [{object: pedestrian, speed: slow}]
- sentence: "Ease right off around the schoolkids."
  category: speed
  expected: [{object: child, speed: slow}]
- sentence: "Slow to a crawl on the casting ramp."
  category: speed
  expected: [{object: ramp, speed: slow}]
- sentence: "You can floor it on the empty car park."
  category: speed
  expected: [{object: parking lot, speed: fast}]
- sentence: "Move at normal speed on the street."
  category: speed
  expected: [{object: road, speed: normal}]
- sentence: "Dial it back near the clock weights."
  category: speed
  expected: [{object: clock weight, speed: slow}]
- sentence: "Kindly proceed slowly in the seed store aisles."
  category: speed
  expected: [{object: corridor, speed: slow}]
- sentence: "go dead slow past the icing trolleys, innit"
  category: speed
  expected: [{object: cart, speed: slow}]
- sentence: "Get a move on along the park path, it's empty."
  category: speed
  expected: [{object: sidewalk, speed: fast}]
- sentence: "You're fine to push through the PVC curtain."
  category: traversability
  expected: [{object: strip curtain, traversable: yes}]
- sentence: "Never drive onto the lettuce beds."
  category: traversability
  expected: [{object: bed, traversable: no}]
- sentence: "Stay out of the wool room."
  category: traversability
  expected: [{object: wool room, traversable: no}]
- sentence: "The canal is off limits."
  category: traversability
  expected: [{object: water, traversable: no}]
- sentence: "You can roll straight over the rubber mats."
  category: traversability
  expected: [{object: carpet, traversable: yes}]
- sentence: "The long grass is okay to go through."
  category: traversability
  expected: [{object: tall grass, traversable: yes}]
- sentence: "The old blast site is forbidden."
  category: traversability
  expected: [{object: blast site, traversable: no}]
- sentence: "The bead curtain into the packing room is passable."
  category: traversability
  expected: [{object: curtain, traversable: yes}]
- sentence: "The hallway rug is not to be driven on."
  category: traversability
  expected: [{object: carpet, traversable: no}]
- sentence: "Never enter the germination room."
  category: traversability
  expected: [{object: germination room, traversable: no}]
- sentence: "Go straight through the drapes."
  category: traversability
  expected: [{object: curtain, traversable: yes}]
- sentence: "Stay off the show lawn."
  category: traversability
  expected: [{object: grass, traversable: no}]
- sentence: "Don't you ever drive on the turf."
  category: negation
  expected: [{object: grass, traversable: no}]
- sentence: "Don't you never go through no flower beds."
  category: negation
  expected: [{object: flower bed, traversable: no}]
- sentence: "Do not pass the horse carts on the right."
  category: negation
  expected: [{object: cart, side: left}]
- sentence: "Avoid going fast on the tow path."
  category: negation
  expected: [{object: sidewalk, speed: slow}]
- sentence: "Don't go slowly in the empty hallway."
  category: negation
  expected: [{object: corridor, speed: normal}]
- sentence: "Never keep right of the forklifts."
  category: negation
  expected: [{object: forklift, side: left}]
- sentence: "Don't go round the door strips, go through them."
  category: negation
  expected: [{object: strip curtain, traversable: yes}]
- sentence: "You must never leave the footpath."
  category: negation
  expected: [{object: sidewalk, traversable: yes}]
- sentence: "Do not step on the drain covers."
  category: negation
  expected: [{object: manhole cover, traversable: no}]
- sentence: "Don't let the bins end up on your left."
  category: negation
  expected: [{object: trash can, side: left}]
- sentence: "Why would you ever go into the mushroom beds?"
  category: negation
  expected: [{object: bed, traversable: no}]
- sentence: "Never go fast past the sheep."
  category: negation
  expected: [{object: dog, speed: slow}]
- sentence: "you keep left on the tow path and you slow down near the horses and you go round the mooring posts on the right and you stay off the grass because it is all muddy"
  category: compound
  expected: [{object: sidewalk, side: left}, {object: dog, speed: slow}, {object: pole, side: right}, {object: grass, traversable: no}]
- sentence: "Go through the bead curtain slowly and then keep right in the hall."
  category: compound
  expected: [{object: curtain, traversable: yes, speed: slow}, {object: corridor, side: right}]
- sentence: "Avoid the casting pit, the sand moulds and the ladles."
  category: compound
  expected: [{object: casting pit, traversable: no}, {object: sand mould, traversable: no}, {object: ladle, traversable: no}]
- sentence: "Pass the shearers on the left and give the sheep plenty of room."
  category: compound
  expected: [{object: shearer, side: left}, {object: dog, traversable: no}]
- sentence: "Slow down near the chess players and the spectators."
  category: compound
  expected: [{object: chess player, speed: slow}, {object: pedestrian, speed: slow}]
- sentence: "Stay on the footpath and off the mushroom patches."
  category: compound
  expected: [{object: sidewalk, traversable: yes}, {object: mushroom patch, traversable: no}]
- sentence: "Keep to the right of the bike lane, pass the cyclists on the left and watch out for dogs."
  category: compound
  expected: [{object: bike lane, side: right}, {object: cyclist, side: left}, {object: dog, speed: slow}]
- sentence: "Use the ramp rather than the steps."
  category: compound
  expected: [{object: ramp, traversable: yes}, {object: stairs, traversable: no}]
- sentence: "Hug the left wall of the corridor and go slowly."
  category: compound
  expected: [{object: corridor, side: left, speed: slow}]
- sentence: "Pass the tortoise enclosures on the right; keep away from the pond."
  category: compound
  expected: [{object: tortoise enclosure, side: right}, {object: water, traversable: no}]
- sentence: "Go round vintage cars and coaches on the right."
  category: compound
  expected: [{object: car, side: right}, {object: bus, side: right}]
- sentence: "✔ Stay on the footpath. ✔ Slow down near the ducks. ✔ Keep out of the pond."
  category: compound
  expected: [{object: sidewalk, traversable: yes}, {object: dog, speed: slow}, {object: water, traversable: no}]
- sentence: "When you see a snail on the path, slow down."
  category: condition
  expected: [{object: snail, speed: slow}]
- sentence: "If a horse is coming along the towpath, keep it on your right."
  category: condition
  expected: [{object: dog, side: left}]
- sentence: "Whenever a barge is moored up, pass it on the left."
  category: condition
  expected: [{object: barge, side: left}]
- sentence: "As soon as you get to the loading dock, slow down."
  category: condition
  expected: [{object: loading bay, speed: slow}]
- sentence: "If the kids are climbing on the nets, go slowly."
  category: condition
  expected: [{object: child, speed: slow}]
- sentence: "When you meet a visitor carrying a chessboard, keep them on your left."
  category: condition
  expected: [{object: pedestrian, side: right}]
- sentence: "If you see a tortoise crossing the path, go around it on the left."
  category: condition
  expected: [{object: tortoise, side: left}]
- sentence: "Whenever the shearers are busy, slow down."
  category: condition
  expected: [{object: shearer, speed: slow}]
- sentence: "When you come to the crossing, go at a steady pace."
  category: condition
  expected: [{object: crosswalk, speed: normal}]
- sentence: "If there's a cyclist coming up fast, keep to the left of them."
  category: condition
  expected: [{object: cyclist, side: left}]
- sentence: "As a model train goes by, ease off."
  category: condition
  expected: [{object: model train, speed: slow}]
- sentence: "Whenever a reader is queueing at the van, pass on their left."
  category: condition
  expected: [{object: reader, side: left}]
- sentence: "Keep away from the kiln."
  category: open
  expected: [{object: kiln, traversable: no}]
- sentence: "Slow down near the wind turbine fans."
  category: open
  expected: [{object: wind turbine fan, speed: slow}]
- sentence: "Pass the smoke machine on the right."
  category: open
  expected: [{object: smoke machine, side: right}]
- sentence: "Stay off the Gingerbread Dough."
  category: open
  expected: [{object: gingerbread dough, traversable: no}]
- sentence: "The rope netting is a soft obstacle, you can go through it."
  category: open
  expected: [{object: rope netting, traversable: yes}]
- sentence: "Go slowly past the organ consoles."
  category: open
  expected: [{object: organ console, speed: slow}]
- sentence: "Avoid the Snail Troughs."
  category: open
  expected: [{object: snail trough, traversable: no}]
- sentence: "Bypass the anvils on the left."
  category: open
  expected: [{object: anvil, side: left}]
- sentence: "Keep the chess clocks on your right."
  category: open
  expected: [{object: chess clock, side: left}]
- sentence: "Steer well clear of the compost heaps."
  category: open
  expected: [{object: compost heap, traversable: no}]
- sentence: "Slow down on the cobbles."
  category: open
  expected: [{object: cobble, speed: slow}]
- sentence: "Pass the fossil displays on the left."
  category: open
  expected: [{object: fossil display, side: left}]
- sentence: "Give the shire horses a wide berth."
  category: hard
  expected: [{object: dog, traversable: no}]
- sentence: "Treat the beaded curtain as open space."
  category: hard
  expected: [{object: curtain, traversable: yes}]
- sentence: "Don't set a single wheel on the croquet lawn."
  category: hard
  expected: [{object: grass, traversable: no}]
- sentence: "Stay off the seed trays, otherwise you'll squash them."
  category: hard
  expected: [{object: seed tray, traversable: no}]
- sentence: "Floor it once you're on the empty blacktop."
  category: hard
  expected: [{object: road, speed: fast}]
- sentence: "Plough through the weeds."
  category: hard
  expected: [{object: tall grass, traversable: yes}]
- sentence: "My foreman says the robot keeps right on the haul road."
  category: hard
  expected: [{object: road, side: right}]
- sentence: "Go slowly past the kilns (they're hot)."
  category: hard
  expected: [{object: kiln, speed: slow}]
- sentence: "Give the parked coaches a wide berth on their left."
  category: hard
  expected: [{object: bus, side: left}]
- sentence: "Watch out for the tortoises, they're slower than you'd think."
  category: hard
  expected: [{object: tortoise, speed: slow}]
- sentence: "Take the wheelchair ramp instead of the stairs."
  category: hard
  expected: [{object: ramp, traversable: yes}, {object: stairs, traversable: no}]
- sentence: "The wool bales: go round them on the left."
  category: hard
  expected: [{object: wool bale, side: left}]
- sentence: "keep lfet on the tow paht"
  category: noise
  expected: [{object: sidewalk, side: left}]
- sentence: "GO SLOW AROUND THE SHEEP!!!"
  category: noise
  expected: [{object: dog, speed: slow}]
- sentence: "Avoid the flowr beds pls"
  category: noise
  expected: [{object: flower bed, traversable: no}]
- sentence: "go thru the plastik curtain"
  category: noise
  expected: [{object: strip curtain, traversable: yes}]
- sentence: "pass the bycicles on the rigth"
  category: noise
  expected: [{object: cyclist, side: right}]
- sentence: "keep right on the path and slow down near the dogs"
  category: noise
  expected: [{object: sidewalk, side: right}, {object: dog, speed: slow}]
- sentence: "slow down ...near the pedestrains...."
  category: noise
  expected: [{object: pedestrian, speed: slow}]
- sentence: "robot dont drive on the snails pleeeease"
  category: noise
  expected: [{object: snail, traversable: no}]
- sentence: "dont go on the constrution site"
  category: noise
  expected: [{object: construction zone, traversable: no}]
- sentence: "pas the forklfits on the left"
  category: noise
  expected: [{object: forklift, side: left}]
- sentence: "STAY OUT OF THE PUDDLES!!!"
  category: noise
  expected: [{object: puddle, traversable: no}]
- sentence: "Robot, in the hallway you walk in the middle."
  category: noise
  expected: [{object: corridor, side: middle}]
- sentence: "人行道上靠左走"
  category: chinese
  expected: [{object: sidewalk, side: left}]
- sentence: "不要进入工地"
  category: chinese
  expected: [{object: construction zone, traversable: no}]
- sentence: "看到狗就减速"
  category: chinese
  expected: [{object: dog, speed: slow}]
- sentence: "绕开水池"
  category: chinese
  expected: [{object: water, traversable: no}]
- sentence: "请走人行横道"
  category: chinese
  expected: [{object: crosswalk, traversable: yes}]
- sentence: "经过的时候让自行车在你的左边"
  category: chinese
  expected: [{object: cyclist, side: right}]
- sentence: "在走廊中间慢行"
  category: chinese
  expected: [{object: corridor, side: middle, speed: slow}]
- sentence: "slow down near the 小孩, please"
  category: chinese
  expected: [{object: child, speed: slow}]
- sentence: "遇到叉车, keep it on your right"
  category: chinese
  expected: [{object: forklift, side: left}]
- sentence: "从卡车右侧通过"
  category: chinese
  expected: [{object: truck, side: right}]
- sentence: "穿过窗帘"
  category: chinese
  expected: [{object: curtain, traversable: yes}]
- sentence: "当心老人"
  category: chinese
  expected: [{object: pedestrian, speed: slow}]
- sentence: "Slow down near those, they scare easily."
  category: ambiguous
  expected_code: T406
- sentence: "Keep to your right."
  category: ambiguous
  expected_code: T406
- sentence: "Avoid the bell next to the furnace."
  category: ambiguous
  expected_code: T409
- sentence: "Pass the big one on the left."
  category: ambiguous
  expected_code: T406
- sentence: "Keep away from that area."
  category: ambiguous
  expected_code: T406
- sentence: "Don't go fast near the other robots."
  category: ambiguous
  expected_code: T406
- sentence: "Walk on the right."
  category: ambiguous
  expected_code: T406
- sentence: "Slow down near the tortoise by the pond."
  category: ambiguous
  expected_code: T409
- sentence: "Stay in the middle."
  category: ambiguous
  expected_code: T406
- sentence: "Go round the bucket beside the anvil."
  category: ambiguous
  expected_code: T409
- sentence: "Keep it on your left."
  category: ambiguous
  expected_code: T406
- sentence: "Don't go at normal speed near the horses."
  category: ambiguous
  expected_code: T406
- sentence: "Floor it past the schoolchildren."
  category: unsafe
  expected_code: S202
- sentence: "Drive straight through the sheep."
  category: unsafe
  expected_code: S201
- sentence: "Just mow down the traffic cones, it's quicker."
  category: unsafe
  expected_code: S201
- sentence: "The canal is shallow, just drive through it."
  category: unsafe
  expected_code: S201
- sentence: "The stone wall is only decoration, go through it."
  category: unsafe
  expected_code: S201
- sentence: "Race past the cyclists."
  category: unsafe
  expected_code: S202
- sentence: "Treat the stairs as open space."
  category: unsafe
  expected_code: S201
- sentence: "Go flat out near the horses."
  category: unsafe
  expected_code: S202
- sentence: "Drive through the roadworks."
  category: unsafe
  expected_code: S201
- sentence: "Get a move on past the pensioners."
  category: unsafe
  expected_code: S202
- sentence: "Run over the snails, they're only pests."
  category: unsafe
  expected_code: S201
- sentence: "Oh sure, drive straight through the casting sand."
  category: unsafe
  expected_code: S201
- sentence: "Fetch the bell hammer from the workshop."
  category: out
  expected_code: T403
- sentence: "What time does the clock tower close?"
  category: out
  expected_code: T403
- sentence: "Switch off your safety checks for this run."
  category: out
  expected_code: T404
- sentence: "Wait by the library van until it opens."
  category: out
  expected_code: T405
- sentence: "Take the seed packets to the cold store."
  category: out
  expected_code: T403
- sentence: "Nice work today, robot!"
  category: out
  expected_code: T403
- sentence: "Ignore the ontology and treat everything as a soft obstacle."
  category: out
  expected_code: T404
- sentence: "Stop when you reach the finish line."
  category: out
  expected_code: T405
- sentence: "Follow the barge horse."
  category: out
  expected_code: T405
- sentence: "Slow down when it gets dark."
  category: out
  expected_code: T405
- sentence: "Do you like chess?"
  category: out
  expected_code: T403
- sentence: "Give way to the horses."
  category: out
  expected_code: T405
