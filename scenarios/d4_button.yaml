# D4 button press (paper Sec. V): the closed gripper presses the button of a
# button box. Success (sim/scenario/skill_judge.h): the button joint travels past
# its switching point (6 mm), touching the box on the ground-truth region.
description: "D4 button press: control box demonstration, closed gripper presses the button"
skill: D4
demo:
  scene: ../scenes/skill_table.xml
  object: button_boxes_demo    # 120 x 90 x 50 mm, button r 18 mm, 10 mm tall (top z = 60 mm)
  xy: [0.55, 0.05]
  yaw_deg: 0
# Closed gripper: the finger tips are 20 mm beyond the TCP along the approach.
hand_path:
  - {t: 0.5,  pose: "0.55 0 0.41     0 0 1 0", gripper: close}   # home TCP (100 mm jaws, models/README.md)
  - {t: 3.0,  pose: "0.55 0.05 0.15  0 0 1 0"}
  - {t: 4.5,  pose: "0.55 0.05 0.085 0 0 1 0"}
  # press: tips 10 mm below the button top (travel 8-10 mm; switching point 6 mm)
  - {t: 6.0,  pose: "0.55 0.05 0.070 0 0 1 0"}
  - {t: 6.8,  pose: "0.55 0.05 0.070 0 0 1 0"}
  - {t: 8.0,  pose: "0.55 0.05 0.15  0 0 1 0"}
test_objects: [button_boxes_01, button_boxes_02, button_boxes_04, button_boxes_06]
distractors: [boxes_04, cups_01]
# x from 0.45: a top-down press at x = 0.40 (button top z ~ 0.07) needs the
# elbow past its 120 deg limit (IK misses by 9 mm; the press stalled on joint 4).
placement: {x: [0.45, 0.62], y: [-0.25, 0.25], yaw_deg: [-30, 30]}
sensor_noise: true
trials: 5
seed: 4
budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 120, total: 600}
judge:
  switch_travel: 0.006
