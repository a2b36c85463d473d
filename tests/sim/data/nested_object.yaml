# Broken on purpose: an object inside another object.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
  - name: right_door
    category: door
    colour: brown
    body: wooden_cabinet_right_door
