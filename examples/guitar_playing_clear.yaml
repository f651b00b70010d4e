# The guitar "playing" task (thesis Table 3.2, specs/tasks/guitar/playing.yaml) with one change:
# `interference: refuse`. The equations of the contacts allow grasps in which another phalanx
# passes into the neck or one finger into another; the shipped task reports such overlaps in
# grasp.json, and this one refuses them, so the search goes on until the hand's collision
# geometry is clear of the guitar and of itself (31 grasps refused first, about 0.3 s).
kind: task
use: ../specs/tasks/guitar/playing.yaml
name: guitar.playing_clear
stages:
  solve: {interference: refuse}
