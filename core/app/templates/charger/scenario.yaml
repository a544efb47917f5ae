# Select @NAME@ as the scenario's charger model (the `plugins:` map of a scenario):
plugins:
  charger:
    plugin: @NAME@
    params: {power: 350 kW, efficiency: 0.9}
