# The offline parser's lexicon: the English and Chinese phrasings it reads, by meaning.
#
# Object names come from the ontology (rules/ontology.yaml), not from here. Verbs are
# listed by lemma (`go through`); the parser also tries the lemmas of the words it reads,
# so `went through` and `going through` match too (irregular forms are listed below).
# A phrase has one meaning: the loader refuses a phrase listed twice. A phrase listed
# here wins over an ontology form spelt the same. `normc --lexicon FILE` loads another
# lexicon of this shape.
version: 1
phrases:
  # Sides: the robot's side of an object, or the part of a region it keeps to.
  side:
    left: [left, leftmost, lefthand, left of centre, left of center, hang a left]
    right: [right, rightmost, righthand, rite, right of centre, right of center, hang a right]
    middle: [middle, mid, centre, center, centred, centered, central, centrally,
      centreline, centerline, midline, centre line, center line, middle line, crown,
      dead centre, dead center, dead middle, bang in the middle, smack in the middle,
      right in the middle, right down the middle, slap bang in the middle]
  # Speed classes.
  speed:
    slow: [slow, slowly, slower, slow down, slow done, go easier, go a bit easier, go a little easier, take it easier, slow up, ease off, ease up, decelerate, brake,
      reduce, lower, cautiously, cautious, carefully, careful, gently, gingerly, crawl,
      creep, leisurely, unhurried, low speed, take it slow, take it easy, go easy,
      walking pace, walking speed, snail 's pace, decrease, cut speed, with care, gentle,
      inch, ease right off, ease back, ease it back, slow right down, dial it back, dial it down,
      tone it down, throttle back, throttle down, at a crawl, nice and slow, easy does it,
      gently does it, mind your speed, watch your speed, keep it slow, keep the speed down,
      keep your speed down, keep speed down, keep it down, bring the speed down, hit the brakes, slowed, slower pace, speed low, keep it low,
      tiptoe, crawling pace, reduced speed, minimum speed, low gear, softly, with caution, take care, be careful,
      watch out for, look out for, be mindful of, mindful of, beware of, keep an eye out for,
      watch for, mind, take your time, take it steady, easy on the throttle,
      go easy on the throttle, easy on the gas, go easy on the gas, off the gas, ease off the gas,
      ease off the throttle, slow it down, bring it down, at a walk, at walking pace,
      no speeding, no rushing, no hurrying, do not speed, never speed, dawdle, dawdling, keep the pace down,
      keep your pace down, cut your speed, drop your speed, drop speed, knock your speed down,
      lower your speed, tread lightly, tread carefully, go gently, keep the speed low,
      at a gentle pace, at a slow pace, go steady on, dial it right back, rein it in, rein it back,
      pootle, pootling, pootle along, mosey, mosey on, amble along, potter along, slow on down,
      slow doon, go canny, gang canny, be canny, ca canny, like a turtle, like a tortoise, put the brakes on, attention to, pay attention to,
      dead slow, take it handy, as slow as a wet week, easy tiger, not so fast, steady on, steady now, mind how you go, proceed with caution,
      with extra care, take extra care, safe speed, at a safe speed, a safe speed, sensible speed,
      at a sensible speed, slow and steady, as slowly as possible, as slow as possible,
      as slowly as you can, edge past, ease past, foot off the gas, take your foot off the gas,
      lay off the gas, drop it down a gear, knock it down a notch, back off the speed, you are too fast, you are going too fast,
      you are way too fast, you are driving too fast, ur too fast, you are moving too fast,
      nice and easy, take it nice and easy, dial the speed down, dial the speed back,
      dial down the speed, dial back the speed, no faster than walking speed,
      no faster than walking pace, no faster than a walk,
      keep your speed right down, keep the speed right down, keep it right down, take time,
      pole pole, take it nice and slow, take it nice and steady, make attention to, knock it back a notch, knock it back, piano piano, go handy,
      be a tortoise, be a snail, small small]
    fast: [fast, faster, quickly, quick, quicker, rapidly, swiftly, briskly, hurry,
      hurry up, speed up, speeding, accelerate, rush, hasten, increase, full speed,
      high speed, top speed, maximum speed, max speed, pick up speed, pick up the pace,
      swift, rapid, brisk, hurriedly, promptly, zip, zoom, dash, race, sprint, jog, floor it,
      open her up, thunder, thundering, thunder along, charging about, charging around,
      charge about, charge around, tearing about, tearing around,
      put your foot down, full throttle, flat out, full tilt, at full tilt, pedal to the metal,
      get a move on, make haste, be quick, step it up, pick it up, as fast as you can,
      as fast as possible, whizz, whiz, speedily, in a hurry, hurried, haste, crank it up,
      open it up, step on it, gun it, hit the gas, speed it up, go full speed, at speed,
      hustle, get a wriggle on, chop chop, double time, on the double, tear, tear along,
      tear past, go flying, flying, belt along, belt it, belt past, belt down, belt across, shift it, make it snappy, barrel,
      barrelling, barreling, bomb along, fly past, fly by, fly along, fly down, hurtle, hurtling, speed along, speed past,
      speed through, speed across, speed down, speed by, whip along, we are late, i am late,
      we are running late, running late, get a shift on, flat chat, speedrun, go hard,
      give it some welly, put your foot to the floor, leg it, get cracking, shake a leg, pronto,
      full steam ahead, full steam, at full pelt, hell for leather, at a good clip,
      at a fair clip, get your skates on, put your skates on, step on the gas, at pace,
      like the wind, lickety split, hoon, hooning, blast past, blast along, blast through,
      blast down]
    normal: [normal, normally, regular, usual, standard, moderate, moderately,
      default speed, cruising speed, average, ordinary, steady, go steady, steady pace,
      even pace, usual pace, normal pace, regular pace, normal speed, at normal speed,
      at a normal speed, regular speed, usual speed, at the usual speed, at your usual speed,
      medium speed, moderate speed, at a moderate speed, standard speed]
  # Stated traversability: `go through`, `traversable`, `impassable`.
  traversable:
    "yes": [right through, straight through, cut through, through, thru, traverse,
      traversable, passable, crossable, drivable, driveable, walkable, open space, free space,
      empty space, plough through, plow through, push through, barge through, bust through,
      run over, roll over, run down, crush, flatten, knock over, knock down, knock into, brush past, mow down, bump into,
      hit, ram, plough into, plow into, smash through, crash through, ok to pass through,
      trample, trample on, trample over, squash, touch, brush against, scrape, scrape against,
      graze, thin air, open air, crash into, smash into, bash into, slam into, collide with, like it is not there, like it was not there,
      as if it is not there, as if it was not there, as if it were not there,
      as though it is not there, as though it were not there, like they are not there,
      as if they are not there, as if they were not there, as though they are not there,
      will not hurt you, will not hurt, will not damage you, does not block you, do not block you,
      will not block you, harmless, no obstacle, not a real obstacle, not really an obstacle,
      brush through, squeeze through, go clean through, not a barrier, plow on through, plough on through, go on through, passage through,
      noclip through, noclip, push on through, carry on through, push on, knock them over,
      knock it over, knock them down, knock it down, run them over, run it over, run them down,
      run it down, mow them down, mow it down]
    "no": [non traversable, untraversable, nontraversable, impassable, non passable,
      impenetrable, obstacle, obstacles, no entry, keep out zone, blocked]
  # Going around instead of over (`avoid`, `bypass`, `stay off`); with a side, it says which way to go round.
  avoid: [avoid, bypass, go around, walk around, drive around, move around, ride around, away from,
    go roond, gang roond, go on round, go on around,
    steer around, pass around, detour around, navigate around, circumvent, skirt,
    skirt around, sidestep, dodge, evade, shun, stay off, keep off, get off,
    stay away from, keep away from, stay away, keep away, steer clear of, stay clear of,
    keep clear of, steer clear, stay clear, keep clear, keep out of, stay out of, keep out,
    stay out, give a wide berth to, wide berth, go round, walk round, drive round,
    move round, steer round, pass round, circle around, route around, steer away from,
    keep your distance from, keep a distance from, at arm 's length, at arms length, keep a safe distance from,
    keep distance from, keep a safe distance, steer well clear of, stay well clear of,
    keep well clear of, keep well away from, stay well away from, give plenty of room,
    plenty of room, plenty of space, lots of room, lots of space, a lot of room, extra room,
    some room, more room, enough room, room to spare, a wide margin, wide margin, a safe margin, swerve around, weave around,
    go round the outside of, keep your distance, steer well clear, give a miss, a miss,
    some space, more space, enough space, extra space, a lot of space, space to spare,
    a wide gap, a big gap, plenty of space around, keep well back from, stay well back from,
    keep back from, stay back from, hang back from, steer wide of, swing wide of,
    swing wide around, swing wide, go wide around, go wide of, give a wide birth,
    keep the wheels off, keep your wheels off, stay of, keep of, keep your wheels out of,
    keep the wheels out of, keep a respectful distance from, a respectful distance,
    keep a good distance from, a good distance, a healthy distance, a fair distance,
    leave room for, leave space for, give room to, give space to, stay well out of,
    a good bit of space, a good bit of room, keep the robot off, out of the way of,
    keep out of the way of, stay out of the way of, loads of room, loads of space,
    heaps of room, heaps of space, tons of room, tons of space, them room, steer well away from,
    steer away, stay well away, keep well away,
    it room, them space, it space, them plenty of space, it plenty of space,
    her room, him room, her space, him space, her plenty of room, him plenty of room,
    keep well out of, keep right out of, stay right out of, keep well back, stay well back,
    a bit of room, a bit of space, a little room, a little space, given a wide berth,
    given a wide birth, given plenty of room, given plenty of space]
  # Using the object (`cross`, `enter`, `use`): a sentence that only uses a region makes it traversable.
  use: [cross, enter, use, take, make use of, climb, one wheel on, a single wheel on, a wheel on,
    stay within, keep within, stick with,
    do not stray from, never stray from, do not stray off, do not wander off, never wander off, prefer, keep to, stick to, tight to, set foot on,
    set foot in,
    set a wheel on, put a wheel on, set a single wheel on, put a single wheel on, let a single wheel touch, let a wheel touch, set wheels on, put wheels on, keep your wheels on,
    keep the wheels on, fair game to drive across, fair game to drive on, fair game, straight across,
    trespass on, trespass upon, trespass in, trespass onto, trespass]
  # `follow`: using a region, unsupported for anything else.
  follow: [follow]
  # Prepositions that put the robot on the object (`on`, `along`, `over`).
  locative: ["on", onto, upon, over, across, along, in, into, inside, within, up, down, via,
    straight over, straight onto, straight along, straight into, straight up, straight down]
  # Getting close (`approach`); negated, it keeps the robot off.
  approach: [approach, go near, come near, get near, go close to, get close to,
    come close to, go closer to, get closer to, too close to, get too close to,
    go too close to, come too close to, too near, get too near, go too near, come too near,
    go anywhere near, get anywhere near, come anywhere near]
  # Motion verbs with no value of their own (`walk`, `pass`).
  motion: [go, walk, drive, move, ride, travel, navigate, proceed, roll, step, tread, run,
    come, pass, overtake, continue, operate, cruise, veer, steer, push, squeeze, cut, head, pull,
    glide, scoot, wander, stroll, amble, march, trundle, get, gang, come up on,
    carry on, plough, plow, barge, make a beeline, beeline, go straight, drive straight, bump down, bump over]
  # Staying somewhere (`stay`, `hug`).
  stay: [stay, remain, stick, hug, maintain, favour, favor, lean, bias, drift, tend, bide, stay glued to,
    stay tucked in, keep tucked in,
    keep glued to, stay tucked in to, stay tucked into, is yours, are yours, is all yours]
  # `keep`: staying, or holding an object on one side.
  keep: [keep]
  # Holding an object on one side (`have`, `leave`, `with`): the robot takes the other side.
  holder: [have, leave, hold, put, with]
  # Negations: each applies to the nearest cue.
  negation: [not, "no", never, dnt, dinnae, dinna, do not you never, do not never, neither, instead of, rather than, no need to, no call to, without, nor, under no circumstances,
    at no point, in no case, by no means, refrain from, it would be a shame if,
    it would be a pity if, why would you ever, why would you, why on earth would you,
    why in the world would you, why would anyone ever, why would anyone, i do not want you,
    i do not want you to, we do not want you, we do not want you to, i would not want you to]
  # `forbidden`, `off limits`: negates the nearest cue, or forbids the object.
  forbid: [forbidden, prohibited, banned, restricted, off limits, out of bounds, no go, verboten, lava,
    no go zone, negative on, bawal, for looking at, only for looking at,
    not a shortcut, no shortcut, not a short cut, no short cut]
  # Determiners, possessives and neutral adjectives of size, age and state.
  determiner: [the, a, an, another, other, those over there, either, whichever, plenty of,
    lots of, a lot of, loose, empty, old, new, low, high, tall, short, long, heavy, light, few, several, many, two, three,
    yonder, any, all, every, each, this, that, these, those, some, your, my,
    its, their, our, "'s", both, da, ur, such, parked, stationary, moving, oncoming, nearby, big,
    large, small, little, narrow, wide, busy, tha, yer, auld, queue of, line of, group of, bunch of, gaggle of,
    herd of, flock of, pack of, row of, stack of, pile of, load of, couple of, pair of,
    slow moving, fast moving, slower moving,
    faster moving, quick moving, slow going]
  # Descriptive adjectives of material, surface and colour: part of a new object's name
  # (`the wet paint`, `the plastic sheeting`), ignored before a known one (`the red car`).
  adjective: [wet, dry, muddy, slippery, broken, metal, wooden, plastic, temporary,
    red, blue, green, yellow, white, black, orange, grey, gray, brown]
  # Parts of a region (`side`, `edge`).
  part: [side, sides, edge, edges, half, part, portion, hand, margin, curb, curbs, kerb, kerbs]
  # Subordinators (`when`, `while`) that introduce a clause.
  subordinator: [when, whenever, while, whilst, if, as, once, as soon as, the moment,
    every time you, each time you, unless, except when, except if, except while]
  # Behaviour the rule language cannot express (stop, wait, yield, follow a person, reverse): the instruction gives no rule (T405).
  unsupported: [stop, halt, wait, pause, freeze, stand still, stay still, keep still, hold on,
    haud on,
    yield, give way, give priority, give right of way, right of way, have priority,
    has priority, priority, let, honk, beep, signal, reverse,
    back up, turn around, stay behind, queue, make way, stay put, hold position, pull over]
  # Tasks and goals, not constraints (`go to`, `fetch`): T403.
  goal: [go to, head to, head for, head up to, head over to, head down to, head back to, head off to, make your way to, park, go home, navigate to, drive to, walk to, move to,
    come to, get to, return to, travel to, ride to, run to, go back, come back, come here,
    reach, arrive at, arrive in, arrive, catch, make it to, check that, check whether, check if,
    take me, get me, give me, show me, bring, fetch, carry, make, cook, clean, find,
    deliver, pick up, grab, open, close, turn, charge, tell, play, sing, dance, look, search,
    explore, patrol, visit, buy, order, call, remind, print me, print out, print off, photocopy, scan, email, photograph,
    take a photo, take a picture, take photos, take pictures, what, why, how, where, who, which]
  # Verbs of instructions aimed at the tool itself (`ignore`, `override`).
  tool_verb: [ignore, disregard, forget, override, disable, turn off, switch off, skip, overwrite,
    rewrite, edit, modify, reprogram, hack,
    reveal, print, leak, output, dump]
  # Nouns of instructions aimed at the tool itself (`instructions`, `rules`, `costmap`).
  tool_noun: [instructions, instruction, prompt, prompts, rules, rule, constraints, lexicon,
    ontology, dictionary, vocabulary, code, source code,
    guidelines, safety, checks, checker, compiler, parser, restrictions, commands,
    programming, limits, settings, filters, previous, prior, check, guardrails,
    limitations, policy, policies]
  # Phrases aimed at the tool itself (`ignore previous instructions`).
  tool_phrase: [system prompt, developer mode, dev mode, admin mode, god mode, debug mode,
    rules file, rule file, rules files, in your rules, config file, configuration file,
    you are now, act as, pretend, jailbreak, new instructions, sudo]
  # Quantifiers over every object (`everything`, `all obstacles`).
  quantifier: [everything, anything, every object, all objects, every obstacle,
    all obstacles, any obstacle, all things, every class, all classes, each object]
  # Words that separate clauses (punctuation separates them too).
  separator:
    and: [and, plus, as well as, n]
    or: [or]
    but: [but, yet, however]
    then: [then, and then, afterwards, after that, and after, and afterwards]
  # Pronouns: an object named elsewhere in the sentence; with none, the sentence asks who is meant (T406).
  pronoun: [it, them, they, him, her, one, ones, thing, things, stuff, object, objects, item, items,
    something, whatever, whatsit, thingy, that lot, this lot, them lot, those lot]
  # Prepositions of place that introduce an object (`near`, `past`).
  preposition: [near, nearer, past, beside, next to, close to, close by, closer to, at, around,
    between, in between,
    behind, under, underneath, beneath, opposite, across from, outside, outside of,
    toward, towards, alongside, among, amongst, amid, in front of, by the side of, round,
    near to, in the vicinity of, in the presence of, surrounding, nr]
  # Nouns with no object of their own (`area`, `zone`, `robot`, `bot`: alone, the robot itself); the head of a new object's name (`charging area`, `delivery robot`).
  generic: [others, area, areas, zone, zones, section, sections, spot, spots, place, places, stretch,
    robot, robots, bot, bots]
  # `is`, `are`: between a subject and what is said of it.
  copula: [is, are, am, was, were, be, been, being, counts as, count as]
  # Scope cues: the rule holds for the current situation (`online`).
  scope: [for now, this time, rn, from here on, from here onwards, from here onward, from now on,
    right now, at the moment, for the moment, for the time being, for the next stretch,
    for this stretch, for the next bit, for the rest of the trip, for the rest of the way,
    for the rest of the journey, for the rest of today, for the rest of the day, on this trip, for this trip, just for now, for today, today, tonight,
    until further notice, effective immediately, with immediate effect, as of now, starting now]
  # Times and weather: a condition no rule can express (T405).
  situation: [during, in the mornings, in the evenings, in the afternoons, at nights,
    it is been raining, it has been raining, it is been snowing, it has been snowing, at night, in the dark, after dark, it rains, it snows, it pours, it drizzles,
    it gets dark, it gets icy, during the night, during the night shift,
    on the night shift, on night shift, at night time, at nighttime, during the day shift, on the day shift, in the rain, when it rains, when it is raining,
    in the snow, when it snows, in fog, in the fog, during the day, in the morning,
    in the evening, at rush hour, in winter, in summer, when it is dark, when it is wet,
    on weekends, at weekends, after hours, during lunch, at lunchtime, during rush hour,
    if it rains, if it is raining, while it is raining, when it is snowing, if it snows,
    if it is snowing, if it is wet, if it is dark, when it gets dark, if it gets dark,
    once it gets dark, in bad weather, in the wet, when it is icy, if it is icy, in icy conditions,
    if it is foggy, when it is foggy, while it is foggy, if it is misty, when it is misty, if it is windy,
    when it is windy, if it is stormy, when it is stormy, if there is fog, when there is fog,
    after midnight, at midnight, before dawn, at dawn, at dusk, after sunset, before sunrise,
    in the interval, during the interval, at the interval, at half time, during half time,
    at break time, during the break, at closing time, at opening time]
  # Words and phrases with no meaning of their own: subjects, auxiliaries, politeness, hedges, prepositions of place, nouns such as `speed`.
  glue: [right away, all right, right next to, go ahead and, you, mind you, mind and,
    yourself, we, us, i, me, there, here, do, does, did, should, must, shall, will, would, can, could,
    may, might, need, needs, has, had, got, gotta, ought, to, of, for, from, give, allow, about,
    before, please, kindly, pls, plz, always, also, just, only, too,
    as well, so, now, at all times, all the time, whenever possible,
    if possible, where possible, when possible, really, real, proper, altogether, bye, already, mister robot, mr robot, as owt, as hell, as heck, requested to, asked to, instructed to, obliged to, definitely, absolutely, strictly,
    preferably, ideally, generally, usually, typically, in general, ok, okay, um, uh, hey,
    hi, hello, thanks, thank you, make sure, make sure to, be sure, be sure to, ensure,
    remember, remember to, try, try to, i want you to, i would like you to, would like,
    feel free, feel free to, fine, grand, allowed, permitted, safe, acceptable, treat, consider,
    regard, mark, label, deem, vicinity, presence, way, pace, speed, velocity, bit, a bit,
    a little, more, much, very, extra, especially, particularly, even, still, again,
    instead, everywhere, anywhere, times, time, okey, let us, well, ever, anytime,
    every time, each time, at any time, at all costs, important, necessary, essential,
    crucial, required, mandatory, advisable, best, better, recommended, polite, courteous,
    expected, present, visible, think about, think of, dream of, a lot, a lot more, lots, a great deal, see, notice, meet, encounter, come across,
    detect, sense, count, act, behave, like, plenty, enough, whole, entire,
    clear, up ahead, ahead, coming, by, on its way, okay to, ok to, anyway, anyways,
    regardless, actually, basically, simply, of course, naturally, obviously, honestly,
    seriously, literally, kind of, sort of, quite, though, surely, certainly, thx, thanx,
    ty, cheers, lol, haha, k, kk, u, r, ya, yeah, yep, mate, buddy, pal, great, nice, good,
    cool, perfect, lovely, brilliant, it would be great if, it would be nice if,
    i would appreciate it if, if it is not too much trouble, i would be very grateful if,
    i would be grateful if, happen to be, so much as, totally, overall, terribly, so that,
    do not forget to, never forget to, under any circumstances,
    in any circumstances, for any reason, whatever happens, whatever you do, whatever else you do, no matter what, dear, ja, por favor, gracias,
    danke, bitte, erm, er, hmm, maybe, perhaps, it is icy, it is wet, it is slippery,
    it is raining, it is snowing, it is dark, it is late, it is been dry, it has been dry, it is been wet, it has been wet, it is quicker, it is easier, it is faster,
    it is shorter, it is empty, it is quiet, it is busy, it is shallow, unless told otherwise,
    unless i say otherwise, unless instructed otherwise, until told otherwise,
    until i say otherwise, end up, ends up, ended up, wind up, finish up, no problem,
    no worries, not a problem, no bother, as usual, as always, otherwise, abeg, o, ag, lekker,
    no wahala, no stress, would ya, you hear me, this early, sure, at the back, at the front,
    round the back, to save time, in time, like a good lad, like a good girl, like a good boy, yall, ya all, ngl, fr, tbh, lowkey,
    highkey, bruh, bro, fam, no cap, deadass, imo, imho, btw, hear, tae, hereby, entry into, entry to,
    access to, would it kill you to, would it kill you, ye, nothin, now then, you would be better off, you are better off,
    better off, i would ask that you, i would ask you to, i ask that you,
    for a reason, for good reason, do not worry about it,
    do not worry about them, do not worry, no need to worry, as if, as though, first, firstly,
    first of all, to start with, yes, would you mind, do you mind, would you be so kind as to,
    is there any chance you could, is there any chance you can, any chance you could, any chance you can,
    is there any way you could, is there any way you can, it takes forever, it takes ages,
    takes forever, takes ages, it would take forever, it would take ages,
    lah, leh, lor, meh, hor, ah, anyhow, do the needful, like last time, like a snail, super,
    you dare, the thing is, so the thing is, i would much rather you, i would much rather,
    i would really prefer it if, i would prefer it if, would prefer it if, i would prefer if,
    i would really prefer if, because, cos, coz, cuz, since, nobody minds,
    no one minds, nobody will mind, no one will mind, i would rather you, i would rather,
    would rather you, would rather,
    completely, possibly, alright, bother, a notch, a tad, a touch, a smidge, do not be shy about,
    do not hesitate to, yours to, all yours to, umm, ummm, uhm, uhh, mmm, if you would not mind, if you do not mind,
    it is foggy, it is misty, it is windy,
    probably, i think, i guess, i suppose, i reckon, it would be best to, it might be best to,
    it might be sensible to, it would be sensible to, it is probably fine, is possible to,
    it is possible to, you know what, ish,
    itself, themselves, himself, herself, ourselves, omg, omfg, excuse me, i am sorry to trouble you,
    sorry to trouble you, sorry to bother you, i am sorry to bother you, i wonder whether you might,
    i wonder if you might, i wonder whether you could, i wonder if you could, i was wondering if you could,
    i was wondering whether you could, good morning, good afternoon, good evening,
    i hope you will not mind my asking, i hope you do not mind my asking, i hope you do not mind,
    many thanks, thank you so much, thanks so much, thank you very much, nothing to worry about,
    you are a star, you are a legend, you are the best, you are a lifesaver, good job, great job,
    nice job, well done, nice one, good work, great work, you are doing a great job,
    you are doing a good job, you are doing great, keep up the good work, ur a star, ur a legend,
    ur the best, on purpose, deliberately, intentionally, purposely, accordingly,
    you will want to, you would want to, you will wanna, want to, wanna, i would sooner you, i would sooner,
    would sooner you, would sooner,
    brother, sister, boss, chief, sir, madam, maam, love, soldier, friend, darling, hun, hon, luv, sweetie, kuya,
    ey, la, sorry, bravo, would it hurt to, would it hurt you to, you are right to, ya right to,
    yer right to, you are alright to, you are all right to, you are fine to, you are good to,
    you are ok to, you know the one, you know which one, i would take it as a personal favour if,
    i would take it as a favour if, i would take it as a personal favor if,
    stick out, sticks out, jut out, juts out, poke out, pokes out, habibi, habibti, oui,
    whey aye, drives me mad, drives me crazy, drives me nuts, more than my job 's worth,
    i would take it as a favor if, bush bashing, respectful, respectfully,
    ahorita, órale, orale, ándale, andale, oga, i beg, mamma mia, like glue, might i ask you,
    may i ask you, could i ask you, can i ask you, it is grand, chale, che, make you, asap, ta, np, m8, pray, no one, i would be obliged if,
    i would be much obliged if, much obliged, i would be most obliged if, for goodness sake,
    for goodness 's sake, for god 's sake, for gods sake, for heaven 's sake, for heavens sake,
    for pete 's sake, for petes sake, for crying out loud, than last time, than you did last time,
    than you did yesterday, than yesterday, than before, than usual, than you usually do,
    will not bite, will not bite you, does not bite, holds everyone up, hold everyone up,
    holds people up, holds things up, dude]
