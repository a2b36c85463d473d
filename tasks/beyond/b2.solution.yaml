# Reference solution of b2 (motion-suite test data).
steps:
  - name: open the left door
    program: |
      minimize_l2_distance_reward("palm", "wooden_cabinet_left_handle")
      set_joint_fraction_reward("wooden_cabinet_left_door", 1, primary_reward=True)
