# Select @NAME@ as the scenario's dispatch policy (the `plugins:` map of a scenario):
plugins:
  dispatch:
    plugin: @NAME@
    params:             # max_wait comes from the scenario's planning.max_wait (the trip wait)
      charge_to: 90 %   # target SoC of every charge
