id: broken
scene: cabinet
instruction: Open the wooden cabinet.
sucess: joint(wooden_cabinet) >= 1.4
time_budget_s: 60
