# Reference solution of b6 (motion-suite test data).
steps:
  - name: put the cube in the bin
    program: |
      minimize_l2_distance_reward("palm", "red_cube")
      minimize_l2_distance_reward("red_cube", "blue_bin_inside", primary_reward=True)
