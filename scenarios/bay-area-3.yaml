# Three of the five vertiports of scenarios/bay-area-5.yaml: San Francisco (SFO), San Jose (SJC)
# and Monterey (MRY), legs of 30, 55 and 80 miles, with the same sites, wind and demand on the
# six directions among them. The middle size of the planner's scaling table
# (docs/performance.md, "Fleet-size MILP").
#   vertisim plan scenarios/bay-area-3.yaml
name: bay-area-3
description: Three vertiports of the Bay Area and Monterey (SFO, SJC, MRY), demand on every pair.
seed: 2024
start: 2019-07-01T00:00:00Z
horizon: 24 h

network:
  vertiports:
    - id: SFO
      name: San Francisco International
      position: {lat: 37.6213, lon: -122.3790}
      fato_pads: 2
      parking_pads: 16
      chargers: 12
    - id: SJC
      name: San Jose Mineta International
      position: {lat: 37.3626, lon: -121.9291}
      fato_pads: 2
      parking_pads: 14
      chargers: 10
    - id: MRY
      name: Monterey Regional
      position: {lat: 36.5870, lon: -121.8430}
      fato_pads: 1
      parking_pads: 10
      chargers: 8

fleet:
  size: 20
  initial_soc: 100 %
  placement: {SFO: 8, SJC: 7, MRY: 5}

# 10-minute steps and 16 levels of 5 %: the planner proves this network's optimum in 9-19 s
# (docs/performance.md, "Fleet-size MILP", at network scale); 15-minute waits aggregate the
# thinner directions into flights.
planning:
  step: 10 min
  soc_levels: 16
  max_wait: 15 min      # the trip-formation wait: the planner's flight demand and dispatch.on_demand
  limit_parking: true

plugins:
  wind:
    plugin: wind.constant
    params: {speed: 15 mph, from: 290 deg}   # the summer sea breeze from the west-northwest
  aircraft:
    plugin: aircraft.lift_cruise
  charger:
    plugin: charger.cc_taper
    params: {power: 350 kW, efficiency: 0.9, elbow_soc: 20 %}
  demand:
    plugin: demand.autoregressive
    params:
      passengers_per_direction_per_day: 30
      alpha: 0
      directions:
        - {from: SFO, to: SJC, passengers_per_day: 90}
        - {from: SJC, to: SFO, passengers_per_day: 90}
        - {from: SFO, to: MRY, passengers_per_day: 70}
        - {from: MRY, to: SFO, passengers_per_day: 70}
        - {from: SJC, to: MRY, passengers_per_day: 50}
        - {from: MRY, to: SJC, passengers_per_day: 50}
  dispatch:
    plugin: dispatch.on_demand
    params:                 # trips leave after planning.max_wait (15 min), the one trip wait
      charge_to: 90 %
      top_up_below: 60 %
      keep_ready: 1
      reposition: true
  planner:
    plugin: planner.fleet_milp
    params: {time_limit: 300 s}

outputs:
  dir: out/bay-area-3
  sinks:
    - plugin: output.csv
    - plugin: output.json
