# D3 bottle stirring (paper Sec. V): grasp a bottle from the side, swirl it
# (its axis tilted 15 deg and turned about the vertical, three turns) and put it
# back upright. Success (sim/scenario/skill_judge.h): held with drift <= 1 cm, the
# turns completed, standing upright on the table at the end.
description: "D3 stirring: wine bottle demonstration, side grasp, three swirls, put back upright"
skill: D3
demo:
  scene: ../scenes/skill_table.xml
  object: bottles_demo         # wine bottle, body r 32.5 mm up to z = 185 mm, 300 mm tall
  xy: [0.58, 0.56]
  yaw_deg: 90                  # the ground-truth RIF's pads (phi = pi/2, 3 pi/2: +-y_O) face the jaws (+-x_W)
# Redesigned in session 5 (the judge is unchanged). The first demonstration
# (bottle at (0.55, 0.12), approach +x_W, i.e. away from the robot base, the
# hand horizontal) sat at the arm's inner reach limit: with the hand
# horizontal and pointing away from the base, the wrist is 0.26 m nearer the
# base than the TCP, and the elbow (joint 4, +-120 deg) cannot fold that far
# for TCPs nearer than x ~ 0.62 (z 0.05) or 0.65 (z 0.2); the demo's own
# pre-grasp (0.43, 0.12, 0.2) had no IK solution, and link 6's capsule
# (r 60 mm along the hand's axis) was in the table for any grasp below
# z = 0.06 (test bottles' RIF lies at z 0.03-0.045). Test bottles in the old
# placement area were reachable only in its far part (ci: 0/2, sweep 0/4).
# Now:
# - the approach runs along +y_W, across the robot's reach (the wrist stays
#   as far from the base as the TCP), tilted 20 deg down about the jaw axis
#   (x_W), camera on top (x_G ~ +z_W). Orientation q_g = R_x(-20) q_h with
#   q_h = -0.5 0.5 0.5 0.5 (hand horizontal, approach +y_W, jaws along x_W):
#   q_g = -0.4055798 0.5792280 0.5792280 0.4055798 (w x y z). Pre-grasp 10 cm
#   back along the approach, reached from above, after a first waypoint
#   (t = 1.5 s) 0.30 m above the table, 5 cm short of the demo spot, in the
#   home orientation (whole-path joint margin 0.40 rad, d3_reach_test; at
#   (0.51, 0.36) 0.15: joint 6, the flange 40 mm higher than the TCP's old
#   place): the imitation moves the approach rigidly to the test grasp
#   (x'_i = g x_i), so this waypoint lands above the test bottle, near the
#   arm's home, and the 1.5 s blend-in from home stays short. (Session 5's
#   (0.52, 0.18, 0.27), 34 cm back along -y_W, landed at y ~ -0.3 for test
#   bottles and the blend towards it ran joint 6 into its limit.)
#   Why 20 deg (session 8, with the 100 mm jaws, models/README.md "Long
#   jaws"): the TCP is 80 mm ahead of the palm face and the camera housing
#   (40 mm with the 60 mm fingers of sessions 1-7). For a hand tilted alpha
#   about the jaw axis, link 6 (r 60 mm, 215-296 mm behind the TCP) clears
#   the table at TCP z 0.035 for alpha > ~7 deg (0.035 + 0.215 sin a -
#   0.06 cos a > 0: 5 cm at 20 deg), and the housing's front-top corner
#   (x_G 0.08, z_G -0.08) stays out of a bottle of radius r while
#   0.08 (cos a - sin a) > r: alpha < 28 deg for the demo bottle (32.5 mm),
#   15 mm clear at 20 deg, ~18 mm for the test bottles (27-31 mm). With the
#   60 mm fingers the window was empty (link 6 wanted > 9 deg, the housing
#   < 6-7 deg): at 15 deg the housing touched the demo bottle (1.2 N), the
#   test grasps the planner kept were tilted ~5 deg and link 6 passed the
#   table by tenths of a millimetre (session 7: D3 1/8). Now the demo
#   drifts 2.3 mm in the hand (6.1 mm in session 7) and the arm check
#   passes the first or second planned grasp on bottles_04/05.
# - the bottle is grasped where the ground-truth RIF puts the pads (mid-body,
#   TCP z = 91 mm since the part boundaries' fix, session 10: the body, knots
#   at z 4 and 185 mm; z 58 mm before, the old boundary's middle), lifted (a
#   gentle first 4 mm, then) to TCP z = 0.21 (a test bottle, grasped at
#   52-69 mm, 14-16 cm up: above the distractors, <= 12 cm, when an imitation
#   carries it here; the demo bottle 12 cm up, nothing below it). Grasp
#   heights 0.090-0.093 pass the judge (drift 2.8-3.5 mm, also lifted to
#   0.22, 0.23 or 0.24); at 0.089 the drift was 8.1 mm, at 0.094-0.095 the
#   bottle sat 12 mm off-centre along the jaws from the close on, crept
#   13-15 mm and fell at the put-down (tests/sim/scenario/skill_demo_test.cc),
#   held 0.5 s, tilted in over 1 s (the imitation blends in from its own
#   grasp to x_eff^n over these 1.5 s), swirled R_z(psi) R_x(15 deg)
#   R_z(-psi) q_g about the TCP, psi in 45 deg steps of 0.25 s, three turns
#   (the bottle creeps in the pads about the jaw axis with time: 0.35 s steps
#   and a 1.5 s hold gave 9-10.5 mm of drift in the demo, these 6.5 mm with
#   the 60 mm fingers, 2.3 mm with the 100 mm ones), then put back on its spot, the TCP 1 mm
#   below the grasp's height (4 mm before session 7; the bottle turns in the pads about the jaw axis
#   while swirled, ~6-10 deg: pressed on the table it stands flat again;
#   released above the table, tilted, it fell over), held there 0.8 s before
#   the release (the demonstrator's hand lags the waypoints by ~0.3 s: opened
#   earlier, it dropped the bottle from 2-6 mm, and the skill's EIF pose, the
#   last held pose at the deepest approach, fell on the lift instead of the
#   put-down), released, and left backwards along the approach.
#   Session 7: the put-down goes to 1 mm below the grasp's height (not 4),
#   slowing to 8 mm/s over its last 7 mm (0.064 at 19.9 s, 0.057 at 20.8 s):
#   the skill builder takes the EIF pose among the poses held WITHOUT a gap
#   from the close on, and the 16 mm/s touchdown to 0.054 made the pads lose
#   the bottle for one 10 ms sample (97 N on the table), so the EIF pose fell
#   on the lift at the grasp: the imitation then rebuilt the whole task from
#   the table, carried the test bottle 0.5 m along the table to the demo spot
#   (the arm's links through the distractors: -0.7 .. -4.8 mm in the path
#   check) and replayed the 15 s hold as a 3 N press (offsets -30 .. +12 mm).
#   Now the EIF pose is the release (segment 2 pose 0), the lift is replayed
#   at the grasp and the carry runs at z 0.21. Still fragile: the hold gap is
#   chaotic (one of four variants of this touchdown still had it).
# - the demonstration spot (0.58, 0.56) lies outside the test placement area
#   below: the imitation puts each test bottle down where the demo bottle
#   ended (its EIF end pose), and the arm's wrist behind it (link 6's
#   capsule, 296 mm behind the TCP with the 100 mm jaws, r 60 mm: down to
#   y ~ 0.22 at 20 deg) stays clear of the placed objects (y <= 0.16 + footprint
#   <= 4.5 cm). At (0.58, 0.52), the session 5-7 spot, the longer hand put
#   link 5 0.1-0.7 mm into a distractor on the put-down and the retreat for
#   the low grasps (bottles_04 seed 1004: the fifth planned grasp, 8 mm high,
#   ran and missed the region). Whole-path IK of this hand path from home:
#   feasible, joint margin > 0.3 rad (tests/sim/scenario/d3_reach_test.cc);
#   test placements in x 0.45-0.64, y -0.06-0.16 are reachable for grasps at
#   z 0.035.
# - test objects (and distractors) are placed at any yaw (session 9). Sessions
#   5-8 kept them at 90 +- 30 deg because the judge wanted the pads at the
#   canonical azimuths phi = pi/2, 3 pi/2 (+-y_O), which faced the approach
#   cone (theta = 30 deg) only by chance at other yaws; the judge's region is
#   now the ground truth up to the category's symmetries (the band all round
#   the axis: sim/scenario/skill_judge.h), as the imitation turns a
#   transferred RIF about the axis (axial_symmetry.h). Paper seeds, camera:
#   9/20 at any yaw, 11/20 at 90 +- 30 (session 9, the old part boundaries);
#   session 10, the grasp at the corrected body middle: 15/20, 17/20 with
#   the imitation's widened-cone fallback (gift/pipeline/imitation.h
#   approach_cone_fallback_rad); oracle --trials 2: 5/8.
hand_path:
  - {t: 1.50, pose: "0.5800 0.5100 0.3000  0.0000000 0.0000000 1.0000000 0.0000000"}
  - {t: 3.00, pose: "0.5800 0.4660 0.2000  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 4.50, pose: "0.5800 0.4660 0.1252  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 6.00, pose: "0.5800 0.5600 0.0910  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 6.30, pose: "0.5800 0.5600 0.0910  -0.4055798 0.5792280 0.5792280 0.4055798", gripper: close}
  - {t: 7.30, pose: "0.5800 0.5600 0.0910  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 7.80, pose: "0.5800 0.5600 0.0950  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 9.00, pose: "0.5800 0.5600 0.2100  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 9.50, pose: "0.5800 0.5600 0.2100  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 10.50, pose: "0.5800 0.5600 0.2100  -0.4777144 0.5213338 0.5213338 0.4777144"}
  - {t: 10.75, pose: "0.5800 0.5600 0.2100  -0.5090308 0.5742726 0.4994059 0.4021100"}
  - {t: 11.00, pose: "0.5800 0.5600 0.2100  -0.4777144 0.6272114 0.5213338 0.3265056"}
  - {t: 11.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.6491394 0.5742726 0.2951892"}
  - {t: 11.50, pose: "0.5800 0.5600 0.2100  -0.3265056 0.6272114 0.6272114 0.3265056"}
  - {t: 11.75, pose: "0.5800 0.5600 0.2100  -0.2951892 0.5742726 0.6491394 0.4021100"}
  - {t: 12.00, pose: "0.5800 0.5600 0.2100  -0.3265056 0.5213338 0.6272114 0.4777144"}
  - {t: 12.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.4994059 0.5742726 0.5090308"}
  - {t: 12.50, pose: "0.5800 0.5600 0.2100  -0.4777144 0.5213338 0.5213338 0.4777144"}
  - {t: 12.75, pose: "0.5800 0.5600 0.2100  -0.5090308 0.5742726 0.4994059 0.4021100"}
  - {t: 13.00, pose: "0.5800 0.5600 0.2100  -0.4777144 0.6272114 0.5213338 0.3265056"}
  - {t: 13.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.6491394 0.5742726 0.2951892"}
  - {t: 13.50, pose: "0.5800 0.5600 0.2100  -0.3265056 0.6272114 0.6272114 0.3265056"}
  - {t: 13.75, pose: "0.5800 0.5600 0.2100  -0.2951892 0.5742726 0.6491394 0.4021100"}
  - {t: 14.00, pose: "0.5800 0.5600 0.2100  -0.3265056 0.5213338 0.6272114 0.4777144"}
  - {t: 14.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.4994059 0.5742726 0.5090308"}
  - {t: 14.50, pose: "0.5800 0.5600 0.2100  -0.4777144 0.5213338 0.5213338 0.4777144"}
  - {t: 14.75, pose: "0.5800 0.5600 0.2100  -0.5090308 0.5742726 0.4994059 0.4021100"}
  - {t: 15.00, pose: "0.5800 0.5600 0.2100  -0.4777144 0.6272114 0.5213338 0.3265056"}
  - {t: 15.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.6491394 0.5742726 0.2951892"}
  - {t: 15.50, pose: "0.5800 0.5600 0.2100  -0.3265056 0.6272114 0.6272114 0.3265056"}
  - {t: 15.75, pose: "0.5800 0.5600 0.2100  -0.2951892 0.5742726 0.6491394 0.4021100"}
  - {t: 16.00, pose: "0.5800 0.5600 0.2100  -0.3265056 0.5213338 0.6272114 0.4777144"}
  - {t: 16.25, pose: "0.5800 0.5600 0.2100  -0.4021100 0.4994059 0.5742726 0.5090308"}
  - {t: 16.50, pose: "0.5800 0.5600 0.2100  -0.4777144 0.5213338 0.5213338 0.4777144"}
  - {t: 17.50, pose: "0.5800 0.5600 0.2100  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 19.00, pose: "0.5800 0.5600 0.1110  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 19.90, pose: "0.5800 0.5600 0.0970  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 20.80, pose: "0.5800 0.5600 0.0900  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 21.30, pose: "0.5800 0.5600 0.0900  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 21.60, pose: "0.5800 0.5600 0.0900  -0.4055798 0.5792280 0.5792280 0.4055798", gripper: open}
  - {t: 22.60, pose: "0.5800 0.5600 0.0900  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 23.80, pose: "0.5800 0.4848 0.1174  -0.4055798 0.5792280 0.5792280 0.4055798"}
  - {t: 24.80, pose: "0.5800 0.4848 0.2200  -0.4055798 0.5792280 0.5792280 0.4055798"}
test_objects: [bottles_01, bottles_04, bottles_05, bottles_06]
distractors: [cups_02, boxes_01]
placement: {x: [0.45, 0.64], y: [-0.06, 0.16], yaw_deg: [-180, 180]}
sensor_noise: true
trials: 5
seed: 3
budgets_s: {scan: 120, map: 120, grasp: 60, plan: 60, execute: 180, total: 600}
judge:
  turns: 3
  drift_max: 0.01
  upright_tilt_max_deg: 10
