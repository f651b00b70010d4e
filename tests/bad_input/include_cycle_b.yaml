# Inherits from include_cycle_a.yaml, which inherits from this file.
use: include_cycle_a.yaml
name: cycle.b
