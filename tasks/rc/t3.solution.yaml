# Reference solution of t3 (test data for `replan motion-suite`; never shown to an agent).
# The red block lies through both handles: it has to slide out sideways (along -y) first, far
# enough (0.45 m from the right handle) that it falls clear of the right door's opening; pulled
# only 0.3 m it dropped on end right under the arm's path to the cabinet's inside.
steps:
  - name: remove the red block
    program: |
      minimize_l2_distance_reward("palm", "red_block_right_side")
      maximize_l2_distance_reward("red_block_right_side", "wooden_cabinet_right_handle", distance=0.45, primary_reward=True)
  - name: open the right door
    program: |
      minimize_l2_distance_reward("palm", "wooden_cabinet_right_handle")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1, primary_reward=True)
  - name: place the cube inside
    program: |
      minimize_l2_distance_reward("palm", "yellow_cube")
      set_joint_fraction_reward("wooden_cabinet_right_door", 1)
      minimize_l2_distance_reward("yellow_cube", "wooden_cabinet_inside", primary_reward=True)
