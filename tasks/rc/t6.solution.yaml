# Reference solution of t6 (test data for `replan motion-suite`; never shown to an agent).
# {crate.colour} is this seed's crate colour: the program carries the matching cube.
steps:
  - name: put the matching cube on the crate
    program: |
      minimize_l2_distance_reward("palm", "{crate.colour}_cube")
      minimize_l2_distance_reward("{crate.colour}_cube", "crate_inside", primary_reward=True)
