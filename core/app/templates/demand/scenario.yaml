# Select @NAME@ as the scenario's demand model (the `plugins:` map of a scenario):
plugins:
  demand:
    plugin: @NAME@
    params: {passengers_per_direction_per_day: 200}
