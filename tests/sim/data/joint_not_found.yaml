# Broken on purpose: a misspelt articulation joint.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    articulations:
      - {name: right_door, joint: wooden_cabinet_right_hing, closed: 0, open: 1.5}
