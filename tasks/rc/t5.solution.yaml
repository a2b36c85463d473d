# Reference solution of t5 (test data for `replan motion-suite`; never shown to an agent).
steps:
  - name: pull the lever
    program: |
      minimize_l2_distance_reward("palm", "red_lever_handle")
      set_joint_fraction_reward("red_lever", 1, primary_reward=True)
  - name: open the right door
    program: |
      minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True)
