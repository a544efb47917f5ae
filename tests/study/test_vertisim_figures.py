#!/usr/bin/python3
"""Tests python/vertisim_figures.py on small synthetic study databases.

    /usr/bin/python3 tests/study/test_vertisim_figures.py      (or -m unittest from here)

`make_study_db(path, ...)` writes a database with the schema `vertisim study` writes; with
the real sizes (14 distances, 1826 days, 8 clusters) it also serves for timing draw_all.
"""

import datetime
import math
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
MODULE_DIR = os.path.normpath(os.path.join(HERE, "..", "..", "python"))
sys.path.insert(0, MODULE_DIR)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

import vertisim_figures  # noqa: E402

SCHEMA = """
CREATE TABLE study(key TEXT PRIMARY KEY, value TEXT);
CREATE TABLE distances(distance_mi REAL PRIMARY KEY, distance_m REAL, flights_key TEXT,
                       still_air_energy_ab_kwh REAL, still_air_energy_ba_kwh REAL);
CREATE TABLE flights(distance_mi REAL, direction TEXT, day TEXT, hour INTEGER, duration_s REAL,
                     energy_kwh REAL, soc_used REAL, below_reserve INTEGER, rta_fallbacks INTEGER);
CREATE TABLE days(distance_mi REAL, day TEXT, cluster INTEGER, infeasible_hours INTEGER);
CREATE TABLE clusters(distance_mi REAL, cluster INTEGER, days INTEGER, share REAL,
                      medoid_day TEXT, infeasible_days INTEGER,
                      mean_duration_ab_s REAL, mean_duration_ba_s REAL,
                      mean_energy_ab_kwh REAL, sd_energy_ab_kwh REAL,
                      mean_energy_ba_kwh REAL, sd_energy_ba_kwh REAL);
CREATE TABLE centroids(distance_mi REAL, cluster INTEGER, direction TEXT, hour INTEGER,
                       duration_s REAL, energy_kwh REAL);
CREATE TABLE elbow(distance_mi REAL, clusters INTEGER, explained REAL, within_ss REAL);
CREATE TABLE demand(origin TEXT, destination TEXT, step INTEGER, start_s REAL, flights INTEGER);
CREATE TABLE plans(distance_mi REAL, cluster INTEGER, status TEXT, fleet INTEGER,
                   objective REAL, best_bound REAL, relative_gap REAL,
                   rows INTEGER, columns INTEGER, flights INTEGER, charges INTEGER,
                   charge_time_origin_s REAL, charge_time_destination_s REAL, message TEXT);
CREATE TABLE validations(distance_mi REAL, cluster INTEGER, day TEXT, fleet INTEGER,
                         passengers INTEGER, spill INTEGER, energy_exhausted INTEGER,
                         reserve_intrusions INTEGER, flights_planned INTEGER,
                         flights_flown INTEGER, delay_mean_s REAL, delay_p95_s REAL,
                         delay_max_s REAL, energy_kwh REAL, min_landing_soc REAL,
                         diversions INTEGER, ground_delays INTEGER, ground_delay_s REAL,
                         min_energy_priorities INTEGER, error TEXT);
CREATE TABLE cross(distance_mi REAL, plan_cluster INTEGER, day_cluster INTEGER, day TEXT,
                   passengers INTEGER, spill INTEGER, energy_exhausted INTEGER,
                   reserve_intrusions INTEGER, error TEXT);
CREATE TABLE sample_runs(distance_mi REAL, plan_cluster INTEGER, day TEXT, passengers INTEGER,
                         spill INTEGER, energy_exhausted INTEGER, reserve_intrusions INTEGER,
                         min_landing_soc REAL, diversions INTEGER, ground_delays INTEGER,
                         error TEXT);
CREATE TABLE resilience(distance_mi REAL, plan_cluster INTEGER, fleet INTEGER, days INTEGER,
                        zero_spill_days INTEGER, share REAL, failed_days INTEGER,
                        spill_days INTEGER, safety_days INTEGER, exhausted_days INTEGER,
                        reserve_days INTEGER, clean_days INTEGER);
CREATE TABLE resilient_fleet(distance_mi REAL, fleet INTEGER, plan_cluster INTEGER,
                             share REAL, sample_days INTEGER, cause TEXT);
CREATE TABLE stages(stage TEXT, seconds REAL, detail TEXT);
"""

EXPECTED = ["demand", "energy_clusters", "duration_clusters", "energy_by_cluster",
            "charging_time", "fleet_heatmap", "elbow", "spill_matrix"]


