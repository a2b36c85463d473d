# Broken on purpose: the MJCF has an attribute MuJoCo does not know.
scene: broken_model
model: scene.xml
cameras: {scene: scene, wrist: wrist}
objects: []
