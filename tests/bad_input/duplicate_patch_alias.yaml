# The third patch is an alias of the first: the duplicate is reported at the alias (line 9),
# past the alias inside the second patch.
kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - &top {name: top, degree: [1, 1], control_points: &points [[[0, 0, 10], [0, 10, 10]], [[10, 0, 10], [10, 10, 10]]]}
  - {name: side, degree: [1, 1], control_points: *points}
  - *top