FAILED_RUN = "audit: aircraft 3's SoC fell below zero"


def make_study_db(path, distances=(40.0, 80.0, 120.0), days=30, clusters=3, seed=7,
                  infeasible=((120.0, 2),), time_limit=((80.0, 1),), failed_cross=((80.0, 0, 2),),
                  safety_cross=((40.0, 1, 0),), empty=()):
    """Writes a plausible synthetic study database; `empty` names tables left empty.

    infeasible / time_limit: (distance, cluster) cells without a plan; failed_cross: (distance,
    plan cluster, day cluster) runs of the cross-evaluation that failed (spill NULL, error set);
    safety_cross: runs with an aircraft whose battery ran empty. The largest distance has no
    resilient fleet: its cause is the best plan's days (resilient_fleet.cause)."""
    rng = random.Random(seed)
    nrng = np.random.default_rng(seed)
    db = sqlite3.connect(path)
    db.executescript(SCHEMA)
    start = datetime.date(2015, 1, 1)
    day_names = [(start + datetime.timedelta(d)).isoformat() for d in range(days)]
    focus = distances[len(distances) // 2]
    keys = dict(name="synthetic", origin="A", destination="B", origin_name="Monterey",
                destination_name="San Jose", course_deg="13", period_start=day_names[0],
                period_end=(start + datetime.timedelta(days)).isoformat(), days=str(days),
                clusters=str(clusters), focus_distance_mi=str(focus + 1.0), soc_levels="32",
                step_s="300", explained_threshold="0.7", zero_spill_share="0.95",
                battery_kwh="200", reserve_soc="0.2", wind="wind.synthetic@1 {}",
                departures_per_day="24", passengers_per_flight="4", clusters_rule="fixed",
                demand_day="2019-01-01", passengers="1006", sample_days="100")
    db.executemany("INSERT INTO study VALUES (?, ?)", keys.items())

    def put(table, rows):
        if table not in empty:
            rows = list(rows)
            if rows:
                marks = ",".join("?" * len(rows[0]))
                db.executemany(f"INSERT INTO {table} VALUES ({marks})", rows)

    steps = 288
    demand = []
    for o, d, phase in (("A", "B", 8.0), ("B", "A", 17.0)):
        for st in range(steps):
            h = st * 300 / 3600.0
            rate = 0.3 + 2.5 * math.exp(-((h - phase) / 2.0) ** 2)
            demand.append((o, d, st, st * 300.0, int(nrng.poisson(rate))))
    put("demand", demand)
    hours = np.arange(24)
    for dist in distances:
        put("distances", [(dist, dist * 1609.344, f"flights-{dist:g}", base_energy(dist),
                           base_energy(dist))])
        labels = nrng.integers(0, clusters, days)
        labels[:clusters] = np.arange(clusters)  # every cluster has members
        # cluster c: wind strength (headwind A->B positive), shifts energies and durations
        wind = {c: (c - (clusters - 1) / 2.0) * 12.0 for c in range(clusters)}
        base_t = dist / 150.0 * 3600.0 + 300.0
        base_e = dist * 0.9 + 15.0
        per = {}
        flights = []
        for di, day in enumerate(day_names):
            c = int(labels[di])
            diurnal = 1.0 + 0.3 * np.sin((hours - 14) / 24.0 * 2 * np.pi)
            for direction, sign in (("AB", 1.0), ("BA", -1.0)):
                w = sign * wind[c] * diurnal + nrng.normal(0, 3.0, 24)
                t = base_t * (1.0 + w / 150.0)
                e = base_e * (1.0 + w / 120.0)
                per.setdefault((c, direction), []).append((t, e))
                soc = e / 160.0
                for h in range(24):
                    flights.append((dist, direction, day, h, float(t[h]), float(e[h]),
                                    float(soc[h]), int(soc[h] > 0.8), 0))
        put("flights", flights)
        put("days", [(dist, day, int(labels[i]), 0) for i, day in enumerate(day_names)])
        crow, cent = [], []
        for c in range(clusters):
            members = np.flatnonzero(labels == c)
            ab, ba = np.array(per[(c, "AB")]), np.array(per[(c, "BA")])
            crow.append((dist, c, len(members), len(members) / days, day_names[members[0]], 0,
                         ab[:, 0].mean(), ba[:, 0].mean(), ab[:, 1].mean(), ab[:, 1].std(),
                         ba[:, 1].mean(), ba[:, 1].std()))
            for direction, arr in (("AB", ab), ("BA", ba)):
                for h in range(24):
                    cent.append((dist, c, direction, h, arr[:, 0, h].mean(), arr[:, 1, h].mean()))
        put("clusters", crow)
        put("centroids", cent)
        put("elbow", [(dist, k, (1.0 - math.exp(-0.35 * (k - 1))) * (0.9 + dist / 2000.0),
                       1000.0 * math.exp(-0.35 * (k - 1))) for k in range(1, 13)])
        plans, vals, cross, resil, samples = [], [], [], [], []
        last = dist == max(distances)
        for c in range(clusters):
            fleet = 6 + int(dist / 40) + c
            status = "optimal"
            if (dist, c) in infeasible:
                status, fleet = "infeasible", None
            elif (dist, c) in time_limit:
                status = "time_limit"
            charge = (None, None) if fleet is None else (
                3600.0 * (2 + dist / 40 + rng.random()), 3600.0 * (1.5 + dist / 60 + rng.random()))
            plans.append((dist, c, status, fleet, fleet, fleet and fleet - 0.5, 0.02, 5000,
                          8000, 0 if fleet is None else 480, 0 if fleet is None else 200,
                          charge[0], charge[1], "" if fleet else "no plan"))
            if fleet is not None:
                vals.append((dist, c, crow[c][4], fleet, 1006, rng.randint(0, 20), 0, 0, 480,
                             478, 30.0, 120.0, 600.0, 12000.0, 0.31, 0, 2, 240.0, 0, None))
                # sample days: zero spill + spill + failed = 100; clean = zero spill - safety
                failed, safety = (2, 1) if last else (0, 0)
                zero = rng.randint(80, 93 if last else 100) - failed  # last: none reaches 95 %
                clean = zero - safety
                resil.append((dist, c, fleet, 100, zero, clean / 100.0, failed,
                               100 - zero - failed, safety, safety, 0, clean))
                for k in range(failed):
                    samples.append((dist, c, day_names[k], 1006, None, None, None, None, None,
                                    None, FAILED_RUN))
            for dc in range(clusters):
                if fleet is None:
                    continue
                if (dist, c, dc) in failed_cross:
                    cross.append((dist, c, dc, crow[dc][4], 1006, None, None, None, FAILED_RUN))
                else:
                    cross.append((dist, c, dc, crow[dc][4], 1006,
                                  0 if dc == c else rng.randint(0, 150),
                                  int((dist, c, dc) in safety_cross), 0, None))
        put("plans", plans)
        put("validations", vals)
        put("cross", cross)
        put("resilience", resil)
        put("sample_runs", samples)
        ok = [r for r in resil if r[5] >= 0.95]  # the smallest fleet reaching 95 % clean days
        if ok and not last:
            best = min(ok, key=lambda r: (r[2], r[1]))
            put("resilient_fleet", [(dist, best[2], best[1], best[5], 100, None)])
        else:
            put("resilient_fleet", [(dist, None, None, None, 100, resilient_cause(resil))])
    put("stages", [("flights", 12.0, ""), ("plans", 300.0, "")])
    db.commit()
    db.close()


def base_energy(dist):
    return dist * 0.9 + 15.0


def resilient_cause(resil):
    """resilient_fleet.cause as the study writes it (core/study/resilience.cpp), from the best
    plan's days (highest share, then smallest fleet)."""
    if not resil:
        return "no plan (infeasible cells)"
    best = min(resil, key=lambda r: (-r[5], r[2], r[1]))
    days, failed, spill, safety = best[3], best[6], best[7], best[8]
    parts = []
    for n, what in ((spill, "spill"), (safety, "safety events"), (failed, "failed runs")):
        if n:
            parts.append(f"{what} on {n}" + (f" of {days} days" if not parts else
                                              (" day" if n == 1 else " days")))
    return "; ".join(parts)


def png_is_drawn(path):
    img = matplotlib.image.imread(path)
    flat = img.reshape(-1, img.shape[-1])
    sample = flat[:: max(1, len(flat) // 20000)]
    return float(img.var()) > 0.0 and len(np.unique(sample, axis=0)) > 1


class FiguresTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="vertisim-figures-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def read_all(self, folder):
        out = {}
        for name in sorted(os.listdir(folder)):
            with open(os.path.join(folder, name), "rb") as f:
                out[name] = f.read()
        return out

    def test_draws_every_figure_deterministically(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"))
        written = vertisim_figures.draw_all(self.dir)
        folder = os.path.join(self.dir, "figures")
        expected = [os.path.join(folder, f"{n}.{e}") for n in EXPECTED for e in ("png", "svg")]
        self.assertEqual(sorted(written), sorted(expected))
        self.assertEqual(sorted(os.listdir(folder)), sorted(os.path.basename(p) for p in expected),
                         "no temporary files left behind")
        for name in EXPECTED:
            png = os.path.join(folder, f"{name}.png")
            self.assertTrue(png_is_drawn(png), f"{name}.png is blank")
            with open(os.path.join(folder, f"{name}.svg"), encoding="utf-8") as f:
                svg = f.read()
            self.assertIn("<svg", svg)
            self.assertNotIn("<dc:date>", svg)
        first = self.read_all(folder)
        vertisim_figures.draw_all(self.dir, jobs=1)  # in this process, rather than in several
        second = self.read_all(folder)
        self.assertEqual(sorted(first), sorted(second))
        for name in first:
            self.assertEqual(first[name], second[name], f"{name} differs between two runs")
        with open(os.path.join(folder, "fleet_heatmap.svg"), encoding="utf-8") as f:
            svg = f.read()  # matplotlib writes each text as a comment next to its glyphs
        self.assertIn("infeasible", svg)
        self.assertIn("time limit", svg)
        self.assertIn("resilient", svg)

    def test_only_and_formats(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"), distances=(20.0, 50.0))
        out = vertisim_figures.draw_all(self.dir, only=["elbow", "demand"], formats=["png"])
        self.assertEqual([os.path.basename(p) for p in out], ["elbow.png", "demand.png"])
        with self.assertRaises(vertisim_figures.FiguresError):
            vertisim_figures.draw_all(self.dir, only=["nonsense"])

    def test_empty_tables_draw_no_data(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"), distances=(30.0, 60.0),
                      empty=("plans", "cross", "elbow", "resilient_fleet", "demand",
                             "centroids", "clusters", "days", "flights"))
        written = vertisim_figures.draw_all(self.dir)
        self.assertEqual(len(written), 2 * len(EXPECTED))
        for path in written:
            if path.endswith(".png"):
                self.assertTrue(png_is_drawn(path), path)

    def run_cli(self, *args):
        return subprocess.run([sys.executable, os.path.join(MODULE_DIR, "vertisim_figures.py"),
                               *args], capture_output=True, text=True, timeout=120)

    def test_cli_writes_and_prints(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"), distances=(40.0, 80.0))
        r = self.run_cli(self.dir, "--only", "fleet_heatmap", "spill_matrix", "--formats", "svg")
        self.assertEqual(r.returncode, 0, r.stderr)
        lines = r.stdout.splitlines()
        self.assertEqual([os.path.basename(x) for x in lines],
                         ["fleet_heatmap.svg", "spill_matrix.svg"])
        for line in lines:
            self.assertTrue(os.path.isfile(line))

    def test_missing_database_exits_2(self):
        r = self.run_cli(os.path.join(self.dir, "nowhere"))
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stdout, "")
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
        self.assertTrue(r.stderr.startswith("vertisim_figures: error: "), r.stderr)
        self.assertIn("study.sqlite", r.stderr)

    def test_invalid_database_exits_2(self):
        with open(os.path.join(self.dir, "study.sqlite"), "wb") as f:
            f.write(b"this is not a database at all" * 100)
        r = self.run_cli(self.dir)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
        self.assertTrue(r.stderr.startswith("vertisim_figures: error: "), r.stderr)

    def test_missing_table_exits_2(self):
        path = os.path.join(self.dir, "study.sqlite")
        make_study_db(path, distances=(40.0,), days=10)
        db = sqlite3.connect(path)
        db.execute("DROP TABLE cross")
        db.commit()
        db.close()
        r = self.run_cli(self.dir)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(len(r.stderr.splitlines()), 1, r.stderr)
        self.assertTrue(r.stderr.startswith("vertisim_figures: error: "), r.stderr)
        self.assertIn("cross", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "figures")),
                         "nothing is drawn when a table is missing")

    def test_missing_column_exits_2(self):
        path = os.path.join(self.dir, "study.sqlite")
        make_study_db(path, distances=(40.0,), days=10)
        db = sqlite3.connect(path)
        db.execute("ALTER TABLE elbow RENAME COLUMN explained TO explained_share")
        db.commit()
        db.close()
        r = self.run_cli(self.dir)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr.strip(),
                         f"vertisim_figures: error: {path}: table elbow has no column explained")
        self.assertEqual(self.run_cli(self.dir, "--only", "demand").returncode, 0)

    def test_spill_matrix_draws_failed_runs_and_missing_plans_as_such(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"), distances=(40.0, 80.0, 120.0, 150.0),
                      infeasible=((120.0, 2), (150.0, 0), (150.0, 1), (150.0, 2)))
        study = vertisim_figures.Study(self.dir)
        try:
            panels = vertisim_figures.spill_matrix_cells(study)
        finally:
            study.close()
        self.assertEqual(sorted(panels), [40.0, 80.0, 120.0, 150.0],
                         "a distance without any plan still has its panel")
        pcs, dcs, cells = panels[80.0]
        failed = cells[(0, 2)]  # the run failed: spill NULL in `cross`
        self.assertEqual(failed.kind, "failed")
        self.assertIsNone(failed.value, "a failed run has no spill share, not 0 %")
        self.assertEqual(failed.label, "failed")
        self.assertEqual(cells[(0, 0)].kind, "spill")
        self.assertEqual(cells[(0, 0)].value, 0.0)  # a real zero stays a zero
        # The infeasible plan of cluster 2 at 120 mi: "no plan" on every medoid day.
        _, dcs120, cells120 = panels[120.0]
        self.assertEqual([cells120[(2, dc)].kind for dc in dcs120], ["no plan"] * len(dcs120))
        self.assertTrue(all(c.value is None for c in cells120.values() if c.kind != "spill"))
        _, _, cells150 = panels[150.0]
        self.assertEqual({c.kind for c in cells150.values()}, {"no plan"})
        self.assertTrue(cells[(0, 2)].kind != "spill" and panels[40.0][2][(1, 0)].safety)
        out = vertisim_figures.draw_all(self.dir, only=["spill_matrix"], formats=["svg"])
        with open(out[0], encoding="utf-8") as f:
            svg = f.read()
        for text in ("failed run (no spill known)", "no plan for the cluster", "safety event",
                     "150 mi"):
            self.assertIn(text, svg)

    def test_heatmap_names_why_no_fleet_is_resilient(self):
        label = vertisim_figures.resilient_label
        self.assertEqual(label(14, 2, 0.97, None), ("14", "plan 2 · 97 %"))
        self.assertEqual(label(None, None, None, None), ("none", None))
        main, sub = label(None, None, None, "spill on 12 of 100 days; failed runs on 2 days")
        self.assertIsNone(main)
        self.assertEqual(sub, "spill on 12 of 100 days\nfailed runs on 2 days")
        path = os.path.join(self.dir, "study.sqlite")
        make_study_db(path, distances=(40.0, 80.0, 120.0, 150.0),
                      infeasible=((150.0, 0), (150.0, 1), (150.0, 2)))
        db = sqlite3.connect(path)
        causes = dict(db.execute("SELECT distance_mi, cause FROM resilient_fleet "
                                 "WHERE fleet IS NULL"))
        db.close()
        self.assertEqual(causes[150.0], "no plan (infeasible cells)")
        make_study_db(path + ".2", distances=(40.0, 80.0, 120.0))
        os.replace(path + ".2", path)
        db = sqlite3.connect(path)
        cause = db.execute("SELECT cause FROM resilient_fleet WHERE fleet IS NULL "
                           "AND distance_mi = 120").fetchone()[0]
        db.close()
        self.assertRegex(cause, r"^spill on \d+ of 100 days; safety events on 1 day; "
                                r"failed runs on 2 days$")
        out = vertisim_figures.draw_all(self.dir, only=["fleet_heatmap"], formats=["svg"])
        with open(out[0], encoding="utf-8") as f:
            svg = f.read()
        for line in label(None, None, None, cause)[1].split("\n"):
            self.assertIn(line, svg)
        self.assertIn("no safety event and no failed run", svg)

    def test_report_states_the_rule_and_the_cause(self):
        make_study_db(os.path.join(self.dir, "study.sqlite"))
        r = subprocess.run([sys.executable, os.path.join(MODULE_DIR, "vertisim_report.py"),
                            self.dir], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.dir, "report.md"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("with zero spill, no safety event", text)
        self.assertIn("no failed run", text)
        db = sqlite3.connect(os.path.join(self.dir, "study.sqlite"))
        cause = db.execute("SELECT cause FROM resilient_fleet WHERE fleet IS NULL "
                           "AND distance_mi = 120").fetchone()[0]
        db.close()
        self.assertIn(f"none: {cause} (best: ", text)
        self.assertIn(FAILED_RUN, text, "the sample days' failed runs are listed with their error")
        self.assertIn("## Resilience: each plan flown on the sample days", text)

    def test_import_leaves_rcparams_alone(self):
        self.assertNotEqual(matplotlib.rcParams["svg.hashsalt"], "vertisim")


if __name__ == "__main__":
    unittest.main()
