# A count written as a string ("1" is text in YAML): refused, as a quoted seed is, rather than
# read as the number it spells.
kind: object
name: block
units: {length: mm, angle: deg}
patches:
  - name: top
    degree: ["1", 1]
    control_points:
      - [[0, 0, 0], [0, 1, 0]]
      - [[1, 0, 0], [1, 1, 0]]
