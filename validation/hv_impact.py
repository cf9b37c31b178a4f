#!/usr/bin/python3
"""High-velocity impacts (Howell & Ball 2002, section 4.4): our runs beside the paper.

    validation/hv_impact.py [--run] [--case al|steel|both] [--out DIR] [--report]
                            [--resolutions R [R ...]]

--run runs `build/tessera run examples/hv_impact_<case>.toml -o DIR/<case>` first (about
20-25 min each on one core; one thread unless --threads says otherwise); with --report, a run
that fails is reported as failed with what it wrote before (the status is then 3). Prints, next to the
paper's figures (validation/paper_numbers_hv_impact.toml):
  - the pressure at the projectile's centre at 1 us (the probe 'projectile_centre') and the
    largest pressure in the projectile then;
  - the lowest pressure in the materials at 2 us;
  - at 8 us, the projectile's advance through the plate: its leading edge's x less the
    plate's initial front face (x = 20 mm), the projectile's thickness in x (the extent of its
    particles within 1 mm of the axis, so that ejecta do not count), and the hole's width: the gap in y between the plate's material above and below
    the axis, among plate particles within 4 mm of the plate's initial position;
  - the volumetric error of eq. (46): the largest at a free surface over the run, and at 1, 4
    and 8 us the share of the materials' mass in cells above 1 % and 10 %, and the largest;
  - the void particles removed and added, the material particles merged, the steps, the
    rebuilds and the meshes they built and their share of the wall time (from the run's log),
    the timestep (from history.csv);
and draws, as the paper's Figs. 12 (aluminium) and 14 (steel), the pressure with 1 GPa
contours and the material interfaces (`tessera render --field pressure --contours 1e9`) and
the materials (`--field material`) at 1, 2, ..., 8 us (--times: others), the pressure on one colour scale
(-20 to 30 GPa, beyond which the end colours): one picture per time in
DIR/figures/<case>/ and the eight together in DIR/figures/fig12_al_pressure.png,
fig12_al_material.png (fig14_steel_* for steel). --resolutions runs each case again to 3 us
with every lattice spacing of its deck (regions and inflow) divided by R (R = 0.5: half the
paper's resolution in each direction) into DIR/<case>_resolution_<R>/ and prints and reports
the figures of 1, 2 and 3 us at each resolution beside the full run's. --report also writes the markdown section
DIR/report.md, the cases not run listed as such (validation/report.py assembles
docs/validation.md).
"""
import argparse
import csv
import os
import pathlib
import re
import subprocess
import sys
import time
import tomllib

import h5py
import numpy as np

import reportlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
PLATE_FRONT, PLATE_BACK = 0.020, 0.022  # m
AXIS_BAND = 0.001                      # m: the projectile's thickness is measured within it of y = 0
PROJECTILE_RADIUS = 0.005              # m: the focused core is looked for within it of y = 0
PICTURE_TIMES_US = [1, 2, 3, 4, 5, 6, 7, 8]
PANEL_WIDTH = 400                      # px of each picture's map
CONTOUR_INTERVAL = 1e9                 # Pa: Figs. 12 and 14, 1.0e6 kPa
PRESSURE_RANGE = (-20e9, 30e9)         # Pa: one colour scale for every picture of both cases
CASES = {"al": {"title": "aluminium on aluminium", "paper": "al_on_al", "figure": 12},
         "steel": {"title": "steel on aluminium", "paper": "steel_on_al", "figure": 14}}


class Failure(Exception):
    pass


def snapshot_at(out, time, tolerance=None):
    best = None
    for path in sorted(out.glob("snapshot_*.h5")):
        with h5py.File(path, "r") as f:
            t = f.attrs["time"]
        if best is None or abs(t - time) < abs(best[0] - time):
            best = (t, path)
    if best is None:
        raise Failure(f"{out} has no snapshots: run with --run first")
    if tolerance is not None and abs(best[0] - time) > tolerance:
        return None
    return best


def fields(path):
    with h5py.File(path, "r") as f:
        found = {k: f["/fields/" + k][...] for k in ("x", "y", "pressure", "stress_xx", "material", "is_void",
                                                     "mass", "volume_error")}
        found["topology"] = f["/mesh/topology"][...]
        found["time"] = f.attrs["time"]
    return found


