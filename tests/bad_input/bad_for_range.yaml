kind: hand
name: mini
units: {length: mm, angle: deg}
links:
  - palm
  - {for: {i: [3, 1]}, item: "finger${i}"}
