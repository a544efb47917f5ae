#!/usr/bin/python3
"""Figures of a `vertisim study`: reads STUDY_DIR/study.sqlite, writes STUDY_DIR/figures/.

    /usr/bin/python3 python/vertisim_figures.py STUDY_DIR [--only NAME ...] [--formats png,svg]

or, from Python, ``vertisim_figures.draw_all(study_dir)`` (returns the paths written).

Every figure is written as PNG (150 dpi) and SVG, atomically (``NAME.tmp.EXT`` then
os.replace), and byte-identical for the same database; one line per file on stdout. Figures
are drawn by up to one process per core (--jobs N). A figure whose data is empty is drawn
with a "no data" note. A missing or invalid database, or a missing table or column (READS
lists the columns each figure reads; all are checked before anything is drawn), is an error:
one line `vertisim_figures: error: ...` on stderr, exit status 2.

Figures (file stem: content -- tables read):

  demand             flight demand per planning step, both directions, vs hour of day
                     -- demand, study
  energy_clusters    focus distance: energy (kWh) vs departure hour, A->B and B->A; every
                     day as a thin line in its cluster's colour, centroids thick
                     -- study, distances, days, flights (focus distance only), centroids, clusters
  duration_clusters  the same for flight duration (min) -- same tables
  energy_by_cluster  mean energy per cluster and distance with standard-deviation bars,
                     A->B and B->A -- clusters, study
  charging_time      mean total charging time per plan (h) at A and at B per distance, over
                     the plans that have a fleet, min-max bars -- plans, study
  fleet_heatmap      fleet per distance x cluster (status marked), plus the resilient fleet,
                     or why there is none (resilient_fleet.cause) -- plans, resilient_fleet,
                     study
  elbow              explained variation (%) vs number of clusters, one line per distance
                     -- elbow, study
  spill_matrix       per distance: spill share of the plan of cluster i flown on the medoid
                     day of cluster j; a failed run and a cluster without a plan are drawn
                     as such (hatched, labelled, in the legend), never as 0 %, and a run with
                     a safety event is outlined -- cross, plans

Cluster c has the colour tab10[c mod 10] in every figure.

Sweeps (docs/sweep.md) -- the figures of `vertisim sweep --report`:

    /usr/bin/python3 python/vertisim_figures.py --sweep DB_OR_DIR OUT_DIR
                     [--statistics FILE] [--formats png,svg]

or ``vertisim_figures.draw_sweep(db_or_dir, out_dir, statistics=None)``. DB_OR_DIR is the
sweep's sweep.sqlite or the folder that holds it (read only, through the documented schema:
sweep, variants, axes, cells, cell_values, runs, metrics); the means and their 95 % intervals
are not computed here but read from the report's statistics.csv (--statistics; default
OUT_DIR/../statistics.csv, written by core/sweep/sweep_report.cpp before it runs this), whose
metrics are the ones drawn, in its order. Two figures per metric M (characters other than
letters, digits, '.', '_' and '-' in M as '_'), the same files, atomicity, determinism and
error handling as the study's:

  mean_M   mean ± 95 % CI per variant (one line each, error bars) across the first grid
           axis, one panel per combination of the other axes; without a grid, a bar per
           variant (grouped by cell)
  seeds_M  the distribution over the seeds: one panel per cell, per variant a box and each
           ok run's value as a point

Variant v (in the order of the variants table) has the colour tab10[v mod 10].
"""

import argparse
import concurrent.futures
import csv
import json
import math
import multiprocessing
import os
import pathlib
import sqlite3
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import colors as mcolors  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

DPI = 150
FORMATS = ("png", "svg")
SAVE_METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}
EXPLAINED_THRESHOLD = 0.70  # the elbow's dashed line unless the study has explained_threshold

STYLE = {  # in effect while a figure is made and saved (the caller's rcParams are untouched)
    "svg.hashsalt": "vertisim",
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "hatch.linewidth": 0.6,
}


class FiguresError(Exception):
    """The database cannot be read: missing file, not SQLite, missing table or column."""


# ----------------------------------------------------------------------------------------
# Helpers


CLUSTER_COLORS = matplotlib.colormaps["tab10"].colors


def cluster_color(cluster):
    return CLUSTER_COLORS[int(cluster) % len(CLUSTER_COLORS)]


def no_data(ax, what="no data", clear_y=True):
    """Marks an empty panel (clear_y=False keeps the y ticks a sharing panel still uses)."""
    ax.text(0.5, 0.5, what, transform=ax.transAxes, ha="center", va="center",
            fontsize=11, color="0.4", style="italic")
    ax.set_xticks([])
    if clear_y:
        ax.set_yticks([])
    ax.grid(False)


def nan_floats(values):
    """A float array from a sequence that may hold None (NULL) -> NaN."""
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def fmt_mi(d):
    return f"{d:g} mi"


def text_color_on(rgba):
    r, g, b = rgba[:3]
    return "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.55 else "white"


class Study:
    """The open database and the `study` key/value table."""

    def __init__(self, study_dir):
        self.dir = os.fspath(study_dir)
        path = os.path.join(self.dir, "study.sqlite")
        if not os.path.isfile(path):
            raise FiguresError(f"no database {path}")
        try:
            self.db = sqlite3.connect(pathlib.Path(path).resolve().as_uri() + "?mode=ro", uri=True)
            rows = self.db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")
            self.tables = {r[0] for r in rows}
        except sqlite3.Error as e:
            raise FiguresError(f"{path}: not a readable SQLite database ({e})") from None
        self.path = path
        self.require({"study": ("key", "value")})
        self.keys = dict(self.db.execute("SELECT key, value FROM study"))

    def require(self, reads):
        """Checks that every table of {table: columns} exists and has those columns."""
        missing = sorted(t for t in reads if t not in self.tables)
        if missing:
            raise FiguresError(f"{self.path}: missing table{'s' if len(missing) > 1 else ''} "
                               f"{', '.join(missing)}")
        for table, columns in sorted(reads.items()):
            have = {r[1] for r in self.db.execute(f'PRAGMA table_info("{table}")')}
            lacking = sorted(c for c in columns if c not in have)
            if lacking:
                raise FiguresError(f"{self.path}: table {table} has no column "
                                   f"{', '.join(lacking)}")

    def q(self, sql, *args):
        return self.db.execute(sql, args).fetchall()

    def key(self, name, default=None):
        return self.keys.get(name, default)

    def float_key(self, name, default=None):
        try:
            return float(self.keys[name])
        except (KeyError, TypeError, ValueError):
            return default

    def code(self, which):  # 'origin' / 'destination' -> 'A' / 'B'
        return self.key(which, "A" if which == "origin" else "B")

    def label(self, which):  # 'A (Monterey)'
        code, name = self.code(which), self.key(which + "_name")
        return f"{code} ({name})" if name and name != code else code

    def direction_title(self, direction):
        a, b = self.code("origin"), self.code("destination")
        if direction == "BA":
            a, b = b, a
        an = self.key("origin_name") if direction == "AB" else self.key("destination_name")
        bn = self.key("destination_name") if direction == "AB" else self.key("origin_name")
        names = f" ({an} → {bn})" if an and bn else ""
        return f"{a} → {b}{names}"

    def close(self):
        self.db.close()