def neighbour_pairs(f):
    """The pairs (a, b) of cells that share a Voronoi edge, as two index arrays."""
    top = f["topology"]
    first_owner, pairs = {}, []
    k = cell = 0
    while k < len(top):  # XDMF mixed polygons: 3, vertex count, vertex ids
        count = int(top[k + 1])
        ids = top[k + 2:k + 2 + count]
        for j in range(count):
            edge = (min(ids[j], ids[(j + 1) % count]), max(ids[j], ids[(j + 1) % count]))
            other = first_owner.pop(edge, None)
            if other is None:
                first_owner[edge] = cell
            else:
                pairs.append((other, cell))
        k += 2 + count
        cell += 1
    if not pairs:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    a, b = np.array(pairs).T
    return a, b


def interface_cells(f):
    """The material cells that share a Voronoi edge with a cell of another material (not void):
    the cells on the projectile-plate interface."""
    material, void = f["material"], f["is_void"]
    a, b = neighbour_pairs(f)
    across = (void[a] == 0) & (void[b] == 0) & (material[a] != material[b])
    return np.unique(np.concatenate([a[across], b[across]]))


def surface_cells(f):
    """The material cells that share a Voronoi edge with a void cell: the free surfaces."""
    void = f["is_void"]
    a, b = neighbour_pairs(f)
    across = void[a] != void[b]
    return np.unique(np.where(void[a[across]] == 0, a[across], b[across]))


def volume_error_figures(out, times_us=(1, 4, 8)):
    """The volumetric error (eq. 46) of the material cells: the largest at a free surface over
    the run (history.csv), and at each time reached, the share of the material's mass in cells
    above 1 % and above 10 %, the surface cells above 1 %, and the largest with where it is."""
    figures = {"times": []}
    history = out / "history.csv"
    if history.exists():
        rows = list(csv.DictReader(open(history)))
        if rows and "max_volume_error_surface" in rows[0]:
            figures["surface_max_pct"] = 100 * max(float(r["max_volume_error_surface"]) for r in rows)
    for t in times_us:
        f = at_time(out, t * 1e-6)
        if f is None:
            continue
        material = f["is_void"] == 0
        error = np.abs(f["volume_error"])
        mass = f["mass"]
        surface = surface_cells(f)
        worst = np.flatnonzero(material)[np.argmax(error[material])]
        figures["times"].append({
            "time_us": t,
            "mass_above_1_pct": 100 * mass[material & (error > 0.01)].sum() / mass[material].sum(),
            "mass_above_10_pct": 100 * mass[material & (error > 0.1)].sum() / mass[material].sum(),
            "surface_cells": surface.size,
            "surface_above_1": int((error[surface] > 0.01).sum()),
            "largest_pct": 100 * error[worst],
            "largest_at_mm": (f["x"][worst] * 1e3, f["y"][worst] * 1e3),
            "largest_at_surface": bool(np.isin(worst, surface)),
        })
    return figures


def volume_error_sentence(figures):
    """One sentence on the volumetric error, for the report (the paper gives none for this
    problem; its 'less than 1 %' is the shell's)."""
    parts = []
    if "surface_max_pct" in figures:
        parts.append(f"the largest at a free surface over the run is {figures['surface_max_pct']:.0f} %")
    for row in figures["times"]:
        x, y = row["largest_at_mm"]
        parts.append(f"at {row['time_us']:g} us {row['mass_above_1_pct']:.1f} % of the materials' mass is in cells "
                     f"above 1 % ({row['mass_above_10_pct']:.1f} % above 10 %), {row['surface_above_1']:,} of the "
                     f"{row['surface_cells']:,} surface cells are above 1 %, and the largest, {row['largest_pct']:.0f} %, "
                     f"is {'at a free surface' if row['largest_at_surface'] else 'inside'} at ({x:.1f}, {y:.1f}) mm")
    if not parts:
        return ""
    verdict = ""
    if "surface_max_pct" in figures:
        verdict = ("; within the aim of 1 % at the free surfaces" if figures["surface_max_pct"] < 1
                   else "; above the aim of 1 % at the free surfaces")
    return ("Volumetric error (eq. 46; the paper gives none for this problem, and its 'less than 1 %' "
            f"is the shell's{verdict}): " + "; ".join(parts) + ".")


def snapshots_between(out, start, end):
    """(time, path) of the snapshots from start to end (to 0.1 %)."""
    found = []
    for path in sorted(out.glob("snapshot_*.h5")):
        with h5py.File(path, "r") as f:
            t = f.attrs["time"]
        if start * (1 - 1e-3) <= t <= end * (1 + 1e-3):
            found.append((t, path))
    return found