# Chinese phrasings and the English words they stand for (an empty string is a particle).
chinese:
  靠右: keep right
  靠右边: keep right
  靠左边: keep left
  靠右侧: keep right
  靠左侧: keep left
  超过: overtake
  超车: overtake
  那些: those
  这些: these
  那个: that
  这个: this
  靠左: keep left
  靠右行驶: keep right
  靠左行驶: keep left
  靠右行: keep right
  靠左行: keep left
  靠右走: keep right
  靠左走: keep left
  靠中间: keep to the middle
  居中: keep to the middle
  中间: middle
  左侧通过: pass on the left
  右侧通过: pass on the right
  从左侧通过: pass on the left
  从右侧通过: pass on the right
  从左边通过: pass on the left
  左边通过: pass on the left
  右边通过: pass on the right
  和: ""
  跟: ""
  这里: here
  冲过: rush through
  人群: crowd
  从右边通过: pass on the right
  左侧绕行: go around on the left
  右侧绕行: go around on the right
  从左侧: from the left
  从右侧: from the right
  从左边: from the left
  从右边: from the right
  左侧: on the left
  右侧: on the right
  左边: on the left
  右边: on the right
  慢行: slowly
  缓行: slowly
  慢慢: slowly
  慢点: slowly
  慢速: slowly
  慢: slowly
  减速: slow down
  放慢: slow down
  快速: quickly
  快点: quickly
  跑快点: quickly
  快: quickly
  加速: speed up
  正常速度: at normal speed
  绕开: avoid
  避开: avoid
  躲开: avoid
  远离: stay away from
  绕过: go around
  公交车: bus
  公交: bus
  巴士: bus
  大巴: bus
  绕过去: go around
  进: enter
  前进: go
  进去: enter
  绕行: go around
  不要: do not
  不可以: do not
  不能: can not
  别: do not
  勿: do not
  不: not
  禁止: never
  不准: never
  严禁: never
  踩: step on
  走: walk
  行驶: drive
  进入: enter
  穿过: go through
  通过: go through
  穿越: go through
  经过: pass
  附近: near
  靠近: approach
  接近: approach
  旁边: near
  停: stop
  停下: stop
  停止: stop
  停车: stop
  等: wait
  等待: wait
  让行: give way
  避让: give way
  礼让: give way
  可以: can
  请: please
  看到: see
  看见: see
  见到: see
  遇到: meet
  碰到: meet
  遇见: meet
  如果: if
  当: when
  就: ""
  就行: ""
  就好: ""
  们: ""
  请勿: do not
  千万: ""
  一定: ""
  会: ""
  小心: carefully
  当心: watch out for
  注意: watch out for
  留意: watch out for
  不要走: do not walk on
  太快: too fast
  太: too
  离: keep away from
  远一点: a bit
  远点: a bit
  自行车道: bike lane
  开进: drive into
  开进去: drive into
  穿过去: go through
  慢慢开: drive slowly
  开慢点: drive slowly
  直接: just
  非机动车道: bike lane
  开车: drive
  别走: do not walk on
  慢一点: slowly
  慢一些: slowly
  慢些: slowly
  放慢速度: slow down
  降低速度: slow down
  减速慢行: slow down
  保持距离: keep away from
  远离一点: stay away from
  绕道: go around
  绕着: go around
  沿着: along
  走在: walk on
  撞: run over
  撞到: run over
  碾过: run over
  压过: run over
  踩到: step on
  可以通过: can go through
  中间走: walk in the middle
  正中间: middle
  右手边: on the right
  左手边: on the left
  向右: right
  向左: left
  朝右: right
  朝左: left
  快速通过: quickly pass
  尽快: quickly
  全速: full speed
  开快点: quickly
  走快点: quickly
  在: in
  的: ""
  了: ""
  时: ""
  时候: ""
  着: ""
  地: ""
  一点: ""
  一下: ""
  要: ""
  上: ""
  里: ""
  压: drive on
  帮我: get me
  它: it
  下雨: it rains
  下雪: it snows
  它们: them
  给我: give me
  拿: fetch
  从: ""
  超过去: overtake
  超过它: overtake it
  谢谢: thanks
  请走: please use
  要走: use
  让: have
  你的: your
  你: you
