#!/usr/bin/python3
"""Beryllium shell collapse (Howell & Ball 2002, section 4.2): our runs beside the paper.

    validation/shell_collapse.py [--run] [--case 50|45|40 ...] [--out DIR] [--report]

The three cases of Table II stop the inner surface at r0' = 50, 45 and 40 mm; they differ only
in the initial velocity at the inner face, u0 = 417.1, 454.7 and 490.2 m/s (eq. 55 gives the
rest of the shell; mesh, materials and CFL are the same, section 4.2.1). --run runs
examples/shell_collapse.toml for each chosen case (default all three) into DIR/<r0'>/, with
the case's u0 set by --set on the deck's velocity_radial region, to --end-time (190 us: past
the first elastic oscillation after the stop, about 30 us long) with a snapshot every
--snapshot-interval (2 us), on one thread unless --threads says otherwise. If the deck's void
is `motion = "paper"`, void.flow_time is set to the case's stopping time (eq. 49). Without
--run it reads the runs already in DIR (a DIR that holds history.csv itself is taken as the
run of the one --case given, 50 by default). With --report, a run that fails is reported as
failed with what it wrote before (the status is then 3).

It prints, beside the paper's numbers (validation/paper_numbers_shell_collapse.toml:
Tables II-V):
  - the initial kinetic energy and the stopping time, when 99.9 % of it is dissipated
    (Table III), interpolated between history rows;
  - the inner and outer radii (the mean radius of the Voronoi vertices on the shell's free
    surfaces, section 4.2.2) taken as the paper does, the median over the first elastic
    oscillation: from the first turning point after the stop (a minimum of the kinetic
    energy) to the next but one (a whole period), over the snapshots inside it; their
    errors against the incompressible theory (Table II) and beside AUTODYN's (Table IV).
    Also the radii at the last snapshot;
  - the middle radius r_m (the vertices between the shell's two middle rings, initially at
    90 mm) against the incompressible theory, sqrt(r0'^2 + R_m^2 - R0^2);
  - the circumferential symmetry sigma of eq. (57) with the smallest and largest deviation
    (Table V) at the snapshot nearest the stopping time, and at the last snapshot;
and writes DIR/<r0'>/radii.csv (the radii and sigma of every snapshot) and DIR/figures/:
fig3_energies.png (kinetic and internal energy, every case overlaid), fig4_radii.png (inner,
middle and outer radius against time, theory's stopping radii marked) and fig5_meshes.png
(the initial mesh and each case's mesh after the collapse). --report also writes the
markdown section DIR/report.md (validation/report.py assembles docs/validation.md).
"""
import argparse
import csv
import math
import os
import pathlib
import subprocess
import sys
import time
import tomllib

import h5py
import numpy as np

import reportlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
DECK = ROOT / "examples" / "shell_collapse.toml"
PLOT = ROOT / "scripts" / "plot.py"
END_TIME = 190e-6            # s: the 40 mm case stops at ~137 us; one elastic period ~30 us
SNAPSHOT_INTERVAL = 2e-6     # s: ~15 samples of the radii over the first elastic oscillation


class Failure(Exception):
    pass


def load_paper():
    with open(ROOT / "validation" / "paper_numbers_shell_collapse.toml", "rb") as f:
        paper = tomllib.load(f)
    paper["cases"] = {c["r0_stop_mm"]: c for c in paper["case"]}
    return paper


# ---------------------------------------------------------------------------------- running

def toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    raise Failure(f"cannot write {value!r} as TOML")


def case_overrides(deck, case, paper, end_time, snapshot_interval):
    """The --set overrides that make the deck's shell the case's: its u0 (Table II) on the
    region with velocity_radial (sign kept: the deck's is inwards), the end time and the
    snapshot interval, and void.flow_time (the case's stopping time) for the paper's void."""
    with open(deck, "rb") as f:
        d = tomllib.load(f)
    shells = [i for i, r in enumerate(d.get("region", [])) if "velocity_radial" in r]
    if len(shells) != 1:
        raise Failure(f"{deck}: expected one region with velocity_radial (the shell), found {len(shells)}")
    index = shells[0]
    radial = dict(d["region"][index]["velocity_radial"])
    u0 = paper["cases"][case]["u0_m_s"]
    radial["u0"] = -u0 if radial["u0"] < 0 else u0
    sets = [f"region[{index}].velocity_radial={toml_value(radial)}",
            f"run.end_time={end_time!r}", f"output.snapshot_interval={snapshot_interval!r}"]
    if d.get("void", {}).get("motion") == "paper":
        sets.append(f"void.flow_time={paper['cases'][case]['fl']['stop_time_us'] * 1e-6!r}")
    return sets