def probe_at(out, time):
    """The probe's pressure at the history row nearest the time; None when the run has no row
    within 0.05 us of it."""
    rows = [r for r in csv.DictReader(open(out / "probes.csv")) if r["probe"] == "projectile_centre"]
    if not rows:
        return None
    row = min(rows, key=lambda r: abs(float(r["time"]) - time))
    return float(row["pressure"]) if abs(float(row["time"]) - time) <= 0.05e-6 else None


def at_time(out, time):
    """The snapshot at the time (to 0.1 %), or None when the run has none there."""
    found = snapshot_at(out, time, tolerance=1e-3 * time)
    return fields(found[1]) if found else None


def projectile_max_pressure(f):
    """The largest pressure in the projectile's material particles of a snapshot [Pa]."""
    return f["pressure"][(f["material"] == 0) & (f["is_void"] == 0)].max()


def measure(out):
    """Our figures; a figure whose time the run did not reach is None."""
    if not (out / "probes.csv").exists():
        raise Failure(f"{out / 'probes.csv'} is missing: run with --run first")
    result = {key: None for key, *_ in QUANTITIES}
    p1 = probe_at(out, 1e-6)
    if p1 is not None:
        result["centre_pressure_1us_GPa"] = p1 / 1e9
    f = at_time(out, 1e-6)
    if f is not None:
        result["max_pressure_1us_GPa"] = projectile_max_pressure(f) / 1e9
        interface = interface_cells(f)
        if interface.size:
            result["interface_min_pressure_1us_GPa"] = f["pressure"][interface].min() / 1e9
            result["interface_tension_x_1us_GPa"] = f["stress_xx"][interface].max() / 1e9
    late = [fields(path) for t, path in snapshots_between(out, 3e-6, 8e-6)]
    if late and late[-1]["time"] >= 8e-6 * (1 - 1e-3):  # only over the whole span
        best = None
        for f in late:  # the projectile's body, not its ejecta (which reach the box's walls)
            projectile = np.flatnonzero((f["material"] == 0) & (f["is_void"] == 0) &
                                        (np.abs(f["y"]) < PROJECTILE_RADIUS))
            i = projectile[np.argmax(f["pressure"][projectile])]
            if best is None or f["pressure"][i] > best[0]:
                rear = f["x"][projectile].min()
                best = (f["pressure"][i], f["time"], f["x"][i] - rear, f["y"][i])
        result["core_max_pressure_3to8us_GPa"] = best[0] / 1e9
        result["core_where"] = (best[1] * 1e6, best[2] * 1e3, best[3] * 1e3)
    f = at_time(out, 3e-6)
    if f is not None:  # the wave reflected from the projectile's rear focuses on the axis
        result["core_max_pressure_3us_GPa"] = projectile_max_pressure(f) / 1e9
    f = at_time(out, 2e-6)
    if f is not None:
        result["min_pressure_2us_GPa"] = f["pressure"][f["is_void"] == 0].min() / 1e9
    f = at_time(out, 8e-6)
    if f is not None:
        projectile = (f["material"] == 0) & (f["is_void"] == 0)
        plate = (f["material"] == 1) & (f["is_void"] == 0)
        result["penetration_8us_mm"] = (f["x"][projectile].max() - PLATE_FRONT) * 1e3
        axis = projectile & (np.abs(f["y"]) < AXIS_BAND)  # the body on the axis, not the ejecta
        if axis.any():
            result["projectile_thickness_8us_mm"] = (f["x"][axis].max() - f["x"][axis].min()) * 1e3
        near = plate & (f["x"] > PLATE_FRONT - 0.004) & (f["x"] < PLATE_BACK + 0.004)
        above = f["y"][near & (f["y"] > 0)]
        below = f["y"][near & (f["y"] < 0)]
        if above.size and below.size:
            result["hole_width_8us_mm"] = (above.min() - below.max()) * 1e3
    times = [float(r["time"]) for r in csv.DictReader(open(out / "history.csv"))] if (out / "history.csv").exists() else []
    if times:
        result["end_us"] = times[-1] * 1e6
    else:
        with h5py.File(sorted(out.glob("snapshot_*.h5"))[-1], "r") as f:
            result["end_us"] = f.attrs["time"] * 1e6
    return result


