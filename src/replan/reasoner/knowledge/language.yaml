# How instructions are worded: verbs and phrases -> goal predicates, the words of relative
# references, and words that carry no meaning for grounding. General English, no scene's names.

# Each goal form: the verbs that start it, the prepositions that may join its two noun phrases
# (empty for one phrase) and the goal it means, over {0} (first phrase) and {1} (second).
goals:
  - {verbs: [open, unlock, "swing open", "slide open", "pull open"], joins: [], goal: "open({0})"}
  - {verbs: [close, shut], joins: [], goal: "not open({0})"}
  - {verbs: [find, locate, "look for", "search for", reveal, "show me", uncover, spot], joins: [], goal: "visible({0})"}
  - {verbs: [place, put, move, bring, carry, transfer, drop, set, store, stow, load, pack, return, take, get],
     joins: [inside, into, in, "in to"], goal: "inside({0}, {1})"}
  - {verbs: [place, put, move, bring, carry, transfer, drop, set, stack, lay, rest, take, get],
     joins: ["on top of", onto, "on to", on, "upon", atop], goal: "on({0}, {1})"}
  - {verbs: [take, remove, get, pull, lift, empty], joins: ["out of", from], goal: "not inside({0}, {1})"}
  - {verbs: [pull, press, push, flip, turn, toggle, actuate, activate, operate, use], joins: [], goal: "actuated({0})"}
  - {verbs: [move, push, shove, clear, slide, remove], joins: ["away from", "out of the way of", "clear of"], goal: "away({0}, {1})"}

# Relative references inside a noun phrase: "the cube with the same colour as the crate".
relations:
  same_colour: ["with the same colour as", "with the same color as", "of the same colour as",
                "of the same color as", "that has the same colour as", "that has the same color as",
                "whose colour matches", "whose color matches", "matching the colour of",
                "matching the color of", "the same colour as", "the same color as",
                "coloured like", "colored like", "that matches", "matching"]
  different_colour: ["with a different colour from", "with a different color from",
                     "with a different colour than", "with a different color than",
                     "of a different colour from", "of a different color from",
                     "of a different colour than", "of a different color than",
                     "whose colour differs from", "whose color differs from",
                     "whose colour is different from", "whose color is different from",
                     "that is not the same colour as", "that is not the same color as",
                     "not the same colour as", "not the same color as",
                     "with another colour than", "with another color than", "unlike"]
  not_colour: ["that is not", "which is not", "that isn't", "which isn't", "not", "non"]

# Words that only decorate a noun phrase.
ignore: [the, a, an, this, that, these, those, please, can, you, could, would, i, want, to,
         robot, now, then, and, its, it, one, object, thing, item, which, is, of, there,
         kindly, go, ahead, try, me, for, my, your, so, just, all, way, please]

# Words for where a part sits on its object; a handle and a door that share one belong together.
sides: [left, right, top, bottom, front, back, upper, lower, middle, centre, center, near, far]

# Part words that may stand for each other in a name ("the kettle's grip" for its handle).
part_words: [[handle, knob, grip, pull], [side, end], [inside, interior, inner], [top, upper],
             [door, lid, flap]]

# Part-name words: where a hand grasps an object or opens an articulation, and where things go.
grasp_parts: [handle, grip, knob, side, end, rim, bar]
inside_parts: [inside, interior]
top_parts: [top, surface]

# Phrases in a catalogue description that say how much a container holds.
capacity:
  - {phrases: ["room for one", "holds one", "fits one", "space for one", "only one"], objects: 1}
  - {phrases: ["room for two", "holds two", "fits two", "space for two"], objects: 2}

# Size words in noun phrases: compare the candidates' sizes as perceived.
sizes:
  small: [small, little, tiny, smaller, smallest, short]
  large: [large, big, huge, bigger, biggest, largest, tall, long]

colours: [red, green, blue, yellow, orange, purple, pink, brown, black, white, grey, gray,
          silver, gold, beige, cyan, magenta, violet]
