# Broken on purpose: an unclosed flow map.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist
objects: []