def run_case(deck, case, out, tessera, threads, sets):
    out.mkdir(parents=True, exist_ok=True)
    reportlib.clear_failure(out)
    for name in out.glob("snapshot_*.h5"):
        name.unlink()  # a shorter earlier run's snapshots would be read as this run's
    command = [str(tessera), "run", str(deck), "-o", str(out), "--quiet"]
    for s in sets:
        command += ["--set", s]
    print(f"running r0' = {case} mm into {out} ...", flush=True)
    started = time.monotonic()
    with open(out / "run.log", "w") as log:
        log.write(" ".join(command) + "\n")
        log.flush()
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                env=dict(os.environ, OMP_NUM_THREADS=str(threads))).returncode
    reportlib.record_run(out, time.monotonic() - started, threads)
    if status != 0:
        raise Failure(f"r0' = {case} mm: tessera exited with status {status}; see {out / 'run.log'}")


# -------------------------------------------------------------------------------- measuring

def read_history(path):
    if not path.exists():
        raise Failure(f"{path} is missing: run with --run first")
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data["time"], data["kinetic_energy"], data["internal_energy"]


def stopping_time(t, ke, fraction):
    """The first time the kinetic energy falls below (1 - fraction) of its initial value,
    interpolated linearly between the history rows either side; None if it never does."""
    threshold = (1.0 - fraction) * ke[0]
    below = np.flatnonzero(ke < threshold)
    if below.size == 0:
        return None
    k = below[0]
    if k == 0:
        return t[0]
    return t[k - 1] + (t[k] - t[k - 1]) * (ke[k - 1] - threshold) / (ke[k - 1] - ke[k])


def parabola_vertex(t, y, k):
    if k == 0 or k == len(t) - 1:
        return t[k]
    a, b, _ = np.polyfit(t[k - 1:k + 2], y[k - 1:k + 2], 2)
    return -b / (2 * a) if a > 0 else t[k]


def first_oscillation(t, ke, t_stop):
    """The first elastic oscillation after the stop: from the first minimum of the kinetic
    energy (a turning point of the shell) to the next but one, one whole period (the shell
    turns outwards at the first, inwards again at the third). The extremes are found with a
    hysteresis of a quarter of the kinetic energy's range after the stop, so the ripples of
    the shell's thickness modes are not taken for turning points. Returns (t_a, t_b) with
    t_b None when the run ends first (t_a None when it ends before the first turning point)."""
    start = int(np.searchsorted(t, t_stop))
    if start >= len(t) - 2:
        return None, None
    segment = ke[start:]
    h = 0.25 * (segment.max() - segment.min())
    minima, best, looking_for_minimum = [], start, True
    for i in range(start, len(t)):
        if looking_for_minimum:
            if ke[i] < ke[best]:
                best = i
            elif ke[i] > ke[best] + h:
                minima.append(best)
                looking_for_minimum, best = False, i
        else:
            if ke[i] > ke[best]:
                best = i
            elif ke[i] < ke[best] - h:
                looking_for_minimum, best = True, i
    turns = [parabola_vertex(t, ke, k) for k in minima]
    if not turns:
        return None, None
    return turns[0], (turns[2] if len(turns) >= 3 else None)


class Mesh:
    """A snapshot's particles and the faces of its Voronoi mesh (pairs of cells sharing an
    edge; cells are in particle order)."""

    def __init__(self, path):
        with h5py.File(path, "r") as f:
            self.time = float(f.attrs["time"])
            self.vertices = f["/mesh/vertices"][...]
            topology = f["/mesh/topology"][...]
            self.is_void = f["/fields/is_void"][...].astype(bool)
            self.x, self.y = f["/fields/x"][...], f["/fields/y"][...]
        cells, a, b, self.polygons = [], [], [], []
        at, cell = 0, 0
        while at < len(topology):
            count = int(topology[at + 1])
            ids = topology[at + 2:at + 2 + count]
            self.polygons.append(ids)
            cells.append(np.full(count, cell))
            a.append(ids)
            b.append(np.roll(ids, -1))
            at += 2 + count
            cell += 1
        cells, a, b = np.concatenate(cells), np.concatenate(a), np.concatenate(b)
        low, high = np.minimum(a, b), np.maximum(a, b)
        key = low.astype(np.int64) * len(self.vertices) + high
        order = np.argsort(key, kind="stable")
        key, cells, low, high = key[order], cells[order], low[order], high[order]
        pair = np.flatnonzero(key[1:] == key[:-1])  # an interior edge appears once per side
        self.left, self.right = cells[pair], cells[pair + 1]
        self.vertex_a, self.vertex_b = low[pair], high[pair]

    def mean_vertex_radius(self, faces, centre):
        ids = np.unique(np.concatenate([self.vertex_a[faces], self.vertex_b[faces]]))
        if ids.size == 0:
            return float("nan")
        return float(np.mean(np.hypot(self.vertices[ids, 0] - centre[0], self.vertices[ids, 1] - centre[1])))


