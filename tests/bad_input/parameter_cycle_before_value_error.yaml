# Two template mistakes: a parameter defined in terms of itself (line 5) and a division by zero
# in a value (line 10). A template error stops the document, and the first in the file is the one.
kind: object
name: block
parameters: {size: 10, spare: "${spare + 1}"}
units: {length: mm, angle: deg}
patches:
  - name: top
    degree: [1, 1]
    control_points:
      - [[0, 0, 10], [0, "${size / 0}", 10]]
      - [[10, 0, 10], [10, 10, 10]]
