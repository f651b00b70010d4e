# A required key written as null, as when a variant would remove it from its base: told at the
# null, not as a key missing from the whole document (1:1).
use: support/task.yaml
name: no contacts
contacts: ~
