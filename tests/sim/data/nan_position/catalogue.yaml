# Broken on purpose: a number of the MJCF is out of range.
scene: nan_position
model: scene.xml
cameras: {scene: scene, wrist: wrist}
objects: []
