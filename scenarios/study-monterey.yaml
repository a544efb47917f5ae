# The paper's wind-resilience study (docs/study.md): the Monterey route at 20..150 miles on the
# 13° course, five years of hourly wind with the RAP statistics (2015-2019, 1500 ft AGL), the
# days clustered into 8 wind-day types per distance, one optimal fleet plan per (distance,
# cluster) on the paper's 5-min steps and 32 SoC levels, each plan flown on real days.
#   vertisim study scenarios/study-monterey.yaml
#   vertisim study scenarios/study-monterey.yaml --set planning.soc_levels=8   # about 3 min
#   vertisim study scenarios/study-monterey.yaml --figures-only                # redraw
name: study-monterey
description: Fleet size, energy and charging of the Monterey route under five years of wind.
scenario: monterey.yaml   # network, aircraft, charger, demand, operations (its wind is replaced)

routes:
  origin: A
  destination: B
  course: 13 deg
  distances: {from: 20 mi, to: 150 mi, step: 10 mi}

# Any wind plugin block: wind.gridded (CSV) and wind.grib2 (RAP GRIB2 folders) work unchanged.
# Time 0 of the wind is the period's start.
wind:
  plugin: wind.synthetic
  params:
    mean_speed: 25.5 mph
    speed_std: 15.5 mph
    direction: 226 deg
    direction_std: 98 deg
    years: 5

period: {start: 2015-01-01, end: 2020-01-01}
departures: {step: 1 h, passengers: 4}

clustering:
  clusters: 8          # the paper's choice; `auto` takes the smallest k reaching the threshold
  max_clusters: 12     # the elbow table's range
  threshold: 70 %
  restarts: 10
  seed: 1

planning:
  step: 5 min
  soc_levels: 32
  time_limit: 300 s

demand: {day: 2019-01-01}   # the paper's fixed realisation (ADD 500, alpha 0)

validation:
  sample_days: 100          # days each plan is flown on (0: every day of the period)
  seed: 1
  zero_spill_share: 95 %    # a fleet is wind-resilient when this share of days is clean (no spill, no safety event)

figures: {focus_distance: 80 mi}
jobs: 0                     # planner processes at a time (0: every core)
outputs: {dir: out/study-monterey}
