#!/usr/bin/python3
"""High-velocity impacts (Howell & Ball 2002, section 4.4): our runs beside the paper.

    validation/hv_impact.py [--run] [--case al|steel|both] [--out DIR]

--run runs `build/tessera run examples/hv_impact_<case>.toml -o DIR/<case>` first (a few
minutes each on 2 cores). Prints, next to the paper's figures
(validation/paper_numbers_hv_impact.toml):
  - the pressure at the projectile's centre at 1 us (the probe 'projectile_centre') and the
    largest pressure in the projectile then;
  - the lowest pressure in the materials at 2 us;
  - at 8 us, the projectile's advance through the plate: its leading edge's x less the
    plate's initial front face (x = 20 mm), and the hole's width: the gap in y between the
    plate's material above and below the axis, among plate particles within 4 mm of the
    plate's initial position;
  - the void particles removed and added, the steps and the wall time (from the run's log).
"""
import argparse
import csv
import pathlib
import re
import subprocess
import sys
import tomllib

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
PLATE_FRONT, PLATE_BACK = 0.020, 0.022  # m


def snapshot_at(out, time):
    best = None
    for path in sorted(out.glob("snapshot_*.h5")):
        with h5py.File(path, "r") as f:
            t = f.attrs["time"]
        if best is None or abs(t - time) < abs(best[0] - time):
            best = (t, path)
    return best


def fields(path):
    with h5py.File(path, "r") as f:
        return {k: f["/fields/" + k][...] for k in ("x", "y", "pressure", "material", "is_void")}


def probe_at(out, time):
    rows = [r for r in csv.DictReader(open(out / "probes.csv")) if r["probe"] == "projectile_centre"]
    row = min(rows, key=lambda r: abs(float(r["time"]) - time))
    return float(row["time"]), float(row["pressure"])


def measure(out):
    result = {}
    t1, p1 = probe_at(out, 1e-6)
    result["centre_pressure_1us_GPa"] = p1 / 1e9
    _, path = snapshot_at(out, 1e-6)
    f = fields(path)
    projectile = (f["material"] == 0) & (f["is_void"] == 0)
    result["max_pressure_1us_GPa"] = f["pressure"][projectile].max() / 1e9
    _, path = snapshot_at(out, 2e-6)
    f = fields(path)
    material = f["is_void"] == 0
    result["min_pressure_2us_GPa"] = f["pressure"][material].min() / 1e9
    t8, path = snapshot_at(out, 8e-6)
    f = fields(path)
    projectile = (f["material"] == 0) & (f["is_void"] == 0)
    plate = (f["material"] == 1) & (f["is_void"] == 0)
    result["penetration_8us_mm"] = (f["x"][projectile].max() - PLATE_FRONT) * 1e3
    near = plate & (f["x"] > PLATE_FRONT - 0.004) & (f["x"] < PLATE_BACK + 0.004)
    above = f["y"][near & (f["y"] > 0)]
    below = f["y"][near & (f["y"] < 0)]
    result["hole_width_8us_mm"] = (above.min() - below.max()) * 1e3 if above.size and below.size else float("nan")
    result["time_8us"] = t8
    return result


def log_figures(log):
    text = log.read_text() if log.exists() else ""
    figures = {}
    m = re.search(r"done: (\d+) steps.*?([\d.]+) s wall", text)
    if m:
        figures["steps"], figures["wall_s"] = int(m.group(1)), float(m.group(2))
    m = re.search(r"void particles: (\d+) removed, (\d+) added", text)
    if m:
        figures["void_removed"], figures["void_added"] = int(m.group(1)), int(m.group(2))
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true")
    parser.add_argument("--case", choices=["al", "steel", "both"], default="both")
    parser.add_argument("--out", default=str(ROOT / "out" / "hv_impact"))
    parser.add_argument("--set", action="append", default=[], help="override passed to tessera run")
    args = parser.parse_args()
    paper = tomllib.load(open(ROOT / "validation" / "paper_numbers_hv_impact.toml", "rb"))
    cases = ["al", "steel"] if args.case == "both" else [args.case]
    for case in cases:
        out = pathlib.Path(args.out) / case
        if args.run:
            out.mkdir(parents=True, exist_ok=True)
            command = [str(ROOT / "build" / "tessera"), "run",
                       str(ROOT / "examples" / f"hv_impact_{case}.toml"), "-o", str(out)]
            for s in args.set:
                command += ["--set", s]
            with open(out / "run.log", "w") as log:
                status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT).returncode
            if status != 0:
                print(f"{case}: tessera exited with status {status}; see {out / 'run.log'}")
                sys.exit(status)
        ours = measure(out)
        ref = paper["al_on_al" if case == "al" else "steel_on_al"]
        print(f"== {'aluminium' if case == 'al' else 'steel'} on aluminium ({out})")
        if case == "al":
            print(f"  pressure at the projectile's centre, 1 us: {ours['centre_pressure_1us_GPa']:7.2f} GPa"
                  f"   paper {ref['centre_pressure_1us_GPa']} GPa")
            print(f"  lowest pressure in the materials, 2 us:   {ours['min_pressure_2us_GPa']:7.2f} GPa"
                  f"   paper {ref['min_pressure_2us_GPa']} GPa")
        else:
            print(f"  largest pressure in the projectile, 1 us: {ours['max_pressure_1us_GPa']:7.2f} GPa"
                  f"   paper {ref['max_pressure_1us_GPa']} GPa")
            print(f"  pressure at the projectile's centre, 1 us: {ours['centre_pressure_1us_GPa']:7.2f} GPa")
        print(f"  advance through the plate, 8 us:          {ours['penetration_8us_mm']:7.2f} mm"
              f"   paper {ref['penetration_8us_mm']['fl']} (SPH {ref['penetration_8us_mm']['ad_sph']}) mm")
        print(f"  hole width, 8 us:                         {ours['hole_width_8us_mm']:7.2f} mm"
              f"   paper {ref['hole_width_8us_mm']['fl']} (SPH {ref['hole_width_8us_mm']['ad_sph']}) mm")
        for key, value in log_figures(out / "run.log").items():
            print(f"  {key}: {value}")


if __name__ == "__main__":
    main()
