# Couplings are equations on an angle's sine and cosine (thesis 3.4.1): between revolute
# joints only. A hand that couples two prismatic jaws is an error in the hand, where validate
# of the hand alone sees it, not only in every task that uses it.
kind: hand
name: gripper
units: {length: mm, angle: deg}
root: base
links: [base, jaw.l, jaw.r]
joints:
  - {name: jaw.l.slide, type: prismatic, parent: base, child: jaw.l, point: [0, 0, 50], axis: [0, 1, 0], limits: [5, 60]}
  - {name: jaw.r.slide, type: prismatic, parent: base, child: jaw.r, point: [0, 0, 50], axis: [0, -1, 0], limits: [5, 60]}
couplings:
  - {leader: jaw.l.slide, follower: jaw.r.slide}
patches:
  - {name: jaw.l.pad, link: jaw.l, degree: [1, 1], control_points: [[[-10, 0, 0], [-10, 0, 30]], [[10, 0, 0], [10, 0, 30]]]}
