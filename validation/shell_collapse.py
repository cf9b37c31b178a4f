#!/usr/bin/python3
"""Beryllium shell collapse (Howell & Ball 2002, section 4.2): our run beside the paper.

    validation/shell_collapse.py [--run] [--out DIR]

--run runs `build/tessera run examples/shell_collapse.toml -o DIR` first (a few minutes).
Prints the initial kinetic energy, the stopping time (99.9 % of the kinetic energy
dissipated, as Table III defines it) and the inner and outer radii after stopping (the mean
radius of the Voronoi vertices on the shell's free surfaces, as section 4.2.2 measures them),
next to Table II (theory) and Table III (the paper's free-Lagrange code).
"""
import argparse
import csv
import math
import pathlib
import subprocess
import sys
import tomllib

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent


def paper_numbers():
    with open(ROOT.parent / "shared" / "reference" / "paper-numbers.toml", "rb") as f:
        return tomllib.load(f)["shell_collapse"]


def stopping(history):
    rows = list(csv.DictReader(open(history)))
    ke0 = float(rows[0]["kinetic_energy"])
    for row in rows:
        if float(row["kinetic_energy"]) < 1e-3 * ke0:
            return ke0, float(row["time"])
    return ke0, None


def surface_radii(snapshot):
    """Mean radius of the vertices on faces between shell and void cells, inner and outer."""
    with h5py.File(snapshot, "r") as f:
        vertices = f["/mesh/vertices"][...]
        topology = f["/mesh/topology"][...]
        is_void = f["/fields/is_void"][...]
        x, y = f["/fields/x"][...], f["/fields/y"][...]
        time = f.attrs["time"]
    edge_owner = {}
    radii = {"inner": [], "outer": []}
    at, cell = 0, 0
    while at < len(topology):
        count = topology[at + 1]
        ids = topology[at + 2 : at + 2 + count]
        for k in range(count):
            a, b = int(ids[k]), int(ids[(k + 1) % count])
            key = (min(a, b), max(a, b))
            other = edge_owner.pop(key, None)
            if other is None:
                edge_owner[key] = cell
            elif is_void[other] != is_void[cell]:
                shell, vacuum = (cell, other) if not is_void[cell] else (other, cell)
                side = "inner" if math.hypot(x[vacuum], y[vacuum]) < math.hypot(x[shell], y[shell]) else "outer"
                radii[side] += [float(np.hypot(*vertices[a])), float(np.hypot(*vertices[b]))]
        at += 2 + count
        cell += 1
    return time, np.mean(radii["inner"]), np.mean(radii["outer"])


def symmetry(first, last, rings=20):
    """Eq. (57): spread of the shell particles' radii about their ring's mean, and the extreme
    deviations, in %; rings are identified from the initial radii."""
    with h5py.File(first, "r") as f:
        shell = f["/fields/is_void"][...] == 0
        r_initial = np.hypot(f["/fields/x"][...], f["/fields/y"][...])[shell]
    # Void particles come and go; the shell's particles keep their order.
    with h5py.File(last, "r") as f:
        shell_now = f["/fields/is_void"][...] == 0
        r = np.hypot(f["/fields/x"][...], f["/fields/y"][...])[shell_now]
    ring = np.clip(((r_initial - 0.080) / (0.020 / rings)).astype(int), 0, rings - 1)
    relative = np.empty_like(r)
    for i in range(rings):
        relative[ring == i] = r[ring == i] / r[ring == i].mean()
    deviation = 100 * (relative - 1)
    return math.sqrt(np.mean(deviation**2)), deviation.min(), deviation.max()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the deck first")
    parser.add_argument("--out", default=str(ROOT / "out" / "shell_collapse"))
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    if args.run:
        subprocess.run([str(ROOT / "build" / "tessera"), "run", str(ROOT / "examples" / "shell_collapse.toml"),
                        "-o", str(out)], check=True)
    paper = paper_numbers()
    theory, fl = paper["theory"][0], paper["fl"][0]  # r0' = 50 mm
    ke0, stop = stopping(out / "history.csv")
    snapshots = sorted(out.glob("snapshot_*.h5"))
    t_last, inner, outer = surface_radii(snapshots[-1])
    _, inner0, outer0 = surface_radii(snapshots[0])
    r0, r1 = theory["r0_stop_mm"], theory["r1_stop_mm"]
    print("Beryllium shell collapse, r0' = 50 mm (u0 = 417.1 m/s), 20 rings x 256")
    print(f"{'':34s}{'Tessera':>12s}{'paper (fl)':>12s}{'theory':>10s}")
    print(f"{'initial kinetic energy [MJ/m]':34s}{ke0 / 1e6:12.4f}{fl['initial_ke_MJ']:12.4f}")
    print(f"{'stopping time [us]':34s}{(stop or float('nan')) * 1e6:12.1f}{fl['stop_time_us']:12.1f}")
    print(f"{'initial inner / outer radius [mm]':34s}{inner0 * 1e3:6.2f}/{outer0 * 1e3:5.2f}{'':12s}{'80/100':>10s}")
    print(f"{'inner radius at t = %.0f us [mm]' % (t_last * 1e6):34s}{inner * 1e3:12.2f}{r0 * (1 + fl['inner_err_pct'] / 100):12.2f}{r0:10.2f}")
    print(f"{'outer radius at t = %.0f us [mm]' % (t_last * 1e6):34s}{outer * 1e3:12.2f}{r1 * (1 + fl['outer_err_pct'] / 100):12.2f}{r1:10.2f}")
    print(f"{'inner radius error [%]':34s}{100 * (inner * 1e3 - r0) / r0:12.3f}{fl['inner_err_pct']:12.3f}")
    print(f"{'outer radius error [%]':34s}{100 * (outer * 1e3 - r1) / r1:12.3f}{fl['outer_err_pct']:12.3f}")
    sigma, low, high = symmetry(snapshots[0], snapshots[-1])
    sym = paper["symmetry"][0]
    print(f"{'symmetry sigma, eq. (57) [%]':34s}{sigma:12.4f}{sym['sigma_pct']:12.4f}")
    print(f"{'min / max deviation [%]':34s}{low:6.3f}/{high:5.3f}{sym['min_dev_pct']:6.3f}/{sym['max_dev_pct']:5.3f}")
    return 0 if stop is not None else 1


if __name__ == "__main__":
    sys.exit(main())