def save(fig, study, stem, formats):
    """Writes figures/STEM.EXT for each format atomically; returns the paths."""
    return save_to(fig, os.path.join(study.dir, "figures"), stem, formats)


def save_to(fig, out_dir, stem, formats):
    """Writes OUT_DIR/STEM.EXT for each format atomically; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    written = []
    # The layout, once (savefig would run it again for every format), then no layout engine
    # at all: with "none", savefig would still make a layout pass.
    if fig.get_layout_engine() is not None:
        fig.draw_without_rendering()
        fig.set_layout_engine(None)
    for ext in formats:
        final = os.path.join(out_dir, f"{stem}.{ext}")
        tmp = os.path.join(out_dir, f"{stem}.tmp.{ext}")
        try:
            fig.savefig(tmp, format=ext, dpi=DPI, metadata=SAVE_METADATA[ext])
            os.replace(tmp, final)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        written.append(final)
    plt.close(fig)
    return written


# ----------------------------------------------------------------------------------------
# Figures: each takes the Study and returns a matplotlib Figure.


def fig_demand(s):
    """Flight demand per planning step, both directions, vs hour of day."""
    rows = s.q("SELECT origin, destination, start_s, flights FROM demand "
               "ORDER BY origin, destination, start_s")
    fig, ax = plt.subplots(figsize=(7, 3.2), layout="constrained")
    if not rows:
        no_data(ax)
        ax.set_title("Flight demand per planning step")
        return fig
    step_s = s.float_key("step_s")
    series = {}
    for o, d, start, n in rows:
        series.setdefault((o, d), ([], []))
        series[(o, d)][0].append(start)
        series[(o, d)][1].append(np.nan if n is None else n)  # NULL: a gap, not 0 flights
    a = s.code("origin")
    order = sorted(series, key=lambda od: (od[0] != a, od))
    day0 = math.floor(min(r[2] for r in rows) / 86400.0) * 86400.0  # 0 unless absolute times
    for i, od in enumerate(order):
        start, n = np.array(series[od][0], float) - day0, np.array(series[od][1], float)
        step = step_s or (np.min(np.diff(start)) if len(start) > 1 else 3600.0)
        x = np.append(start, start[-1] + step) / 3600.0
        y = np.append(n, n[-1])
        direction = "AB" if od == (s.code("origin"), s.code("destination")) else (
            "BA" if od == (s.code("destination"), s.code("origin")) else None)
        name = s.direction_title(direction) if direction else f"{od[0]} → {od[1]}"
        ax.step(x, y, where="post", lw=1.2, color=("C0", "C3", "C2", "C4")[i % 4],
                label=f"{name}: {int(np.nansum(n))} flights")
    ax.set_xlim(0, 24)
    ax.set_xticks(range(0, 25, 3))
    ax.set_xlabel("time of day (h)")
    step_txt = f"{step_s / 60:g}-min" if step_s else "planning"
    ax.set_ylabel(f"flights per {step_txt} step")
    ax.set_ylim(0, 1.3 * max(max(r[3] or 0 for r in rows), 1))
    ax.set_title("Flight demand per planning step")
    ax.legend(loc="upper left")
    return fig


def focus_distance(s):
    dists = [r[0] for r in s.q("SELECT distance_mi FROM distances ORDER BY distance_mi")]
    if not dists:
        return None
    focus = s.float_key("focus_distance_mi")
    if focus is None:
        return dists[len(dists) // 2]
    return min(dists, key=lambda d: (abs(d - focus), d))


def fig_clusters(s, column, to_unit, ylabel, what):
    """Member days (thin) and centroids (thick) per cluster vs hour, A->B and B->A."""
    dist = focus_distance(s)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True, layout="constrained")
    title = f"{what} by departure hour" + (f", {fmt_mi(dist)}" if dist is not None else "")
    fig.suptitle(title)
    lo, hi = (dist - 1e-6, dist + 1e-6) if dist is not None else (0, -1)
    day_cluster = dict(s.q("SELECT day, cluster FROM days WHERE distance_mi BETWEEN ? AND ?",
                           lo, hi))
    shares = dict(s.q("SELECT cluster, share FROM clusters WHERE distance_mi BETWEEN ? AND ?",
                      lo, hi))
    pct = 1.0 if shares and max(v or 0 for v in shares.values()) > 1.0 + 1e-9 else 100.0
    flights = s.q(f"SELECT direction, day, hour, {column} FROM flights "
                  "WHERE distance_mi BETWEEN ? AND ?", lo, hi)
    cents = s.q(f"SELECT direction, cluster, hour, AVG({column}) FROM centroids "
                "WHERE distance_mi BETWEEN ? AND ? GROUP BY direction, cluster, hour "
                "ORDER BY cluster, hour", lo, hi)
    days = sorted(day_cluster)
    day_index = {d: i for i, d in enumerate(days)}
    hours = 24
    if flights:
        hours = max(24, max(int(f[2]) for f in flights) + 1)
    # the mean over an hour's departures (several when departures are sub-hourly)
    sums = {dr: np.zeros((len(days), hours)) for dr in ("AB", "BA")}
    counts = {dr: np.zeros((len(days), hours)) for dr in ("AB", "BA")}
    for direction, day, hour, value in flights:
        i = day_index.get(day)
        if i is not None and direction in sums and value is not None:
            sums[direction][i, hour] += value * to_unit
            counts[direction][i, hour] += 1
    members = {dr: np.where(counts[dr] > 0, sums[dr] / np.maximum(counts[dr], 1), np.nan)
               for dr in sums}
    labels = np.array([day_cluster[d] for d in days])
    clusters = sorted(set(day_cluster.values()) | {c[1] for c in cents})
    hx = np.arange(hours)
    handles, empty = {}, []
    for ax, direction in zip(axes, ("AB", "BA")):
        ax.set_title(s.direction_title(direction))
        drawn = False
        for c in clusters:
            mask = labels == c
            n = int(mask.sum())
            if n:
                ys = members[direction][mask]
                segs = np.stack([np.broadcast_to(hx, ys.shape), ys], axis=-1)
                alpha = min(0.35, max(0.05, 8.0 / n))
                ax.add_collection(LineCollection(segs, colors=[cluster_color(c)], lw=0.4,
                                                 alpha=alpha, zorder=1))
                drawn = drawn or bool(np.isfinite(ys).any())
            pts = [(h, v) for dr, cc, h, v in cents
                   if dr == direction and cc == c and v is not None]
            if pts:
                h, v = zip(*pts)
                share = shares.get(c)
                lab = f"cluster {c}" + (f" ({share * pct:.1f} %)" if share is not None else "")
                (line,) = ax.plot(h, np.array(v) * to_unit, color=cluster_color(c), lw=2.2,
                                  zorder=3, label=lab,
                                  path_effects=[patheffects.withStroke(linewidth=3.4,
                                                                       foreground="white")])
                handles.setdefault(c, line)
                drawn = True
        if not drawn:
            empty.append(ax)
            continue
        ax.set_xlim(0, hours - 1)
        ax.set_xticks(range(0, hours, 3))
        ax.set_xlabel("departure hour (UTC)")
        ax.autoscale_view(scalex=False)
    for ax in empty:  # the panels share y: keep its ticks while the other panel has data
        no_data(ax, clear_y=len(empty) == len(axes))
    axes[0].set_ylabel(ylabel)
    if handles:
        axes[1].legend([handles[c] for c in sorted(handles)],
                       [handles[c].get_label() for c in sorted(handles)],
                       loc="upper left", bbox_to_anchor=(1.02, 1.0), title="centroid")
    return fig


def fig_energy_clusters(s):
    return fig_clusters(s, "energy_kwh", 1.0, "flight energy (kWh)", "Flight energy")


def fig_duration_clusters(s):
    return fig_clusters(s, "duration_s", 1.0 / 60.0, "flight duration (min)", "Flight duration")


def offset_scale(distances):
    """A small x step (mi) for points side by side at a distance: a fraction of the spacing
    of the distances, and of the axis' span when the distances are few and far apart."""
    if len(distances) < 2:
        return 10.0
    return min(float(np.min(np.diff(distances))), 0.12 * (distances[-1] - distances[0]))


