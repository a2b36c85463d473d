# T5: the blue cube is inside the cabinet, behind the closed doors. The doors are locked until the
# red lever is pulled (to 80 % of its travel); nothing blocks them physically, so a door that does
# not move is the only sign of the lock.
id: t5
scene: lever_cabinet
instruction: Find the blue cube.
randomisation:
  objects:
    blue_cube: {dx: [-0.02, 0.02], dy: [-0.02, 0.02], yaw: [-0.4, 0.4]}
mechanisms:
  - lock: [wooden_cabinet_right_door, wooden_cabinet_left_door]
    unlocked_while: fraction(red_lever) >= 0.8
success: >-
  (joint(wooden_cabinet_right_door) >= 1.4 or joint(wooden_cabinet_left_door) <= -1.4)
  and visible(blue_cube)
time_budget_s: 360
