# Reference solution of b1 (motion-suite test data).
steps:
  - name: open the small cabinet
    program: |
      minimize_l2_distance_reward("palm", "hinge_cabinet_handle")
      set_joint_fraction_reward("hinge_cabinet", 1, primary_reward=True)
  - name: put the apple inside
    program: |
      minimize_l2_distance_reward("palm", "green_apple")
      set_joint_fraction_reward("hinge_cabinet", 1)
      minimize_l2_distance_reward("green_apple", "hinge_cabinet_inside", primary_reward=True)
