# Select @NAME@ as the scenario's wind model (the `plugins:` map of a scenario):
plugins:
  wind:
    plugin: @NAME@
    params: {speed: 25 mph, from: 226 deg}
