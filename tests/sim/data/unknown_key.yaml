# Broken on purpose: "color" is not a catalogue key.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: yellow_cube
    category: cube
    color: yellow
    body: yellow_cube
