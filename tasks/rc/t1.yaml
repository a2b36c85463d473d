# T1: open the wooden cabinet. No hidden difficulty.
id: t1
scene: cabinet
instruction: Open the wooden cabinet.
randomisation:
  objects:
    yellow_cube: {dx: [-0.04, 0.04], dy: [-0.04, 0.04], yaw: [-0.4, 0.4]}
    red_block: {dx: [-0.04, 0.04], dy: [-0.03, 0.03], yaw: [-0.3, 0.3]}
success: joint(wooden_cabinet_right_door) >= 1.4 or joint(wooden_cabinet_left_door) <= -1.4
time_budget_s: 120
