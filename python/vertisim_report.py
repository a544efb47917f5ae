#!/usr/bin/python3
"""The report of a VertiSim++ study: report.md beside study.sqlite, from the database alone.

    /usr/bin/python3 python/vertisim_report.py STUDY_DIR

It sets the headline results of the paper this study reproduces beside ours, number by number
(docs/study.md explains each comparison), then one table per stage: clusters, plans with their
solver status, validation on the medoid days, resilience on the sample days, and the
wind-resilient fleet per distance: the smallest fleet whose plan flies at least the required
share of the sample days with zero spill, no safety event (an aircraft's battery empty, a
landing below the reserve) and no failed run -- or, where no plan does, why not.
Standard library only. Exit code 2 with one error line for a missing or unreadable database.
"""

import os
import sqlite3
import sys

PAPER = {
    "headwind_energy": "up to +43 %",
    "focus_durations": "25–43 min",
    "all_durations": "9–66 min",
    "round_trip": "up to ~70 mi",
    "variation_short": "12–33 %",
    "variation_mid": "14–27 %",
    "extra_long": "up to 6 aircraft",
}


def fail(message):
    print(f"vertisim_report: error: {message}", file=sys.stderr)
    sys.exit(2)


def study_keys(db):
    return {k: v for k, v in db.execute("SELECT key, value FROM study")}


def fmt_range(lo, hi, unit, digits=0):
    if lo is None or hi is None:
        return "n/a"
    return f"{lo:.{digits}f}–{hi:.{digits}f} {unit}"


def pct_range(values):
    values = [v for v in values if v is not None]
    if not values:
        return "n/a"
    return f"{min(values):.0f}–{max(values):.0f} %"


