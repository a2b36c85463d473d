# Broken on purpose: closed and open are the same value.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    articulations:
      - {name: right_door, joint: wooden_cabinet_right_hinge, closed: 0.5, open: 0.5}
