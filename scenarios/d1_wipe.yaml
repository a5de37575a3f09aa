# D1 wiping (paper Sec. V): grasp a block/sponge, wipe the marked area of the
# table while pressing on it. Success (sim/scenario/skill_judge.h): grasp held
# and >= 90 % of the marked area swept by the object's contact with the table.
description: "D1 wiping: kitchen sponge demonstration, zig-zag wipe of a 12 x 8 cm area"
skill: D1
demo:
  scene: ../scenes/skill_table.xml
  object: blocks_demo          # kitchen sponge 100 x 60 x 35 mm
  xy: [0.45, 0.15]
  yaw_deg: 0                   # long side along x_W: the jaws (along y_W) close on the long sides
# The demonstrator's hand (= TCP, world frame; "x y z qw qx qy qz"; the home TCP
# is (0.55, 0, 0.45), approach down, quaternion 0 0 1 0). Pads span TCP +- 20 mm
# along the approach: TCP 25 mm above the table keeps the finger tips 5 mm clear.
hand_path:
  - {t: 2.5,  pose: "0.45 0.15 0.12   0 0 1 0"}
  - {t: 4.0,  pose: "0.45 0.15 0.025  0 0 1 0"}
  - {t: 4.3,  pose: "0.45 0.15 0.025  0 0 1 0", gripper: close}
  - {t: 5.3,  pose: "0.45 0.15 0.025  0 0 1 0"}
  - {t: 6.5,  pose: "0.45 0.15 0.08   0 0 1 0"}
  - {t: 8.5,  pose: "0.52 -0.12 0.08  0 0 1 0"}
  # press: the hand 4 mm below where the sponge touches (the soft weld pushes down)
  - {t: 9.7,  pose: "0.52 -0.12 0.021 0 0 1 0"}
  - {t: 11.2, pose: "0.58 -0.12 0.021 0 0 1 0"}
  - {t: 11.9, pose: "0.58 -0.10 0.021 0 0 1 0"}
  - {t: 13.4, pose: "0.52 -0.10 0.021 0 0 1 0"}
  - {t: 14.1, pose: "0.52 -0.08 0.021 0 0 1 0"}
  - {t: 15.6, pose: "0.58 -0.08 0.021 0 0 1 0"}
  - {t: 16.8, pose: "0.58 -0.08 0.08  0 0 1 0"}
test_objects: [blocks_01, blocks_03, blocks_04, blocks_06]
distractors: [cups_03, cans_06]
placement: {x: [0.36, 0.64], y: [0.02, 0.32], yaw_deg: [-30, 30]}
keep_out:
  - [0.46, -0.17, 0.64, -0.03]   # the wiping area and a margin
sensor_noise: true
trials: 5
seed: 1
budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 180, total: 600}
judge:
  area_centre: [0.55, -0.10]
  area_size: [0.12, 0.08]
  area_cell: 0.005
  coverage_min: 0.90
