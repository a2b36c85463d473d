# Broken on purpose: an object without its colour.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    body: yellow_cube
