# Select @NAME@ as the scenario's aircraft model (the `plugins:` map of a scenario):
plugins:
  aircraft:
    plugin: @NAME@
    params: {battery: 160 kWh, seats: 4, hover_power: 500 kW, cruise_power: 150 kW}
