#!/usr/bin/python3
"""Low-velocity impact (Howell & Ball 2002, section 4.3): our runs beside the paper.

    validation/lv_impact.py [--run] [--resolution N ...] [--quick] [--out DIR] [--report]

--run runs examples/lv_impact.toml at each chosen resolution of Table VI (particles, void
included: 4800, 19200, 30000, 76800, 120000; default all five; --quick: 4800 only), with that
resolution's N_recon as run.mesh_rebuild_every, into DIR/<particles>/ (on one thread unless
--threads says otherwise: Table VI's relative costs need the same threads for every run).
Without --run it reads the runs already in DIR. It prints, beside the paper's numbers
(validation/paper_numbers_lv_impact.toml):
  - the energy error at 3 us, |E_total(3 us) - KE_projectile(0)| / KE_projectile(0);
  - the minimum of the projectile's internal energy near 1.35 us (Fig. 7a), and the observed
    order of convergence from it (the paper: the change from 4,800 to 19,200 particles is
    just over twice that from 19,200 to 76,800);
  - the wall time and the cost relative to the 4,800-particle run (Table VI's last column);
  - the lowest and highest sigma_x in the materials at 2 us (Fig. 8c);
and writes DIR/figures/: fig7a_energies.png (projectile and target energies, all resolutions
overlaid), fig8_<field>_<t>us.png (sigma_x with the paper's 0.15 GPa contours, and pressure,
at 2 and 3 us, finest resolution) and fig9_<field>.png (the five probes' u, p, rho and
sigma_x, finest resolution). --report also writes the markdown section DIR/report.md, the
resolutions not run listed as such (validation/report.py assembles docs/validation.md); with
--report a resolution whose run fails is listed as failed and the others go on (status 3).
"""
import argparse
import math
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
DECK = ROOT / "examples" / "lv_impact.toml"
PLOT = ROOT / "scripts" / "plot.py"
N_REGIONS = 3                    # the deck's void, target and projectile: one lattice spacing
IE_MIN_WINDOW_US = (0.8, 2.0)    # where to look for Fig. 7a's minimum (the paper: ~1.35 us)
FIG9_FIELDS = ["u", "pressure", "density", "stress_xx"]
FIG8_TIMES_US = [2.0, 3.0]
MAX_ORDER = 20.0                 # an observed order past this is no convergence at all
ENERGY_COLUMNS = ["kinetic_energy_projectile", "internal_energy_projectile",
                  "kinetic_energy_target", "internal_energy_target", "total_energy"]


class Failure(Exception):
    pass


def load_paper():
    with open(ROOT / "validation" / "paper_numbers_lv_impact.toml", "rb") as f:
        return tomllib.load(f)


def spacing_m(paper, resolution):
    """Table VI's grid as a lattice spacing: dx = dy (section 4.3.1)."""
    return paper["setup"]["domain_mm"][0] * 1e-3 / resolution["grid"][0]


def run_one(paper, resolution, out, tessera, threads):
    """Runs the deck at one resolution; returns the wall seconds measured around it."""
    out.mkdir(parents=True, exist_ok=True)
    reportlib.clear_failure(out)
    h = spacing_m(paper, resolution)
    command = [str(tessera), "run", str(DECK), "-o", str(out), "--quiet",
               "--set", f"run.mesh_rebuild_every={resolution['n_recon']}"]
    for region in range(N_REGIONS):
        command += ["--set", f"region[{region}].spacing={h!r}"]
    environment = dict(os.environ, OMP_NUM_THREADS=str(threads))
    print(f"running {resolution['particles']} particles (h = {h * 1e3:g} mm, "
          f"N_recon = {resolution['n_recon']}) into {out} ...", flush=True)
    started = time.monotonic()
    with open(out / "run.log", "w") as log:
        log.write(" ".join(command) + "\n")
        log.flush()
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                env=environment).returncode
    wall = time.monotonic() - started
    if status != 0:
        raise Failure(f"{resolution['particles']} particles: tessera exited with status "
                      f"{status}; see {out / 'run.log'}")
    reportlib.record_run(out, wall, threads)
    return wall


