# Reference solution of b5 (motion-suite test data).
steps:
  - name: open the hinge cabinet
    program: |
      minimize_l2_distance_reward("palm", "hinge_cabinet_handle")
      set_joint_fraction_reward("hinge_cabinet", 1, primary_reward=True)
  - name: put the weight on the sensor pad
    program: |
      minimize_l2_distance_reward("palm", "weight")
      set_joint_fraction_reward("hinge_cabinet", 1)
      minimize_l2_distance_reward("weight", "green_sensor_pad_top")
      stack_reward("weight", "green_sensor_pad", primary_reward=True)
