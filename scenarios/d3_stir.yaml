# D3 bottle stirring (paper Sec. V): grasp a bottle from the side, swirl it
# (its axis tilted 15 deg and turned about the vertical, three turns) and put it
# back upright. Success (sim/scenario/skill_judge.h): held with drift <= 1 cm, the
# turns completed, standing upright on the table at the end.
description: "D3 stirring: wine bottle demonstration, side grasp, three swirls, put back upright"
skill: D3
demo:
  scene: ../scenes/skill_table.xml
  object: bottles_demo         # wine bottle, body r 32.5 mm up to z = 185 mm, 300 mm tall
  xy: [0.55, 0.12]
  yaw_deg: 0
# Side grasp where the ground-truth RIF puts the pads (demo_regions.h: canonical
# mid-body s = 0.325, z = 50 mm on this bottle): approach +x_W, jaws along y_W,
# the wrist turned so that the camera is on top (x_G = +z_W, quaternion
# 0 0.7071068 0 0.7071068; with the camera below, the housing would hit the table).
# From home the hand turns through 90 deg about (1, 0, -1) first. Swirl:
# R_z(psi) R_x(15 deg) R_z(-psi) about the TCP, psi in 45 deg steps, three turns.
hand_path:
  - {t: 1.50, pose: "0.5 0.06 0.3  0 0.5 0.7071068 0.5"}
  - {t: 3.00, pose: "0.43 0.12 0.2  0 0.7071068 0 0.7071068"}
  - {t: 4.50, pose: "0.43 0.12 0.052  0 0.7071068 0 0.7071068"}
  - {t: 6.00, pose: "0.55 0.12 0.052  0 0.7071068 0 0.7071068"}
  - {t: 6.30, pose: "0.55 0.12 0.052  0 0.7071068 0 0.7071068", gripper: close}
  - {t: 7.30, pose: "0.55 0.12 0.052  0 0.7071068 0 0.7071068"}
  - {t: 8.50, pose: "0.55 0.12 0.112  0 0.7071068 0 0.7071068"}
  - {t: 9.50, pose: "0.55 0.12 0.112  0.09229596 -0.7010574 0.09229596 -0.7010574"}
  - {t: 9.85, pose: "0.55 0.12 0.112  0.0652631 -0.7663205 0.0652631 -0.6357943"}
  - {t: 10.20, pose: "0.55 0.12 0.112  0 -0.7933533 0 -0.6087614"}
  - {t: 10.55, pose: "0.55 0.12 0.112  0.0652631 0.7663205 0.0652631 0.6357943"}
  - {t: 10.90, pose: "0.55 0.12 0.112  0.09229596 0.7010574 0.09229596 0.7010574"}
  - {t: 11.25, pose: "0.55 0.12 0.112  0.0652631 0.6357943 0.0652631 0.7663205"}
  - {t: 11.60, pose: "0.55 0.12 0.112  0 0.6087614 0 0.7933533"}
  - {t: 11.95, pose: "0.55 0.12 0.112  0.0652631 -0.6357943 0.0652631 -0.7663205"}
  - {t: 12.30, pose: "0.55 0.12 0.112  0.09229596 -0.7010574 0.09229596 -0.7010574"}
  - {t: 12.65, pose: "0.55 0.12 0.112  0.0652631 -0.7663205 0.0652631 -0.6357943"}
  - {t: 13.00, pose: "0.55 0.12 0.112  0 -0.7933533 0 -0.6087614"}
  - {t: 13.35, pose: "0.55 0.12 0.112  0.0652631 0.7663205 0.0652631 0.6357943"}
  - {t: 13.70, pose: "0.55 0.12 0.112  0.09229596 0.7010574 0.09229596 0.7010574"}
  - {t: 14.05, pose: "0.55 0.12 0.112  0.0652631 0.6357943 0.0652631 0.7663205"}
  - {t: 14.40, pose: "0.55 0.12 0.112  0 0.6087614 0 0.7933533"}
  - {t: 14.75, pose: "0.55 0.12 0.112  0.0652631 -0.6357943 0.0652631 -0.7663205"}
  - {t: 15.10, pose: "0.55 0.12 0.112  0.09229596 -0.7010574 0.09229596 -0.7010574"}
  - {t: 15.45, pose: "0.55 0.12 0.112  0.0652631 -0.7663205 0.0652631 -0.6357943"}
  - {t: 15.80, pose: "0.55 0.12 0.112  0 -0.7933533 0 -0.6087614"}
  - {t: 16.15, pose: "0.55 0.12 0.112  0.0652631 0.7663205 0.0652631 0.6357943"}
  - {t: 16.50, pose: "0.55 0.12 0.112  0.09229596 0.7010574 0.09229596 0.7010574"}
  - {t: 16.85, pose: "0.55 0.12 0.112  0.0652631 0.6357943 0.0652631 0.7663205"}
  - {t: 17.20, pose: "0.55 0.12 0.112  0 -0.6087614 0 -0.7933533"}
  - {t: 17.55, pose: "0.55 0.12 0.112  0.0652631 -0.6357943 0.0652631 -0.7663205"}
  - {t: 17.90, pose: "0.55 0.12 0.112  0.09229596 -0.7010574 0.09229596 -0.7010574"}
  - {t: 18.90, pose: "0.55 0.12 0.112  0 0.7071068 0 0.7071068"}
  - {t: 20.10, pose: "0.53 0.1 0.082  0 0.7071068 0 0.7071068"}
  - {t: 21.30, pose: "0.53 0.1 0.053  0 0.7071068 0 0.7071068"}
  - {t: 21.60, pose: "0.53 0.1 0.053  0 0.7071068 0 0.7071068", gripper: open}
  - {t: 22.60, pose: "0.53 0.1 0.053  0 0.7071068 0 0.7071068"}
  - {t: 24.10, pose: "0.41 0.1 0.053  0 0.7071068 0 0.7071068"}
  - {t: 25.10, pose: "0.41 0.1 0.2  0 0.7071068 0 0.7071068"}
test_objects: [bottles_01, bottles_04, bottles_05, bottles_06]
distractors: [cups_02, boxes_01]
placement: {x: [0.45, 0.62], y: [-0.10, 0.25], yaw_deg: [-180, 180]}
sensor_noise: true
trials: 5
seed: 3
budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 180, total: 600}
judge:
  turns: 3
  drift_max: 0.01
  upright_tilt_max_deg: 10
