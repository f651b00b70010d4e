# A key written as null (null, ~ or nothing) is as if not given: here it removes what the base
# gave, so each of these takes its default. The schema accepts it as the loader does.
use: task_base.yaml
name: accepted.null_removes_inherited
description: null
quality: ~
contacts:
  - {hand: finger.tip, object: block.top, region: null}
stages:
  solve: {max_time: null, sigma: ~, order:}
  plan:
    goal: null
    max_time:
