# Reference solution of t2 (test data for `replan motion-suite`; never shown to an agent).
steps:
  - name: open the right door
    program: |
      minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True)
  - name: place the cube inside
    program: |
      minimize_l2_distance_reward("palm", "yellow_cube")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1)
      minimize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True)