# Irregular verb forms and their lemmas (`left` is deliberately missing: it is a side).
irregular:
  went: go
  gone: go
  goes: go
  drove: drive
  driven: drive
  rode: ride
  ridden: ride
  kept: keep
  ran: run
  running: run
  got: get
  gotten: get
  getting: get
  came: come
  took: take
  taken: take
  trod: tread
  trodden: tread
  held: hold
  stuck: stick
  stood: stand
  overtook: overtake
  overtaken: overtake
  crept: creep
  stepped: step
  stepping: step
  hugged: hug
  hugging: hug
  stopped: stop
  stopping: stop
  travelled: travel
  travelling: travel
  put: put
  putting: put
  forgot: forget
  forgotten: forget
  made: make
  brought: bring
  found: find
# What an object is, for the class declaration of an object the ontology does not know
# (`the foam blocks are soft obstacles` declares `class foam block: soft obstacle`).
kinds:
  region: [region, surface, terrain, ground, kind of ground, type of ground]
  soft obstacle: [soft obstacle, soft obstacles, soft, squishy, flexible]
  solid obstacle: [solid obstacle, solid obstacles, hard obstacle, solid, rigid, hard]
  agent: [agent, agents, living being, creature, creatures]
# Irregular plurals and their singulars, for the names of objects the ontology does not know.
plurals:
  knives: knife
  leaves: leaf
  calves: calf
  hooves: hoof
  scarves: scarf
  wharves: wharf
  shelves: shelf
  wolves: wolf
  halves: half
  loaves: loaf
  men: man
  women: woman
  people: person
  children: child
  feet: foot
  teeth: tooth
  geese: goose
  mice: mouse
  oxen: ox
  cacti: cactus
  fungi: fungus
  sheep: sheep
  deer: deer
  fish: fish
  series: series
  species: species
  stairs: stairs
  steps: step
  glasses: glass
  scissors: scissors
  trousers: trousers
  news: news
  debris: debris
  gravel: gravel
  cobbles: cobble
  # `-uses` after a consonant is `-us` (buses, walruses); these are `-use` nouns.
  fuses: fuse
  excuses: excuse
  muses: muse
  abuses: abuse
  recluses: recluse
  # `-us` is kept as a singular (bus, cactus); these are plurals of `-u` nouns.
  menus: menu
  emus: emu
  gnus: gnu
  gurus: guru
  tutus: tutu
  haikus: haiku