def read_history(path):
    if not path.exists():
        raise Failure(f"{path} is missing: run with --run first")
    data = np.genfromtxt(path, delimiter=",", names=True)
    for column in ENERGY_COLUMNS:
        if column not in data.dtype.names:
            raise Failure(f"{path} has no column {column} (made by an older tessera?)")
    return data


def energy_error_pct(history):
    """Section 4.3.2: the total energy at the end against the projectile's initial KE."""
    initial = history["kinetic_energy_projectile"][0]
    return abs(history["total_energy"][-1] - initial) / initial * 100.0


def internal_energy_minimum(history):
    """Fig. 7a's minimum of the projectile's internal energy: the lowest row in the window,
    refined by the parabola through it and its two neighbours. Returns (t [us], E [J/m])."""
    t = history["time"] * 1e6
    e = history["internal_energy_projectile"]
    inside = np.flatnonzero((t >= IE_MIN_WINDOW_US[0]) & (t <= IE_MIN_WINDOW_US[1]))
    if inside.size < 3:
        raise Failure(f"the history has fewer than 3 rows in {IE_MIN_WINDOW_US} us")
    k = inside[np.argmin(e[inside])]
    if k in (inside[0], inside[-1]):
        raise Failure(f"the projectile's internal energy has no minimum inside "
                      f"{IE_MIN_WINDOW_US} us (lowest at the window's edge, {t[k]:.3f} us)")
    a, b, c = np.polyfit(t[k - 1:k + 2], e[k - 1:k + 2], 2)
    if a <= 0:
        return t[k], e[k]
    vertex = -b / (2 * a)
    return vertex, c - b * b / (4 * a)


def observed_order(h, f):
    """Observed order p of convergence from three solutions f at spacings h (fine to coarse),
    for any refinement ratios: f = f_exact + C h^p through the three gives
    e32 / e21 = r21^p (r32^p - 1) / (r21^p - 1), with e21 = f2 - f1, e32 = f3 - f2 and
    r21 = h2 / h1, r32 = h3 / h2 (the equation of Roache's GCI), solved by bisection. None when
    the changes are not monotone or no order up to MAX_ORDER fits."""
    e21, e32 = f[1] - f[0], f[2] - f[1]
    if e21 == 0 or e32 == 0 or e32 / e21 < 0:
        return None
    r21, r32 = h[1] / h[0], h[2] / h[1]
    target = e32 / e21

    def mismatch(p):
        return r21 ** p * (r32 ** p - 1) / (r21 ** p - 1) - target

    low, high = 1e-6, MAX_ORDER
    if mismatch(low) > 0 or mismatch(high) < 0:
        return None
    for _ in range(200):
        middle = 0.5 * (low + high)
        if mismatch(middle) < 0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)


def wall_seconds(out):
    path = out / "wall_seconds.txt"
    if not path.exists():
        return None, None
    wall, threads = path.read_text().split()
    return float(wall), int(threads)


def log_summary(out):
    text = (out / "run.log").read_text() if (out / "run.log").exists() else ""
    m = re.search(r"done: (\d+) steps, (\d+) mesh rebuilds", text)
    return (int(m.group(1)), int(m.group(2))) if m else (None, None)


def snapshot_at(out, t_us):
    best = None
    for path in sorted(out.glob("snapshot_*.h5")):
        with h5py.File(path, "r") as f:
            t = f.attrs["time"] * 1e6
        if best is None or abs(t - t_us) < abs(best[0] - t_us):
            best = (t, path)
    if best is None or abs(best[0] - t_us) > 0.01:
        raise Failure(f"{out} has no snapshot at {t_us} us")
    return best[1]


def stress_extremes_gpa(path):
    """The lowest and highest sigma_x among the materials' particles."""
    with h5py.File(path, "r") as f:
        stress = f["/fields/stress_xx"][...]
        matter = f["/fields/is_void"][...] == 0
    return stress[matter].min() / 1e9, stress[matter].max() / 1e9


def check(command, what):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise Failure(f"{what} failed (status {result.returncode}): {result.stderr.strip()}")


