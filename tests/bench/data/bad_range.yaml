id: broken
scene: cabinet
instruction: Open the wooden cabinet.
randomisation:
  objects:
    yellow_cube:
      dx: [0.04, -0.04]
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
