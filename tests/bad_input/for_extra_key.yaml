kind: hand
name: mini
units: {length: mm, angle: deg}
links:
  - palm
  - {for: {i: [1, 3]}, item: "finger${i}", name: extra}
