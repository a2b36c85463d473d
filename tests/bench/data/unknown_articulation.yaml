id: broken
scene: cabinet
instruction: Open the wooden cabinet.
mechanisms:
  - lock: wooden_cabinet_rigth_door
    unlocked_while: joint(wooden_cabinet_left_door) <= -0.5
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