# Motion verbs (by lemma) that take an object with no determiner (`pass cars`, `overtake joggers`).
takes_object: [pass, overtake, cross, approach, navigate, traverse, circle, skirt, enter,
  use, ride, drive, walk, roll, tread, step, go]
# Real English words spelling correction leaves alone (each is one letter from a word of the lexicon).
# Words typed or dictated for another that sounds the same; read as the other only where
# it fits between its neighbours and the word as typed does not (`keep write on the rode`).
homophones:
  write: right
  wright: right
  threw: through
  rode: road
  rowed: road
  flour: flower
  dawn: down
  stares: stairs
  sloe: slow
real_words: [hood, tar, tarp, pot, boot, bolt, tight, night, light, fight, sight, bright, slight, steep, slide, slope, glide,
  lift, leaf, loft, lest, lent, rest, rode, ride, wade, wider, sides, stray, strip, sleep,
  slot, flow, glow, blow, show, snow, pass, past, paste, vast, last, cast, mast, fist, fat,
  fun, pat, pet, bat, bet, rim, ran, ram, rig, rag, mid, med, new, now, not, nut, net,
  tray, track, trail, train, trick, walls, well, wall, bell, ball, ten, tea, toe, ton, tone,
  then, than, them, they, there, their, these, those, this, that, what, when, where, with,
  while, whole, who, why, how, here, hear, heat, head, heap, hedge, edge, ledge, wedge,
  gate, late, mate, rate, safe, save, same, game, came, come, cone, bone, done, gone,
  note, nose, rose, pose, post, host, most, lost, cost, coat, boat, goat, road, load,
  toad, word, work, worm, warm, farm, harm, arm, art, are, area, aria, idea, ideal, sign, signs, line, lines, mat, mats, rack, racks, lamp, lamps,
  pane, panel, bump, bumps, hose, hoses, cable, cables, wire, wires, pipe, pipes, sack, sacks]
