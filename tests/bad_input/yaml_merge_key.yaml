# YAML merge keys are not supported: one error at the `<<`, not an unknown key '<<' and the
# base's keys missing.
kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - &top
    name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, 10, 10]]
      - [[10, 0, 10], [10, 10, 10]]
  - <<: *top
    name: top2
