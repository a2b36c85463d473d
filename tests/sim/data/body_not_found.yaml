# Broken on purpose: a misspelt body.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yelow_cube
