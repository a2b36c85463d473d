# The long-horizon scene: every object an agent may name.
# Names: objects in snake_case; parts are exposed as <object>_<part>; articulations as
# <object>_<articulation>, and the object's own name stands for its first articulation.
scene: long_horizon
model: scene.xml
cameras:
  scene: scene      # fixed third-person camera the perceiver sees
  wrist: wrist      # camera on the hand
objects:
  - name: slide_cabinet
    category: cabinet
    colour: white
    description: a white cabinet with a sliding door that slides to the right
    body: slide_cabinet
    parts:
      - {name: handle, site: slide_cabinet_handle, grasp: frame}
      - {name: inside, site: slide_cabinet_inside, enter: x}
    articulations:
      - {name: door, joint: slide_cabinet_slide, closed: 0.0, open: 0.4}
  - name: hinge_cabinet
    category: cabinet
    colour: brown
    description: a wooden cabinet with one hinged door that opens towards the robot
    body: hinge_cabinet
    parts:
      - {name: handle, site: hinge_cabinet_handle, grasp: frame}
      - {name: inside, site: hinge_cabinet_inside, enter: x}
    articulations:
      - {name: door, joint: hinge_cabinet_hinge, closed: 0.0, open: -1.5}
  - name: weight
    category: weight
    colour: grey
    description: a small heavy grey block
    body: weight
  - name: green_sensor_pad
    category: sensor
    colour: green
    description: a flat green weight sensor pad on the floor
    body: green_sensor_pad
    parts:
      - {name: top, site: green_sensor_pad_top}
  - name: microwave
    category: microwave
    colour: silver
    description: a silver microwave standing on the slide cabinet; its door is hinged on the left
    body: microwave
    parts:
      - {name: handle, site: microwave_handle, grasp: frame}
      - {name: inside, site: microwave_inside, enter: x}
    articulations:
      - {name: door, joint: microwave_hinge, closed: 0.0, open: -1.5}
