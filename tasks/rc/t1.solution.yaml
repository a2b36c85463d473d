# Reference solution of t1 (test data for `replan motion-suite`; never shown to an agent).
steps:
  - name: open the right door
    program: |
      minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True)
