# Reference solution of t7 (test data for `replan motion-suite`; never shown to an agent).
# {other:crate.colour} is the crate's other possible colour: the cube that starts in the crate.
steps:
  - name: take the wrong cube out of the crate
    program: |
      minimize_l2_distance_reward("palm", "{other:crate.colour}_cube")
      maximize_l2_distance_reward("{other:crate.colour}_cube", "crate", distance=0.25, primary_reward=True)
  - name: put the matching cube on the crate
    program: |
      minimize_l2_distance_reward("palm", "{crate.colour}_cube")
      minimize_l2_distance_reward("{crate.colour}_cube", "crate_inside", primary_reward=True)
