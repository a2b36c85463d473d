id: broken
scene: cabinet
instruction: Open the wooden cabinet.
mechanisms:
  - lock: wooden_cabinet_right_door
    unlocked_while: visible(yellow_cube)
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
