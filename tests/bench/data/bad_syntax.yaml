id: broken
scene: cabinet
instruction: [Open the wooden cabinet.
success: joint(wooden_cabinet) >= 1.4
