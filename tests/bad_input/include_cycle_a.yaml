# Inherits from include_cycle_b.yaml, which inherits from this file.
use: include_cycle_b.yaml
name: cycle.a
