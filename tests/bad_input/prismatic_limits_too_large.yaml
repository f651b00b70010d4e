# A prismatic joint's range is squared and multiplied in the equations: limits of +-1e300 mm
# crashed the LP solver (a segfault in Clp). Every length is at most 1e6 mm.
kind: hand
name: gripper
units: {length: mm, angle: deg}
root: base
links: [base, jaw]
joints:
  - name: jaw.slide
    type: prismatic
    parent: base
    child: jaw
    point: [0, 0, 50]
    axis: [0, 1, 0]
    limits: [-1e300, 1e300]
patches:
  - name: jaw.pad
    link: jaw
    degree: [1, 1]
    control_points:
      - [[-10, 0, 0], [-10, 0, 30]]
      - [[10, 0, 0], [10, 0, 30]]