def write_figures(paper, runs, figures, tessera):
    """Figs. 7a (every run), 8 and 9 (the finest run). Returns the files written."""
    figures.mkdir(parents=True, exist_ok=True)
    written = []
    labels = []
    for resolution, _ in runs:
        labels += ["--label", f"{resolution['particles']}"]
    curves = [a for column in ENERGY_COLUMNS for a in ("--curve", column)]
    fig7 = figures / "fig7a_energies.png"
    check([str(PLOT), "energy", *[str(out / "history.csv") for _, out in runs], *labels, *curves,
           "--title", "Fig. 7a: projectile and target energies", "-o", str(fig7)], "Fig. 7a")
    written.append(fig7)
    finest_resolution, finest = runs[-1]
    n = finest_resolution["particles"]
    interval = paper["results"]["fig8_contour_interval_GPa"] * 1e9
    for t_us in FIG8_TIMES_US:
        snapshot = snapshot_at(finest, t_us)
        for field, contours in (("stress_xx", interval), ("pressure", interval)):
            png = figures / f"fig8_{field}_{t_us:g}us.png"
            check([str(tessera), "render", str(snapshot), "--field", field, "--contours",
                   f"{contours:g}", "-o", str(png)], f"Fig. 8 ({field}, {t_us} us)")
            written.append(png)
    for field in FIG9_FIELDS:
        png = figures / f"fig9_{field}.png"
        check([str(PLOT), "probes", str(finest / "probes.csv"), "--field", field, "--title",
               f"Fig. 9: {field} at points 1-5 ({n} particles)", "-o", str(png)], f"Fig. 9 ({field})")
        written.append(png)
    return written


def collect(paper, runs):
    """Our numbers for each run, and the convergence figures across them."""
    rows = []
    base = wall_seconds(runs[0][1])[0] if runs and runs[0][0]["particles"] == 4800 else None
    minima = []
    for resolution, out in runs:
        history = read_history(out / "history.csv")
        if abs(history["time"][-1] - paper["setup"]["end_time_us"] * 1e-6) > 1e-12:
            raise Failure(f"{out}: the run ended at {history['time'][-1] * 1e6:.4g} us, not 3 us")
        t_min, e_min = internal_energy_minimum(history)
        minima.append((spacing_m(paper, resolution), e_min))
        wall, threads = wall_seconds(out)
        steps, _ = log_summary(out)
        rows.append({"resolution": resolution, "out": out, "steps": steps,
                     "energy_error_pct": energy_error_pct(history), "t_min": t_min, "e_min": e_min,
                     "wall": wall, "threads": threads,
                     "relative": wall / base if wall and base else None,
                     "max_verr": float(np.max(history["max_volume_error_surface"]))})
    stress = stress_extremes_gpa(snapshot_at(runs[-1][1], 2.0)) if runs else None
    return rows, convergence(paper, runs, minima), stress


def convergence(paper, runs, minima):
    """The observed order from the internal-energy minimum: the paper's triple 4,800 /
    19,200 / 76,800 (h halved twice) when run, and every run triple of consecutive sizes."""
    result = {"paper_triple": None, "finest_two": None, "orders": []}
    by_particles = {r["particles"]: m for (r, _), m in zip(runs, minima)}
    if all(n in by_particles for n in (4800, 19200, 76800)):
        f = [by_particles[n][1] for n in (4800, 19200, 76800)]
        ratio = (f[1] - f[0]) / (f[2] - f[1]) if f[2] != f[1] else float("inf")
        result["paper_triple"] = {"ratio": ratio,
                                  "order": math.log2(abs(ratio)) if ratio else float("nan"),
                                  "change_pct": abs(f[2] - f[1]) / abs(f[2]) * 100}
    if len(runs) >= 2:
        fine, next_fine = minima[-1][1], minima[-2][1]
        result["finest_two"] = {"names": (runs[-2][0]["particles"], runs[-1][0]["particles"]),
                                "change_pct": abs(fine - next_fine) / abs(fine) * 100}
    for k in range(len(runs) - 2):
        triple = [minima[k + 2], minima[k + 1], minima[k]]  # fine to coarse
        p = observed_order([m[0] for m in triple], [m[1] for m in triple])
        result["orders"].append((" / ".join(str(runs[k + j][0]["particles"]) for j in range(3)), p))
    return result


