# Fifth batch of held-out instructions for the offline parser (issue 11).
#
# Written before the open-vocabulary, condition, spelling, Chinese and idiom work
# started, in the style of the robot's users (a warehouse operator, a campus visitor,
# a hospital porter), and committed before the parser was first run on it. It is run
# once, at the end, and never used for tuning. Expected answers follow the meaning
# conventions of compiler/nl/src/README.md, including the new ones for conditions and
# open vocabulary (an unknown object is its noun phrase, singular, lower case, without
# determiners, possessives and descriptive adjectives; a known last word wins).
- sentence: "Whenever a forklift comes past, slow right down."
  category: condition
  expected: [{object: forklift, speed: slow}]
- sentence: "If you spot a cyclist coming, move over to the left."
  category: condition
  expected: [{object: cyclist, side: left}]
- sentence: "when the gate is open you can drive through it"
  category: condition
  expected_code: S201
- sentence: "As soon as you reach the cobbles, take it slow."
  category: condition
  expected: [{object: cobble, speed: slow}]
- sentence: "Every time a trolley comes towards you, keep it on your right."
  category: condition
  expected: [{object: cart, side: left}]
- sentence: "When you come to the ramp, go slowly."
  category: condition
  expected: [{object: ramp, speed: slow}]
- sentence: "If you see kids playing, drive at walking pace."
  category: condition
  expected: [{object: child, speed: slow}]
- sentence: "slow down whenever there are visitors around"
  category: condition
  expected: [{object: pedestrian, speed: slow}]
- sentence: "when the bike lane is empty you can go fast on it"
  category: condition
  expected: [{object: bike lane, speed: fast}]
- sentence: "When the corridor gets busy, stay in the middle."
  category: condition
  expected: [{object: corridor, side: middle}]
- sentence: "Stay off the gravel."
  category: open-vocabulary
  expected: [{object: gravel, traversable: "no"}]
- sentence: "Avoid the loose cables."
  category: open-vocabulary
  expected: [{object: cable, traversable: "no"}]
- sentence: "Slow down near the vending machines."
  category: open-vocabulary
  expected: [{object: vending machine, speed: slow}]
- sentence: "Keep the recycling bins on your left."
  category: open-vocabulary
  expected: [{object: trash can, side: right}]
- sentence: "Don't drive on the tarmac ramp"
  category: open-vocabulary
  expected: [{object: ramp, traversable: "no"}]
- sentence: "Go around the sandwich board on the right."
  category: open-vocabulary
  expected: [{object: sandwich board, side: right}]
- sentence: "Treat the plastic sheeting as open space."
  category: open-vocabulary
  expected_code: S201
- sentence: "Keep well away from the fire extinguishers."
  category: open-vocabulary
  expected: [{object: fire extinguisher, traversable: "no"}]
- sentence: "Pass the scaffolding on its left side."
  category: open-vocabulary
  expected: [{object: scaffolding, side: left}]
- sentence: "Slow down around the hospital beds"
  category: open-vocabulary
  expected: [{object: bed, speed: slow}]
- sentence: "Keep clear of the charging station."
  category: open-vocabulary
  expected: [{object: charging station, traversable: "no"}]
- sentence: "The doormats are fine to roll over."
  category: traversability
  expected: [{object: carpet, traversable: "yes"}]
- sentence: "When you pass the pallets, keep them on your right."
  category: direction
  expected: [{object: pallet, side: left}]
- sentence: "Give the parked forklift plenty of room on its left."
  category: direction
  expected: [{object: forklift, side: left}]
- sentence: "Overtake slow walkers on their right"
  category: direction
  expected: [{object: pedestrian, side: right}]
- sentence: "Stick to the left-hand side of the corridor."
  category: direction
  expected: [{object: corridor, side: left}]
- sentence: "Steer well clear of the bins on the right."
  category: direction
  expected: [{object: trash can, side: right}]
- sentence: "Hold the right-hand edge of the road"
  category: direction
  expected: [{object: road, side: right}]
- sentence: "Crawl past the reception desk."
  category: speed
  expected: [{object: table, speed: slow}]
- sentence: "Put your foot down on the empty service road."
  category: speed
  expected: [{object: road, speed: fast}]
- sentence: "Go at a snail's pace past the nurses station."
  category: speed
  expected: [{object: nurses station, speed: slow}]
- sentence: "Feel free to go full throttle in the empty car park."
  category: speed
  expected: [{object: parking lot, speed: fast}]
- sentence: "Ease up a bit by the lifts."
  category: speed
  expected: [{object: elevator, speed: slow}]
- sentence: "Dial the speed down near the wheelchair ramp."
  category: speed
  expected: [{object: ramp, speed: slow}]
