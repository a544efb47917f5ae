# A tiny study for the tests: two distances, 30 days of synthetic wind, two clusters, a coarse
# planning grid (15-min steps, 8 SoC levels). It runs end to end in well under a minute.
name: tiny-study
description: Two distances, thirty days, two clusters.
scenario: ../../scenarios/monterey.yaml
routes:
  origin: A
  destination: B
  course: 13 deg
  distances: [5 mi, 80 mi]   # 5 mi flies the truncated short-route profile
wind:
  plugin: wind.synthetic
  params: {years: 0.1, seed: 7}
period: {start: 2015-01-01, end: 2015-01-31}
departures: {step: 1 h, passengers: 4}
clustering: {clusters: 2, max_clusters: 6, restarts: 4, seed: 1}
# Each plan is proven optimal in about 1.3 s (1 s of CPU); the tests assert that status and
# compare databases, so the limit is lifted: a loaded machine makes a plan slower, never
# time-limited.
planning: {step: 15 min, soc_levels: 8, time_limit: 1e6 s}
demand: {day: 2019-01-01}
validation: {sample_days: 6, seed: 1, zero_spill_share: 95 %}
figures: {focus_distance: 80 mi}
jobs: 2
outputs: {dir: out/tiny-study}