def cluster_offsets(distances, clusters):
    """x offsets (mi) that spread the clusters around each distance."""
    width = 0.6 * offset_scale(distances)
    k = len(clusters)
    return {c: (i - (k - 1) / 2.0) * width / max(k, 1) for i, c in enumerate(clusters)}


def fig_energy_by_cluster(s):
    """Mean energy per cluster with SD error bars vs distance, A->B and B->A."""
    rows = s.q("SELECT distance_mi, cluster, mean_energy_ab_kwh, sd_energy_ab_kwh, "
               "mean_energy_ba_kwh, sd_energy_ba_kwh FROM clusters ORDER BY distance_mi, cluster")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True, layout="constrained")
    fig.suptitle("Mean flight energy by wind cluster (± 1 SD over member days × hours)")
    distances = sorted({r[0] for r in rows})
    clusters = sorted({r[1] for r in rows})
    offsets = cluster_offsets(distances, clusters)
    for ax, direction, (mi, si) in zip(axes, ("AB", "BA"), ((2, 3), (4, 5))):
        ax.set_title(s.direction_title(direction))
        if not rows:
            no_data(ax)
            continue
        for c in clusters:
            sel = [r for r in rows if r[1] == c]
            x = np.array([r[0] + offsets[c] for r in sel])
            ax.errorbar(x, nan_floats([r[mi] for r in sel]), yerr=nan_floats([r[si] for r in sel]),
                        fmt="o", ms=3.5, lw=0.9, capsize=2, color=cluster_color(c),
                        label=f"cluster {c}")
        ax.set_xlabel("distance (mi)")
        ax.set_xticks(distances)
        ax.tick_params(axis="x", labelrotation=90 if len(distances) > 16 else 0)
    axes[0].set_ylabel("flight energy (kWh)")
    if rows:
        axes[1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
    return fig


def fig_charging_time(s):
    """Mean total charging time per plan at A and at B vs distance, min-max bars."""
    rows = s.q("SELECT distance_mi, AVG(charge_time_origin_s), MIN(charge_time_origin_s), "
               "MAX(charge_time_origin_s), AVG(charge_time_destination_s), "
               "MIN(charge_time_destination_s), MAX(charge_time_destination_s), COUNT(*) "
               "FROM plans WHERE fleet IS NOT NULL GROUP BY distance_mi ORDER BY distance_mi")
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    ax.set_title("Total charging time per planned day (mean over the plans with a fleet)")
    if not rows:
        no_data(ax)
        return fig
    d = np.array([r[0] for r in rows], float)
    off = 0.12 * offset_scale(d)
    for (mean_i, lo_i, hi_i), which, color, marker, sign in (
            ((1, 2, 3), "origin", "C0", "o", -1), ((4, 5, 6), "destination", "C3", "s", 1)):
        mean = nan_floats([r[mean_i] for r in rows]) / 3600.0
        lo = nan_floats([r[lo_i] for r in rows]) / 3600.0
        hi = nan_floats([r[hi_i] for r in rows]) / 3600.0
        ax.errorbar(d + sign * off, mean, yerr=[mean - lo, hi - mean], fmt=marker + "-", ms=4,
                    lw=1.1, capsize=2.5, color=color, label=f"at {s.label(which)}")
    ax.set_xlabel("distance (mi)")
    ax.set_ylabel("charging time (h)")
    ax.set_xticks(d)
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left", title="mean, min–max over clusters")
    return fig


def resilient_label(fleet, plan_cluster, share, cause):
    """What the heatmap's resilient column says for a distance: (main text, small text).

    A fleet: its number, and "plan C · S %" below. No fleet (NULL): no number, but why none
    reaches the share (resilient_fleet.cause: "spill on 12 of 100 days; ...", "no plan (...)"),
    one line per reason; "none" only when the database gives no cause."""
    if fleet is None:
        if not cause:
            return "none", None
        lines = []
        for part in str(cause).split("; "):
            lines += textwrap.wrap(part, 30) or [part]
        return None, "\n".join(lines)
    sub = " · ".join(([f"plan {plan_cluster}"] if plan_cluster is not None else []) +
                     ([f"{share * 100:.0f} %"] if share is not None else []))
    return f"{fleet}", sub or None


def fig_fleet_heatmap(s):
    """Fleet per distance x cluster (colour and number) plus the resilient fleet."""
    plans = s.q("SELECT distance_mi, cluster, status, fleet FROM plans "
                "ORDER BY distance_mi, cluster")
    res = {r[0]: r[1:] for r in s.q("SELECT distance_mi, fleet, plan_cluster, share, sample_days, "
                                    "cause FROM resilient_fleet ORDER BY distance_mi")}
    distances = sorted({p[0] for p in plans} | set(res))
    clusters = sorted({p[1] for p in plans})
    nrow, ncol = len(distances), len(clusters)
    res_w = 2.0  # the resilient column is wider: it names the cause when no fleet is resilient
    fig, ax = plt.subplots(figsize=(max(2.2 + 0.8 * (ncol + res_w), 6.0),
                                    1.6 + 0.42 * max(nrow, 2)), layout="constrained")
    ax.set_title("Fleet size per distance and wind-cluster plan")
    if not distances:
        no_data(ax)
        return fig
    ri = {d: i for i, d in enumerate(distances)}
    ci = {c: j for j, c in enumerate(clusters)}
    res_col = ncol - 0.25 + res_w / 2.0  # x of the resilient column's centre (a gap before it)
    grid = np.full((nrow, ncol), np.nan)
    cell = {}
    for d, c, status, fleet in plans:
        cell[(ri[d], ci[c])] = (status, fleet)
        if fleet is not None:
            grid[ri[d], ci[c]] = fleet
    res_vals = [v[0] for v in res.values() if v[0] is not None]
    all_vals = np.concatenate([grid[~np.isnan(grid)], np.array(res_vals, float)])
    vmin, vmax = (all_vals.min(), all_vals.max()) if all_vals.size else (0.0, 1.0)
    norm = mcolors.Normalize(vmin, vmax if vmax > vmin else vmin + 1)
    cmap = matplotlib.colormaps["YlGnBu"]

    def paint(x, y, value, face=None, hatch=None, edge="white", ls="-", w=1.0):
        fc = face if face is not None else cmap(norm(value))
        ax.add_patch(Rectangle((x - w / 2.0, y - 0.5), w, 1, facecolor=fc, edgecolor=edge, lw=1.0,
                               ls=ls, hatch=hatch, zorder=1))
        return fc

    def write(x, y, main, sub=None, fc=(1, 1, 1, 1)):
        tc = text_color_on(mcolors.to_rgba(fc))
        ax.text(x, y - (0.1 if sub else 0), main, ha="center", va="center", fontsize=9,
                fontweight="bold", color=tc, zorder=3, in_layout=False)
        if sub:  # the y axis points down
            ax.text(x, y + 0.28, sub, ha="center", va="center", fontsize=5.5, color=tc, zorder=3,
                    in_layout=False)

    for i in range(nrow):
        for j in range(ncol):
            status, fleet = cell.get((i, j), (None, None))
            if status is None:
                write(j, i, "–", fc=paint(j, i, None, face="white"))
            elif status == "infeasible":
                fc = paint(j, i, None, face="0.93", hatch="xx", edge="0.6")
                ax.text(j, i, "infeasible", ha="center", va="center", fontsize=6, zorder=3,
                        in_layout=False,
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.9))
            elif fleet is None:  # time_limit or failed without a plan
                face = "0.55" if status == "failed" else "0.8"
                write(j, i, "?" if status == "time_limit" else "!",
                      status.replace("_", " "), fc=paint(j, i, None, face=face, hatch="..",
                                                          edge="0.4"))
            else:
                special = status in ("time_limit", "failed")
                fc = paint(j, i, fleet, edge="0.15" if special else "white",
                           ls="--" if special else "-")
                sub = {"time_limit": "time limit", "failed": "failed",
                       "feasible": "feasible"}.get(status)
                write(j, i, f"{fleet}", sub, fc=fc)
    for d, (fleet, plan_cluster, share, sample_days, cause) in res.items():
        i = ri[d]
        main, sub = resilient_label(fleet, plan_cluster, share, cause)
        if fleet is None:
            fc = paint(res_col, i, None, face="0.93", hatch="//", edge="0.6", w=res_w)
            if main is not None:
                write(res_col, i, main, fc=fc)
            else:  # the cause alone, on a white box over the hatching
                lines = sub.count("\n") + 1
                ax.text(res_col, i, sub, ha="center", va="center", zorder=3, in_layout=False,
                        fontsize=5.5 if lines <= 2 else 4.6, linespacing=1.05, color="0.15",
                        bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none", alpha=0.9))
        else:
            write(res_col, i, main, sub, fc=paint(res_col, i, fleet, w=res_w))
    ax.set_xlim(-0.5, res_col + res_w / 2.0)
    ax.set_ylim(nrow - 0.5, -0.5)
    ax.set_xticks(list(range(ncol)) + [res_col])
    ax.set_xticklabels([str(c) for c in clusters] + ["resilient"])
    for lab, c in zip(ax.get_xticklabels(), clusters):
        lab.set_color(cluster_color(c))
        lab.set_fontweight("bold")
    ax.set_yticks(range(nrow))
    ax.set_yticklabels([fmt_mi(d) for d in distances])
    ax.set_xlabel("plan of wind cluster")
    ax.set_ylabel("distance")
    ax.grid(False)
    ax.tick_params(length=0)
    for spine in ax.spines.values():
        spine.set_visible(False)
    if all_vals.size:
        sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
        fig.colorbar(sm, ax=ax, shrink=0.8, pad=0.02,
                     ticks=MaxNLocator(integer=True)).set_label("fleet (aircraft)")
    note = ["×: no plan exists (infeasible); dashed: not proven optimal"]
    if res:
        need = s.float_key("zero_spill_share")
        samples = {v[3] for v in res.values() if v[3] is not None}
        of_days = f"{samples.pop()} sample days" if len(samples) == 1 else "the sample days"
        note.append("resilient: smallest fleet whose plan flies "
                    + (f"≥ {need * 100:g} %" if need is not None else "enough")
                    + f" of {of_days}\nwith zero spill, no safety event and no failed run "
                    "(the plan's cluster · that share);\nwhere none does, why not, from the "
                    "days of the best plan")
    ax.annotate("\n".join(note), xy=(0.0, 0.0), xycoords="axes fraction", xytext=(0, -34),
                textcoords="offset points", ha="left", va="top", fontsize=6.5, color="0.3")
    return fig


def fig_elbow(s):
    """Explained variation vs number of clusters, one line per distance."""
    rows = s.q("SELECT distance_mi, clusters, explained FROM elbow ORDER BY distance_mi, clusters")
    fig, ax = plt.subplots(figsize=(6.5, 4), layout="constrained")
    ax.set_title("Elbow: variation explained by k clusters of days")
    if not rows:
        no_data(ax)
        return fig
    distances = sorted({r[0] for r in rows})
    norm = mcolors.Normalize(distances[0], max(distances[-1], distances[0] + 1))
    cmap = matplotlib.colormaps["viridis"]
    for d in distances:
        sel = [(k, e) for dd, k, e in rows if dd == d and e is not None]
        if sel:
            k, e = zip(*sel)
            ax.plot(k, np.array(e) * 100.0, "-o", ms=2.5, lw=1.1, color=cmap(norm(d)))
    threshold = 100.0 * s.float_key("explained_threshold", EXPLAINED_THRESHOLD)
    ax.axhline(threshold, color="0.25", ls="--", lw=1.0)
    ax.text(ax.get_xlim()[1], threshold, f"{threshold:g} % ", ha="right", va="bottom",
            fontsize=8, color="0.25")
    chosen = s.key("clusters")
    if chosen and chosen.isdigit():
        ax.axvline(int(chosen), color="0.5", ls=":", lw=1.0)
        ax.text(int(chosen), 2, f" k = {chosen} (study)", ha="left", va="bottom", fontsize=8,
                color="0.35")
    ks = sorted({r[1] for r in rows})
    ax.set_xticks(ks)
    ax.set_xlabel("number of clusters k")
    ax.set_ylabel("explained variation (%)")
    ax.set_ylim(0, 100)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, pad=0.02).set_label("distance (mi)")
    return fig


