#!/usr/bin/env python3
"""Writes specs/arms/tx90.urdf and its collision meshes specs/arms/meshes/tx90/*.off.

Run from anywhere:  python3 specs/arms/tools/gen_tx90.py

The arm: the Staubli TX90 (thesis sec. 7.4, "the industrial arm Staubli TX90, which has 6
revolute joints"), a 6R arm with a spherical wrist. The thesis gives no dimensions; these are the
published ones (Staubli TX90 characteristics: reach 1000 mm between axis 1 and the flange,
shoulder offset 50 mm, upper arm 425 mm, forearm 425 mm, wrist centre to flange 100 mm, axis 2 at
478 mm above the mounting face, and the 50 mm lateral offset of the forearm from the upper arm),
as transcribed in ROS-Industrial staubli_experimental, staubli_tx90_support/urdf/tx90_macro.xacro,
which also gives the joint limits in degrees:
  J1 [-180, 180], J2 [-130, 147.5], J3 [-145, 145], J4 [-270, 270], J5 [-115, 140], J6 [-270, 270].
Velocity limits there (deg/s): 400, 400, 430, 540, 475, 760; effort limits (N m): 318, 166, 76,
34, 29, 11. None of this was checked against Staubli's own data sheet here.

Frames (metres, as URDF wants): every link frame is parallel to the base frame at zero angles,
z up; at zero the arm stands straight up. base_link sits on the mounting face; joint_1 (axis z)
at z = 0.478; joint_2 (axis y) 0.050 along x from it; joint_3 (axis y) 0.425 up and 0.050 along
y; joint_4 (axis z) at joint_3; joint_5 (axis y) 0.425 up: the wrist centre, where the axes of
joints 4, 5 and 6 meet; joint_6 (axis z) 0.100 up, its frame on the flange face; `flange` is a
fixed link on that frame (z out of the flange, x as the base's x at zero).

Collision geometry: the TX90's own CAD meshes are not free to ship, so each link gets a few
capsules and cylinders that envelope it (sizes read off the TX90 outline drawing only roughly,
on the generous side), written as closed triangle meshes in the link frame (OFF, metres). The
polyhedra circumscribe the ideal solids (vertices pushed out by 1/cos of half the angular step),
so they never under-approximate. Their sizes are listed in LINK_SHAPES below.

Being generous, they bind before the published limits where links fold onto each other. The
forearm's capsule (link_4) meets the flange's cylinder (link_6) at a wrist bend (joint_5) beyond
+-98.5 deg (published: -115 to 140), and the upper arm's capsule (link_2) meets the forearm's at
an elbow fold (joint_3) beyond +-103.2 deg (published: +-145), whatever the other joints. The
planner treats those configurations as self-collisions, so its goals and paths stay within
these ranges. The SA hand on the flange (with the plan tasks' half-relaxed start hand, the
rest of the arm at zero) does not narrow the wrist's range at any joint_6 angle tried.
CollisionModel.EnvelopesBindBeforeThePublishedLimits (tests/planner) pins both numbers.
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ARMS = os.path.normpath(os.path.join(HERE, ".."))
MESH_DIR = os.path.join(ARMS, "meshes", "tx90")
URDF = os.path.join(ARMS, "tx90.urdf")

SEGMENTS = 24   # around an axis
CAP_RINGS = 6   # latitude steps per hemispherical cap

# (name, parent, child, origin xyz (m), axis, lower deg, upper deg, effort N m, velocity deg/s)
JOINTS = [
    ("joint_1", "base_link", "link_1", (0, 0, 0.478), (0, 0, 1), -180, 180, 318, 400),
    ("joint_2", "link_1", "link_2", (0.050, 0, 0), (0, 1, 0), -130, 147.5, 166, 400),
    ("joint_3", "link_2", "link_3", (0, 0.050, 0.425), (0, 1, 0), -145, 145, 76, 430),
    ("joint_4", "link_3", "link_4", (0, 0, 0), (0, 0, 1), -270, 270, 34, 540),
    ("joint_5", "link_4", "link_5", (0, 0, 0.425), (0, 1, 0), -115, 140, 29, 475),
    ("joint_6", "link_5", "link_6", (0, 0, 0.100), (0, 0, 1), -270, 270, 11, 760),
]

# Per link: solids in the link frame. capsule: (axis 'x'|'y'|'z', centre, radius, segment length
# without the caps); cylinder: (axis, centre, radius, length).
LINK_SHAPES = {
    # Foot and column: r 125 mm up to 300 mm above the mounting face.
    "base_link": [("cylinder", "z", (0, 0, 0.150), 0.125, 0.300)],
    # Turret (r 105 mm, from the column top to joint_2) and the joint_2 motor housing (r 90 mm,
    # on the side away from the forearm).
    "link_1": [("cylinder", "z", (0, 0, -0.090), 0.105, 0.176),
               ("capsule", "y", (0.050, -0.080, 0), 0.090, 0.060)],
    # Upper arm: r 70 mm in the plane y = 0 of link_2, its axis segment from joint_2 to 95 mm
    # below joint_3 (the elbow housing, link_3, covers the rest), so that the forearm can fold
    # past it on its side of the 50 mm lateral offset.
    "link_2": [("capsule", "z", (0, 0, 0.165), 0.070, 0.330)],
    # Elbow housing about the joint_3 axis, bridging the 50 mm lateral offset.
    "link_3": [("capsule", "y", (0, -0.025, 0), 0.075, 0.050)],
    # Forearm: r 60 mm, from 100 mm past the elbow to 90 mm before the wrist centre.
    "link_4": [("capsule", "z", (0, 0, 0.2175), 0.060, 0.235)],
    # Wrist knuckle about the joint_5 axis.
    "link_5": [("capsule", "y", (0, 0, 0), 0.055, 0.090)],
    # Joint 6 housing and flange (r 40 mm, 50 mm behind the flange face) plus a 30 mm hand
    # adapter in front of it (tx90.yaml mounts the palm frame 30 mm out).
    "link_6": [("cylinder", "z", (0, 0, -0.010), 0.040, 0.080)],
}


def basis(axis):
    """Unit vectors (a, b, c) with c along `axis` and (a, b, c) right-handed."""
    return {"x": ((0, 1, 0), (0, 0, 1), (1, 0, 0)),
            "y": ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
            "z": ((1, 0, 0), (0, 1, 0), (0, 0, 1))}[axis]


def place(axis, centre, u, v, w):
    a, b, c = basis(axis)
    return tuple(centre[i] + u * a[i] + v * b[i] + w * c[i] for i in range(3))


def revolve(profile):
    """A closed solid of revolution about the local w axis: `profile` is a list of (radius, w)
    from bottom to top, the first and last radius 0 (the poles). Returns vertices (u, v, w) and
    outward triangles."""
    verts, tris = [], []
    rings = []
    for (r, w) in profile:
        if r == 0:
            rings.append([len(verts)])
            verts.append((0.0, 0.0, w))
        else:
            ring = []
            for k in range(SEGMENTS):
                t = 2 * math.pi * k / SEGMENTS
                ring.append(len(verts))
                verts.append((r * math.cos(t), r * math.sin(t), w))
            rings.append(ring)
    for lo, hi in zip(rings, rings[1:]):
        for k in range(SEGMENTS):
            k1 = (k + 1) % SEGMENTS
            if len(lo) == 1:
                tris.append((lo[0], hi[k1], hi[k]))
            elif len(hi) == 1:
                tris.append((lo[k], lo[k1], hi[0]))
            else:
                tris.append((lo[k], lo[k1], hi[k1]))
                tris.append((lo[k], hi[k1], hi[k]))
    return verts, tris


def cylinder_profile(radius, length):
    r = radius / math.cos(math.pi / SEGMENTS)
    return [(0, -length / 2), (r, -length / 2), (r, length / 2), (0, length / 2)]


def capsule_profile(radius, length):
    # Vertices on radius R' = radius / (cos(pi/SEGMENTS) cos(pi/(4 CAP_RINGS))) so that every facet
    # lies outside the ideal capsule.
    r = radius / (math.cos(math.pi / SEGMENTS) * math.cos(math.pi / (4 * CAP_RINGS)))
    prof = [(0, -length / 2 - r)]
    for i in range(1, CAP_RINGS + 1):
        phi = -math.pi / 2 + (math.pi / 2) * i / CAP_RINGS
        prof.append((r * math.cos(phi), -length / 2 + r * math.sin(phi)))
    for i in range(0, CAP_RINGS):
        phi = (math.pi / 2) * i / CAP_RINGS
        prof.append((r * math.cos(phi), length / 2 + r * math.sin(phi)))
    prof.append((0, length / 2 + r))
    return prof


def link_mesh(shapes):
    verts, tris = [], []
    for shape in shapes:
        kind, axis, centre, radius, length = shape
        prof = cylinder_profile(radius, length) if kind == "cylinder" else capsule_profile(radius, length)
        v, t = revolve(prof)
        base = len(verts)
        verts += [place(axis, centre, *p) for p in v]
        tris += [(a + base, b + base, c + base) for (a, b, c) in t]
    return verts, tris


def write_off(path, name, shapes, verts, tris):
    with open(path, "w", encoding="utf-8") as f:
        f.write("OFF\n")
        f.write(f"# TX90 {name} collision envelope, link frame, metres.\n")
        f.write("# GENERATED by specs/arms/tools/gen_tx90.py; edit that script, not this file.\n")
        for s in shapes:
            f.write(f"# {s[0]} along {s[1]}: centre {s[2]}, radius {s[3]}, length {s[4]}\n")
        f.write(f"{len(verts)} {len(tris)} 0\n")
        for p in verts:
            f.write(" ".join(f"{c:.9f}" for c in p) + "\n")
        for t in tris:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")


def fmt(x):
    return "0" if x == 0 else repr(float(x))


def main():
    os.makedirs(MESH_DIR, exist_ok=True)
    links = ["base_link"] + [j[2] for j in JOINTS]
    out = []
    out.append('<?xml version="1.0"?>')
    out.append("<!-- GENERATED by specs/arms/tools/gen_tx90.py; edit that script, not this file.")
    out.append("     Staubli TX90, 6R with a spherical wrist (thesis sec. 7.4), metres and radians.")
    out.append("     Dimensions and joint limits: Staubli's published TX90 characteristics as transcribed in")
    out.append("     ROS-Industrial staubli_experimental (staubli_tx90_support/urdf/tx90_macro.xacro): joint_1 at")
    out.append("     0.478 m, shoulder offset 0.050 m, upper arm 0.425 m, lateral forearm offset 0.050 m,")
    out.append("     forearm 0.425 m, wrist centre to flange 0.100 m. The thesis itself gives no dimensions.")
    out.append("     Collision meshes are capsule/cylinder envelopes (see the generator), not Staubli's CAD;")
    out.append("     they self-collide beyond a wrist bend (joint_5) of +-98.5 deg and an elbow fold (joint_3)")
    out.append("     of +-103.2 deg, inside the published limits below.")
    out.append("     Effort and velocity limits are from the same source; taskgrasp does not use them. -->")
    out.append('<robot name="tx90">')
    for link in links:
        shapes = LINK_SHAPES.get(link, [])
        if not shapes:
            out.append(f'  <link name="{link}"/>')
            continue
        verts, tris = link_mesh(shapes)
        write_off(os.path.join(MESH_DIR, f"{link}.off"), link, shapes, verts, tris)
        out.append(f'  <link name="{link}">')
        out.append("    <collision>")
        out.append('      <origin xyz="0 0 0" rpy="0 0 0"/>')
        out.append(f'      <geometry><mesh filename="meshes/tx90/{link}.off"/></geometry>')
        out.append("    </collision>")
        out.append("  </link>")
    for (name, parent, child, xyz, axis, lo, hi, effort, vel) in JOINTS:
        out.append(f'  <joint name="{name}" type="revolute">')
        out.append(f'    <parent link="{parent}"/>')
        out.append(f'    <child link="{child}"/>')
        out.append(f'    <origin xyz="{" ".join(fmt(c) for c in xyz)}" rpy="0 0 0"/>')
        out.append(f'    <axis xyz="{" ".join(str(c) for c in axis)}"/>')
        out.append(f'    <limit lower="{math.radians(lo)!r}" upper="{math.radians(hi)!r}" '
                   f'effort="{effort}" velocity="{math.radians(vel)!r}"/>')
        out.append("  </joint>")
    out.append('  <link name="flange"/>')
    out.append('  <joint name="flange_fixed" type="fixed">')
    out.append('    <parent link="link_6"/>')
    out.append('    <child link="flange"/>')
    out.append('    <origin xyz="0 0 0" rpy="0 0 0"/>')
    out.append("  </joint>")
    out.append("</robot>")
    with open(URDF, "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
