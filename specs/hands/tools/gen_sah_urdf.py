#!/usr/bin/env python3
"""Writes specs/hands/sah.urdf: the SA hand of sah.yaml (thesis Table 3.3) as URDF.

Run from anywhere:  python3 specs/hands/tools/gen_sah_urdf.py  (writes ../sah.urdf next to sah.yaml)

Mapping (docs/spec-language.md, "Joint kinematics"): a URDF joint with origin xyz = p, rpy = R_o
and axis a is the revolute joint with point p, reference R_o, v = a, u = R_o a. A universal
joint J of sah.yaml (point p, u, v, reference R_ref) becomes two revolute joints through a
massless link "J.cross" (named <finger>.mcp.cross here):
  J.abduction: parent -> cross, origin (p, R_c), axis a1 with R_c a1 = u
  J.flexion:   cross -> child, origin (0, R_k), axis a2 = v, with R_c R_k = R_ref.
The choices below give exactly sah.yaml's u, v and reference:
  ring/middle/index.mcp: R_c = I, a1 = x, R_k = Ry(-90 deg), a2 = y  (R_ref columns x'=(0,0,1), y'=(0,1,0))
  thumb.mcp:             R_c = Ry(35 deg), a1 = z (so u = (sin 35, 0, cos 35)), R_k = Rx(180 deg), a2 = y
                         (R_ref columns x'=(cos 35, 0, -sin 35), y'=(0,-1,0): the thumb flexes towards the palm)
  thumb.base (revolute): R_o = Ry(-90 deg), a = x (so u = R_o a = z, v = x)
  pip / dip (revolute):  R_o = I, a = y.
Capsules of sah.yaml (URDF has none) become a cylinder of the capsule's length plus a sphere at
each end of its axis segment: the same solid, if a capsule's `length` is the length of its axis
segment (without the caps), as FCL defines it.
Lengths are written in metres (URDF), converted from sah.yaml's millimetres exactly in decimal.
"""

import math
import os
from decimal import Decimal

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "sah.urdf")

HALF_PI = math.pi / 2
THUMB_TILT = math.radians(35)  # u11 = (cos 55, 0, sin 55) = (sin 35, 0, cos 35)


def metres(mm):
    """Exact decimal mm -> m text ('145.43' -> '0.14543')."""
    d = (Decimal(str(mm)) / 1000).normalize()
    text = format(d, "f")
    return "0" if text in ("-0", "0") else text


def xyz(mm):
    return " ".join(metres(v) for v in mm)


def rad(deg):
    return repr(math.radians(deg))


def rpy_text(rpy):
    return " ".join("0" if a == 0 else repr(a) for a in rpy)


