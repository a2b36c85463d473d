# A test task: the right door is locked until the yellow cube lies beside the red block.
id: locked_cabinet
scene: cabinet
instruction: Open the wooden cabinet.
mechanisms:
  - lock: wooden_cabinet_right_door
    unlocked_while: distance(yellow_cube, red_block) < 0.1
success: joint(wooden_cabinet_right_door) >= 1.4
time_budget_s: 60
