# Broken on purpose: a number of the MJCF is out of range.
scene: zero_timestep
model: scene.xml
cameras: {scene: scene, wrist: wrist}
objects: []
