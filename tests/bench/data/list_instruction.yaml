id: broken
scene: cabinet
instruction:
  - Open the wooden cabinet.
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
