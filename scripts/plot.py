#!/usr/bin/python3
"""Plots of a Tessera run's CSV outputs (docs/outputs.md), with Debian's python3-matplotlib.

  scripts/plot.py energy out/demo/history.csv -o energy.png [--curve COLUMN ...]
      kinetic, internal and total energy against time, and the plastic work when the run did
      any (the paper's Figs. 3 and 7); --curve draws the named history columns instead, e.g.
      kinetic_energy_projectile (the per-material energies of Fig. 7);
  scripts/plot.py probes out/demo/probes.csv --field pressure -o pressure.png [--probe NAME ...]
      one field of every probe (or of the named ones) against time (Fig. 9).

Both take several files, one per run, to overlay the runs in one figure (e.g. the
resolutions of Fig. 7a): each curve keeps its colour and each run has its own line style,
named by --label (one per file, in order; default: the file's folder name).

Exit status 0 on success, 2 for a missing or malformed file or an unknown field or probe.
"""
import argparse
import csv
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the file-only backend)
import numpy as np  # noqa: E402

# The units of the probe fields (src/tessera/io/particle_fields.cpp).
FIELD_UNITS = {
    "x": "m", "y": "m", "u": "m/s", "v": "m/s", "density": "kg/m^3", "pressure": "Pa",
    "internal_energy": "J/kg", "sound_speed": "m/s", "deviatoric_xx": "Pa",
    "deviatoric_yy": "Pa", "deviatoric_xy": "Pa", "stress_xx": "Pa", "stress_yy": "Pa",
    "stress_xy": "Pa", "von_mises": "Pa", "plastic_strain": "-", "mass": "kg/m",
    "material": "index",
}

ENERGY_CURVES = [("kinetic_energy", "kinetic"), ("internal_energy", "internal"),
                 ("total_energy", "total"), ("plastic_work", "plastic work")]

