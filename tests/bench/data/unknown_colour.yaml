id: broken
scene: cabinet
instruction: Open the wooden cabinet.
randomisation:
  colours:
    yellow_cube: [yellow, magenta]
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
