# The paper's two-vertiport route: Monterey (A) and a vertiport B 80 miles away on the 13Â° course.
# The paper's on-demand heuristic flies it: a trip leaves when 4 passengers wait for it or the
# first of them has waited 5 minutes (planning.max_wait); an aircraft that lacks the energy charges first; with none
# at the origin, one is repositioned. Change the distance or the wind from the command line, e.g.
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
      name: Monterey Bahía
      position: {lat: 36.587, lon: -121.843}
      fato_pads: 1
      parking_pads: 20
      chargers: 16
    - id: B
      name: Vertiport B
      from: {vertiport: A, course: 13 deg, distance: 80 mi}
      fato_pads: 1
      parking_pads: 20
      chargers: 16

fleet:
  size: 32          # enough for ADD 500 with 90 % charges on the tapering charger
  initial_soc: 100 %
  placement: {A: 16, B: 16}

# The fleet planner's grid: `vertisim plan`, and runs with dispatch.optimized (which size the fleet
# by the plan instead of `fleet`): the paper's 5-min steps and 32 levels of 2.5 %. This day's plan
# is proven optimal in about 40 s on two cores (docs/performance.md); for a quick look plan on 8
# levels of 10 % (about 4 s): --set planning.soc_levels=8
planning:
  step: 5 min
  soc_levels: 32
  max_wait: 5 min       # a trip leaves when 4 passengers wait or the first has waited this long:
                        # the planner's flight demand and dispatch.on_demand share this one rule
  limit_parking: true   # the plan keeps each vertiport within its parking pads

plugins:
  wind:
    plugin: wind.constant
    params: {speed: 25.5 mph, from: 226 deg}   # the paper's mean speed and predominant direction
  aircraft:
    plugin: aircraft.lift_cruise   # the paper's power model (aircraft.constant_power is the minimal one)
  charger:
    plugin: charger.cc_taper   # 350 kW x 0.9, constant to 20 % SoC, then tapering to 100 %
    params: {power: 350 kW, efficiency: 0.9, elbow_soc: 20 %}
  demand:
    plugin: demand.autoregressive   # hourly Poisson with the airport-bank profile
    params: {passengers_per_direction_per_day: 500, alpha: 0}
  dispatch:
    plugin: dispatch.on_demand   # the paper's heuristic (dispatch.first_available is the minimal one)
    params:
      charge_to: 90 %       # the taper makes the last 10 % slow (almost 2 h more to full)
      top_up_below: 60 %    # ready idle aircraft below this top up where a charger is free
      keep_ready: 1         # a top-up leaves at least one ready aircraft idle at the vertiport
      reposition: true
  planner:
    plugin: planner.fleet_milp   # the fleet-size and charging MILP on CBC/CLP
    params: {time_limit: 300 s}

outputs:
  dir: out/monterey-80mi
  sinks:
    - plugin: output.csv
    - plugin: output.json
    - plugin: output.sqlite
      params: {file: study.sqlite}
