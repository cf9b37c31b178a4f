"""Shared by the validation scripts: what a run records about itself (wall time, threads, the
machine, the commit) and the pieces of their markdown report sections.

A script's --run calls record_run() after each tessera run, which writes into the run's folder
  wall_seconds.txt   "<wall seconds> <threads>"
  machine.txt        "key = value" lines: nproc, cpu, commit, date
and its --report reads them back with run_info(); a run made some other way has neither, and
its wall time is taken from the run summary in its log (run.log or log.txt) when there is one.
"""
import datetime
import math
import os
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def nproc():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 0


def commit():
    """The repository's HEAD, with '+changes' when the tree differs from it."""
    try:
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("+changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine():
    return {"nproc": nproc(), "cpu": cpu_model()}


def record_run(out, wall, threads):
    out = pathlib.Path(out)
    (out / "wall_seconds.txt").write_text(f"{wall:.3f} {threads}\n")
    m = machine()
    (out / "machine.txt").write_text(
        f"nproc = {m['nproc']}\ncpu = {m['cpu']}\ncommit = {commit()}\n"
        f"date = {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}\n")


def log_wall_seconds(out):
    """The wall seconds of the run summary ("done: N steps, ... X s wall") in the run's log."""
    for name in ("run.log", "log.txt"):
        path = pathlib.Path(out) / name
        if path.exists():
            m = re.search(r"done: \d+ steps.*?([\d.]+) s wall", path.read_text())
            if m:
                return float(m.group(1))
    return None


def clear_failure(out):
    """Removes a previous run's failure files, so that they are not taken for this run's."""
    for name in ("failure_snapshot.h5", "failure_checkpoint.h5"):
        path = pathlib.Path(out) / name
        if path.exists():
            path.unlink()


def failure(out):
    """The run's failure message (tessera's error line from its log) when it stopped on one
    (it left failure_snapshot.h5), else None."""
    out = pathlib.Path(out)
    if not (out / "failure_snapshot.h5").exists():
        return None
    for name in ("run.log", "log.txt"):
        path = out / name
        if path.exists():
            for m in re.finditer(r"^tessera: (.+)$", path.read_text(), re.M):
                if not re.match(r"\d+ particles,", m.group(1)):  # the run's opening line
                    return m.group(1).strip()
    return "stopped on a failure (failure_snapshot.h5; no log)"


def run_info(out):
    """What is known of how a run was made: wall (s), threads, nproc, cpu, commit, date, and
    'source': 'recorded' (by record_run), 'log' (wall time from the log only) or None."""
    out = pathlib.Path(out)
    info = {"wall": None, "threads": None, "nproc": None, "cpu": None, "commit": None,
            "date": None, "source": None}
    path = out / "wall_seconds.txt"
    if path.exists():
        parts = path.read_text().split()
        info["wall"] = float(parts[0])
        info["threads"] = int(parts[1]) if len(parts) > 1 else None
        info["source"] = "recorded"
    path = out / "machine.txt"
    if path.exists():
        for line in path.read_text().splitlines():
            if "=" in line:
                key, value = (s.strip() for s in line.split("=", 1))
                info[key] = value
    if info["wall"] is None:
        info["wall"] = log_wall_seconds(out)
        if info["wall"] is not None:
            info["source"] = "log"
    return info


def duration(seconds):
    if seconds is None:
        return "not recorded"
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.2f} h"


def run_line(name, out):
    """One markdown bullet: the run, its wall time and where it ran."""
    info = run_info(out)
    text = f"- {name}: wall time {duration(info['wall'])}"
    if info["threads"]:
        text += f" on {info['threads']} thread{'s' if int(info['threads']) > 1 else ''}"
    if info["cpu"]:
        text += f", {info['cpu']} ({info['nproc']} cores)"
    if info["commit"]:
        text += f", commit {info['commit']}"
    if info["date"]:
        text += f", {info['date']}"
    if info["source"] == "log":
        text += " (from the run's log: threads and machine not recorded, the run was not made by this script)"
    message = failure(out)
    if message:
        text += f"; **failed**: {message}"
    return text


def machine_line():
    m = machine()
    return f"{m['cpu']}, {m['nproc']} cores (nproc)"


def table(header, rows):
    """A markdown table; None cells print as a dash."""
    cells = [[("-" if c is None else str(c)) for c in row] for row in rows]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(row) + " |" for row in cells]
    return "\n".join(lines)


def number(value, digits=2, sign=False):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return None
    return f"{value:+.{digits}f}" if sign else f"{value:.{digits}f}"


def relative_pct(ours, reference):
    return 100.0 * (ours - reference) / abs(reference)


def figure(path, caption, base):
    """A markdown image with its caption, the path relative to the section's folder."""
    return f"![{caption}]({pathlib.Path(path).relative_to(base).as_posix()})\n\n*{caption}*"
