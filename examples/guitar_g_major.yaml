# The guitar "playing" task (specs/tasks/guitar/playing.yaml) with another chord: G major in
# its two-finger voicing 3 x 0 0 0 3 (G D G B G, the A string muted), fretted as usual with the
# middle finger on the low E string and the ring finger on the high E string, both at the 3rd
# fret. The thumb stays on the back of the neck.
#   taskgrasp ... examples/guitar_g_major.yaml
use: ../specs/tasks/guitar/playing.yaml
with:
  chord:
    first: {finger: middle, string: 6, fret: 3}
    second: {finger: ring, string: 1, fret: 3}
name: guitar.playing.g_major
description: "Play a G major chord (3x0003): middle finger on string 6 and ring finger on string 1 at the 3rd fret, thumb on the neck."
