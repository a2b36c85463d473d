# Broken on purpose: a misspelt wrist camera.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wirst}
objects:
  - name: yellow_cube
    category: cube
    colour: yellow
    body: yellow_cube