def log_figures(out):
    text = ""
    for name in ("run.log", "log.txt"):
        if (out / name).exists():
            text = (out / name).read_text()
            break
    figures = {}
    m = re.search(r"done: (\d+) steps.*?([\d.]+) s wall", text)
    if m:
        figures["steps"], figures["wall_s"] = int(m.group(1)), float(m.group(2))
    m = re.search(r"void particles: (\d+) removed, (\d+) added", text)
    if m:
        figures["void_removed"], figures["void_added"] = int(m.group(1)), int(m.group(2))
    m = re.search(r"material particles merged: (\d+)", text)
    if m:
        figures["particles_merged"] = int(m.group(1))
    m = re.search(r"tessera: (\d+) particles", text)
    if m:
        figures["initial_particles"] = int(m.group(1))
    m = re.search(r"total energy change ([-+.\deE]+) \(relative\)", text)
    if m:
        figures["energy_change"] = float(m.group(1))
    m = re.search(r"(\d+) mesh rebuilds", text)
    if m:
        figures["rebuilds"] = int(m.group(1))
    m = re.search(r"rebuilds ([\d.e+-]+) \((\d+) meshes built", text)
    if m:
        figures["rebuild_s"], figures["meshes_built"] = float(m.group(1)), int(m.group(2))
    m = re.search(r"rebuilds in this run: (\d+) scheduled .*?, (\d+) on a tangled convected mesh, "
                  r"(\d+) for crushed void, (\d+) after particles came or went", text)
    if m:
        for key, value in zip(("rebuilds_scheduled", "rebuilds_tangled", "rebuilds_crushed_void",
                               "rebuilds_particles_changed"), m.groups()):
            figures[key] = int(value)
    history = out / "history.csv"
    if history.exists():
        dt = np.array([float(r["dt"]) for r in csv.DictReader(open(history))])
        dt = dt[dt > 0]
        if dt.size:
            figures["dt_median_ns"], figures["dt_p1_ns"] = np.median(dt) * 1e9, np.percentile(dt, 1) * 1e9
    return figures


def run_case(case, out, tessera, threads, sets):
    out.mkdir(parents=True, exist_ok=True)
    reportlib.clear_failure(out)
    command = [str(tessera), "run", str(ROOT / "examples" / f"hv_impact_{case}.toml"), "-o", str(out)]
    for s in sets:
        command += ["--set", s]
    print(f"running {CASES[case]['title']} into {out} ...", flush=True)
    started = time.monotonic()
    with open(out / "run.log", "w") as log:
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                env=dict(os.environ, OMP_NUM_THREADS=str(threads))).returncode
    reportlib.record_run(out, time.monotonic() - started, threads)
    if status != 0:
        raise Failure(f"{case}: tessera exited with status {status}; see {out / 'run.log'}")


STUDY_END = 3e-6  # s: the resolution study's runs end after the figures of 1, 2 and 3 us


def resolution_sets(case, resolution):
    """--set overrides that divide every lattice spacing of the case's deck by the resolution."""
    deck = tomllib.load(open(ROOT / "examples" / f"hv_impact_{case}.toml", "rb"))
    sets = []
    for table in ("region", "inflow"):
        for i, entry in enumerate(deck.get(table, [])):
            if "spacing" in entry:
                sets.append(f"{table}[{i}].spacing={entry['spacing'] / resolution!r}")
    return sets + [f"run.end_time={STUDY_END!r}"]


def study_out(base, case, resolution):
    return base / f"{case}_resolution_{resolution:g}"


def material_particles(out):
    """The number of material particles at the start (the first snapshot)."""
    with h5py.File(sorted(out.glob("snapshot_*.h5"))[0], "r") as f:
        return int((f["/fields/is_void"][...] == 0).sum())


def early_quantities(case):
    """The figures of 1, 2 and 3 us for the case: what the resolution study compares."""
    return [q for q in QUANTITIES if case in q[4] and q[0].split("_")[-2] in ("1us", "2us", "3us")]


def print_study(case, rows):
    print(f"== {CASES[case]['title']}: resolution study (figures of 1, 2 and 3 us)")
    for resolution, particles, ours in rows:
        text = f"  resolution {resolution:g} ({particles:,} material particles):"
        for key, label, unit, *_ in early_quantities(case):
            text += f"  {label} {shown(ours[key]).strip()} {unit}"
        print(text)