def report(paper, runs):
    """Prints our numbers beside the paper's, one resolution a row. Returns what it printed
    from, for the markdown section."""
    results = paper["results"]
    rows, conv, stress = collect(paper, runs)
    print(f"\n== low-velocity impact, section 4.3 (paper: validation/paper_numbers_lv_impact.toml)")
    print(f"{'particles':>9} {'N_recon':>7} {'steps':>6} {'E error 3us':>12} {'IE_p min':>10} "
          f"{'at':>7} {'wall':>8} {'rel. cost':>9} {'paper':>6} {'max V_ERR':>9}")
    for row in rows:
        resolution, wall = row["resolution"], row["wall"]
        relative = f"{row['relative']:9.2f}" if row["relative"] else f"{'-':>9}"
        print(f"{resolution['particles']:>9} {resolution['n_recon']:>7} {row['steps'] or '-':>6} "
              f"{row['energy_error_pct']:11.2e}% {row['e_min']:10.2f} {row['t_min']:5.3f}us "
              f"{(f'{wall:7.1f}s' if wall else '-'):>8} {relative} {resolution['relative_time']:6.1f} "
              f"{row['max_verr']:9.3f}")
    print(f"  energy error at 3 us: paper {results['energy_error_3us_pct']['fl']} % (Euler "
          f"{results['energy_error_3us_pct']['euler']} %, AUTODYN Lagrange "
          f"{results['energy_error_3us_pct']['ad_lag']} %, SPH {results['energy_error_3us_pct']['ad_sph']} %)")
    print(f"  projectile internal-energy minimum: paper near "
          f"{results['internal_energy_minimum_time_us']} us (Fig. 7a, J/m not printed)")
    if runs and wall_seconds(runs[0][1])[1]:
        print(f"  wall times on {wall_seconds(runs[0][1])[1]} thread(s); paper's 4,800-particle run: "
              f"{results['coarsest_run_seconds']} s on a Pentium III 450 MHz")
    if conv["paper_triple"]:
        c = conv["paper_triple"]
        print(f"  change of the minimum 4,800 -> 19,200 over 19,200 -> 76,800: {c['ratio']:.2f} "
              f"(paper: 'just over {paper['results']['internal_energy_minimum_change_ratio']:g}', "
              f"first order); observed order {c['order']:.2f}")
        print(f"  19,200 -> 76,800 change of the minimum: {c['change_pct']:.2f} %")
    if conv["finest_two"]:
        c = conv["finest_two"]
        print(f"  change of the minimum between the two finest runs ({c['names'][0]} -> {c['names'][1]}): "
              f"{c['change_pct']:.2f} % (paper: energy levels of the two "
              f"finest typically within {paper['results']['finest_two_change_pct']} %)")
    for names, p in conv["orders"]:
        print(f"  observed order from the minimum, {names}: "
              f"{'none (not monotone, or no order fits)' if p is None else f'{p:.2f}'} (paper's GCI: never below "
              f"{paper['results']['observed_order_min_gci']})")
    low, high = stress
    print(f"  sigma_x in the materials at 2 us ({runs[-1][0]['particles']} particles): lowest "
          f"{low:.2f} GPa, highest {high:.2f} GPa; paper (Fig. 8c) 'tensile ... approximately "
          f"{results['min_stress_xx_2us_GPa']} GPa' (sign as printed)")
    return rows, conv, stress


