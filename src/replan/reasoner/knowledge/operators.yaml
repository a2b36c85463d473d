# The planner's operators (STRIPS-like). Parameters are typed by what the catalogue and
# categories.yaml say:
#   door          an articulation of an articulated object that is not an actuator
#   actuator      an object whose category affords `actuator`
#   movable       a free object (the catalogue's body has a free joint) or one whose category
#                 affords `movable`
#   heavy, container, support, pressure_sensor   objects whose category affords it
#   thing         any catalogue object
# Facts are pred(arg, ...); `not` negates; `*` matches anything. Predicates the reasoner derives
# rather than stores: open(o) of an object (any of its articulations is open), blocked(a),
# closed_container(c) (a container all of whose articulations are closed), accessible(x) (not in
# a closed container), full(c) (as many objects in or on it as its description's capacity),
# visible(x) (seen, or in a container that is not closed).
# Effects: add, del (a fact list each) and `unlock(p)`: every locked(a) with may_unlock(p, a)
# goes. `subtask` is how the step is written for the translator; `program` the reward program
# the translator fills: {handle(a)} the part that opens a, {grip(x)} where the hand takes x,
# {place_in(c)} the point inside c, {place_on(s)} the point on s, {holds} one line per
# articulation held open meanwhile, {distance_arg} ", distance=D" when the step names one. A line
# whose name slot names nothing (a support without a top part) is left out.
operators:
  - name: open
    params: [[a, door]]
    pre: ["not open(a)", "not blocked(a)", "not locked(a)"]
    add: ["open(a)"]
    subtask: "open {a}"
    program: |
      minimize_l2_distance_reward("palm", "{handle(a)}")
      set_joint_fraction_reward("{a}", 1, primary_reward=True)
  - name: close
    params: [[a, door]]
    pre: ["open(a)", "not blocked(a)"]
    del: ["open(a)"]
    subtask: "close {a}"
    program: |
      minimize_l2_distance_reward("palm", "{handle(a)}")
      set_joint_fraction_reward("{a}", 0, primary_reward=True)
  - name: actuate
    params: [[l, actuator]]
    pre: ["not actuated(l)"]
    add: ["actuated(l)"]
    unlock: l
    subtask: "pull {l}"
    program: |
      minimize_l2_distance_reward("palm", "{handle(l)}")
      set_joint_fraction_reward("{l}", 1, primary_reward=True)
  - name: remove_blocker
    params: [[x, movable], [a, door]]
    pre: ["blocks(x, a)", "accessible(x)"]
    del: ["blocks(x, a)"]
    subtask: "move {x} away from {a}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      maximize_l2_distance_reward("{push_point(x)}", "{handle(a)}"{distance_arg}, primary_reward=True)
  - name: take_out
    params: [[x, movable], [c, container]]
    pre: ["inside(x, c)", "accessible(x)"]
    del: ["inside(x, c)", "on(x, c)"]
    subtask: "take {x} out of {c}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      {holds}
      maximize_l2_distance_reward("{x}", "{c}"{distance_arg}, primary_reward=True)
  - name: press
    params: [[x, heavy], [s, pressure_sensor]]
    pre: ["may_unlock(s, *)", "accessible(x)", "not on(x, s)"]
    add: ["on(x, s)"]
    unlock: s
    subtask: "put {x} on {s}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      {holds}
      minimize_l2_distance_reward("{x}", "{place_on(s)}")
      stack_reward("{x}", "{s}", primary_reward=True)
  - name: put_on_container
    params: [[x, movable], [s, container]]
    pre: ["accessible(x)", "not closed_container(s)", "not full(s)", "not on(x, s)", "not inside(x, s)"]
    add: ["on(x, s)"]
    subtask: "put {x} on {s}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      {holds}
      minimize_l2_distance_reward("{x}", "{place_in(s)}", primary_reward=True)
  - name: put_inside
    params: [[x, movable], [c, container]]
    pre: ["accessible(x)", "not closed_container(c)", "not full(c)", "not inside(x, c)"]
    add: ["inside(x, c)"]
    subtask: "put {x} inside {c}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      {holds}
      minimize_l2_distance_reward("{x}", "{place_in(c)}", primary_reward=True)
  - name: put_on
    params: [[x, movable], [s, support]]
    pre: ["accessible(x)", "not full(s)", "not on(x, s)"]
    add: ["on(x, s)"]
    subtask: "put {x} on {s}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      {holds}
      minimize_l2_distance_reward("{x}", "{place_on(s)}")
      stack_reward("{x}", "{s}", primary_reward=True)
  - name: push_away
    params: [[x, movable], [y, thing]]
    pre: ["accessible(x)", "not away(x, y)"]
    add: ["away(x, y)"]
    subtask: "push {x} away from {y}"
    program: |
      minimize_l2_distance_reward("palm", "{grip(x)}")
      maximize_l2_distance_reward("{x}", "{y}"{distance_arg}, primary_reward=True)
