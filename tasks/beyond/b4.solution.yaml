# Reference solution of b4 (motion-suite test data).
steps:
  - name: stack the yellow cube on the red one
    program: |
      minimize_l2_distance_reward("palm", "yellow_cube")
      stack_reward("yellow_cube", "red_cube", primary_reward=True)
