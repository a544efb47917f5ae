# Select @NAME@ as the scenario's dispatch policy (the `plugins:` map of a scenario):
plugins:
  dispatch:
    plugin: @NAME@
    params:
      charge_to: 90 %   # target SoC of every charge
