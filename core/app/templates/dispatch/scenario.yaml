# Select @NAME@ as the scenario's dispatch policy (the `plugins:` map of a scenario):
plugins:
  dispatch:
    plugin: @NAME@
    params:
      max_wait: 5 min   # a trip leaves when the seats are full or the first has waited this long
      charge_to: 90 %   # target SoC of every charge
