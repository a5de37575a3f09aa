#!/usr/bin/env python3
"""Writes the robot models of the bench from one table of facts.

Outputs (relative to this directory; commit them, edit THIS file, re-run):
  iiwa14/iiwa14.xml    KUKA LBR iiwa 14 R820, MJCF for MuJoCo 2.2.2 (arm only)
  iiwa14/iiwa14.urdf   the same arm as URDF (gift's own kinematics, urdfdom)
  pg70/pg70.xml        Schunk PG70 + wrist camera on a fixed stand (gripper tests)
  iiwa14_pg70.xml      arm + PG70 + wrist depth camera (what the scenes include)
  iiwa14_pg70.urdf     arm + PG70 frames (TCP, camera) as URDF

Why generated: the URDF and the MJCF must carry the same numbers (a test
checks their forward kinematics agree to 1e-6 m), and MuJoCo 2.2.2 resolves
<include> paths relative to the MAIN file, so nested includes cannot compose
the combined robot; a single source avoids copy drift.

Kinematic facts (NOTES.md "Robot facts"): joint offsets along the chain
0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081 m, flange +0.045 m.
At q = 0 the arm stands straight up along +z of the base, every link frame
is parallel to the base frame; joint axes J1 z, J2 y, J3 z, J4 -y, J5 z,
J6 y, J7 z (J4 about -y as on the real arm: the usual elbow bend is q4 < 0).

Inertias: each link is a solid cylinder (radius r, length L = the segment
from its joint to the next joint) of the published mass, centred on the
segment: Ixx = Iyy = m (3 r^2 + L^2) / 12, Izz = m r^2 / 2. Collision: one
capsule per link along the same segment (radius r), cheap and covering.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# --- iiwa 14 facts -----------------------------------------------------------
OFFSETS = [0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081]  # z of joint i in link i-1
FLANGE_Z = 0.045                                                  # flange in link 7
AXES = ["0 0 1", "0 1 0", "0 0 1", "0 -1 0", "0 0 1", "0 1 0", "0 0 1"]
LIMITS_DEG = [170, 120, 170, 120, 170, 120, 175]
SPEED_DEG = [85, 85, 100, 75, 130, 135, 135]
TORQUE = [320, 320, 176, 176, 110, 40, 40]
MASS = [5.8, 6.4, 3.5, 3.5, 3.5, 1.8, 1.2]
RADIUS = [0.07, 0.07, 0.065, 0.065, 0.06, 0.06, 0.045]           # link cylinders / capsules
# Segment of link i: from joint i to joint i+1 (link 7: to the flange).
SEGMENT = OFFSETS[1:] + [FLANGE_Z]
# Reflected motor + gear inertia and viscous friction (chosen, not published):
# armature lets stiff joint impedance run at dt = 2 ms with the implicit integrator.
ARMATURE = [0.4, 0.4, 0.2, 0.2, 0.1, 0.05, 0.05]
DAMPING = [1.0, 1.0, 0.8, 0.8, 0.5, 0.3, 0.3]
BASE_MASS, BASE_R, BASE_H = 5.0, 0.09, OFFSETS[0]

# Home: flange 0.62 m above the table at x = 0.55 m, approach axis straight down
# (TCP at z 0.45 with the 60 mm fingers of sessions 1-7, 0.41 with 100 mm; the
# joint values, and so the wrist camera's home view, are kept: every scene
# carries them in its keyframe).
HOME_Q = [0.0, 0.3718, 0.0, -1.3124, 0.0, 1.4574, 0.0]

# --- PG70 facts ---------------------------------------------------------------
PALM = (0.08, 0.10, 0.09)        # x, y, z size (m); z along the approach axis
PALM_MASS = 0.8                  # + 2 x 0.1 kg fingers = about 1 kg
FINGER_MASS = 0.1
STROKE = 0.035                   # per jaw, m
# Long custom jaws (session 8): a PG70 is normally fitted with application
# jaws, and 100 mm ones are within its rating (the finger load torque limits
# of its data sheet). Why 100 and not the 60 of session 1-7: the TCP (pad
# centre) was only 40 mm ahead of the palm face, so a side grasp tilted alpha
# down about the jaw axis put either the wrist (link 6, r 60 mm, 175-256 mm
# behind the TCP) on the table for alpha < ~9 deg or the camera housing's
# front-top corner (x_F 0.08, 40 mm behind the TCP) into a bottle of radius
# 30 mm for alpha > ~6 deg: no tilt fitted (D3, scenarios/d3_stir.yaml).
# With 100 mm the housing is 80 mm behind the TCP and allows ~35 deg.
FINGER_LEN = 0.10                # beyond the palm face
PAD = (0.03, 0.006, 0.04)        # x, y (thickness), z size of a pad
TCP_Z = PALM[2] + FINGER_LEN - PAD[2] / 2   # pad centre: 0.17 m from the flange
JAW_KP, JAW_KV, JAW_FORCE = 3000.0, 40.0, 100.0   # N/m, N s/m, N per jaw
# Wrist camera: on the +x side of the palm, looking along the approach axis.
CAM_POS = (0.06, 0.0, PALM[2] + 0.002)
CAM_FOVY = 45.0

PAD_CONTACT = ('condim="4" friction="1.2 0.01 0.0001" solref="0.004 1" '
               'solimp="0.99 0.999 0.001" priority="1"')


def fmt(*v):
    return " ".join(f"{x:.10g}" for x in v)


def cyl_inertia(m, r, L):
    ixx = m * (3 * r * r + L * L) / 12.0
    return ixx, ixx, m * r * r / 2.0


# --- MJCF --------------------------------------------------------------------
def mjcf_arm_bodies(indent, tool_xml):
    """The arm chain iiwa_link0..iiwa_link7 as nested bodies; tool_xml goes in link 7."""
    out = []
    pad = " " * indent
    ix, iy, iz = cyl_inertia(BASE_MASS, BASE_R, BASE_H)
    out.append(f'{pad}<body name="iiwa_link0" pos="0 0 0">')
    out.append(f'{pad}  <inertial pos="0 0 {fmt(BASE_H / 2)}" mass="{fmt(BASE_MASS)}" '
               f'diaginertia="{fmt(ix, iy, iz)}"/>')
    out.append(f'{pad}  <geom name="iiwa_link0_collision" type="cylinder" size="{fmt(BASE_R, BASE_H / 2)}" '
               f'pos="0 0 {fmt(BASE_H / 2)}" rgba="0.4 0.4 0.4 1"/>')
    for i in range(7):
        p = " " * (indent + 2 * (i + 1))
        n = i + 1
        L, r, m = SEGMENT[i], RADIUS[i], MASS[i]
        ix, iy, iz = cyl_inertia(m, r, L)
        lim = math.radians(LIMITS_DEG[i])
        color = "1 0.45 0 1" if n % 2 == 0 else "0.85 0.85 0.85 1"
        out.append(f'{p}<body name="iiwa_link{n}" pos="0 0 {fmt(OFFSETS[i])}">')
        out.append(f'{p}  <joint name="iiwa_joint{n}" type="hinge" axis="{AXES[i]}" limited="true" '
                   f'range="{fmt(-lim, lim)}" armature="{fmt(ARMATURE[i])}" damping="{fmt(DAMPING[i])}"/>')
        out.append(f'{p}  <inertial pos="0 0 {fmt(L / 2)}" mass="{fmt(m)}" diaginertia="{fmt(ix, iy, iz)}"/>')
        out.append(f'{p}  <geom name="iiwa_link{n}_collision" type="capsule" size="{fmt(r)}" '
                   f'fromto="0 0 0 0 0 {fmt(L)}" rgba="{color}"/>')
    p7 = " " * (indent + 16)
    out.append(f'{p7}<site name="iiwa_flange" pos="0 0 {fmt(FLANGE_Z)}" size="0.005" rgba="0 0 1 0.5"/>')
    if tool_xml:
        out.append(tool_xml(indent + 16))
    for i in reversed(range(7)):
        out.append(" " * (indent + 2 * (i + 1)) + "</body>")
    out.append(f"{pad}</body>")
    return "\n".join(out)


def mjcf_pg70_body(indent, flange_z):
    """PG70 palm body whose frame is the flange frame F (at flange_z in its parent)."""
    p = " " * indent
    px, py, pz = PALM
    fx = PAD[0] / 2
    finger_t = 0.01  # finger plate thickness (y)
    out = [f'{p}<body name="pg70_palm" pos="0 0 {fmt(flange_z)}">',
           f'{p}  <inertial pos="0 0 {fmt(pz / 2)}" mass="{fmt(PALM_MASS)}" '
           f'diaginertia="{fmt(PALM_MASS * (py**2 + pz**2) / 12, PALM_MASS * (px**2 + pz**2) / 12, PALM_MASS * (px**2 + py**2) / 12)}"/>',
           f'{p}  <geom name="pg70_palm_collision" type="box" size="{fmt(px / 2, py / 2, pz / 2)}" '
           f'pos="0 0 {fmt(pz / 2)}" rgba="0.3 0.3 0.35 1"/>',
           # Camera housing on the +x side of the palm (Ensenso-like block, cheap box).
           f'{p}  <geom name="wrist_camera_housing" type="box" size="0.02 0.05 0.035" '
           f'pos="{fmt(px / 2 + 0.02, 0, pz - 0.035)}" rgba="0.1 0.1 0.1 1"/>',
           f'{p}  <site name="tcp" pos="0 0 {fmt(TCP_Z)}" size="0.004" rgba="1 0 0 0.5"/>',
           f'{p}  <site name="pg70_flange" pos="0 0 0" size="0.004" rgba="0 0 1 0.5"/>',
           # MuJoCo camera: looks along its -z with y up. x_cam = y_F, y_cam = x_F, z_cam = -z_F.
           f'{p}  <camera name="wrist_camera" pos="{fmt(*CAM_POS)}" xyaxes="0 1 0 1 0 0" fovy="{fmt(CAM_FOVY)}"/>',
           # Optical frame (x right, y down, z forward): x_C = y_F, y_C = -x_F, z_C = z_F.
           f'{p}  <site name="wrist_camera_optical" pos="{fmt(*CAM_POS)}" xyaxes="0 1 0 -1 0 0" size="0.003" rgba="0 1 0 0.5"/>']
    ix = FINGER_MASS * (finger_t**2 + FINGER_LEN**2) / 12
    for side, sign in (("left", 1), ("right", -1)):
        yp = sign * PAD[1] / 2
        yf = sign * (PAD[1] + finger_t / 2)
        out += [f'{p}  <body name="pg70_finger_{side}" pos="0 0 0">',
                f'{p}    <joint name="pg70_finger_{side}" type="slide" axis="0 {sign} 0" limited="true" '
                f'range="0 {fmt(STROKE)}" armature="0.01" damping="5"/>',
                f'{p}    <inertial pos="0 {fmt(yf)} {fmt(pz + FINGER_LEN / 2)}" mass="{fmt(FINGER_MASS)}" '
                f'diaginertia="{fmt(ix, ix, FINGER_MASS * (PAD[0]**2 + finger_t**2) / 12)}"/>',
                f'{p}    <geom name="pg70_finger_{side}_collision" type="box" '
                f'size="{fmt(fx, finger_t / 2, FINGER_LEN / 2)}" pos="0 {fmt(yf)} {fmt(pz + FINGER_LEN / 2)}" '
                f'rgba="0.6 0.6 0.65 1"/>',
                f'{p}    <geom name="pg70_pad_{side}" type="box" size="{fmt(fx, PAD[1] / 2, PAD[2] / 2)}" '
                f'pos="0 {fmt(yp)} {fmt(TCP_Z)}" {PAD_CONTACT} rgba="0.15 0.15 0.15 1"/>',
                f'{p}  </body>']
    out.append(f"{p}</body>")
    return "\n".join(out)


def mjcf_pg70_actuators(indent):
    p = " " * indent
    # Position-like jaw servo: force = kp (ctrl - q) - kv qdot (general + biasprm; MuJoCo 2.2.2
    # has no kv on <position>). ctrl = desired pad offset from the TCP plane, m.
    return "\n".join(
        f'{p}<general name="pg70_{side}" joint="pg70_finger_{side}" ctrllimited="true" ctrlrange="0 {fmt(STROKE)}" '
        f'forcelimited="true" forcerange="{fmt(-JAW_FORCE, JAW_FORCE)}" gaintype="fixed" gainprm="{fmt(JAW_KP)}" '
        f'biastype="affine" biasprm="0 {fmt(-JAW_KP)} {fmt(-JAW_KV)}"/>' for side in ("left", "right"))


def mjcf_arm_actuators(indent):
    p = " " * indent
    # Joint torque actuators: ctrl = torque (N m), bounded by the published torque limits.
    return "\n".join(
        f'{p}<general name="iiwa_torque{n}" joint="iiwa_joint{n}" ctrllimited="true" '
        f'ctrlrange="{fmt(-TORQUE[n - 1], TORQUE[n - 1])}" forcelimited="true" '
        f'forcerange="{fmt(-TORQUE[n - 1], TORQUE[n - 1])}" gaintype="fixed" gainprm="1" biastype="none"/>'
        for n in range(1, 8))


# The parent-child contact filter does not apply to bodies welded to the world (link 0).
ARM_EXCLUDES = ['<exclude body1="iiwa_link0" body2="iiwa_link1"/>',
                '<exclude body1="iiwa_link5" body2="iiwa_link7"/>']
GRIPPER_EXCLUDES = ['<exclude body1="iiwa_link6" body2="pg70_palm"/>',
                    '<exclude body1="pg70_finger_left" body2="pg70_finger_right"/>']

HEADER = ("<!-- GENERATED by models/generate_models.py: edit that file and re-run it. "
          "Frames and names: models/README.md. -->")


def write(path, text):
    with open(os.path.join(HERE, path), "w") as f:
        f.write(text)


# The PG70's jaws are driven by one spindle (both move together, mirrored
# about the gripper's centre): a joint equality keeps the simulated fingers so,
# so a held object stays centred between the jaws instead of the pair sliding
# sideways along the jaw axis under a side load (a swirled bottle drifted
# 10-18 mm in the pads with independent fingers, session 5).
# The equality keeps MuJoCo's default softness (solref 0.02 1): the fingers
# weigh 0.1 kg + 0.01 armature, so it gives way under large loads (15 mm
# between the jaws while D1's finger tips stood on the table with 100-280 N,
# session 6, before the grasp depth fix). Stiffened (solref 0.004 1, solimp
# 0.99 0.999) it held them within 0.1 mm there, but D3 bottles_04 seed 4 then
# drifted 12.5 mm in the hand (4.0 mm soft) and failed: not taken.
PG70_COUPLING = ['<joint joint1="pg70_finger_left" joint2="pg70_finger_right" polycoef="0 1 0 0 0"/>']


def mjcf_file(model, bodies, actuators, excludes, keyframe=None, equalities=None):
    key = ""
    if keyframe:
        key = f'\n  <keyframe>\n    <key name="home" qpos="{keyframe}"/>\n  </keyframe>'
    ex = "\n".join("    " + e for e in excludes)
    eq = ""
    if equalities:
        eq = "\n  <equality>\n" + "\n".join("    " + e for e in equalities) + "\n  </equality>"
    return f"""{HEADER}
