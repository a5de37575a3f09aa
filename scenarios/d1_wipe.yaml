# D1 wiping (paper Sec. V): grasp a block/sponge, wipe the marked area of the
# table while pressing on it. Success (sim/scenario/skill_judge.h): grasp held
# and >= 90 % of the marked area swept by the object's contact with the table.
description: "D1 wiping: kitchen sponge demonstration, five overlapping strokes over a 12 x 8 cm area"
skill: D1
demo:
  scene: ../scenes/skill_table.xml
  object: blocks_demo          # kitchen sponge 100 x 60 x 35 mm
  xy: [0.45, 0.15]
  yaw_deg: 0                   # long side along x_W: the jaws (along y_W) close on the long sides
# The demonstrator's hand (= TCP, world frame; "x y z qw qx qy qz"; the home TCP
# is (0.55, 0, 0.41), approach down, quaternion 0 0 1 0). Pads span TCP +- 20 mm
# along the approach: the grasp high on the sponge (TCP 32 mm above the table,
# 3 mm below its top) keeps the finger tips 12 mm clear, so that a test block
# grasped at the same relative height (30 mm blocks_03: TCP ~27 mm) keeps them
# clear through the press too. The imitation keeps that depth: planner grasps
# (centred on the test block's RIF region) move back along the approach to the
# demonstrated pad depth (gift/pipeline/grasp_depth.h); centred, blocks_04's
# finger tips were 4 mm above the table and the press stood them on it.
# Wipe: five overlapping back-and-forth strokes along x_W, 16-17 mm apart in y
# (less than half the narrowest test block's 40 mm contact face, blocks_04),
# each reaching 8 mm beyond where that block's face just covers the marked
# area (x 0.49-0.61, y -0.14 to -0.06: stroke ends x 0.515 / 0.585, rows
# y -0.125 .. -0.060; a block lags ~1-1.7 cm behind the hand across a +y
# step). The demo sponge (100 x 60 mm) stays inside keep_out.
# Carry: the sponge is lifted to TCP z 0.14 (its bottom ~11 cm above the
# table) before it is moved to the area: test objects are carried as the
# sponge was (imitation.cc, task_rebuild object), and at TCP z 0.08 a held
# block's bottom passed ~5 cm above the table, into the distractors on the
# way (cups_03 6.6 cm, cans_06 5.5 cm tall: blocks_04 seed 3003 hit cups_03,
# 61 % wiped, and blocks_03 seed 2 grazed cans_06 at 12 N). Then down to 0.08 above the
# first stroke and on down as before (the block touches at ~0.03).
# Press: the hand goes 2 mm below where the sponge touches and then 3.7 mm
# further, steadily, through the strokes (~0.4 mm/s): a position-tracked hand
# pressing a rigid block on a rigid table makes the block slip up the pads
# until the press is gone (a fixed press depth left blocks_04/06 0.5-2 mm
# above the table after the first stroke); pressing on while wiping keeps the
# block sliding up the pads under the friction of the grip, i.e. pressing
# with about that force, on every stroke.
hand_path:
  - {t: 2.5,  pose: "0.45 0.15 0.12   0 0 1 0"}
  - {t: 4.0,  pose: "0.45 0.15 0.032  0 0 1 0"}
  - {t: 4.3,  pose: "0.45 0.15 0.032  0 0 1 0", gripper: close}
  - {t: 5.3,  pose: "0.45 0.15 0.032  0 0 1 0"}
  - {t: 7.0,  pose: "0.45 0.15 0.14   0 0 1 0"}
  - {t: 9.2,  pose: "0.515 -0.125 0.14  0 0 1 0"}
  - {t: 10.4, pose: "0.515 -0.125 0.08  0 0 1 0"}
  - {t: 11.6, pose: "0.515 -0.125 0.0300 0 0 1 0"}
  - {t: 13.1, pose: "0.585 -0.125 0.0294 0 0 1 0"}
  - {t: 13.7, pose: "0.585 -0.109 0.0292 0 0 1 0"}
  - {t: 15.2, pose: "0.515 -0.109 0.0287 0 0 1 0"}
  - {t: 15.8, pose: "0.515 -0.092 0.0284 0 0 1 0"}
  - {t: 17.3, pose: "0.585 -0.092 0.0279 0 0 1 0"}
  - {t: 17.9, pose: "0.585 -0.076 0.0276 0 0 1 0"}
  - {t: 19.4, pose: "0.515 -0.076 0.0271 0 0 1 0"}
  - {t: 20.0, pose: "0.515 -0.060 0.0269 0 0 1 0"}
  - {t: 21.5, pose: "0.585 -0.060 0.0263 0 0 1 0"}
  - {t: 22.7, pose: "0.585 -0.060 0.08  0 0 1 0"}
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
