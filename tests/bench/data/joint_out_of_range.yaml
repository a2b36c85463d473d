id: broken
scene: cabinet
instruction: Open the wooden cabinet.
initial:
  joints:
    wooden_cabinet_right_door: 2.5
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
