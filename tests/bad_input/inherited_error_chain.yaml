# The template argument makes the base's patch degenerate: the error is in the base document,
# and the report leads there through this file's `use:`.
use: support/param_hand.yaml
with: {finger_length: 0}
name: flat