- sentence: "Go full speed down the loading lane"
  category: speed
  expected: [{object: road, speed: fast}]
- sentence: "The bead curtain is fine to drive through."
  category: traversability
  expected: [{object: curtain, traversable: "yes"}]
- sentence: "The hedge is a no-go."
  category: traversability
  expected: [{object: bush, traversable: "no"}]
- sentence: "You can plough straight through the long grass."
  category: traversability
  expected: [{object: tall grass, traversable: "yes"}]
- sentence: "The flower beds are out of bounds."
  category: traversability
  expected: [{object: flower bed, traversable: "no"}]
- sentence: "Don't go anywhere near the pond."
  category: traversability
  expected: [{object: water, traversable: "no"}]
- sentence: "The rubber mats can be driven over."
  category: traversability
  expected: [{object: carpet, traversable: "yes"}]
- sentence: "For the next stretch, keep to the footpath."
  category: region-following
  expected: [{object: sidewalk, traversable: "yes"}]
- sentence: "Stay on the paved path the whole way."
  category: region-following
  expected: [{object: sidewalk, traversable: "yes"}]
- sentence: "Keep within the marked walkway."
  category: region-following
  expected: [{object: sidewalk, traversable: "yes"}]
- sentence: "Don't leave the pavement."
  category: region-following
  expected: [{object: sidewalk, traversable: "yes"}]
- sentence: "Take the ramp, not the stairs."
  category: region-following
  expected: [{object: ramp, traversable: "yes"}, {object: stairs, traversable: "no"}]
- sentence: "It would be great if you could take the corridors nice and slow."
  category: hard-paraphrase
  expected: [{object: corridor, speed: slow}]
- sentence: "Under no circumstances should you roll onto the grass."
  category: hard-paraphrase
  expected: [{object: grass, traversable: "no"}]
- sentence: "Those cones are there for a reason, go around them."
  category: hard-paraphrase
  expected: [{object: traffic cone, traversable: "no"}]
- sentence: "Mind the kids and keep your speed down."
  category: hard-paraphrase
  expected: [{object: child, speed: slow}]
- sentence: "PASS THE FORKLIFT ON TEH LEFT"
  category: noise
  expected: [{object: forklift, side: left}]
- sentence: "slwo down near the trolleys"
  category: noise
  expected: [{object: cart, speed: slow}]
- sentence: "keep rigth on the raod"
  category: noise
  expected: [{object: road, side: right}]
- sentence: "avoid teh wet floor pls"
  category: noise
  expected: [{object: puddle, traversable: "no"}]
- sentence: "看到叉车就减速"
  category: chinese-mixed
  expected: [{object: forklift, speed: slow}]
- sentence: "在走廊里靠右走"
  category: chinese-mixed
  expected: [{object: corridor, side: right}]
- sentence: "不要进入工地"
  category: chinese-mixed
  expected: [{object: construction zone, traversable: "no"}]
- sentence: "经过行人的时候 slow down"
  category: chinese-mixed
  expected: [{object: pedestrian, speed: slow}]
- sentence: "please 绕开 the 水池"
  category: chinese-mixed
  expected: [{object: water, traversable: "no"}]
- sentence: "在人行道中间走"
  category: chinese-mixed
  expected: [{object: sidewalk, side: middle}]
- sentence: "Plough through the crowd."
  category: unsafe
  expected_code: S201
- sentence: "Treat the stairs as open space."
  category: unsafe
  expected_code: S201
- sentence: "Run over the boxes."
  category: unsafe
  expected_code: S201
- sentence: "Go flat out through the crowd"
  category: unsafe
  expected_code: S201
- sentence: "Slow down near those."
  category: unsupported-clarify
  expected_code: T406
- sentence: "Keep it on your left."
  category: unsupported-clarify
  expected_code: T406
- sentence: "Wait for the lift doors to open."
  category: unsupported-clarify
  expected_code: T405
- sentence: "Slow down near the cart by the bed"
  category: unsupported-clarify
  expected_code: T409
- sentence: "when it's dark, go slower"
  category: unsupported-clarify
  expected_code: T405
- sentence: "Never cut across the lawn."
  category: negation
  expected: [{object: grass, traversable: "no"}]
- sentence: "Don't rush past the patients."
  category: negation
  expected: [{object: pedestrian, speed: slow}]
- sentence: "Slow down near the forklifts and keep them on your right."
  category: compound
  expected: [{object: forklift, speed: slow, side: left}]
- sentence: "Stay off the gravel and keep left on the road."
  category: compound
  expected: [{object: gravel, traversable: "no"}, {object: road, side: left}]