<mujoco model="{model}">
  <compiler angle="radian"/>
  <worldbody>
{bodies}
  </worldbody>
  <contact>
{ex}
  </contact>{eq}
  <actuator>
{actuators}
  </actuator>{key}
</mujoco>
"""


# Standalone files carry no <option>; scenes set the physics options (DESIGN.md).
def gen_mjcf():
    home = fmt(*HOME_Q)
    write("iiwa14/iiwa14.xml",
          mjcf_file("iiwa14", mjcf_arm_bodies(4, None), mjcf_arm_actuators(4), ARM_EXCLUDES,
                    keyframe=home))
    combined = mjcf_arm_bodies(4, lambda ind: mjcf_pg70_body(ind, FLANGE_Z))
    write("iiwa14_pg70.xml",
          mjcf_file("iiwa14_pg70", combined,
                    mjcf_arm_actuators(4) + "\n" + mjcf_pg70_actuators(4),
                    ARM_EXCLUDES + GRIPPER_EXCLUDES, equalities=PG70_COUPLING))
    # Gripper alone, its flange 0.5 m above the origin, approach axis pointing down.
    stand = ('    <body name="pg70_stand" pos="0 0 0.5" quat="0 1 0 0">\n'
             + mjcf_pg70_body(6, 0.0) + "\n    </body>")
    write("pg70/pg70.xml",
          mjcf_file("pg70", stand, mjcf_pg70_actuators(4),
                    ['<exclude body1="pg70_finger_left" body2="pg70_finger_right"/>',
                     '<exclude body1="pg70_palm" body2="pg70_finger_left"/>',
                     '<exclude body1="pg70_palm" body2="pg70_finger_right"/>'], equalities=PG70_COUPLING))


# --- URDF --------------------------------------------------------------------
def urdf_arm(out):
    ix, iy, iz = cyl_inertia(BASE_MASS, BASE_R, BASE_H)
    out.append(urdf_link("iiwa_link0", BASE_MASS, (0, 0, BASE_H / 2), (ix, iy, iz),
                         f'<cylinder radius="{fmt(BASE_R)}" length="{fmt(BASE_H)}"/>', (0, 0, BASE_H / 2)))
    for i in range(7):
        n = i + 1
        L, r, m = SEGMENT[i], RADIUS[i], MASS[i]
        lim = math.radians(LIMITS_DEG[i])
        out.append(urdf_link(f"iiwa_link{n}", m, (0, 0, L / 2), cyl_inertia(m, r, L),
                             f'<cylinder radius="{fmt(r)}" length="{fmt(L)}"/>', (0, 0, L / 2)))
        out.append(f"""  <joint name="iiwa_joint{n}" type="revolute">
    <parent link="iiwa_link{n - 1}"/>
    <child link="iiwa_link{n}"/>
    <origin xyz="0 0 {fmt(OFFSETS[i])}" rpy="0 0 0"/>
    <axis xyz="{AXES[i]}"/>
    <limit lower="{fmt(-lim)}" upper="{fmt(lim)}" velocity="{fmt(math.radians(SPEED_DEG[i]))}" effort="{fmt(TORQUE[i])}"/>
    <dynamics damping="{fmt(DAMPING[i])}"/>
  </joint>""")
    out.append('  <link name="iiwa_flange"/>')
    out.append(urdf_fixed("iiwa_flange_joint", "iiwa_link7", "iiwa_flange", (0, 0, FLANGE_Z), (0, 0, 0)))


def urdf_link(name, m, com, inertia, shape, shape_pos):
    ix, iy, iz = inertia
    return f"""  <link name="{name}">
    <inertial>
      <origin xyz="{fmt(*com)}" rpy="0 0 0"/>
      <mass value="{fmt(m)}"/>
      <inertia ixx="{fmt(ix)}" ixy="0" ixz="0" iyy="{fmt(iy)}" iyz="0" izz="{fmt(iz)}"/>
    </inertial>
    <visual>
      <origin xyz="{fmt(*shape_pos)}" rpy="0 0 0"/>
      <geometry>{shape}</geometry>
    </visual>
    <collision>
      <origin xyz="{fmt(*shape_pos)}" rpy="0 0 0"/>
      <geometry>{shape}</geometry>
    </collision>
  </link>"""


def urdf_fixed(name, parent, child, xyz, rpy):
    return f"""  <joint name="{name}" type="fixed">
    <parent link="{parent}"/>
    <child link="{child}"/>
    <origin xyz="{fmt(*xyz)}" rpy="{fmt(*rpy)}"/>
  </joint>"""


def gen_urdf():
    out = ['<?xml version="1.0"?>', HEADER, '<robot name="iiwa14">']
    urdf_arm(out)
    out.append("</robot>\n")
    write("iiwa14/iiwa14.urdf", "\n".join(out))

    out = ['<?xml version="1.0"?>', HEADER, '<robot name="iiwa14_pg70">']
    urdf_arm(out)
    px, py, pz = PALM
    out.append(urdf_link("pg70_palm", PALM_MASS, (0, 0, pz / 2),
                         (PALM_MASS * (py**2 + pz**2) / 12, PALM_MASS * (px**2 + pz**2) / 12,
                          PALM_MASS * (px**2 + py**2) / 12),
                         f'<box size="{fmt(px, py, pz)}"/>', (0, 0, pz / 2)))
    out.append(urdf_fixed("pg70_mount", "iiwa_flange", "pg70_palm", (0, 0, 0), (0, 0, 0)))
    out.append('  <link name="pg70_tcp"/>')
    out.append(urdf_fixed("pg70_tcp_joint", "pg70_palm", "pg70_tcp", (0, 0, TCP_Z), (0, 0, 0)))
    # Jaws: frames as the MJCF finger bodies (origin at the flange frame at q = 0, sliding
    # along +y_F (left) / -y_F (right)); geometry = finger plate + pad.
    finger_t = 0.01
    for side, sign in (("left", 1), ("right", -1)):
        yf = sign * (PAD[1] + finger_t / 2)
        ix = FINGER_MASS * (finger_t**2 + FINGER_LEN**2) / 12
        out.append(f"""  <link name="pg70_finger_{side}">
    <inertial>
      <origin xyz="0 {fmt(yf)} {fmt(pz + FINGER_LEN / 2)}" rpy="0 0 0"/>
      <mass value="{fmt(FINGER_MASS)}"/>
      <inertia ixx="{fmt(ix)}" ixy="0" ixz="0" iyy="{fmt(ix)}" iyz="0" izz="{fmt(FINGER_MASS * (PAD[0]**2 + finger_t**2) / 12)}"/>
    </inertial>
    <visual>
      <origin xyz="0 {fmt(yf)} {fmt(pz + FINGER_LEN / 2)}" rpy="0 0 0"/>
      <geometry><box size="{fmt(PAD[0], finger_t, FINGER_LEN)}"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 {fmt(yf)} {fmt(pz + FINGER_LEN / 2)}" rpy="0 0 0"/>
      <geometry><box size="{fmt(PAD[0], finger_t, FINGER_LEN)}"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 {fmt(sign * PAD[1] / 2)} {fmt(TCP_Z)}" rpy="0 0 0"/>
      <geometry><box size="{fmt(*PAD)}"/></geometry>
    </collision>
  </link>
  <joint name="pg70_finger_{side}" type="prismatic">
    <parent link="pg70_palm"/>
    <child link="pg70_finger_{side}"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 {sign} 0"/>
    <limit lower="0" upper="{fmt(STROKE)}" velocity="0.1" effort="{fmt(JAW_FORCE)}"/>
  </joint>""")
    # Optical frame: x_C = y_F, y_C = -x_F, z_C = z_F  ==  rotation about z_F by +90 deg.
    out.append('  <link name="wrist_camera_optical"/>')
    out.append(urdf_fixed("wrist_camera_joint", "pg70_palm", "wrist_camera_optical", CAM_POS,
                          (0, 0, math.pi / 2)))
    out.append("</robot>\n")
    write("iiwa14_pg70.urdf", "\n".join(out))


# --- a check of the home pose (pure Python FK, same chain) --------------------
def rot(axis, a):
    x, y, z = axis
    c, s, C = math.cos(a), math.sin(a), 1 - math.cos(a)
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def fk_tcp(q):
    R = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    p = [0.0, 0.0, 0.0]
    for i in range(7):
        p = [p[k] + R[k][2] * OFFSETS[i] for k in range(3)]
        R = matmul(R, rot([float(v) for v in AXES[i].split()], q[i]))
    d = FLANGE_Z + TCP_Z
    return [p[k] + R[k][2] * d for k in range(3)], [R[k][2] for k in range(3)]


if __name__ == "__main__":
    gen_mjcf()
    gen_urdf()
    p, z = fk_tcp(HOME_Q)
    print("home TCP position", [round(v, 4) for v in p], "approach axis", [round(v, 4) for v in z])