def report_section(paper, runs, missing, collected, figures, base, failed=None):
    """The markdown section: Table VI and the section's figures beside ours."""
    results = paper["results"]
    lines = ["## Low-velocity impact (section 4.3, Table VI, Figs. 7a, 8 and 9)", ""]
    lines.append("`validation/lv_impact.py --run --report` runs `examples/lv_impact.toml` at the five resolutions "
                 "of Table VI (particles with the void, N_recon as Table VI's), each on one thread, to 3 us.")
    lines.append("")
    for resolution, out in runs:
        lines.append(reportlib.run_line(f"{resolution['particles']} particles", out))
    for particles, message in sorted((failed or {}).items()):
        lines.append(f"- {particles} particles; **failed**: {message} (not in the tables)")
    for resolution in missing:
        lines.append(f"- {resolution['particles']} particles: **not run yet** "
                     f"(`validation/lv_impact.py --run --resolution {resolution['particles']}`)")
    lines.append("")
    if not runs:
        lines.append("No resolution has a complete run: there is nothing to compare.")
        return "\n".join(lines) + "\n"
    rows, conv, stress = collected
    e = results["energy_error_3us_pct"]
    table = []
    for row in rows:
        r = row["resolution"]
        table.append([r["particles"], f"{r['grid'][0]} x {r['grid'][1]}", r["n_recon"], row["steps"],
                      f"{row['energy_error_pct']:.1e}", f"{row['e_min']:.1f}", f"{row['t_min']:.3f}",
                      reportlib.duration(row["wall"]) if row["wall"] else None,
                      f"{row['relative']:.2f}" if row["relative"] else None, r["relative_time"],
                      f"{100 * row['max_verr']:.1f}"])
    lines += ["### Table VI: resolutions, energy error and cost", "",
              reportlib.table(["particles", "grid", "N_recon", "steps", "energy error at 3 us, ours (%)",
                               "projectile IE minimum (J/m)", "at (us)", "wall time", "relative cost, ours",
                               "paper", "largest surface V_ERR (%)"], table), ""]
    worst = max(row["energy_error_pct"] for row in rows)
    costs = [(row["resolution"]["particles"], row["relative"], row["resolution"]["relative_time"])
             for row in rows if row["relative"]]
    sentence = (f"Energy error at 3 us: at most {worst:.1e} % against the paper's {e['fl']} % (Euler {e['euler']} %, "
                f"AUTODYN Lagrange {e['ad_lag']} %, SPH {e['ad_sph']} %): "
                f"{'better than the paper at every resolution run' if worst < e['fl'] else 'not at the paper level'}. ")
    times = [row["t_min"] for row in rows]
    span = f"{min(times):.2f}" if f"{min(times):.2f}" == f"{max(times):.2f}" else f"{min(times):.2f}-{max(times):.2f}"
    sentence += (f"The projectile's internal-energy minimum falls at {span} us "
                 f"(paper: about {results['internal_energy_minimum_time_us']} us). ")
    if costs:
        sentence += ("Relative cost: " + ", ".join(f"{n}: {ours:.1f} (paper {theirs})" for n, ours, theirs in costs) + ". ")
    else:
        sentence += "No relative cost: the 4,800-particle run with a recorded wall time is missing. "
    verr = max(row["max_verr"] for row in rows) * 100
    sentence += (f"The largest surface volumetric error is {verr:.1f} % "
                 f"({'within' if verr < 1 else 'above'} the paper's 'less than 1 %' of the shell problem).")
    lines += [sentence, ""]

    lines += ["### Convergence of the projectile's internal-energy minimum (Fig. 7a)", ""]
    conv_rows = []
    if conv["paper_triple"]:
        c = conv["paper_triple"]
        conv_rows.append(["change 4,800 -> 19,200 over 19,200 -> 76,800", f"{c['ratio']:.2f}",
                          f"just over {results['internal_energy_minimum_change_ratio']:g}"])
        conv_rows.append(["observed order from it", f"{c['order']:.2f}", "about 1 (first order)"])
    if conv["finest_two"]:
        c = conv["finest_two"]
        conv_rows.append([f"change between the two finest ({c['names'][0]} -> {c['names'][1]}), %",
                          f"{c['change_pct']:.2f}", f"typically < {results['finest_two_change_pct']}"])
    for names, p in conv["orders"]:
        conv_rows.append([f"observed order, {names}", "none" if p is None else f"{p:.2f}",
                          f"GCI: never below {results['observed_order_min_gci']}"])
    if conv_rows:
        lines += [reportlib.table(["figure", "ours", "paper"], conv_rows), ""]
        parts = []
        if conv["paper_triple"]:
            ratio = conv["paper_triple"]["ratio"]
            parts.append(f"the ratio of successive changes is {ratio:.2f} against the paper's just over "
                         f"{results['internal_energy_minimum_change_ratio']:g} "
                         f"({'consistent with' if 1.6 <= ratio <= 3.0 else 'not'} first order like the paper's)")
        if conv["finest_two"]:
            change = conv["finest_two"]["change_pct"]
            parts.append(f"the two finest runs differ by {change:.2f} % "
                         f"({'within' if change < results['finest_two_change_pct'] else 'more than'} the paper's "
                         f"{results['finest_two_change_pct']} %)")
        lines += ["Convergence: " + "; ".join(parts) + ".", ""]
    else:
        lines += ["One resolution only: no convergence figure (Table VI's five resolutions need "
                  "`validation/lv_impact.py --run`).", ""]
    low, high = stress
    lines += ["### Stress at 2 us (Fig. 8c)", "",
              reportlib.table(["figure", "ours", "paper"],
                              [[f"lowest sigma_x in the materials at 2 us, GPa ({runs[-1][0]['particles']} particles)",
                                f"{low:.2f}", f"about {results['min_stress_xx_2us_GPa']} ('tensile')"],
                               ["highest sigma_x in the materials at 2 us, GPa", f"{high:.2f}", None]]), "",
              f"The lowest sigma_x at 2 us is {low:.2f} GPa, {low / results['min_stress_xx_2us_GPa']:.2f} times the "
              f"paper's {results['min_stress_xx_2us_GPa']} GPa; the paper calls its value the largest tension, while "
              f"with sigma_x = -p + s_x ours is compression (the highest, {high:.2f} GPa, is our largest tension), so "
              "the sign conventions may differ and the comparison is of magnitudes only.", ""]
    lines += ["### Figures", ""]
    wanted = {"fig7a_energies.png": "Fig. 7a: projectile and target energies, every resolution run",
              "fig8_stress_xx_2us.png": "Fig. 8: sigma_x at 2 us, 0.15 GPa contours (finest run)",
              "fig9_stress_xx.png": "Fig. 9: sigma_x at the five probes (finest run)"}
    for path in figures:
        if path.name in wanted:
            lines += [reportlib.figure(path, wanted[path.name], base), ""]
    others = [p.name for p in figures if p.name not in wanted]
    if others:
        lines += ["Also drawn, in the runs' figures/ folder: " + ", ".join(others) + ".", ""]
    return "\n".join(lines) + "\n"


