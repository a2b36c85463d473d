# What to ask when a step fails, and what the answers make the planner believe.
#
# `questions`: the questions the perceiver understands, each a pattern over one name {0}; the
# planner asks, per failed operator, the ones listed under `ask` (its parameters filled in).
questions:
  blocking: "what is blocking {0}?"
  state: "is {0} open?"
  unlockers: "which actuators and sensors are there?"
  contents: "what is in or on {0}?"
  where: "where is {0}?"
ask:
  open: [[blocking, a], [state, a], [unlockers]]
  close: [[blocking, a], [state, a]]
  actuate: [[state, l]]
  remove_blocker: [[where, x], [blocking, a]]
  take_out: [[where, x], [contents, c]]
  press: [[where, x], [contents, s]]
  put_inside: [[where, x], [contents, c], [state, c]]
  put_on_container: [[where, x], [contents, s]]
  put_on: [[where, x], [contents, s]]
  push_away: [[where, x]]

# Hypotheses: when the step `failed` and every fact of `if` holds (in what is known after the
# diagnosis, with the failed step's parameters bound), the facts of `then` are believed.
# Variables are the step's parameters and any other single letter.
hypotheses:
  - {failed: open, if: ["nothing_blocks(a)", "not open(a)"], then: ["locked(a)"]}
  - {failed: open, if: ["locked(a)", "actuator(l)"], then: ["may_unlock(l, a)"]}
  - {failed: open, if: ["locked(a)", "pressure_sensor(s)"], then: ["may_unlock(s, a)"]}
