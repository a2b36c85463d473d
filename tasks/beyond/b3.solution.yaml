# Reference solution of b3 (motion-suite test data).
steps:
  - name: open the microwave
    program: |
      minimize_l2_distance_reward("palm", "microwave_handle")
      set_joint_fraction_reward("microwave", 1, primary_reward=True)
