# Broken on purpose: an unknown grasp kind.
scene: broken
model: ../../../scenes/cabinet/scene.xml
cameras: {scene: scene, wrist: wrist}
objects:
  - name: wooden_cabinet
    category: cabinet
    colour: brown
    body: wooden_cabinet
    parts:
      - {name: right_handle, site: wooden_cabinet_right_handle, grasp: side}
