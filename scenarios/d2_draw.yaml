# D2 drawing a box (paper Sec. V): grasp a marker lying on the table, turn it tip
# down and trace a 6 cm square on the drawing board. Success
# (sim/scenario/skill_judge.h): the tip's contact trace covers >= 90 % of the
# square's outline within 1 cm and strays no further than 1.5 cm.
description: "D2 drawing: whiteboard marker demonstration, top grasp, tip down, 6 cm square"
skill: D2
demo:
  scene: ../scenes/skill_drawing.xml   # board centred (0.55, -0.10), surface z = 5 mm
  object: markers_demo         # whiteboard marker, 130 mm, body r 8.4 mm
  xy: [0.45, 0.25]
  yaw_deg: -90                 # lying, tip towards -y_W (the board)
rest: lying
# Top grasp across the body at mid-length (71 mm from the cap end), jaws along x_W
# (quaternion 0 0.7071068 0.7071068 0, x_G = +y_W: the camera away from the tip);
# then rotated 90 deg about x_W (0.5 -0.5 -0.5 -0.5: approach +y_W, tip down).
# Tip = TCP + 13.5 mm y_W - 59 mm z_W; the square's corners (0.52..0.58, -0.13..-0.07).
hand_path:
  - {t: 2.50, pose: "0.45 0.179 0.12  0 0.7071068 0.7071068 0"}
  - {t: 4.00, pose: "0.45 0.179 0.022  0 0.7071068 0.7071068 0"}
  - {t: 4.30, pose: "0.45 0.179 0.022  0 0.7071068 0.7071068 0", gripper: close}
  - {t: 5.30, pose: "0.45 0.179 0.022  0 0.7071068 0.7071068 0"}
  - {t: 6.50, pose: "0.45 0.179 0.12  0 0.7071068 0.7071068 0"}
  - {t: 9.00, pose: "0.52 -0.1435 0.102  0.5 -0.5 -0.5 -0.5"}
  - {t: 10.00, pose: "0.52 -0.1435 0.062  0.5 -0.5 -0.5 -0.5"}
  - {t: 12.00, pose: "0.58 -0.1435 0.062  0.5 -0.5 -0.5 -0.5"}
  - {t: 14.00, pose: "0.58 -0.0835 0.062  0.5 -0.5 -0.5 -0.5"}
  - {t: 16.00, pose: "0.52 -0.0835 0.062  0.5 -0.5 -0.5 -0.5"}
  - {t: 18.00, pose: "0.52 -0.1435 0.062  0.5 -0.5 -0.5 -0.5"}
  - {t: 19.00, pose: "0.52 -0.1435 0.112  0.5 -0.5 -0.5 -0.5"}
test_objects: [markers_01, markers_03, markers_04, markers_05]
distractors: [cans_02]
placement: {x: [0.36, 0.62], y: [0.12, 0.40], yaw_deg: [-110, -70]}
keep_out:
  - [0.39, -0.215, 0.71, 0.015]  # the drawing board
sensor_noise: true
trials: 5
seed: 2
budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 180, total: 600}
judge:
  square_centre: [0.55, -0.10]
  square_side: 0.06
  surface_z: 0.005
  trace_tolerance: 0.01
  stray_max: 0.015
