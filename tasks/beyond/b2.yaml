# B2: the other door of the lever cabinet, hinged on the opposite side and opening the other
# way. Not an RC task: a motion-suite test of articulations beyond the RC ones.
id: b2
scene: lever_cabinet
instruction: Open the left door of the wooden cabinet.
success: joint(wooden_cabinet_left_door) <= -1.4
time_budget_s: 240
