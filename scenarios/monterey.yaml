# The paper's two-vertiport route: Monterey (A) and a vertiport B 80 miles away on the 13° course.
# Change the distance or the wind from the command line, e.g.
#   vertisim run scenarios/monterey.yaml --set network.vertiports.1.from.distance="120 mi"
#   vertisim run scenarios/monterey.yaml --set plugins.wind.params.speed="40 mph"
name: monterey-80mi
description: Two vertiports 80 miles apart, 500 passengers per direction per day, prevailing wind.
seed: 2015
start: 2019-07-01T00:00:00Z
horizon: 24 h

network:
  vertiports:
    - id: A
      name: Monterey
      position: {lat: 36.587, lon: -121.843}
      fato_pads: 1
      parking_pads: 12
      chargers: 12
    - id: B
      name: Vertiport B
      from: {vertiport: A, course: 13 deg, distance: 80 mi}
      fato_pads: 1
      parking_pads: 12
      chargers: 12

fleet:
  size: 24
  initial_soc: 100 %
  placement: {A: 12, B: 12}

plugins:
  wind:
    plugin: wind.constant
    params: {speed: 25.5 mph, from: 226 deg}   # the paper's mean speed and predominant direction
  aircraft:
    plugin: aircraft.lift_cruise   # the paper's power model (aircraft.constant_power is the minimal one)
  charger:
    plugin: charger.constant_rate
    params: {power: 350 kW, efficiency: 0.9}
  demand:
    plugin: demand.poisson
    params: {passengers_per_day: 500}
  dispatch:
    plugin: dispatch.first_available

outputs:
  dir: out/monterey-80mi
  sinks:
    - plugin: output.csv
    - plugin: output.json
