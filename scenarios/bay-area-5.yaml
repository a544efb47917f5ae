# A five-vertiport regional network around the San Francisco Bay and Monterey: the airports of
# San Francisco (SFO), San Jose (SJC), Livermore (LVK) and Monterey (MRY), and a vertiport on the
# Santa Cruz waterfront. The ten legs are 24 to 80 miles long (great circle); passengers travel
# on all 20 directions, most of them to and from the two big airports. Santa Cruz is the small
# site: 6 parking pads and 3 chargers, which bind in the plan; Livermore has 4 chargers.
#   vertisim plan scenarios/bay-area-5.yaml                       # 8 levels, 15-min steps
#   vertisim run  scenarios/bay-area-5.yaml --set plugins.dispatch.plugin=dispatch.optimized \
#                 --set 'plugins.dispatch.params={}'               # fly the plan
name: bay-area-5
description: Five vertiports of the Bay Area and Monterey, demand on every pair, prevailing wind.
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
    - id: LVK
      name: Livermore Municipal
      position: {lat: 37.6934, lon: -121.8204}
      fato_pads: 1
      parking_pads: 8
      chargers: 4
    - id: SCZ
      name: Santa Cruz waterfront
      position: {lat: 36.9641, lon: -122.0180}
      fato_pads: 1
      parking_pads: 6
      chargers: 3
    - id: MRY
      name: Monterey Regional
      position: {lat: 36.5870, lon: -121.8430}
      fato_pads: 1
      parking_pads: 10
      chargers: 8

fleet:
  size: 30
  initial_soc: 100 %
  placement: {SFO: 9, SJC: 8, LVK: 4, SCZ: 3, MRY: 6}

# 15-minute steps and 8 levels of 10 %: the finest grid on which the planner proves this
# network's optimum (36 aircraft in about 45 s; docs/performance.md, "Fleet-size MILP", at network
# scale); 15-minute waits aggregate the thinner directions into flights.
planning:
  step: 15 min
  soc_levels: 8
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
        - {from: SFO, to: SCZ, passengers_per_day: 50}
        - {from: SCZ, to: SFO, passengers_per_day: 50}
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
  dir: out/bay-area-5
  sinks:
    - plugin: output.csv
    - plugin: output.json
