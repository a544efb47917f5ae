# The paper's heuristic against the optimizer-driven dispatch, replicated: three dispatch
# variants x three demand levels x ten seeds (90 runs), the same seeds for every variant.
#
#   vertisim sweep scenarios/sweep-dispatch.yaml            # locally, one process per run
#   vertisim sweep scenarios/sweep-dispatch.yaml --report   # out/sweep-dispatch/report/report.html
#   vertisim sweep scenarios/sweep-dispatch.yaml --backend slurm --wait   # on a Slurm cluster
#
# The heuristic runs take a few tens of milliseconds each; an optimized run plans its day first
# (8 SoC levels of 10 %, 5-min steps: most plans are proven optimal in 3-10 s on one core, a
# few take the planner's whole time limit and then fly the best plan found, which depends on
# the machine's speed). docs/sweep.md has the file format and the database.
name: sweep-dispatch
scenario: monterey.yaml
set:
  planning.soc_levels: 8
  plugins.planner.params.time_limit: 120 s
variants:
  on_demand: {}                                                # the paper's heuristic, as in monterey.yaml
  no_reposition: {plugins.dispatch.params.reposition: false}  # the heuristic without empty flights
  optimized: {plugins.dispatch.plugin: dispatch.optimized}    # flies the fleet-size MILP's plan
baseline: on_demand
grid:
  plugins.demand.params.passengers_per_direction_per_day: [300, 500, 700]
replications: 10
first_seed: 1
metrics:
  - passengers.wait_s.mean
  - passengers.wait_s.p95
  - passengers.unserved
  - fleet.size
  - flights.flown
  - flights.empty
  - energy.charged_kwh
  - aircraft.utilization
output: out/sweep-dispatch
slurm:
  shards: 10
  time: "00:30:00"
  cpus_per_task: 1
  mem: 1G
