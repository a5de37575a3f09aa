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
# Top grasp across the body where the ground-truth RIF puts the pads (49.6 mm from
# the cap end, y 0.200: demo_regions.h, canonical mid-body s = 0.375; 31 mm, y 0.219,
# before the part boundaries of 053ca1d: the demo then hit its own region at 73 %), jaws along x_W
# (quaternion 0 0.7071068 0.7071068 0, x_G = +y_W: the camera away from the tip);
# then rotated 90 deg about x_W (0.5 -0.5 -0.5 -0.5: approach +y_W, tip down).
# Measured in the demo: tip = TCP + 8..13 mm y_W - 74.7 mm z_W (the drawing poses 18.6 mm lower than with
# the grasp at 31 mm; the marker pivots ~4.6 deg in the pads about the jaw axis over the y strokes, MuJoCo's
# soft friction creeping under the board's drag); the square's corners (0.52..0.58, -0.13..-0.07).
# The demonstrator records the board's push on the tool per pose (66 N at the touchdown, ~5 N median while
# drawing); the imitation replays the press as that force, capped at 1.5 N (gift/pipeline/contact_task.h:
# force-limited tracking along the table normal, searching up to 12 mm for the board), not as the
# demonstrated depth: a stiff arm replaying the depth pressed 80-100 N or stopped 4 mm above the board.
# Session 8 (100 mm jaws): the drawing hand is turned -15 deg about the vertical through the tip
# (0.4304593 -0.5609855 -0.4304593 -0.5609855; the square's waypoints moved with it, the tip's square unchanged):
# with the jaws 40 mm longer the wrist sat 40 mm further along -y_W and joint 6 ran at 111-114 deg of its
# 120 while drawing (markers_01 traced 74 %); turned, 100 % (-20 and -30 deg: the demo itself failed).
hand_path:
  - {t: 2.50, pose: "0.45 0.200 0.12  0 0.7071068 0.7071068 0"}
  - {t: 4.00, pose: "0.45 0.200 0.022  0 0.7071068 0.7071068 0"}
  - {t: 4.30, pose: "0.45 0.200 0.022  0 0.7071068 0.7071068 0", gripper: close}
  - {t: 5.30, pose: "0.45 0.200 0.022  0 0.7071068 0.7071068 0"}
  - {t: 6.50, pose: "0.45 0.200 0.16  0 0.7071068 0.7071068 0"}
  - {t: 9.00, pose: "0.5157 -0.1459 0.1179  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 10.00, pose: "0.5157 -0.1459 0.0779  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 13.00, pose: "0.5757 -0.1459 0.0779  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 16.00, pose: "0.5757 -0.0859 0.0779  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 19.00, pose: "0.5157 -0.0859 0.0779  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 22.00, pose: "0.5157 -0.1459 0.0779  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
  - {t: 23.00, pose: "0.5157 -0.1459 0.1279  0.4304593 -0.5609855 -0.4304593 -0.5609855"}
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
