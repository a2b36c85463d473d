# Reference solution of t4 (test data for `replan motion-suite`; never shown to an agent).
steps:
  - name: move the kettle away
    program: |
      minimize_l2_distance_reward("palm", "blue_kettle_handle")
      maximize_l2_distance_reward("blue_kettle", "microwave_handle", primary_reward=True)
  - name: open the microwave
    program: |
      minimize_l2_distance_reward("palm", "microwave_handle")
      set_joint_fraction_reward("microwave", 1, primary_reward=True)
