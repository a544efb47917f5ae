# Select @NAME@ as the scenario's fleet planner (the `plugins:` map of a scenario), used by
# `vertisim plan` and by runs with dispatch.optimized:
plugins:
  planner:
    plugin: @NAME@
    params: {time_limit: 60 s}
