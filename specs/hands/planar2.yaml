# The planar two-finger hand of thesis sec. 5.3.1 (Table 5.2, Fig. 5.4): two fingers of two
# phalanges each (m = 4 joints), all joint axes parallel to z, grasping an ellipse
# s = (0.8 cos g, 0.7 sin g) cm in the xy plane.
#
# Units are the table's: centimetres ("Phalanx length [cm]", "Contact point ... [cm]"), so the
# loader scales everything by 10 to millimetres (phalanges 10 mm, ellipse 8 x 7 mm).
# Geometry, from Table 5.2 and our reading of it:
#  - Finger base frames T11 and T21 are homogeneous planar transforms with identity rotation and
#    translations (1, 0) and (-1, 0): finger 1 is based at x = +1 cm, finger 2 at x = -1 cm.
#  - "All phalanges are of length 1" and the contact point is x_c = (0, 1) in the distal frame,
#    so each phalanx lies along the +y axis of its link frame (frame origin at the joint that
#    carries it): at zero angles both fingers point straight up (+y), 2 cm apart.
#  - Joint limits ql = (0, -90, 0, -90) deg, qu = (90, 45, 90, 45) deg, in the order
#    (f1.base, f1.ip, f2.base, f2.ip). The thesis calls the hand and its parameters symmetric,
#    and the same limits for both fingers only make a symmetric hand if finger 2 is the mirror
#    image of finger 1: so finger 1 turns about +z and finger 2 about -z. Positive base angles
#    then swing both fingers inwards, towards each other (up to horizontal at 90 deg), and
#    positive inter-phalangeal angles curl the distal phalanges further in.
#  - The fingertip contact is the point (0, 1) of the distal frame: a point patch, with no
#    normal. This matches the thesis, where the contact normals are not aligned (b_c = 1: the
#    contacting link's orientation is free); a task with this hand constrains only the position
#    of the contact, not the normals.
#  - Not used by ch.5, but handy for collision checks: each phalanx is a 1 mm-radius cylinder
#    along its y axis, whose distal end face is centred on the contact point.
# Torque limits [1, 10], joint stiffness Kq = diag(1, 1, 1, 1), PCWF friction mu = 0.5 and contact
# stiffness diag(1, 1) belong to the task (comply stage), not to the hand.
kind: hand
name: planar2
units: {length: cm, angle: deg}
root: palm
links:
  - palm
  - f1.proximal
  - f1.distal
  - f2.proximal
  - f2.distal
joints:
  - name: f1.base
    type: revolute
    parent: palm
    child: f1.proximal
    point: [1, 0, 0]        # T11
    axis: [0, 0, 1]
    limits: [0, 90]
  - name: f1.ip
    type: revolute
    parent: f1.proximal
    child: f1.distal
    point: [0, 1, 0]        # end of the proximal phalanx
    axis: [0, 0, 1]
    limits: [-90, 45]
  - name: f2.base
    type: revolute
    parent: palm
    child: f2.proximal
    point: [-1, 0, 0]       # T21
    axis: [0, 0, -1]        # mirror of finger 1
    limits: [0, 90]
  - name: f2.ip
    type: revolute
    parent: f2.proximal
    child: f2.distal
    point: [0, 1, 0]
    axis: [0, 0, -1]
    limits: [-90, 45]
patches:
  - name: f1.tip
    link: f1.distal
    degree: [0, 0]
    control_points:
      - [[0, 1, 0]]
  - name: f2.tip
    link: f2.distal
    degree: [0, 0]
    control_points:
      - [[0, 1, 0]]
collision:
  - {link: f1.proximal, cylinder: {radius: 0.1, length: 1}, pose: {position: [0, 0.5, 0], rpy: [-90, 0, 0]}}
  - {link: f1.distal, cylinder: {radius: 0.1, length: 1}, pose: {position: [0, 0.5, 0], rpy: [-90, 0, 0]}}
  - {link: f2.proximal, cylinder: {radius: 0.1, length: 1}, pose: {position: [0, 0.5, 0], rpy: [-90, 0, 0]}}
  - {link: f2.distal, cylinder: {radius: 0.1, length: 1}, pose: {position: [0, 0.5, 0], rpy: [-90, 0, 0]}}
