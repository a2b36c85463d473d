# Broken on purpose: a number of the MJCF is out of range.
scene: huge_size
model: scene.xml
cameras: {scene: scene, wrist: wrist}
objects: []