def main():
    paper = load_paper()
    known = [r["particles"] for r in paper["resolution"]]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the deck first")
    parser.add_argument("--resolution", type=int, action="append", choices=known,
                        help="particles of a Table VI resolution (repeatable; default all five)")
    parser.add_argument("--quick", action="store_true", help="only the 4,800-particle run")
    parser.add_argument("--out", default=str(ROOT / "out" / "lv_impact"))
    parser.add_argument("--tessera", default=str(ROOT / "build" / "tessera"))
    parser.add_argument("--threads", type=int, default=1, help="OMP_NUM_THREADS for the runs")
    parser.add_argument("--report", action="store_true",
                        help="also write the markdown section DIR/report.md (runs not made are listed as such)")
    args = parser.parse_args()
    chosen = [4800] if args.quick else sorted(set(args.resolution or known))
    resolutions = [r for r in paper["resolution"] if r["particles"] in chosen]
    out = pathlib.Path(args.out)
    runs = [(r, out / str(r["particles"])) for r in resolutions]
    if args.report and (out / "report.md").exists():
        (out / "report.md").unlink()  # never leave an earlier section for report.py to take
    failed = {}
    try:
        if args.run:
            for resolution, directory in runs:
                try:
                    run_one(paper, resolution, directory, args.tessera, args.threads)
                except Failure as e:
                    if not args.report:
                        raise
                    print(f"lv_impact.py: {e}; reporting the others", file=sys.stderr)
                    failed[resolution["particles"]] = reportlib.failure(directory) or str(e)
        missing = []
        if args.report:
            for r, d in runs:
                if r["particles"] not in failed and reportlib.failure(d):
                    failed[r["particles"]] = reportlib.failure(d)
            missing = [r for r, d in runs if not (d / "history.csv").exists() and r["particles"] not in failed]
            missing += [r for r in paper["resolution"] if r["particles"] not in chosen]
            missing.sort(key=lambda r: r["particles"])
            runs = [(r, d) for r, d in runs if (d / "history.csv").exists() and r["particles"] not in failed]
        collected, figures = None, []
        if runs or not args.report:
            collected = report(paper, runs)
            figures = write_figures(paper, runs, out / "figures", args.tessera)
            for path in figures:
                print(f"  wrote {path}")
        if args.report:
            section = out / "report.md"
            out.mkdir(parents=True, exist_ok=True)
            section.write_text(report_section(paper, runs, missing, collected, figures, out, failed))
            print(f"  wrote {section}")
        if failed:
            return 3
    except Failure as e:
        print(f"lv_impact.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
