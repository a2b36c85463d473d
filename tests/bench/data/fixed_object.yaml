id: broken
scene: cabinet
instruction: Open the wooden cabinet.
initial:
  objects:
    wooden_cabinet: {pos: [1.0, 0.0, 0.0]}
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
