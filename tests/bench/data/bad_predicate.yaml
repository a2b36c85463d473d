id: broken
scene: cabinet
instruction: Open the wooden cabinet.
time_budget_s: 60
success: joint(wooden_cabinet) >= 1.4 or opn(wooden_cabinet)
