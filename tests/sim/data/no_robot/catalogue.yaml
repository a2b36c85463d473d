# Broken on purpose: the MJCF has no arm.
scene: no_robot
model: scene.xml
cameras: {scene: scene, wrist: wrist}
objects: []