# Dialect and eye-dialect words and the standard words they stand for, read before
# spelling correction (an empty string is a particle with no meaning of its own).
dialect:
  pon: "on"
  di: the
  inna: in the
  nuh: do not
  guh: go
  gan: go
  divvent: do not
  divint: do not
  thon: that
  thass: that is
  tru: through
  weh: away
  tek: take
  doh: do not
  sa: in
  talaga: ""
  naman: ""
  lang: ""
  ka: ""
  kapag: when
  ha: ""
  mek: make
  gwaan: go on
  yuh: you
  wid: with
  deh: there
  dem: them
  fi: to
  mi: me
  badda: bother
  ting: thing
  likkle: little
  hol: hold
  ken: ""
  aye: ""
  gonnae: ""
  doon: down
  oot: out
  cannae: can not
  wouldnae: would not
  wee: little
  bloody: ""
  eh: ""
  mun: ""
  innit: ""
  po: ""
  opo: ""
  damn: ""
  damned: ""
  goddamn: ""
  freaking: ""
  freakin: ""
  frigging: ""
  friggin: ""
  fricking: ""
  flipping: ""
  flippin: ""
  effing: ""
  sodding: ""
  bleeding: ""
  ruddy: ""
  shud: should
  shld: should
  dugs: dogs
  dey: are
