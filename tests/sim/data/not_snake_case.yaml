# Broken on purpose: an object name in CamelCase.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: YellowCube
    category: cube
    colour: yellow
    body: yellow_cube