def study_section(case, rows, ref, paper_particles):
    """The markdown table of the resolution study and a sentence on how the figures move."""
    quantities = early_quantities(case)
    header = ["resolution (of the paper's)", "material particles"] + [f"{label} ({unit})" for _, label, unit, *_ in quantities]
    table = [[f"{r:g}", f"{n:,}"] + [reportlib.number(ours[key]) for key, *_ in quantities] for r, n, ours in rows]
    table.append(["paper", f"{paper_particles:,}"] + [paper_values(ref, paper_key)[0] for _, _, _, paper_key, _ in quantities])
    lines = [f"Resolution study, {CASES[case]['title']} (`--resolutions`: every lattice spacing of the deck "
             "divided by the resolution, run to 3 us; resolution 1 is the run above):", "", reportlib.table(header, table), ""]
    parts = []
    for key, label, unit, paper_key, _ in quantities:
        fl = paper_values(ref, paper_key)[0]
        measured = [row for row in rows if row[2][key] is not None]
        if fl is None or not measured:
            continue
        by_resolution = sorted(measured, key=lambda row: row[0])
        finest = by_resolution[-1]
        nearest = min(measured, key=lambda row: abs(row[2][key] - fl))
        part = (f"{label}: {reportlib.relative_pct(finest[2][key], fl):+.1f} % from the paper's at our finest "
                f"resolution ({finest[0]:g}); nearest the paper's at resolution {nearest[0]:g} "
                f"({reportlib.number(nearest[2][key])} {unit})")
        if len(by_resolution) > 1:  # how far our own answer still moves
            coarser = by_resolution[-2]
            part += (f"; {reportlib.relative_pct(finest[2][key], coarser[2][key]):+.1f} % from resolution "
                     f"{coarser[0]:g} to {finest[0]:g}")
        parts.append(part)
    if parts:
        lines += ["Against the paper: " + "; ".join(parts) + ".", ""]
    return lines


def render(tessera, snapshot, field, png, contours=None, colour_range=None):
    command = [str(tessera), "render", str(snapshot), "--field", field, "--width", str(PANEL_WIDTH), "-o", str(png)]
    if contours:
        command += ["--contours", f"{contours:g}"]
    if colour_range:
        command += ["--range", f"{colour_range[0]:g}", f"{colour_range[1]:g}"]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise Failure(f"tessera render {snapshot} --field {field} failed: {result.stderr.strip()}")


def map_of(png):
    """The map of a `tessera render` picture, without its title band and colour bar: the
    rectangle of non-white pixels under the column where the map starts (the domain is all
    cells, void grey, so the map has no white inside)."""
    import matplotlib.image as mpimg
    image = mpimg.imread(png)[..., :3]
    coloured = np.any(image < 0.97, axis=2)
    columns = np.flatnonzero(coloured.any(axis=0))
    if columns.size == 0:
        raise Failure(f"{png} is blank")
    x0 = columns[0]
    rows = np.flatnonzero(coloured[:, x0 + 2])
    y0, y1 = rows[0], rows[-1] + 1
    return image[y0:y1, x0:x0 + PANEL_WIDTH]


