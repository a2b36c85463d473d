id: broken
scene: cabinet
success: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
