#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draws brdfbake's speed/accuracy chart from DIR/tradeoff.csv (written by `brdfbake chart`):
DIR/tradeoff.png and .svg (max error against the median bake time, log-log, one curve per method
in cost order with the time's range as bars, one panel per table kind, the machine, threads,
repeats and --quick stated) and, for each DIR/heatmap_*.csv, a PNG of |error| over (NoV, r), one
panel per channel, roughness increasing upward."""
import csv
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "brdfbake"  # the SVG's ids do not change between runs
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

# No timestamp, no library version in the files: a heatmap's PNG is the same bytes in every run.
METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}
MARKERS = "osD^v<>ph*X"
ERROR_FLOOR = 1e-16  # an error of 0 (or below double rounding) is drawn here


def read_commented_csv(path):
    """The "# key: value" lines of the file's header (before any data) as a dict, and the rest."""
    comments, lines = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("# ") and ": " in line:
                key, value = line[2:].rstrip("\n").split(": ", 1)
                comments.setdefault(key, value)
            elif not line.startswith("#"):
                lines.append(line)
    return comments, lines


def setup_text(setup):
    quick = "--quick (small tables, short ladders)" if setup.get("quick") == "yes" else "full ladders"
    return (f"{setup.get('machine', 'unknown CPU')}, {setup.get('cpus', '?')} CPUs; "
            f"{setup.get('threads', '?')} threads; {quick}; tables {setup.get('tables', '?')}\n"
            f"time: median of {setup.get('repeats', '?')} whole-table bakes, bars from the fastest to the slowest; "
            f"error: max |baked - finest quadrature level|")


def tradeoff(directory):
    setup, lines = read_commented_csv(os.path.join(directory, "tradeoff.csv"))
    rows = list(csv.DictReader(lines))
    kinds = list(dict.fromkeys(r["kind"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))  # one colour and marker per method, every panel
    colours = plt.get_cmap("tab20" if len(methods) > 10 else "tab10")
    fig, axes = plt.subplots(1, len(kinds), figsize=(5.2 * len(kinds), 5.0), squeeze=False)
    handles = {}
    for ax, kind in zip(axes[0], kinds):
        for i, m in enumerate(methods):
            pts = [r for r in rows if r["kind"] == kind and r["method"] == m]  # in cost order (the CSV's)
            if not pts:
                continue
            t = [float(r["time_ms"]) for r in pts]
            spread = [[ti - float(r["time_min_ms"]) for ti, r in zip(t, pts)],
                      [float(r["time_max_ms"]) - ti for ti, r in zip(t, pts)]]
            e = [max(float(r["max_error"]), ERROR_FLOOR) for r in pts]
            line = ax.errorbar(t, e, xerr=spread, fmt=MARKERS[i % len(MARKERS)] + ("-" if len(pts) > 1 else ""),
                               color=colours(i), markersize=5 if len(pts) > 1 else 10, capsize=2, linewidth=1.2)
            handles.setdefault(m, line)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("whole-table bake time (ms, median)")
        ax.set_ylabel("max |error| against the finest quadrature level")
        ax.set_title(kind)
        ax.grid(True, which="both", alpha=0.3)
    fig.legend(list(handles.values()), list(handles.keys()), loc="center left", bbox_to_anchor=(1.0, 0.5),
               fontsize=8, title="method (ladder: samples or level)")
    fig.suptitle(setup_text(setup), fontsize=8.5, y=0.005, va="bottom")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(directory, "tradeoff." + ext), dpi=110, bbox_inches="tight", metadata=METADATA[ext])
    plt.close(fig)


def read_heatmap(path):
    """The header (kind, method, step, x, y, extent) and [(channel, meaning, rows)], row 0 the lowest r."""
    header, channels = {}, []
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("# channel "):
                name, meaning = line[len("# channel "):].split(": ", 1)
                channels.append((name, meaning, []))
            elif line.startswith("# ") and ": " in line and not channels:
                key, value = line[2:].split(": ", 1)
                header[key] = value
            elif line and not line.startswith("#"):
                channels[-1][2].append([float(v) for v in line.split(",")])
    return header, channels


def decade_norm(grid):
    """A log scale over whole decades, from the smallest error above the floor to the largest."""
    values = [v for row in grid for v in row if v > ERROR_FLOOR]
    if not values:
        return LogNorm(vmin=ERROR_FLOOR, vmax=10 * ERROR_FLOOR)
    lo, hi = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    return LogNorm(vmin=10.0**lo, vmax=10.0 ** max(hi, lo + 1))


def heatmaps(directory):
    for path in sorted(glob.glob(os.path.join(directory, "heatmap_*.csv"))):
        header, channels = read_heatmap(path)
        extent = [float(v) for v in header["extent"].split()]
        fig, axes = plt.subplots(1, len(channels), figsize=(5.4 * len(channels), 4.9), squeeze=False)
        for ax, (name, meaning, grid) in zip(axes[0], channels):
            norm = decade_norm(grid)
            shown = [[max(v, norm.vmin) for v in row] for row in grid]
            # origin "lower": row 0 of the table, the lowest roughness, at the bottom, as in a plot
            im = ax.imshow(shown, origin="lower", extent=extent, aspect="auto", norm=norm, cmap="magma",
                           interpolation="nearest")
            floor = f", below {norm.vmin:.0e}: the bottom colour" if any(v < norm.vmin for row in grid for v in row) else ""
            fig.colorbar(im, ax=ax, label=f"|error| of {name} (log scale)")
            ax.set_xlabel(header["x"])
            ax.set_ylabel(header["y"])
            ax.set_title(f"{header['kind']}, {header['method']}, {header['step']}\nchannel {name}, "
                         f"max |error| {max(max(row) for row in grid):.2e}{floor}", fontsize=9)
        fig.tight_layout()
        fig.savefig(path[:-4] + ".png", dpi=100, metadata=METADATA["png"])
        plt.close(fig)


if __name__ == "__main__":
    tradeoff(sys.argv[1])
    heatmaps(sys.argv[1])
