# Reference solution of t8 (test data for `replan motion-suite`; never shown to an agent).
# The weight's centre cannot come closer than half its height to the pad's top point, so the
# weight-to-pad distance term only makes the controller carry it; stacking is the primary term.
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
  - name: open the slide cabinet
    program: |
      minimize_l2_distance_reward("palm", "slide_cabinet_handle")
      set_joint_fraction_reward("slide_cabinet", 1, primary_reward=True)