def headline(db, keys):
    """Our numbers for each of the paper's headline results."""
    out = {}
    usable = float(keys["battery_kwh"]) * (1.0 - float(keys["reserve_soc"]))
    focus = float(keys["focus_distance_mi"])
    distances = [r[0] for r in db.execute("SELECT distance_mi FROM distances ORDER BY distance_mi")]
    if not distances:
        return out, None
    focus_d = min(distances, key=lambda d: abs(d - focus))

    # Energy against the same flight in still air: the largest ratio of the period.
    row = db.execute(
        """SELECT MAX(f.energy_kwh / CASE f.direction WHEN 'AB' THEN d.still_air_energy_ab_kwh
                                                      ELSE d.still_air_energy_ba_kwh END),
                  f.distance_mi
           FROM flights f JOIN distances d ON d.distance_mi = f.distance_mi""").fetchone()
    out["headwind_energy"] = (
        f"up to +{100 * (row[0] - 1):.0f} % (largest ratio to still air, all flights)"
        if row[0] else "n/a")
    row = db.execute(
        """SELECT MAX(f.energy_kwh / CASE f.direction WHEN 'AB' THEN d.still_air_energy_ab_kwh
                                                      ELSE d.still_air_energy_ba_kwh END)
           FROM centroids f JOIN distances d ON d.distance_mi = f.distance_mi""").fetchone()
    if row[0]:
        out["headwind_energy"] += f"; up to +{100 * (row[0] - 1):.0f} % in a cluster centroid"

    lo, hi = db.execute("SELECT MIN(duration_s) / 60, MAX(duration_s) / 60 FROM centroids "
                        "WHERE distance_mi = ?", (focus_d,)).fetchone()
    out["focus_durations"] = fmt_range(lo, hi, "min") + f" (centroids, {focus_d:g} mi)"
    lo, hi = db.execute("SELECT MIN(duration_s) / 60, MAX(duration_s) / 60 FROM centroids").fetchone()
    flo, fhi = db.execute("SELECT MIN(duration_s) / 60, MAX(duration_s) / 60 FROM flights").fetchone()
    out["all_durations"] = (fmt_range(lo, hi, "min") + " (centroids); " +
                            fmt_range(flo, fhi, "min") + " (every flight)")

    # Round trip on one charge: A→B then B→A within the usable energy above the reserve.
    still = [d for (d, ab, ba) in db.execute(
        "SELECT distance_mi, still_air_energy_ab_kwh, still_air_energy_ba_kwh FROM distances")
        if ab + ba <= usable]
    # One grouped pass over the table: A→B + B→A of the same departure hour, per distance.
    trips = {}
    for d, trip in db.execute("SELECT distance_mi, SUM(energy_kwh) FROM flights "
                              "GROUP BY distance_mi, day, hour"):
        trips.setdefault(d, []).append(trip)
    median_ok = [d for d, t in trips.items() if sorted(t)[len(t) // 2] <= usable]
    out["round_trip"] = (
        f"up to {max(still):g} mi in still air" if still else "no distance in still air")
    out["round_trip"] += (f"; up to {max(median_ok):g} mi on the median hour of the period"
                          if median_ok else "")

    # Fleet-size variation across the clusters of a distance.
    fleets = {}
    for d, fleet in db.execute("SELECT distance_mi, fleet FROM plans WHERE fleet IS NOT NULL"):
        fleets.setdefault(d, []).append(fleet)
    variation = {d: 100.0 * (max(f) - min(f)) / min(f) for d, f in fleets.items() if min(f) > 0}
    out["variation_short"] = pct_range([v for d, v in variation.items() if d <= 40])
    out["variation_mid"] = pct_range([v for d, v in variation.items() if 50 <= d <= 100])
    extra = [max(f) - min(f) for d, f in fleets.items() if d > 100]
    out["extra_long"] = f"up to {max(extra)} aircraft" if extra else "n/a"
    return out, focus_d


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join("" if c is None else str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def share_text(keys):
    try:
        return f"{100 * float(keys['zero_spill_share']):g} %"
    except (KeyError, TypeError, ValueError):
        return "the required share"


def resilient_text(db, distance, row):
    """The resilient fleet of a distance, or why there is none and the best plan's days."""
    if row and row[0] is not None:
        return f"{row[0]} (plan of cluster {row[1]}, {100 * row[2]:.0f} % of days)"
    cause = row[3] if row and row[3] else "no plan reaches the share"
    # The best candidate as the study picks it: the highest share, then the smallest fleet.
    best = db.execute("SELECT fleet, plan_cluster, share FROM resilience WHERE distance_mi = ? "
                      "ORDER BY share DESC, fleet, plan_cluster LIMIT 1", (distance,)).fetchone()
    if best is None:
        return f"none: {cause}"
    return (f"none: {cause} (best: {best[0]}, plan of cluster {best[1]}, "
            f"{100 * best[2]:.0f} % of days)")


def report(db):
    keys = study_keys(db)
    ours, focus_d = headline(db, keys)
    lines = [f"# Study {keys.get('name', '')}", ""]
    if keys.get("description"):
        lines += [keys["description"], ""]
    lines += [
        f"Route {keys['origin_name']} ({keys['origin']}) → {keys['destination_name']} "
        f"({keys['destination']}) on the {float(keys['course_deg']):g}° course; wind "
        f"`{keys['wind']}` from {keys['period_start']} to {keys['period_end']} "
        f"({keys['days']} days, {keys['departures_per_day']} departures a day, "
        f"{keys['passengers_per_flight']} passengers); {keys['clusters']} day clusters "
        f"({keys['clusters_rule']}); plans on {float(keys['step_s']) / 60:g}-min steps and "
        f"{keys['soc_levels']} SoC levels; the demand of {keys['demand_day']} "
        f"({keys['passengers']} passengers); resilience on {keys['sample_days']} days.",
        "",
        "## The paper's headline results beside ours",
        "",
        table(["result", "paper", "this study"], [
            ["energy in headwinds", PAPER["headwind_energy"], ours.get("headwind_energy", "n/a")],
            [f"cluster flight durations at {focus_d:g} mi" if focus_d else "focus durations",
             PAPER["focus_durations"], ours.get("focus_durations", "n/a")],
            ["flight durations, all distances", PAPER["all_durations"],
             ours.get("all_durations", "n/a")],
            ["round trip on one charge", PAPER["round_trip"], ours.get("round_trip", "n/a")],
            ["fleet-size variation across clusters, ≤ 40 mi", PAPER["variation_short"],
             ours.get("variation_short", "n/a")],
            ["fleet-size variation across clusters, 50–100 mi", PAPER["variation_mid"],
             ours.get("variation_mid", "n/a")],
            ["extra aircraft across clusters, > 100 mi", PAPER["extra_long"],
             ours.get("extra_long", "n/a")],
        ]),
        "",
        "## Fleet per distance",
        "",
        "Fleet of each cluster's plan (status in brackets where not optimal), and the resilient "
        "fleet: the smallest plan fleet that flies at least "
        f"{share_text(keys)} of the sample days with zero spill, no safety event (an "
        "aircraft's battery ran empty, or an aircraft landed below the reserve) and no failed "
        "run. A day with spill, a day with a safety event and a failed run each count against "
        "the plan, and are counted apart (`resilience`: `spill_days`, `safety_days`, "
        "`failed_days`); where no plan reaches the share, the column says why, from the days of "
        "the best plan (`resilient_fleet.cause`).",
        "",
    ]
    clusters = int(keys["clusters"]) if keys.get("clusters") else 0
    rows = []
    for (d,) in db.execute("SELECT distance_mi FROM distances ORDER BY distance_mi"):
        cells = []
        for status, fleet, bound in db.execute(
                "SELECT status, fleet, best_bound FROM plans WHERE distance_mi = ? "
                "ORDER BY cluster", (d,)):
            if status == "optimal":
                cells.append(str(fleet))
            elif fleet is not None:
                lower = f", bound {bound:.3f}" if bound is not None else ""
                cells.append(f"{fleet} ({status}{lower})")
            else:
                cells.append(f"({status})")
        resilient_row = db.execute("SELECT fleet, plan_cluster, share, cause FROM resilient_fleet "
                                   "WHERE distance_mi = ?", (d,)).fetchone()
        rows.append([f"{d:g}"] + cells + [""] * (clusters - len(cells)) +
                    [resilient_text(db, d, resilient_row)])
    lines += [table(["mi"] + [f"c{c}" for c in range(clusters)] + ["resilient fleet"], rows), ""]

    lines += ["## Clusters", "",
              table(["mi", "cluster", "days", "share", "medoid day", "days with infeasible hours",
                     "mean energy A→B (kWh)", "mean energy B→A (kWh)"],
                    [[f"{d:g}", c, n, f"{100 * sh:.1f} %", md, inf, f"{ea:.1f} ± {sa:.1f}",
                      f"{eb:.1f} ± {sb:.1f}"]
                     for d, c, n, sh, md, inf, ea, sa, eb, sb in db.execute(
                         "SELECT distance_mi, cluster, days, share, medoid_day, infeasible_days, "
                         "mean_energy_ab_kwh, sd_energy_ab_kwh, mean_energy_ba_kwh, "
                         "sd_energy_ba_kwh FROM clusters ORDER BY distance_mi, cluster")]), ""]

    lines += ["## Validation: each plan flown on its cluster's medoid day", "",
              "Spill: passengers still waiting or on board at the end of the day; energy "
              "exhausted: aircraft whose battery ran empty; below reserve: landings below the "
              "reserve SoC; a failed run has no counts, only its error.", "",
              table(["mi", "cluster", "day", "fleet", "passengers", "spill", "energy exhausted",
                     "below reserve", "flights flown", "delay mean / p95 / max (s)", "error"],
                    [[f"{d:g}", c, day, fl, p, sp, ex, ri, f"{fo}/{fp}",
                      "" if dm is None else f"{dm:.0f} / {d95:.0f} / {dmx:.0f}", err]
                     for d, c, day, fl, p, sp, ex, ri, fp, fo, dm, d95, dmx, err in db.execute(
                         "SELECT distance_mi, cluster, day, fleet, passengers, spill, "
                         "energy_exhausted, reserve_intrusions, flights_planned, flights_flown, "
                         "delay_mean_s, delay_p95_s, delay_max_s, error FROM validations "
                         "ORDER BY distance_mi, cluster")]), ""]

    lines += ["## Resilience: each plan flown on the sample days", "",
              "Days of each kind (a day with spill can also have a safety event; a failed run "
              "has neither); clean: zero spill, no safety event, no failed run; share: clean "
              "days / days, the share the resilient fleet needs.", "",
              table(["mi", "cluster", "fleet", "days", "clean", "spill", "safety events",
                     "energy exhausted", "below reserve", "failed", "share"],
                    [[f"{d:g}", c, fl, n, clean, sp, sf, ex, rv, fd, f"{100 * sh:.0f} %"]
                     for d, c, fl, n, clean, sp, sf, ex, rv, fd, sh in db.execute(
                         "SELECT distance_mi, plan_cluster, fleet, days, clean_days, spill_days, "
                         "safety_days, exhausted_days, reserve_days, failed_days, share "
                         "FROM resilience ORDER BY distance_mi, plan_cluster")]), ""]
    failures = db.execute(
        "SELECT distance_mi, plan_cluster, COUNT(*), MIN(day), error FROM sample_runs "
        "WHERE error IS NOT NULL GROUP BY distance_mi, plan_cluster, error "
        "ORDER BY distance_mi, plan_cluster, error").fetchall()
    if failures:
        lines += ["Failed runs on the sample days (`sample_runs.error`):", "",
                  table(["mi", "cluster", "days", "first day", "error"],
                        [[f"{d:g}", c, n, first, err] for d, c, n, first, err in failures]), ""]

    has_replays = db.execute("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' "
                             "AND name = 'replays'").fetchone()[0]
    if has_replays:
        n, exact = db.execute("SELECT COUNT(*), COALESCE(SUM(exact), 0) FROM replays").fetchone()
        lines += ["## Replay: each plan in its own world", "",
                  f"{exact} of {n} plans replayed (`planning.replay`: the plan's flight times, "
                  "SoC use and sessions) were flown exactly as planned: every planned flight in "
                  "its step by its own aircraft, no recovery, no spill, no safety event.", ""]
        off = db.execute("SELECT distance_mi, cluster, fleet, flights_planned, flights_flown, "
                         "off_step, spill, swaps, recharges, energy_exhausted, error FROM replays "
                         "WHERE exact = 0 ORDER BY distance_mi, cluster").fetchall()
        if off:
            lines += [table(["mi", "cluster", "fleet", "planned", "flown", "off step", "spill",
                             "swaps", "recharges", "exhausted", "error"],
                            [[f"{r[0]:g}"] + ["" if v is None else v for v in r[1:]]
                             for r in off]), ""]

    statuses = db.execute("SELECT status, COUNT(*) FROM plans GROUP BY status ORDER BY status").fetchall()
    lines += ["## Plans", "",
              "Status counts: " + ", ".join(f"{s} {n}" for s, n in statuses) + ".", ""]
    problems = db.execute("SELECT distance_mi, cluster, status, message FROM plans "
                          "WHERE status NOT IN ('optimal') ORDER BY distance_mi, cluster").fetchall()
    if problems:
        lines += [table(["mi", "cluster", "status", "message"],
                        [[f"{d:g}", c, s, m] for d, c, s, m in problems]), ""]
    lines += ["The wall time of each stage is in `study-info.json` (the report holds only what the same "
              "study reproduces byte for byte).", ""]
    lines += ["## Figures", "",
              "Drawn by `python/vertisim_figures.py` from study.sqlite into figures/ "
              "(PNG and SVG; `vertisim study FILE --figures-only` redraws them):",
              ""]
    for stem in ("demand", "energy_clusters", "duration_clusters", "energy_by_cluster",
                 "charging_time", "fleet_heatmap", "elbow", "spill_matrix"):
        lines.append(f"![{stem}](figures/{stem}.png)")
    lines.append("")
    return "\n".join(lines)


def main(argv):
    if len(argv) != 2:
        fail("usage: vertisim_report.py STUDY_DIR")
    path = os.path.join(argv[1], "study.sqlite")
    if not os.path.exists(path):
        fail(f"no study database '{path}'")
    try:
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        text = report(db)
    except (sqlite3.Error, KeyError) as e:
        fail(f"cannot read '{path}': {e}")
    target = os.path.join(argv[1], "report.md")
    temporary = target + ".tmp"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(temporary, target)
    print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