def write_figures(case, out, figures, tessera, times_us=PICTURE_TIMES_US):
    """Figs. 12 / 14: pressure (1 GPa contours, interfaces) and materials at 1-8 us. Returns
    the two eight-panel figures written (times the run has no snapshot for are left blank)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import Normalize
    from matplotlib.cm import ScalarMappable

    number = CASES[case]["figure"]
    panels_dir = figures / case
    panels_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for field, contours, colour_range in (("pressure", CONTOUR_INTERVAL, PRESSURE_RANGE), ("material", None, None)):
        panels = []
        for t_us in times_us:
            found = snapshot_at(out, t_us * 1e-6, tolerance=1e-3 * t_us * 1e-6)
            if found is None:
                panels.append((t_us, None))
                continue
            png = panels_dir / f"{field}_{t_us:g}us.png"
            render(tessera, found[1], field, png, contours, colour_range)
            panels.append((t_us, png))
        if all(p is None for _, p in panels):
            continue
        columns = min(4, len(panels))
        rows = (len(panels) + columns - 1) // columns
        fig, axes = plt.subplots(rows, columns, figsize=(3.0 * columns, 3.45 * rows), squeeze=False)
        for ax in axes.flat[len(panels):]:
            ax.set_axis_off()
        for k, (ax, (t_us, png)) in enumerate(zip(axes.flat, panels)):
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"({chr(ord('a') + k)}) {t_us:g} µs", fontsize=9)
            if png is None:
                ax.text(0.5, 0.5, "no snapshot", ha="center", va="center", transform=ax.transAxes)
            else:
                ax.imshow(map_of(png), interpolation="antialiased")
        if field == "pressure":
            what = "pressure with 1 GPa contours and the material interfaces"
            fig.subplots_adjust(left=0.01, right=0.9, top=0.9, bottom=0.02, wspace=0.04, hspace=0.12)
            bar = fig.add_axes([0.92, 0.1, 0.015, 0.75])
            fig.colorbar(ScalarMappable(Normalize(colour_range[0] / 1e9, colour_range[1] / 1e9), cmap="viridis"),
                         cax=bar, label="pressure [GPa]")
        else:
            what = "materials: projectile dark, plate yellow, void grey"
            fig.subplots_adjust(left=0.01, right=0.99, top=0.9, bottom=0.02, wspace=0.04, hspace=0.12)
        fig.suptitle(f"Fig. {number}: {CASES[case]['title']}, {what}", fontsize=11)
        path = figures / f"fig{number}_{case}_{field}.png"
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    return written


QUANTITIES = [  # key, label, unit, paper key, cases
    ("centre_pressure_1us_GPa", "pressure at the projectile's centre, 1 us", "GPa", "centre_pressure_1us_GPa", ("al",)),
    ("max_pressure_1us_GPa", "largest pressure in the projectile, 1 us", "GPa", "max_pressure_1us_GPa", ("steel",)),
    ("min_pressure_2us_GPa", "lowest pressure in the materials, 2 us", "GPa", "min_pressure_2us_GPa", ("al",)),
    ("interface_min_pressure_1us_GPa", "lowest pressure at the steel-aluminium interface, 1 us", "GPa",
     "interface_min_pressure_1us_GPa", ("steel",)),
    ("interface_tension_x_1us_GPa", "largest tension sigma_x = -p + s_xx at the interface, 1 us", "GPa",
     "interface_tension_x_1us_GPa", ("steel",)),
    ("core_max_pressure_3to8us_GPa", "largest pressure in the projectile, 3-8 us (the focused core)", "GPa",
     "core_max_pressure_3to8us_GPa", ("steel",)),
    ("core_max_pressure_3us_GPa", "largest pressure in the projectile, 3 us (the focus)", "GPa",
     "core_max_pressure_3to8us_GPa", ("steel",)),
    ("penetration_8us_mm", "advance through the plate, 8 us", "mm", "penetration_8us_mm", ("al", "steel")),
    ("hole_width_8us_mm", "hole width, 8 us", "mm", "hole_width_8us_mm", ("al", "steel")),
    ("projectile_thickness_8us_mm", "projectile's thickness in x, 8 us", "mm", "projectile_thickness_8us_mm", ("al",)),
]


LABEL_WIDTH = max(len(label) for _, label, *_ in QUANTITIES) + 2


def paper_values(ref, key):
    value = ref.get(key)
    if value is None:
        return None, None
    if isinstance(value, dict):
        return value["fl"], value.get("ad_sph")
    return value, None


def shown(value, width=7):
    return f"{value:{width}.2f}" if value is not None else f"{'-':>{width}s}"


def print_case(case, out, ours, ref):
    print(f"== {CASES[case]['title']} ({out}; the run ends at {ours['end_us']:.3g} us)")
    for key, label, unit, paper_key, cases in QUANTITIES:
        fl, sph = paper_values(ref, paper_key)
        if case not in cases and key != "centre_pressure_1us_GPa":
            continue
        text = f"  {label + ':':{LABEL_WIDTH}s}{shown(ours[key])} {unit}"
        if ours[key] is None:
            text += " (not reached)"
        if fl is not None:
            text += f"   paper {fl}" + (f" (SPH {sph})" if sph is not None else "") + f" {unit}"
        print(text)
    for key, value in log_figures(out).items():
        print(f"  {key}: {value}")
    volume_sentence = volume_error_sentence(volume_error_figures(out))
    if volume_sentence:
        print(f"  {volume_sentence}")


def report_section(paper, done, missing, figures, base, times_us=PICTURE_TIMES_US, studies=None):
    lines = ["## High-velocity impacts (section 4.4, Figs. 12 and 14)", ""]
    setup = paper["setup"]
    lines.append("`validation/hv_impact.py --run --report` runs `examples/hv_impact_al.toml` and "
                 "`examples/hv_impact_steel.toml` (a 10 mm projectile at "
                 f"{setup['impact_velocity_m_s'] / 1e3:.1f} km/s on a 2 x 50 mm aluminium plate, CFL {setup['cfl']}) to 8 us. "
                 f"The paper has {setup['projectile_particles']:,} particles in the projectile, "
                 f"{setup['target_particles']:,} in the plate and {setup['total_particles']:,} in all, N_recon = {setup['n_recon']}.")
    lines.append("")
    for case, out, ours in done:
        log = log_figures(out)
        extra = []
        if "initial_particles" in log:
            extra.append(f"{log['initial_particles']:,} particles at the start")
        if "steps" in log:
            extra.append(f"{log['steps']:,} steps")
        if "void_removed" in log:
            extra.append(f"void particles {log['void_removed']:,} removed, {log['void_added']:,} added")
        if "particles_merged" in log:
            extra.append(f"{log['particles_merged']:,} crowded material particles merged into others "
                         "(docs/method.md, 'Crowded material particles merge')")
        if "energy_change" in log:
            extra.append(f"total energy change {log['energy_change']:.1e} (relative)")
        if "rebuilds" in log:
            rebuilt = f"{log['rebuilds']:,} mesh rebuilds"
            if "meshes_built" in log:
                rebuilt += f" ({log['meshes_built']:,} meshes built: a rebuild builds again after its void particles change"
                if log.get("wall_s"):
                    rebuilt += f"; {100 * log['rebuild_s'] / log['wall_s']:.0f} % of the wall time"
                rebuilt += ")"
            if "rebuilds_tangled" in log:
                rebuilt += (f", called for by the schedule {log['rebuilds_scheduled']:,} times, a tangled "
                            f"convected mesh {log['rebuilds_tangled']:,}, crushed void "
                            f"{log['rebuilds_crushed_void']:,}, particles that came or went "
                            f"{log['rebuilds_particles_changed']:,}")
            extra.append(rebuilt)
        if "dt_median_ns" in log:
            extra.append(f"timestep {log['dt_median_ns']:.2f} ns (median of the history rows; 1st percentile "
                         f"{log['dt_p1_ns']:.2f} ns), the materials' own CFL step, CFL (2V/P) / (c_L + |du|), in "
                         "every step: the kinematic void has no signal speed and never sets it (docs/method.md, "
                         "\"Timestep\" and \"Void particles\")")
        lines.append(reportlib.run_line(f"{CASES[case]['title']} ({', '.join(extra)})", out))
    for case in missing:
        lines.append(f"- {CASES[case]['title']}: **not run yet** (`validation/hv_impact.py --run --case {case}`)")
    lines.append("")
    if not done:
        lines.append("No case has been run yet: there is nothing to compare.")
        return "\n".join(lines) + "\n"
    for case, out, ours in done:
        ref = paper[CASES[case]["paper"]]
        rows, parts, unreached = [], [], []
        for key, label, unit, paper_key, cases in QUANTITIES:
            fl, sph = paper_values(ref, paper_key)
            if fl is None and key != "centre_pressure_1us_GPa":
                continue
            rows.append([f"{label} ({unit})", reportlib.number(ours[key]), fl, sph])
            if ours[key] is None:
                unreached.append(label)
            elif fl is not None:
                d = reportlib.relative_pct(ours[key], fl)
                text = f"{label} {d:+.1f} %"
                if sph is not None:
                    lo, hi = min(fl, sph), max(fl, sph)
                    text += " (between the paper's and SPH's)" if lo <= ours[key] <= hi else ""
                parts.append((abs(d), text))
        lines += [f"### {CASES[case]['title'].capitalize()} (Fig. {CASES[case]['figure']})", "",
                  reportlib.table(["figure", "ours", "paper (free-Lagrange)", "AUTODYN SPH"], rows), ""]
        close = [t for d, t in parts if d <= 5]
        far = [t for d, t in parts if d > 5]
        sentence = "Against the paper's free-Lagrange figures, (ours - paper) / |paper|: "
        if close:
            sentence += "within 5 %: " + "; ".join(close)
        if far:
            sentence += ("; " if close else "") + "more than 5 % off: " + "; ".join(far)
        if unreached:
            sentence += ("; " if close or far else "") + (f"not reached (the run ends at {ours['end_us']:.3g} us): "
                                                          + "; ".join(unreached))
        lines += [sentence + ".", ""]
        volume_sentence = volume_error_sentence(volume_error_figures(out))
        if volume_sentence:
            lines += [volume_sentence, ""]
        if studies and studies.get(case):
            lines += study_section(case, studies[case], ref, setup["projectile_particles"] + setup["target_particles"])
        if case == "steel" and ours.get("core_where"):  # the paper's core is the steel projectile's
            t, behind, y = ours["core_where"]
            lines += [f"The projectile's largest pressure from 3 us on is at {t:g} us, {behind:.2f} mm from "
                      f"its rear (its lowest x) and {y:+.2f} mm from the axis: the focused core the paper "
                      "finds 'very near the rear of the projectile', at no stated time.", ""]
        for path in figures.get(case, []):
            if "pressure" in path.name:
                caption = (f"Fig. {CASES[case]['figure']}: {CASES[case]['title']}, pressure (1 GPa contours) "
                           f"and material interfaces at {', '.join(f'{t:g}' for t in times_us)} us")
                lines += [reportlib.figure(path, caption, base), ""]
            else:
                lines += [f"The materials at the same times: `figures/{path.name}` in the runs' folder; each "
                          f"picture alone in `figures/{case}/`.", ""]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true")
    parser.add_argument("--case", choices=["al", "steel", "both"], default="both")
    parser.add_argument("--out", default=str(ROOT / "out" / "hv_impact"))
    parser.add_argument("--tessera", default=str(ROOT / "build" / "tessera"))
    parser.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for the runs")
    parser.add_argument("--set", action="append", default=[], help="override passed to tessera run")
    parser.add_argument("--no-figures", action="store_true", help="print the figures only, draw no pictures")
    parser.add_argument("--times", type=float, nargs="+", default=PICTURE_TIMES_US,
                        help="the pictures' times, us (default 1 2 ... 8, as Figs. 12 and 14)")
    parser.add_argument("--report", action="store_true",
                        help="also write the markdown section DIR/report.md (cases not run are listed as such)")
    parser.add_argument("--resolutions", type=float, nargs="+", default=[],
                        help="also run each case to 3 us with its spacings divided by each R (0.5: half the paper's)")
    args = parser.parse_args()
    if any(not r > 0 for r in args.resolutions):
        parser.error("--resolutions: each resolution must be > 0")
    paper = tomllib.load(open(ROOT / "validation" / "paper_numbers_hv_impact.toml", "rb"))
    cases = ["al", "steel"] if args.case == "both" else [args.case]
    base = pathlib.Path(args.out)
    done, missing, figures, failed = [], [], {}, False
    studies = {}
    if args.report and (base / "report.md").exists():
        (base / "report.md").unlink()  # never leave an earlier section for report.py to take
    try:
        for case in cases:
            out = base / case
            if args.run:
                try:
                    run_case(case, out, args.tessera, args.threads, args.set)
                except Failure as e:
                    if not args.report:
                        raise
                    print(f"hv_impact.py: {e}; reporting what it wrote", file=sys.stderr)
                    failed = True
            if args.report and not (out / "probes.csv").exists():
                missing.append(case)
                continue
            ours = measure(out)
            print_case(case, out, ours, paper[CASES[case]["paper"]])
            if not args.no_figures:
                figures[case] = write_figures(case, out, base / "figures", args.tessera, args.times)
                for path in figures[case]:
                    print(f"  wrote {path}")
            done.append((case, out, ours))
            rows = [(1.0, material_particles(out), ours)] if args.resolutions else []
            for resolution in args.resolutions:
                study = study_out(base, case, resolution)
                if args.run:
                    try:
                        run_case(case, study, args.tessera, args.threads,
                                 args.set + resolution_sets(case, resolution))
                    except Failure as e:
                        if not args.report:
                            raise
                        print(f"hv_impact.py: {e}", file=sys.stderr)
                        failed = True
                        continue
                if (study / "probes.csv").exists():
                    rows.append((resolution, material_particles(study), measure(study)))
            if len(rows) > 1:
                rows.sort(key=lambda row: row[0])
                print_study(case, rows)
                studies[case] = rows
        if args.report:
            missing += [c for c in CASES if c not in cases]
            base.mkdir(parents=True, exist_ok=True)
            section = base / "report.md"
            section.write_text(report_section(paper, done, missing, figures, base, args.times, studies))
            print(f"  wrote {section}")
        if failed:
            return 3
    except Failure as e:
        print(f"hv_impact.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