# One line style per overlaid run, in order; after the last they repeat, thinner.
RUN_STYLES = ["-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3))]


class InputError(Exception):
    pass


def read_columns(path):
    """The CSV file as {column: list of strings}, in file order."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"cannot read {path}: {e.strerror}")
    if not rows:
        raise InputError(f"{path} is empty")
    header, body = rows[0], rows[1:]
    if not body:
        raise InputError(f"{path} has a header but no rows")
    for number, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{number}: {len(row)} cells for {len(header)} columns")
    return {name: [row[i] for row in body] for i, name in enumerate(header)}


def numbers(path, columns, name):
    """A column as floats; empty cells are NaN."""
    if name not in columns:
        raise InputError(f"{path} has no column '{name}' (columns: {', '.join(columns)})")
    try:
        return np.array([float(cell) if cell else np.nan for cell in columns[name]])
    except ValueError as e:
        raise InputError(f"{path}: column '{name}': {e}")


def time_scale(seconds):
    """The unit that suits the times' range, as (seconds per unit, axis label)."""
    largest = np.nanmax(np.abs(seconds)) if seconds.size else 0.0
    for scale, unit in ((1.0, "s"), (1e-3, "ms"), (1e-6, "µs")):
        if largest >= scale or scale == 1e-6:
            return scale, f"time [{unit}]"
    return 1.0, "time [s]"


def save(figure, path, legend_beside=False):
    # Legends beside the axes (overlaid runs) get the figure's right quarter.
    figure.tight_layout(rect=(0, 0, 0.74, 1) if legend_beside else None)
    try:
        figure.savefig(path, dpi=120)
    except OSError as e:
        raise InputError(f"cannot write {path}: {e.strerror}")


def run_labels(paths, labels):
    """One legend label per file: --label's, or each file's folder name."""
    if labels and len(labels) != len(paths):
        raise InputError(f"{len(labels)} --label for {len(paths)} files: give one per file, in order")
    if labels:
        return labels
    return [pathlib.Path(p).resolve().parent.name or str(p) for p in paths]


def run_style(k, runs):
    """The line style and width of the k-th of `runs` overlaid runs."""
    if runs == 1:
        return {"linestyle": "-"}
    return {"linestyle": RUN_STYLES[k % len(RUN_STYLES)],
            "linewidth": 1.6 if k < len(RUN_STYLES) else 0.9}


def add_legends(axes, colours, labels):
    """One run: a legend of its curves. Several: the curves by colour, the runs by line style,
    beside the axes, so that the lines stay visible."""
    if len(labels) == 1:
        axes.legend()
        return
    from matplotlib.lines import Line2D
    curves = [Line2D([], [], color=c, label=name) for name, c in colours.items()]
    runs = [Line2D([], [], color="black", label=label, **run_style(k, len(labels)))
            for k, label in enumerate(labels)]
    first = axes.legend(handles=curves, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                        fontsize="small", title="curve")
    axes.add_artist(first)
    axes.legend(handles=runs, loc="lower left", bbox_to_anchor=(1.02, 0.0), fontsize="small",
                title="run")


def energy_curves(path, columns, chosen):
    """The (column, legend) pairs to draw from one history file."""
    if chosen:
        for name in chosen:
            if name not in columns:
                raise InputError(f"{path} has no column '{name}' (columns: {', '.join(columns)})")
        return [(name, name) for name in chosen]
    return [(name, legend) for name, legend in ENERGY_CURVES
            if name != "plastic_work" or (name in columns and np.any(numbers(path, columns, name)))]


def plot_energy(args):
    labels = run_labels(args.history, args.label)
    runs = [read_columns(path) for path in args.history]
    scale, time_label = time_scale(
        np.concatenate([numbers(p, c, "time") for p, c in zip(args.history, runs)]))
    figure, axes = plt.subplots(figsize=(10, 5) if len(runs) > 1 else (7, 4.5))
    colours = {}
    for k, (path, columns, label) in enumerate(zip(args.history, runs, labels)):
        time = numbers(path, columns, "time") / scale
        for name, legend in energy_curves(path, columns, args.curve):
            colour = colours.setdefault(legend, f"C{len(colours) % 10}")
            axes.plot(time, numbers(path, columns, name), color=colour, label=legend,
                      **run_style(k, len(runs)))
    axes.set_xlabel(time_label)
    axes.set_ylabel("energy [J/m]")
    axes.set_title(args.title or "energy")
    axes.grid(True, alpha=0.3)
    add_legends(axes, colours, labels)
    save(figure, args.output, legend_beside=len(labels) > 1)


def probe_names(path, columns, field, chosen):
    """The probes to draw from one probes file; checks the field and the chosen names."""
    if field not in columns or field in ("time", "probe"):
        fields = [c for c in columns if c not in ("time", "probe")]
        raise InputError(f"{path} has no field '{field}' (fields: {', '.join(fields)})")
    names = list(dict.fromkeys(columns["probe"]))
    for name in chosen or []:
        if name not in names:
            raise InputError(f"{path} has no probe '{name}' (probes: {', '.join(names)})")
    return chosen or names


def plot_probes(args):
    labels = run_labels(args.probes, args.label)
    runs = [read_columns(path) for path in args.probes]
    chosen = [probe_names(p, c, args.field, args.probe) for p, c in zip(args.probes, runs)]
    scale, time_label = time_scale(
        np.concatenate([numbers(p, c, "time") for p, c in zip(args.probes, runs)]))
    figure, axes = plt.subplots(figsize=(10, 5) if len(runs) > 1 else (7, 4.5))
    colours = {}
    for k, (path, columns, label, names) in enumerate(zip(args.probes, runs, labels, chosen)):
        time = numbers(path, columns, "time") / scale
        values = numbers(path, columns, args.field)
        probe = np.array(columns["probe"])
        for name in names:
            rows = (probe == name) & ~np.isnan(values)
            if np.any(rows):
                colour = colours.setdefault(name, f"C{len(colours) % 10}")
                axes.plot(time[rows], values[rows], color=colour, label=name,
                          **run_style(k, len(runs)))
    axes.set_xlabel(time_label)
    axes.set_ylabel(f"{args.field} [{FIELD_UNITS.get(args.field, '?')}]")
    axes.set_title(args.title or f"{args.field} at the probes")
    axes.grid(True, alpha=0.3)
    add_legends(axes, colours, labels)
    save(figure, args.output, legend_beside=len(labels) > 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    energy = commands.add_parser("energy", help="energy histories from history.csv")
    energy.add_argument("history", nargs="+", help="a run's history.csv (several: overlaid)")
    energy.add_argument("--curve", action="append",
                        help="draw this history column (repeatable; default: the totals)")
    energy.add_argument("--label", action="append", help="the runs' legend names, one per file")
    energy.add_argument("-o", "--output", required=True, help="the PNG to write")
    energy.add_argument("--title", help="the plot's title")
    energy.set_defaults(plot=plot_energy)
    probes = commands.add_parser("probes", help="probe histories from probes.csv")
    probes.add_argument("probes", nargs="+", help="a run's probes.csv (several: overlaid)")
    probes.add_argument("--label", action="append", help="the runs' legend names, one per file")
    probes.add_argument("--field", required=True, help="the field to plot, e.g. pressure")
    probes.add_argument("--probe", action="append", help="plot only this probe (repeatable)")
    probes.add_argument("-o", "--output", required=True, help="the PNG to write")
    probes.add_argument("--title", help="the plot's title")
    probes.set_defaults(plot=plot_probes)
    args = parser.parse_args()
    try:
        args.plot(args)
    except InputError as e:
        print(f"plot.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