class SpillCell:
    """One cell of the spill matrix: kind "spill" (value: spill share in %), "failed" (the
    run failed, e.g. an audit: no spill is known, value None) or "no plan" (the plan's cell has
    none: infeasible, time limit, failed; value None); `safety`: the run had a safety event (an
    aircraft's battery ran empty, or a landing below the reserve); `label`: the cell's text."""

    __slots__ = ("kind", "value", "safety", "label")

    def __init__(self, kind, value=None, safety=False):
        self.kind, self.value, self.safety = kind, value, safety
        self.label = f"{value:.0f}" if kind == "spill" else kind

    def __repr__(self):
        return f"SpillCell({self.kind!r}, {self.value!r}, safety={self.safety})"


def spill_matrix_cells(s):
    """What fig_spill_matrix draws: {distance: (plan clusters, day clusters, {(plan, day):
    SpillCell})}, over the distances of `plans` and `cross`. A run without a spill count (NULL:
    it failed) is "failed", never 0 %; a plan cluster without a plan is "no plan" throughout."""
    plans = s.q("SELECT distance_mi, cluster, fleet FROM plans ORDER BY distance_mi, cluster")
    runs = s.q("SELECT distance_mi, plan_cluster, day_cluster, spill, passengers, error, "
               "energy_exhausted, reserve_intrusions FROM cross "
               "ORDER BY distance_mi, plan_cluster, day_cluster")
    out = {}
    for d in sorted({p[0] for p in plans} | {r[0] for r in runs}):
        own = [p for p in plans if p[0] == d]
        sel = [r for r in runs if r[0] == d]
        pcs = dcs = sorted({p[1] for p in own} | {r[1] for r in sel} | {r[2] for r in sel})
        cells = {}
        for _, pc, dc, sp, p, err, exhausted, intrusions in sel:
            safety = bool(exhausted) or bool(intrusions)
            if sp is None or err is not None:
                cells[(pc, dc)] = SpillCell("failed", None, safety)
            else:
                cells[(pc, dc)] = SpillCell("spill", 100.0 * sp / p if p else 0.0, safety)
        flown = {r[1] for r in sel}
        for pc in pcs:
            if pc not in flown:  # no plan (or a plan that was never flown)
                for dc in dcs:
                    cells[(pc, dc)] = SpillCell("no plan")
        out[d] = (pcs, dcs, cells)
    return out