def roty(angle):
    c, s = math.cos(angle), math.sin(angle)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rotx(angle):
    c, s = math.cos(angle), math.sin(angle)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def matvec(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def clean(v):
    """Round mm values to 1e-9 mm so that cos(pi/2) artefacts do not reach the file."""
    out = []
    for x in v:
        r = round(x, 9)
        out.append(0.0 if r == 0 else r)
    return out


lines = []


def emit(s=""):
    lines.append(s)


def link(name, collisions=()):
    if not collisions:
        emit(f'  <link name="{name}"/>')
        return
    emit(f'  <link name="{name}">')
    for c in collisions:
        emit(c)
    emit("  </link>")


def box(size_mm, position_mm):
    return (f'    <collision>\n      <origin xyz="{xyz(position_mm)}" rpy="0 0 0"/>\n'
            f'      <geometry><box size="{xyz(size_mm)}"/></geometry>\n    </collision>')


def capsule(radius_mm, length_mm, position_mm, rpy):
    """A capsule as cylinder + two spheres; rpy = (roll, pitch, 0): the axis Ry(pitch) Rx(roll) z."""
    assert rpy[2] == 0
    axis = matvec(roty(rpy[1]), matvec(rotx(rpy[0]), [0, 0, 1]))
    half = length_mm / 2
    ends = [clean([position_mm[i] - half * axis[i] for i in range(3)]),
            clean([position_mm[i] + half * axis[i] for i in range(3)])]
    out = [(f'    <collision>\n      <origin xyz="{xyz(position_mm)}" rpy="{rpy_text(rpy)}"/>\n'
            f'      <geometry><cylinder radius="{metres(radius_mm)}" length="{metres(length_mm)}"/></geometry>\n'
            f'    </collision>')]
    for e in ends:
        out.append(f'    <collision>\n      <origin xyz="{xyz(e)}" rpy="0 0 0"/>\n'
                   f'      <geometry><sphere radius="{metres(radius_mm)}"/></geometry>\n    </collision>')
    return "\n".join(out)


def joint(name, parent, child, point_mm, rpy, axis, limits_deg, mimic=None):
    emit(f'  <joint name="{name}" type="revolute">')
    emit(f'    <parent link="{parent}"/>')
    emit(f'    <child link="{child}"/>')
    emit(f'    <origin xyz="{xyz(point_mm)}" rpy="{rpy_text(rpy)}"/>')
    emit(f'    <axis xyz="{" ".join(str(a) for a in axis)}"/>')
    emit(f'    <limit lower="{rad(limits_deg[0])}" upper="{rad(limits_deg[1])}" effort="1" velocity="1"/>')
    if mimic:
        emit(f'    <mimic joint="{mimic}" multiplier="1" offset="0"/>')
    emit("  </joint>")


PHALANX = [(67.80, "proximal"), (30, "middle"), (30, "distal")]


def phalanx_capsule(length):
    return capsule(10, length, [length / 2, 0, 0], [0, HALF_PI, 0])


def finger_chain(finger, parent, point_mm, c_rpy, a1, k_rpy, a2):
    """Universal MCP (two revolute joints through <finger>.mcp.cross), then PIP and DIP."""
    cross = f"{finger}.mcp.cross"
    link(cross)
    joint(f"{finger}.mcp.abduction", parent, cross, point_mm, c_rpy, a1, (-15, 15))
    link(f"{finger}.proximal", [phalanx_capsule(67.80)])
    joint(f"{finger}.mcp.flexion", cross, f"{finger}.proximal", [0, 0, 0], k_rpy, a2, (-4, 75))
    link(f"{finger}.middle", [phalanx_capsule(30)])
    joint(f"{finger}.pip", f"{finger}.proximal", f"{finger}.middle", [67.80, 0, 0], [0, 0, 0], (0, 1, 0), (4, 75))
    link(f"{finger}.distal", [phalanx_capsule(30)])
    joint(f"{finger}.dip", f"{finger}.middle", f"{finger}.distal", [30, 0, 0], [0, 0, 0], (0, 1, 0), (4, 75),
          mimic=f"{finger}.pip")


emit('<?xml version="1.0"?>')
emit("<!-- GENERATED by specs/hands/tools/gen_sah_urdf.py; edit that script, not this file.")
emit("     The Schunk Anthropomorphic (SA) hand of sah.yaml (thesis Table 3.3, sec. 3.4.1) as URDF, in metres")
emit("     and radians. Import with sah_urdf.yaml (universal: [ring.mcp, middle.mcp, index.mcp, thumb.mcp]):")
emit("     each <finger>.mcp.abduction / <finger>.mcp.flexion pair through the massless <finger>.mcp.cross")
emit("     link fuses into sah.yaml's universal joint <finger>.mcp. Origins and axes are chosen so that the")
emit("     import gives sah.yaml's points, axes and reference rotations exactly (see the generator), including")
emit("     sah.yaml's deliberate thumb-base axis u10 = (0, 0, 1). Capsules are cylinders plus end spheres.")
emit("     Effort and velocity limits are placeholders (taskgrasp does not use them). -->")
emit('<robot name="sah">')
link("palm", [box([40, 110, 150], [-8, 0, 72])])
# ring, middle, index: MCP axis u = x (abduction), then flexion about the proximal link's y.
for finger, y in (("ring", -40.16), ("middle", 0.00), ("index", 40.16)):
    finger_chain(finger, "palm", [-4.30, y, 145.43], [0, 0, 0], (1, 0, 0), [0, -HALF_PI, 0], (0, 1, 0))
# thumb base: revolute about the palm's z (sah.yaml's u10), child x axis along the palm's z.
# Its capsule runs from the thumb-base joint (the link's origin) to the thumb MCP joint at
# (97, 6, -87), as sah.yaml's: length 130.4377 mm, rpy (-2.6365, 131.8892, 0) deg.
link("thumb.base", [capsule(12, 130.4377, [48.5, 3, -43.5], [math.radians(-2.6365), math.radians(131.8892), 0])])
joint("thumb.base", "palm", "thumb.base", [-3, 27.10, 0], [0, -HALF_PI, 0], (1, 0, 0), (0, 90))
finger_chain("thumb", "thumb.base", [97, 6, -87], [0, THUMB_TILT, 0], (0, 0, 1), [math.pi, 0, 0], (0, 1, 0))
emit("</robot>")

with open(OUT, "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"wrote {os.path.normpath(OUT)}")