class Shell:
    """The shell's rings, from the initial snapshot: the distinct initial radii of its
    particles (the rings lattice puts each ring on one radius), and the centre (their mean
    position). The shell's particles keep their order while void particles come and go."""

    def __init__(self, initial):
        shell = ~initial.is_void
        self.count = int(shell.sum())
        self.centre = (float(initial.x[shell].mean()), float(initial.y[shell].mean()))
        r = np.hypot(initial.x[shell] - self.centre[0], initial.y[shell] - self.centre[1])
        radii = np.unique(np.round(r, 7))
        self.rings = len(radii)
        self.ring = np.searchsorted(radii, np.round(r, 7))

    def measure(self, mesh):
        """Inner, middle and outer radius (mean radius of the Voronoi vertices on the shell's
        inner and outer free surfaces, and between its two middle rings), and eq. (57): sigma,
        the smallest and largest deviation of a shell particle's radius from its ring's mean, %."""
        shell = ~mesh.is_void
        if int(shell.sum()) != self.count:
            raise Failure(f"the shell has {int(shell.sum())} particles at t = {mesh.time * 1e6:.1f} us, "
                          f"{self.count} at the start")
        cx, cy = self.centre
        rp = np.hypot(mesh.x - cx, mesh.y - cy)
        ring = np.full(len(mesh.x), -1)
        ring[shell] = self.ring
        l, r = mesh.left, mesh.right
        surface = mesh.is_void[l] != mesh.is_void[r]
        vacuum = np.where(mesh.is_void[l], l, r)
        solid = np.where(mesh.is_void[l], r, l)
        inner = surface & (rp[vacuum] < rp[solid])
        outer = surface & (rp[vacuum] >= rp[solid])
        if self.rings % 2 == 0:
            m = self.rings // 2
            middle_faces = ((ring[l] == m - 1) & (ring[r] == m)) | ((ring[l] == m) & (ring[r] == m - 1))
            middle = mesh.mean_vertex_radius(np.flatnonzero(middle_faces), self.centre)
        else:  # the middle surface runs through a ring: its particles' mean radius
            middle = float(rp[shell][self.ring == self.rings // 2].mean())
        r_shell = rp[shell]
        relative = np.empty_like(r_shell)
        for i in range(self.rings):
            relative[self.ring == i] = r_shell[self.ring == i] / r_shell[self.ring == i].mean()
        deviation = 100 * (relative - 1)
        return {"time": mesh.time,
                "inner": mesh.mean_vertex_radius(np.flatnonzero(inner), self.centre),
                "middle": middle,
                "outer": mesh.mean_vertex_radius(np.flatnonzero(outer), self.centre),
                "sigma": math.sqrt(np.mean(deviation ** 2)),
                "min_dev": float(deviation.min()), "max_dev": float(deviation.max())}


def snapshots_of(out):
    return sorted(out.glob("snapshot_*.h5"))


def measure_case(paper, case, out):
    """Everything the tables and figures need from one case's run."""
    t, ke, ie = read_history(out / "history.csv")
    fraction = paper["setup"]["stopping_fraction"]
    t_stop = stopping_time(t, ke, fraction)
    t_a, t_b = first_oscillation(t, ke, t_stop) if t_stop is not None else (None, None)
    paths = snapshots_of(out)
    if not paths:
        raise Failure(f"{out} has no snapshots")
    initial = Mesh(paths[0])
    shell = Shell(initial)
    series = [shell.measure(initial)] + [shell.measure(Mesh(p)) for p in paths[1:]]
    with open(out / "radii.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time", "inner", "middle", "outer", "sigma_pct", "min_dev_pct", "max_dev_pct"])
        for s in series:
            writer.writerow([repr(s["time"]), repr(s["inner"]), repr(s["middle"]), repr(s["outer"]),
                             repr(s["sigma"]), repr(s["min_dev"]), repr(s["max_dev"])])
    times = np.array([s["time"] for s in series])
    result = {"case": case, "out": out, "t": t, "ke": ke, "ie": ie, "ke0": ke[0], "t_stop": t_stop,
              "t_end": t[-1], "window": (t_a, t_b), "series": series, "initial": series[0],
              "last": series[-1], "rings": shell.rings, "shell_particles": shell.count,
              "first_snapshot": paths[0], "last_snapshot": paths[-1]}
    # The paper's radii: the median over the first elastic oscillation.
    if t_a is not None:
        end = t_b if t_b is not None else t[-1]
        inside = [s for s in series if t_a - 1e-12 <= s["time"] <= end + 1e-12]
    else:
        inside = []
    result["window_complete"] = t_a is not None and t_b is not None
    result["window_samples"] = len(inside)
    if inside:
        result["radii"] = {k: float(np.median([s[k] for s in inside])) for k in ("inner", "middle", "outer")}
        result["radii_from"] = "median"
    else:
        result["radii"] = {k: series[-1][k] for k in ("inner", "middle", "outer")}
        result["radii_from"] = "last"
    # Table V's symmetry "at the end of the collapse": the snapshot nearest the stopping time.
    near = int(np.argmin(np.abs(times - t_stop))) if t_stop is not None else len(series) - 1
    result["symmetry"] = series[near]
    # The free surfaces' volumetric error (eq. 46) at every history row: the paper's "less
    # than 1 % throughout".
    with open(out / "history.csv") as f:
        surface = [abs(float(row["max_volume_error_surface"])) for row in csv.DictReader(f)
                   if row.get("max_volume_error_surface")]
    result["surface_volume_error_pct"] = 100.0 * max(surface) if surface else None
    result["meshes"] = {"initial": paths[0], "final": paths[-1]}
    if t_b is not None:  # Fig. 5: the mesh at the end of the first elastic oscillation
        result["meshes"]["final"] = paths[int(np.argmin(np.abs(times - t_b)))]
    return result


def theory_radii(paper, case):
    c, s = paper["cases"][case], paper["setup"]
    middle = math.sqrt(c["r0_stop_mm"] ** 2 + s["middle_radius_mm"] ** 2 - s["inner_radius_mm"] ** 2)
    return {"inner": c["r0_stop_mm"], "middle": middle, "outer": c["r1_stop_mm"]}


def errors(paper, r):
    theory = theory_radii(paper, r["case"])
    ad = paper["cases"][r["case"]]["ad_lag"]
    ad_radii = {"inner": theory["inner"] * (1 + ad["inner_err_pct"] / 100),
                "outer": theory["outer"] * (1 + ad["outer_err_pct"] / 100)}
    out = {}
    for key in ("inner", "middle", "outer"):
        ours = r["radii"][key] * 1e3
        out[key] = {"mm": ours, "theory": theory[key], "err": reportlib.relative_pct(ours, theory[key])}
        if key in ad_radii:
            out[key]["vs_ad"] = reportlib.relative_pct(ours, ad_radii[key])
    return out


# ---------------------------------------------------------------------------------- printing

def window_text(r):
    t_a, t_b = r["window"]
    if r["radii_from"] == "last":
        why = ("the run ends before the first turning point" if t_a is None else
               "no snapshot inside the oscillation")
        return f"at the last snapshot, t = {r['last']['time'] * 1e6:.1f} us ({why})"
    if not r["window_complete"]:
        n = r["window_samples"]
        return (f"median of {n} snapshot{'s' if n != 1 else ''} from {t_a * 1e6:.1f} us to the run's end "
                f"at {r['t_end'] * 1e6:.1f} us (the run ends inside the first elastic oscillation)")
    return (f"median of {r['window_samples']} snapshots over the first elastic oscillation, "
            f"{t_a * 1e6:.1f}-{t_b * 1e6:.1f} us")


def print_case(paper, r):
    c = paper["cases"][r["case"]]
    fl, ad, tv = c["fl"], c["ad_lag"], c["table_v"]
    e = errors(paper, r)
    stop = r["t_stop"]
    print(f"\n== beryllium shell collapse, r0' = {r['case']} mm (u0 = {c['u0_m_s']} m/s), "
          f"{r['rings']} rings x {r['shell_particles'] // r['rings']} ({r['out']})")
    print(f"{'':40s}{'Tessera':>12s}{'paper (fl)':>12s}{'AUTODYN':>10s}{'theory':>10s}")
    print(f"{'initial kinetic energy [MJ/m]':40s}{r['ke0'] / 1e6:12.4f}{fl['initial_ke_MJ']:12.4f}")
    print(f"{'stopping time (99.9 % of KE) [us]':40s}{(stop or float('nan')) * 1e6:12.1f}"
          f"{fl['stop_time_us']:12.1f}{ad['stop_time_us']:10.1f}")
    i0, o0 = r["initial"]["inner"] * 1e3, r["initial"]["outer"] * 1e3
    print(f"{'initial inner / outer radius [mm]':40s}{i0:6.2f}/{o0:5.2f}{'':22s}"
          f"{paper['setup']['inner_radius_mm']:4.0f}/{paper['setup']['outer_radius_mm']:3.0f}")
    print(f"  stopping radii: {window_text(r)}")
    for key, label in (("inner", "inner"), ("outer", "outer")):
        print(f"{label + ' radius [mm]':40s}{e[key]['mm']:12.2f}"
              f"{e[key]['theory'] * (1 + fl[label + '_err_pct'] / 100):12.2f}"
              f"{e[key]['theory'] * (1 + ad[label + '_err_pct'] / 100):10.2f}{e[key]['theory']:10.2f}")
        print(f"{label + ' radius error vs theory [%]':40s}{e[key]['err']:12.3f}"
              f"{fl[label + '_err_pct']:12.3f}{ad[label + '_err_pct']:10.3f}")
    print(f"{'middle radius [mm]':40s}{e['middle']['mm']:12.2f}{'':22s}{e['middle']['theory']:10.2f}")
    print(f"{'middle radius error vs theory [%]':40s}{e['middle']['err']:12.3f}")
    for key in ("inner", "outer"):
        print(f"{key + ' radius vs AUTODYN (Table V) [%]':40s}{e[key]['vs_ad']:12.3f}{tv[key + '_diff_pct']:12.3f}")
    last = r["last"]
    for key in ("inner", "outer"):
        ours = last[key] * 1e3
        print(f"{key + ' radius at t = %.0f us [mm]' % (last['time'] * 1e6):40s}{ours:12.2f}"
              f"{'':22s}{e[key]['theory']:10.2f}   ({reportlib.relative_pct(ours, e[key]['theory']):+.3f} %)")
    s = r["symmetry"]
    print(f"{'symmetry sigma, eq. (57), t = %.0f us [%%]' % (s['time'] * 1e6):40s}{s['sigma']:12.4f}{tv['sigma_pct']:12.4f}")
    print(f"{'min / max deviation [%]':40s}{s['min_dev']:+7.3f} /{s['max_dev']:+6.3f}"
          f"   {tv['min_dev_pct']:+.4f} / {tv['max_dev_pct']:+.4f}")
    print(f"{'sigma, min / max at t = %.0f us [%%]' % (last['time'] * 1e6):40s}{last['sigma']:12.4f}"
          f"   {last['min_dev']:.3f} / {last['max_dev']:.3f}")


# ---------------------------------------------------------------------------------- figures

def check(command, what):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise Failure(f"{what} failed (status {result.returncode}): {result.stderr.strip()}")


def write_figures(paper, results, figures):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    figures.mkdir(parents=True, exist_ok=True)
    written = []
    fig3 = figures / "fig3_energies.png"
    labels = [a for r in results for a in ("--label", f"{r['case']} mm")]
    check([str(PLOT), "energy", *[str(r["out"] / "history.csv") for r in results], *labels,
           "--curve", "kinetic_energy", "--curve", "internal_energy",
           "--title", "Fig. 3: kinetic and internal energy of the shell", "-o", str(fig3)], "Fig. 3")
    written.append(fig3)

    fig, axes = plt.subplots(1, len(results), figsize=(4.2 * len(results), 4.0), squeeze=False, sharey=True)
    for ax, r in zip(axes[0], results):
        times = np.array([s["time"] for s in r["series"]]) * 1e6
        theory = theory_radii(paper, r["case"])
        for key, colour in (("outer", "tab:blue"), ("middle", "tab:green"), ("inner", "tab:red")):
            ax.plot(times, [s[key] * 1e3 for s in r["series"]], color=colour, label=f"r_{key[0]}")
        for key, colour in (("outer", "tab:blue"), ("inner", "tab:red")):
            ax.axhline(theory[key], color=colour, linestyle=":", linewidth=1)
        if r["t_stop"] is not None:
            ax.axvline(r["t_stop"] * 1e6, color="grey", linewidth=0.8, linestyle="--")
        t_a, t_b = r["window"]
        if t_a is not None:
            ax.axvspan(t_a * 1e6, (t_b if t_b is not None else r["t_end"]) * 1e6, color="grey", alpha=0.15)
        ax.set_title(f"r0' = {r['case']} mm")
        ax.set_xlabel("time [µs]")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("radius [mm]")
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles, _ = axes[0][0].get_legend_handles_labels()
    handles += [Line2D([], [], color="black", linestyle=":", linewidth=1, label="theory's stop"),
                Line2D([], [], color="grey", linestyle="--", linewidth=0.8, label="99.9 % of KE gone"),
                Patch(color="grey", alpha=0.15, label="1st elastic oscillation")]
    axes[0][0].legend(handles=handles, loc="upper right", fontsize=7)
    fig.suptitle("Fig. 4: shell radii", fontsize=10)
    fig.tight_layout()
    fig4 = figures / "fig4_radii.png"
    fig.savefig(fig4, dpi=90)
    plt.close(fig)
    written.append(fig4)

    panels = [("(a) initial", results[0]["meshes"]["initial"])]
    panels += [(f"({'bcd'[i]}) r0' = {r['case']} mm", r["meshes"]["final"]) for i, r in enumerate(results)]
    columns = 2
    rows = (len(panels) + 1) // 2
    fig, axes = plt.subplots(rows, columns, figsize=(4.0 * columns, 4.0 * rows), squeeze=False)
    extent = paper["setup"]["outer_radius_mm"] * 1.05e-3
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, (title, path) in zip(axes.flat, panels):
        mesh = Mesh(path)
        polygons = [mesh.vertices[ids] for ids in mesh.polygons]
        colours = np.where(mesh.is_void, "white", "#9ecae1")
        ax.add_collection(PolyCollection(polygons, facecolors=colours, edgecolors="black", linewidths=0.12))
        ax.set_xlim(-extent, extent)
        ax.set_ylim(-extent, extent)
        ax.set_aspect("equal")
        ax.set_title(f"{title}, t = {mesh.time * 1e6:.0f} µs", fontsize=9)
    fig.suptitle("Fig. 5: the mesh (shell blue, void white)", fontsize=10)
    fig.tight_layout()
    fig5 = figures / "fig5_meshes.png"
    fig.savefig(fig5, dpi=110)
    plt.close(fig)
    written.append(fig5)
    return written


# ---------------------------------------------------------------------------------- report

def fmt(value, digits=2, sign=False):
    return reportlib.number(value, digits, sign)


def report_section(paper, results, missing, figures, base):
    lines = ["## Beryllium shell collapse (section 4.2, Tables II-V, Figs. 3-5)", ""]
    lines.append("`validation/shell_collapse.py --run --report` runs `examples/shell_collapse.toml` for the "
                 "three cases of Table II, which differ only in the initial velocity u0 at the inner face "
                 "(set with `--set` on the deck's `velocity_radial` region), to "
                 f"{END_TIME * 1e6:.0f} us with a snapshot every {SNAPSHOT_INTERVAL * 1e6:.0f} us. The "
                 "radii are the mean radius of the Voronoi vertices on the shell's surfaces; the paper's "
                 "stopping radii are their median over the first elastic oscillation after the stop.")
    lines.append("")
    for r in results:
        lines.append(reportlib.run_line(f"r0' = {r['case']} mm ({r['rings']} rings x "
                                        f"{r['shell_particles'] // r['rings']}, to {r['t_end'] * 1e6:.0f} us, "
                                        f"{len(r['series'])} snapshots)", r["out"]))
    for case in missing:
        lines.append(f"- r0' = {case} mm: **not run yet** (`validation/shell_collapse.py --run --case {case}`)")
    lines.append("")
    if not results:
        lines.append("No case has been run yet: there is nothing to compare.")
        return "\n".join(lines) + "\n"

    # Table III: energy and stopping time.
    rows, ke_diffs, stop_diffs = [], [], []
    for r in results:
        c = paper["cases"][r["case"]]
        ke = r["ke0"] / 1e6
        ke_diffs.append(reportlib.relative_pct(ke, c["fl"]["initial_ke_MJ"]))
        stop = r["t_stop"] * 1e6 if r["t_stop"] is not None else None
        if stop is not None:
            stop_diffs.append((r["case"], stop, c["fl"]["stop_time_us"], reportlib.relative_pct(stop, c["fl"]["stop_time_us"])))
        rows.append([r["case"], c["u0_m_s"], fmt(ke, 4), c["fl"]["initial_ke_MJ"], fmt(stop, 1),
                     c["fl"]["stop_time_us"], c["ad_lag"]["stop_time_us"]])
    lines += ["### Initial kinetic energy and stopping time (Tables II, III and IV)", "",
              reportlib.table(["r0' (mm)", "u0 (m/s)", "initial KE, ours (MJ/m)", "paper", "stopping time, ours (us)",
                               "paper", "AUTODYN"], rows), ""]
    sentence = (f"The initial kinetic energies are within {max(abs(d) for d in ke_diffs):.2f} % of Table III's, so "
                "the cases start as the paper's.")
    if stop_diffs:
        parts = []
        for case, stop, fl, d in stop_diffs:
            ad = paper["cases"][case]["ad_lag"]["stop_time_us"]
            where = ("between the paper's and AUTODYN's" if min(fl, ad) - 0.05 <= stop <= max(fl, ad) + 0.05
                     else "outside the range of the two codes")
            parts.append(f"{stop:.1f} us at {case} mm, {d:+.1f} % from the paper's {fl} us and "
                         f"{reportlib.relative_pct(stop, ad):+.1f} % from AUTODYN's {ad} us ({where})")
        spread = [100 * (c["fl"]["stop_time_us"] - c["ad_lag"]["stop_time_us"]) / c["fl"]["stop_time_us"]
                  for c in paper["cases"].values()]
        sentence += (f" Stopping times: {'; '.join(parts)}. The two codes themselves differ by "
                     f"{min(spread):.2f}-{max(spread):.2f} %.")
    else:
        sentence += " No run has dissipated 99.9 % of its kinetic energy: no stopping time."
    lines += [sentence, ""]

    # Table III/IV: radii against theory.
    rows, inner_errs, outer_errs, notes = [], [], [], []
    for r in results:
        c = paper["cases"][r["case"]]
        e = errors(paper, r)
        inner_errs.append((r["case"], e["inner"]["err"], c["fl"]["inner_err_pct"], c["ad_lag"]["inner_err_pct"]))
        outer_errs.append((r["case"], e["outer"]["err"], c["fl"]["outer_err_pct"], c["ad_lag"]["outer_err_pct"]))
        rows.append([r["case"], fmt(e["inner"]["mm"], 2), e["inner"]["theory"], fmt(e["inner"]["err"], 3, True),
                     f"{c['fl']['inner_err_pct']:+.3f}", f"{c['ad_lag']['inner_err_pct']:+.3f}",
                     fmt(e["outer"]["mm"], 2), f"{e['outer']['theory']:.2f}", fmt(e["outer"]["err"], 3, True),
                     f"{c['fl']['outer_err_pct']:+.3f}", f"{c['ad_lag']['outer_err_pct']:+.3f}"])
        notes.append(f"{r['case']} mm: {window_text(r)}")
    lines += ["### Stopping radii against the incompressible theory (Tables III and IV)", "",
              reportlib.table(["r0' (mm)", "inner, ours (mm)", "theory", "error, ours (%)", "paper", "AUTODYN",
                               "outer, ours (mm)", "theory", "error, ours (%)", "paper", "AUTODYN"], rows), ""]
    lines += ["Radii taken as: " + "; ".join(notes) + ".", ""]
    sentence = []
    for name, errs in (("inner", inner_errs), ("outer", outer_errs)):
        worst = max(abs(o) for _, o, _, _ in errs)
        closer = sum(abs(o) <= abs(fl) for _, o, fl, _ in errs)
        ad_level = sum(abs(o) <= max(abs(ad), 0.1) for _, o, _, ad in errs)
        sentence.append(f"the {name} radius is within {worst:.3f} % of theory ({'' if worst < 1 else 'not '}"
                        f"within the paper's 'better than 1 %'), closer than the paper's in {closer} of "
                        f"{len(errs)} case(s) and within AUTODYN's level (0.1 %) in {ad_level}")
    incomplete = [r["case"] for r in results if r["radii_from"] != "median" or not r["window_complete"]]
    text = "; ".join(sentence)
    text = text[0].upper() + text[1:] + "."
    if incomplete:
        text += (" For " + ", ".join(f"{c} mm" for c in incomplete) + " the run does not cover the first elastic "
                 "oscillation with its snapshots, so these radii are not yet the paper's definition.")
    lines += [text, ""]

    # Table V.
    rows, ratios = [], []
    for r in results:
        tv = paper["cases"][r["case"]]["table_v"]
        e = errors(paper, r)
        s = r["symmetry"]
        ratios.append((r["case"], s["sigma"], tv["sigma_pct"], s["min_dev"], s["max_dev"], tv["min_dev_pct"], tv["max_dev_pct"]))
        rows.append([r["case"], fmt(e["inner"]["vs_ad"], 3, True), f"{tv['inner_diff_pct']:+.3f}",
                     fmt(e["outer"]["vs_ad"], 3, True), f"{tv['outer_diff_pct']:+.3f}",
                     fmt(e["middle"]["err"], 3, True), f"{tv['middle_diff_pct']:+.3f}",
                     fmt(s["sigma"], 4), f"{tv['sigma_pct']:.4f}", fmt(s["min_dev"], 4, True), f"{tv['min_dev_pct']:+.4f}",
                     fmt(s["max_dev"], 4, True), f"{tv['max_dev_pct']:+.4f}", f"{s['time'] * 1e6:.0f}"])
    lines += ["### Radii against AUTODYN and circumferential symmetry (Table V, eq. 57)", "",
              reportlib.table(["r0' (mm)", "inner vs AUTODYN, ours (%)", "paper", "outer vs AUTODYN, ours (%)", "paper",
                               "middle, ours vs theory (%)", "paper's middle vs AUTODYN", "sigma, ours (%)", "paper",
                               "min dev, ours (%)", "paper", "max dev, ours (%)", "paper", "sigma at t (us)"], rows), ""]
    parts = []
    for case, sigma, p_sigma, lo, hi, p_lo, p_hi in ratios:
        if sigma <= p_sigma:
            parts.append(f"at {case} mm sigma = {sigma:.4f} % is at or below the paper's {p_sigma} %")
        else:
            parts.append(f"at {case} mm sigma = {sigma:.4f} % is {sigma / p_sigma:.0f} times the paper's {p_sigma} % "
                         f"(deviations {lo:+.3f} to {hi:+.3f} % against {p_lo:+.4f} to {p_hi:+.4f} %)")
    lines += ["AUTODYN's radii are Table IV's errors applied to the theory; AUTODYN's middle radius is not printed, "
              "so our middle radius is compared with the incompressible theory, sqrt(r0'^2 + R_m^2 - R0^2), "
              "beside the paper's difference to AUTODYN. Symmetry: " + "; ".join(parts) + ".", ""]
    surface = [(r["case"], r["surface_volume_error_pct"]) for r in results
               if r.get("surface_volume_error_pct") is not None]
    if surface:
        largest = max(v for _, v in surface)
        lines += ["Volumetric error at the free surfaces (eq. 46; history.csv's max_volume_error_surface, "
                  "every history row of the run): the largest is "
                  + ", ".join(f"{v:.2f} % at {case} mm" for case, v in surface)
                  + (", within the paper's 'less than 1 % throughout'." if largest < 1.0
                     else ", above the paper's 'less than 1 % throughout'."), ""]

    lines += ["### Figures", ""]
    captions = {"fig3_energies.png": "Fig. 3: kinetic and internal energy, every case run",
                "fig4_radii.png": "Fig. 4: inner, middle and outer radius against time",
                "fig5_meshes.png": "Fig. 5: the initial mesh and the meshes after the collapse"}
    for path in figures:
        lines += [reportlib.figure(path, captions.get(path.name, path.name), base), ""]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------- main

def main():
    paper = load_paper()
    known = sorted(paper["cases"], reverse=True)
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the deck for each case first")
    parser.add_argument("--case", type=int, action="append", choices=known,
                        help="inner stopping radius r0' of a Table II case, mm (repeatable; default all three)")
    parser.add_argument("--out", default=str(ROOT / "out" / "shell_collapse"))
    parser.add_argument("--deck", default=str(DECK))
    parser.add_argument("--tessera", default=str(ROOT / "build" / "tessera"))
    parser.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for the runs")
    parser.add_argument("--end-time", type=float, default=END_TIME, help="s")
    parser.add_argument("--snapshot-interval", type=float, default=SNAPSHOT_INTERVAL, help="s")
    parser.add_argument("--set", action="append", default=[], help="another override for tessera run")
    parser.add_argument("--report", action="store_true", help="also write the markdown section DIR/report.md")
    args = parser.parse_args()
    cases = args.case or known
    cases = [c for c in known if c in cases]
    out = pathlib.Path(args.out)
    single = (out / "history.csv").exists() and not args.run
    failed = False
    if args.report and (out / "report.md").exists():
        (out / "report.md").unlink()  # never leave an earlier section for report.py to take
    if single and len(cases) > 1:
        cases = [50]
    directories = {c: (out if single else out / str(c)) for c in cases}
    try:
        if args.run:
            for case in cases:
                sets = case_overrides(args.deck, case, paper, args.end_time, args.snapshot_interval) + args.set
                try:
                    run_case(args.deck, case, directories[case], args.tessera, args.threads, sets)
                except Failure as e:
                    if not args.report:
                        raise
                    print(f"shell_collapse.py: {e}; reporting what it wrote", file=sys.stderr)
                    failed = True
        results, missing = [], []
        for case in cases:
            if args.report and not (directories[case] / "history.csv").exists():
                missing.append(case)
                continue
            results.append(measure_case(paper, case, directories[case]))
        for r in results:
            print_case(paper, r)
        figures = write_figures(paper, results, out / "figures") if results else []
        for path in figures:
            print(f"  wrote {path}")
        if args.report:
            missing += [c for c in known if c not in cases]
            section = out / "report.md"
            out.mkdir(parents=True, exist_ok=True)
            section.write_text(report_section(paper, results, sorted(missing, reverse=True), figures, out))
            print(f"  wrote {section}")
        if failed:
            return 3
        if any(r["t_stop"] is None for r in results):
            return 1
    except Failure as e:
        print(f"shell_collapse.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