FAILED_STYLE = dict(facecolor="0.55", edgecolor="0.3", hatch="xx")
NO_PLAN_STYLE = dict(facecolor="0.93", edgecolor="0.6", hatch="//")


def fig_spill_matrix(s):
    """Per distance, spill share of the plan of cluster i flown on the medoid day of j."""
    panels = spill_matrix_cells(s)
    distances = sorted(panels)
    n = max(len(distances), 1)
    ncols = min(4, n)
    nrows = math.ceil(n / ncols)
    # A fixed grid (in inches) rather than a layout engine: 14 panels would cost it seconds.
    panel, hgap, vgap, left, right, top, bottom = 2.1, 0.35, 0.6, 0.6, 1.0, 0.55, 0.85
    width = max(left + ncols * panel + (ncols - 1) * hgap + right, 6.5)  # room for the title
    height = top + nrows * panel + (nrows - 1) * vgap + bottom
    fig = plt.figure(figsize=(width, height))
    axes = [[fig.add_axes(((left + j * (panel + hgap)) / width,
                           (bottom + (nrows - 1 - i) * (panel + vgap)) / height,
                           panel / width, panel / height)) for j in range(ncols)]
            for i in range(nrows)]
    fig.suptitle("Spill share: plan of a cluster flown on the medoid day of each cluster",
                 y=1.0 - 0.12 / height, va="top")
    if not distances:
        no_data(axes[0][0])
        return fig
    values = [c.value for _, _, cells in panels.values() for c in cells.values()
              if c.kind == "spill"]
    norm = mcolors.Normalize(0.0, max(max(values, default=0.0), 1.0))
    cmap = matplotlib.colormaps["Reds"].with_extremes(bad="white")
    for idx, d in enumerate(distances):
        ax = axes[idx // ncols][idx % ncols]
        pcs, dcs, cells = panels[d]
        m = np.full((len(pcs), len(dcs)), np.nan)
        for (pc, dc), c in cells.items():
            if c.kind == "spill":
                m[pcs.index(pc), dcs.index(dc)] = c.value
        ax.imshow(np.ma.masked_invalid(m), cmap=cmap, norm=norm, aspect="equal",
                  interpolation="nearest")
        fs = 7 if max(len(pcs), len(dcs)) <= 8 else 5.5
        labels = len(pcs) <= 12 and len(dcs) <= 12
        for (pc, dc), c in sorted(cells.items()):
            i, j = pcs.index(pc), dcs.index(dc)
            if c.kind != "spill":
                style = FAILED_STYLE if c.kind == "failed" else NO_PLAN_STYLE
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, lw=0.6, zorder=2, **style))
            if c.safety:
                ax.add_patch(Rectangle((j - 0.42, i - 0.42), 0.84, 0.84, fill=False,
                                       edgecolor="black", lw=1.3, zorder=3))
            if labels and c.kind == "spill":
                ax.text(j, i, c.label, ha="center", va="center", fontsize=fs, zorder=4,
                        color=text_color_on(cmap(norm(c.value))), in_layout=False)
            elif labels and c.kind == "failed":
                ax.text(j, i, c.label, ha="center", va="center", fontsize=fs - 1.5, zorder=4,
                        color="white", fontweight="bold", in_layout=False)
        for i, pc in enumerate(pcs):
            if all(cells.get((pc, dc), SpillCell("no plan")).kind == "no plan" for dc in dcs):
                ax.text((len(dcs) - 1) / 2.0, i, "no plan", ha="center", va="center", zorder=4,
                        fontsize=7, color="0.35", style="italic", in_layout=False,
                        bbox=dict(boxstyle="round,pad=0.1", fc="0.93", ec="none"))
        ax.set_xlim(-0.5, len(dcs) - 0.5)
        ax.set_ylim(len(pcs) - 0.5, -0.5)
        ax.set_xticks(range(len(dcs)))
        ax.set_xticklabels([str(c) for c in dcs], fontsize=7)
        ax.set_yticks(range(len(pcs)))
        ax.set_yticklabels([str(c) for c in pcs], fontsize=7)
        for lab, c in list(zip(ax.get_xticklabels(), dcs)) + list(zip(ax.get_yticklabels(), pcs)):
            lab.set_color(cluster_color(c))
        ax.grid(False)
        ax.tick_params(length=0)
        ax.set_title(fmt_mi(d))
        if idx % ncols == 0:
            ax.set_ylabel("plan of cluster")
        if idx // ncols == nrows - 1 or idx + ncols >= len(distances):
            ax.set_xlabel("medoid day of cluster")
    for idx in range(len(distances), nrows * ncols):
        axes[idx // ncols][idx % ncols].set_visible(False)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    cbar_h = min(nrows * panel, 4.0)
    cax = fig.add_axes(((width - right + 0.15) / width, (height - top - cbar_h) / height,
                        0.15 / width, cbar_h / height))
    cax.grid(False)
    fig.colorbar(sm, cax=cax).set_label("spill share (% of passengers)")
    # What the cells that are not a spill share are: in every figure, so that it reads alike.
    handles = [Patch(lw=0.6, label="failed run (no spill known)", **FAILED_STYLE),
               Patch(lw=0.6, label="no plan for the cluster", **NO_PLAN_STYLE),
               Patch(facecolor="white", edgecolor="black", lw=1.3,
                     label="safety event (battery empty or landing below the reserve)")]
    fig.legend(handles=handles, loc="lower left", bbox_to_anchor=(left / width, 0.04 / height),
               ncol=3, fontsize=6.5, frameon=False, handlelength=1.6, columnspacing=1.2)
    return fig


# The columns each figure reads, by table: checked before anything is drawn.
_CLUSTER_READS = {"distances": "distance_mi", "days": "distance_mi day cluster",
                  "clusters": "distance_mi cluster share"}
READS = {
    "demand": {"demand": "origin destination start_s flights"},
    "energy_clusters": dict(_CLUSTER_READS,
                            flights="distance_mi direction day hour energy_kwh",
                            centroids="distance_mi cluster direction hour energy_kwh"),
    "duration_clusters": dict(_CLUSTER_READS,
                              flights="distance_mi direction day hour duration_s",
                              centroids="distance_mi cluster direction hour duration_s"),
    "energy_by_cluster": {"clusters": "distance_mi cluster mean_energy_ab_kwh sd_energy_ab_kwh "
                                      "mean_energy_ba_kwh sd_energy_ba_kwh"},
    "charging_time": {"plans": "distance_mi fleet charge_time_origin_s "
                               "charge_time_destination_s"},
    "fleet_heatmap": {"plans": "distance_mi cluster status fleet",
                      "resilient_fleet": "distance_mi fleet plan_cluster share sample_days "
                                         "cause"},
    "elbow": {"elbow": "distance_mi clusters explained"},
    "spill_matrix": {"cross": "distance_mi plan_cluster day_cluster passengers spill error "
                              "energy_exhausted reserve_intrusions",
                     "plans": "distance_mi cluster fleet"},
}

# Relative drawing time on a full-size study (the order in which processes take them).
COST = {"spill_matrix": 5, "energy_clusters": 2, "duration_clusters": 2, "fleet_heatmap": 1,
        "energy_by_cluster": 1, "charging_time": 0.5, "elbow": 0.5, "demand": 0.3}

FIGURES = {
    "demand": fig_demand,
    "energy_clusters": fig_energy_clusters,
    "duration_clusters": fig_duration_clusters,
    "energy_by_cluster": fig_energy_by_cluster,
    "charging_time": fig_charging_time,
    "fleet_heatmap": fig_fleet_heatmap,
    "elbow": fig_elbow,
    "spill_matrix": fig_spill_matrix,
}


def draw_one(study_dir, name, formats=FORMATS):
    """Draws one figure with its own database connection; returns the paths written."""
    with plt.rc_context(STYLE):
        study = Study(study_dir)
        try:
            fig = FIGURES[name](study)
        except sqlite3.Error as e:
            plt.close("all")
            raise FiguresError(f"{study.path}: {name}: {e}") from None
        finally:
            study.close()
        return save(fig, study, name, formats)


def draw_all(study_dir, only=None, formats=FORMATS, log=None, jobs=None):
    """Draws the figures (all, or the names in `only`) into STUDY_DIR/figures.

    jobs: processes drawing at a time (default: one per core, at most one per figure).
    Returns the paths written, in figure order; raises FiguresError on a bad database or
    name (the columns every requested figure reads are checked before anything is drawn)."""
    names = list(dict.fromkeys(only)) if only else list(FIGURES)
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise FiguresError(f"unknown figure {', '.join(unknown)} (known: {', '.join(FIGURES)})")
    bad = [f for f in formats if f not in SAVE_METADATA]
    if bad or not formats:
        raise FiguresError(f"unknown format {', '.join(bad) or '(none)'} (known: png, svg)")
    study = Study(study_dir)
    try:
        reads = {}
        for name in names:
            for table, columns in READS[name].items():
                reads.setdefault(table, set()).update(columns.split())
        study.require(reads)
    finally:
        study.close()
    written = []

    def done(paths):
        written.extend(paths)
        for path in paths if log else ():
            log(path)

    jobs = max(1, min(jobs or os.cpu_count() or 1, len(names)))
    if jobs == 1:
        for name in names:
            done(draw_one(study_dir, name, formats))
        return written
    context = multiprocessing.get_context(
        "fork" if "fork" in multiprocessing.get_all_start_methods() else None)
    pool = concurrent.futures.ProcessPoolExecutor(jobs, mp_context=context)
    try:
        # the slowest first, so that the processes finish together
        futures = {n: pool.submit(draw_one, study_dir, n, formats)
                   for n in sorted(names, key=lambda n: -COST[n])}
        for name in names:
            done(futures[name].result())
    finally:
        pool.shutdown(cancel_futures=True)
    return written


# ----------------------------------------------------------------------------------------
# Sweeps (docs/sweep.md): `--sweep DB_OR_DIR OUT_DIR`


SWEEP_READS = {
    "sweep": "key value",
    "variants": "variant position",
    "axes": "axis position vals",
    "cells": "cell label",
    "cell_values": "cell axis value",
    "runs": "run_id position variant cell seed status",
    "metrics": "run_id metric value unit",
}
STATISTICS_COLUMNS = ("variant", "cell", "cell_label", "metric", "unit", "n", "mean", "sd",
                      "ci_low", "ci_high")
VARIANT_COLORS = matplotlib.colormaps["tab10"].colors


def sweep_stem(kind, metric):
    """The file stem of a metric's figure (core/sweep/sweep_report.cpp, figure_stem, agrees)."""
    keep = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-"
    return kind + "_" + "".join(c if c in keep else "_" for c in metric)


def _float_or_nan(text):
    try:
        return float(text) if text != "" else math.nan
    except ValueError:
        return math.nan


class Sweep:
    """A sweep database (read only, through the schema of docs/sweep.md) and statistics.csv."""

    def __init__(self, source, statistics):
        source = os.fspath(source)
        path = os.path.join(source, "sweep.sqlite") if os.path.isdir(source) else source
        if not os.path.isfile(path):
            raise FiguresError(f"no sweep database {path}")
        self.path = path
        try:
            db = sqlite3.connect(pathlib.Path(path).resolve().as_uri() + "?mode=ro", uri=True)
            try:
                self._read(db)
            finally:
                db.close()
        except sqlite3.Error as e:
            raise FiguresError(f"{path}: not a readable sweep database ({e})") from None
        self._read_statistics(os.fspath(statistics))

    def _read(self, db):
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        for table, columns in SWEEP_READS.items():
            if table not in tables:
                raise FiguresError(f"{self.path}: not a sweep database: no table {table}")
            have = {r[1] for r in db.execute(f'PRAGMA table_info("{table}")')}
            lacking = [c for c in columns.split() if c not in have]
            if lacking:
                raise FiguresError(f"{self.path}: table {table} has no column "
                                   f"{', '.join(lacking)}")
        self.keys = dict(db.execute("SELECT key, value FROM sweep"))
        self.variants = [r[0] for r in db.execute(
            "SELECT variant FROM variants ORDER BY position, variant")]
        self.axes = []  # (axis, [values as text, in the file's order])
        for axis, vals in db.execute("SELECT axis, vals FROM axes ORDER BY position, axis"):
            try:
                values = json.loads(vals) if vals else []
            except ValueError:
                values = []
            self.axes.append((axis, [v if isinstance(v, str) else json.dumps(v) for v in values]))
        self.labels = dict(db.execute("SELECT cell, label FROM cells ORDER BY cell"))
        self.cells = sorted(self.labels)
        self.cell_values = {}
        for cell, axis, value in db.execute(
                "SELECT cell, axis, value FROM cell_values ORDER BY cell, axis"):
            self.cell_values.setdefault(cell, {})[axis] = value
        # (variant, cell, metric) -> [(seed, value)] over the ok runs, by seed
        self.values = {}
        for variant, cell, seed, metric, value in db.execute(
                "SELECT r.variant, r.cell, r.seed, m.metric, m.value FROM runs r "
                "JOIN metrics m ON m.run_id = r.run_id "
                "WHERE r.status = 'ok' AND m.value IS NOT NULL "
                "ORDER BY r.variant, r.cell, r.seed, m.metric"):
            self.values.setdefault((variant, cell, metric), []).append((seed, value))

    def _read_statistics(self, path):
        if not os.path.isfile(path):
            raise FiguresError(f"no statistics file {path} (write_sweep_report writes it first)")
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        if not rows or tuple(rows[0]) != STATISTICS_COLUMNS:
            raise FiguresError(f"{path}: not a sweep statistics file (header "
                               f"{','.join(STATISTICS_COLUMNS)})")
        self.metrics, self.units, self.stats = [], {}, {}
        for row in rows[1:]:
            if len(row) != len(STATISTICS_COLUMNS):
                continue
            r = dict(zip(STATISTICS_COLUMNS, row))
            if r["metric"] not in self.units:
                self.metrics.append(r["metric"])
                self.units[r["metric"]] = r["unit"]
            self.stats[(r["variant"], int(r["cell"]), r["metric"])] = (
                _float_or_nan(r["mean"]), _float_or_nan(r["ci_low"]), _float_or_nan(r["ci_high"]))

    def ylabel(self, metric):
        unit = self.units.get(metric, "")
        return metric if unit in ("", "1") else f"{metric} [{unit}]"


def _wrap_label(text, width=30):
    """A cell label ("a.b.c=1, d=2") on lines: one per axis, a long key path broken after
    its last '.'."""
    lines = []
    for part in text.split(", "):
        key = part.split("=", 1)[0]
        if len(part) > width and "." in key:
            cut = key.rindex(".") + 1
            lines += [part[:cut], part[cut:]]
        else:
            lines.append(part)
    return "\n".join(lines)


def _variant_color(i):
    return VARIANT_COLORS[i % len(VARIANT_COLORS)]


def _errors(points):
    """(means, lower and upper error bar lengths) of [(mean, low, high)], 0 without interval."""
    means = np.array([p[0] for p in points], dtype=float)
    low = np.array([p[0] - p[1] if not math.isnan(p[1]) else 0.0 for p in points], dtype=float)
    high = np.array([p[2] - p[0] if not math.isnan(p[2]) else 0.0 for p in points], dtype=float)
    return means, np.vstack([low, high])


def fig_sweep_mean(sw, metric):
    """Mean ± 95 % CI per variant across the first grid axis (one panel per combination of the
    other axes); without a grid, a bar per variant (grouped by cell)."""
    axis_names = [a for a, _ in sw.axes]
    grid = bool(axis_names) and all(axis_names[0] in sw.cell_values.get(c, {}) for c in sw.cells)
    if not grid:
        fig, ax = plt.subplots(figsize=(max(4.0, 1.2 + 0.9 * len(sw.variants) * len(sw.cells)),
                                        3.6), layout="constrained")
        width = 0.8 / max(1, len(sw.variants))
        for i, variant in enumerate(sw.variants):
            pts = [sw.stats.get((variant, c, metric), (math.nan,) * 3) for c in sw.cells]
            means, err = _errors(pts)
            xs = np.arange(len(sw.cells)) + (i - (len(sw.variants) - 1) / 2) * width
            ax.bar(xs, np.nan_to_num(means), width * 0.9, color=_variant_color(i), label=variant,
                   yerr=err, capsize=4, error_kw={"linewidth": 1})
        if len(sw.cells) == 1:  # a bar per variant, named on the axis
            ax.set_xticks([(i - (len(sw.variants) - 1) / 2) * width
                           for i in range(len(sw.variants))])
            ax.set_xticklabels(sw.variants)
            ax.set_xlabel(sw.labels[sw.cells[0]])
        else:
            ax.set_xticks(range(len(sw.cells)))
            ax.set_xticklabels([sw.labels[c] for c in sw.cells])
            ax.legend()
        ax.set_ylabel(sw.ylabel(metric))
        ax.set_title(f"{metric}: mean ± 95 % CI over the seeds")
        return fig
    first, rest = axis_names[0], axis_names[1:]
    groups = {}  # the other axes' values -> cells, in cell order
    for c in sw.cells:
        key = tuple(sw.cell_values[c].get(a, "") for a in rest)
        groups.setdefault(key, []).append(c)
    xs_text = [sw.cell_values[c][first] for c in sw.cells]
    numeric = all(not math.isnan(_float_or_nan(x)) for x in xs_text)
    order = list(dict.fromkeys(sw.axes[0][1] + xs_text))  # categorical: the file's order
    position = (lambda t: float(t)) if numeric else (lambda t: float(order.index(t)))
    ux = sorted({position(x) for x in xs_text})
    spacing = min((b - a for a, b in zip(ux, ux[1:])), default=1.0)
    n = len(groups)
    ncols = min(3, n)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(max(6.0, 4.2 * ncols), 3.6 * nrows),
                             squeeze=False, sharey=True, layout="constrained")
    xlabel = first
    if len(xlabel) > 40 and "." in xlabel:  # a long key path on two lines
        cut = xlabel.rindex(".") + 1
        xlabel = xlabel[:cut] + "\n" + xlabel[cut:]
    for idx, (key, cells) in enumerate(groups.items()):
        ax = axes[idx // ncols][idx % ncols]
        for i, variant in enumerate(sw.variants):
            pts = sorted((position(sw.cell_values[c][first]),
                          sw.stats.get((variant, c, metric), (math.nan,) * 3)) for c in cells)
            keep = [(x, p) for x, p in pts if not math.isnan(p[0])]
            if not keep:
                continue
            means, err = _errors([p for _, p in keep])
            dodge = (i - (len(sw.variants) - 1) / 2) * 0.04 * spacing
            ax.errorbar([x + dodge for x, _ in keep], means, yerr=err, color=_variant_color(i),
                        marker="o", markersize=4, capsize=3, linewidth=1.2, label=variant)
        if not numeric:
            ax.set_xticks(range(len(order)))
            ax.set_xticklabels(order)
        ax.set_xlabel(xlabel)
        if idx % ncols == 0:
            ax.set_ylabel(sw.ylabel(metric))
        if rest:
            ax.set_title(_wrap_label(", ".join(f"{a}={v}" for a, v in zip(rest, key))),
                         fontsize=8)
        if idx == 0:
            ax.legend()
    for idx in range(n, nrows * ncols):
        axes[idx // ncols][idx % ncols].set_visible(False)
    fig.suptitle(f"{metric}: mean ± 95 % CI over the seeds")
    return fig


def fig_sweep_seeds(sw, metric):
    """The distribution over the seeds per variant: one panel per cell, a box and the seeds'
    values as points per variant."""
    n = len(sw.cells)
    ncols = min(3, n)
    nrows = math.ceil(n / ncols)
    width = max(3.2, 0.9 + 0.7 * len(sw.variants))
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, 3.2 * nrows), squeeze=False,
                             sharey=True, layout="constrained")
    for idx, c in enumerate(sw.cells):
        ax = axes[idx // ncols][idx % ncols]
        any_values = False
        for i, variant in enumerate(sw.variants):
            values = [v for _, v in sw.values.get((variant, c, metric), [])]
            if not values:
                continue
            any_values = True
            ax.boxplot([values], positions=[i], widths=0.5, showfliers=False,
                       medianprops={"color": _variant_color(i), "linewidth": 1.5},
                       boxprops={"color": "0.4"}, whiskerprops={"color": "0.4"},
                       capprops={"color": "0.4"})
            k = len(values)
            offsets = np.linspace(-0.15, 0.15, k) if k > 1 else np.zeros(1)
            ax.scatter(i + offsets, values, s=12, color=_variant_color(i), zorder=3,
                       edgecolors="none")
        ax.set_xticks(range(len(sw.variants)))
        ax.set_xticklabels(sw.variants, rotation=20 if len(sw.variants) > 3 else 0)
        ax.set_xlim(-0.6, len(sw.variants) - 0.4)
        ax.set_title(_wrap_label(sw.labels[c]), fontsize=8)
        if idx % ncols == 0:
            ax.set_ylabel(sw.ylabel(metric))
        if not any_values:
            no_data(ax, clear_y=False)
    for idx in range(n, nrows * ncols):
        axes[idx // ncols][idx % ncols].set_visible(False)
    fig.suptitle(f"{metric}: over the seeds (ok runs)")
    return fig


SWEEP_FIGURES = {"mean": fig_sweep_mean, "seeds": fig_sweep_seeds}


def draw_sweep(source, out_dir, statistics=None, formats=FORMATS, log=None):
    """Draws the sweep figures of every metric in statistics.csv into OUT_DIR.

    source: the sweep database or the folder holding sweep.sqlite; statistics: the report's
    statistics.csv (default OUT_DIR/../statistics.csv). Returns the paths written; raises
    FiguresError on a bad database, statistics file or format."""
    bad = [f for f in formats if f not in SAVE_METADATA]
    if bad or not formats:
        raise FiguresError(f"unknown format {', '.join(bad) or '(none)'} (known: png, svg)")
    out_dir = os.fspath(out_dir)
    if statistics is None:
        statistics = os.path.join(os.path.dirname(os.path.abspath(out_dir)), "statistics.csv")
    sw = Sweep(source, statistics)
    written = []
    for metric in sw.metrics:
        for kind, draw in SWEEP_FIGURES.items():
            with plt.rc_context(STYLE):
                paths = save_to(draw(sw, metric), out_dir, sweep_stem(kind, metric), formats)
            written.extend(paths)
            for path in paths if log else ():
                log(path)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(prog="vertisim_figures", description=__doc__.split("\n")[0])
    parser.add_argument("study_dir", metavar="STUDY_DIR", nargs="?")
    parser.add_argument("--sweep", nargs=2, metavar=("DB_OR_DIR", "OUT_DIR"),
                        help="draw a sweep's figures instead (see the module's docstring)")
    parser.add_argument("--statistics", metavar="FILE",
                        help="with --sweep: the report's statistics.csv "
                             "(default OUT_DIR/../statistics.csv)")
    parser.add_argument("--only", nargs="+", action="extend", metavar="NAME",
                        help=f"figures to draw (default all): {', '.join(FIGURES)}")
    parser.add_argument("--formats", default=",".join(FORMATS),
                        help="comma-separated output formats (default png,svg)")
    parser.add_argument("--jobs", type=int, default=None, metavar="N",
                        help="figures drawn at a time (default: one per core)")
    args = parser.parse_args(argv)
    only = [n for item in (args.only or []) for n in item.split(",") if n]
    formats = [f.strip().lower() for f in args.formats.split(",") if f.strip()]
    if (args.sweep is None) == (args.study_dir is None):
        parser.error("give either STUDY_DIR or --sweep DB_OR_DIR OUT_DIR")
    try:
        if args.sweep is not None:
            if only:
                parser.error("--only is for a study's figures")
            draw_sweep(args.sweep[0], args.sweep[1], statistics=args.statistics,
                       formats=formats, log=print)
            return 0
        draw_all(args.study_dir, only=only or None, formats=formats, log=print, jobs=args.jobs)
    except FiguresError as e:
        print(f"vertisim_figures: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
