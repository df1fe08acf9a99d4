"""perflib.py: shared helpers for the perf/ scripts: locating the binary, running renders with
--stats, medians, machine facts and Markdown/CSV output. Runs are interleaved variant by
variant so that a noisy neighbour slows every variant alike; results are medians."""
import csv
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("ICRENDER_BUILD", os.path.join(ROOT, "build"))
BIN = os.path.join(BUILD, "icrender")

# The paper's scenes and their stand-ins here.
SCENES = {
    "cornell": "scenes/cornell.json",
    "conference": "scenes/conference.json",
    "desk (veach-bidir)": "scenes/veach-bidir.json",
    "office (classroom)": "scenes/classroom.json",
    "sponza": "scenes/sponza.json",
}


def machine_header():
    cpu = platform.processor() or "cpu"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores, %s" % (cpu, os.cpu_count(), datetime.datetime.now().strftime("%Y-%m-%d %H:%M"))


def render(scene, args, out_dir):
    """Runs one render; returns its --stats JSON."""
    stats = os.path.join(out_dir, "stats.json")
    image = os.path.join(out_dir, "image.exr")
    cmd = [BIN, "render", os.path.join(ROOT, scene), "-o", image, "--stats", stats, "--quiet"] + list(args)
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("perf: %s failed: %s" % (" ".join(cmd), result.stderr.strip()))
    with open(stats) as f:
        return json.load(f)


def interleaved(scene, configs, runs, extra=()):
    """configs: {name: [args]}. Returns {name: [stats of each run]}, alternating configs."""
    results = {name: [] for name in configs}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(runs):
            for name, args in configs.items():
                results[name].append(render(scene, list(args) + list(extra), tmp))
    return results


def median(values):
    return statistics.median(values)


def write_table(path_base, header, rows, title):
    os.makedirs(os.path.dirname(path_base), exist_ok=True)
    with open(path_base + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    with open(path_base + ".md", "w") as f:
        f.write("# %s\n\n%s\n\n" % (title, machine_header()))
        f.write("| " + " | ".join(header) + " |\n")
        f.write("|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(str(c) for c in row) + " |\n")
    print(open(path_base + ".md").read())


def scene_available(scene):
    try:
        with open(os.path.join(ROOT, scene)) as f:
            text = f.read()
    except OSError:
        return False
    shared = os.path.join(ROOT, "..", "shared", "scenes")
    return "../data/" in text or os.path.isdir(shared)
