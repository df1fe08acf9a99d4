"""perflib.py: shared helpers for the perf/ scripts: locating the binary, running renders with
--stats, medians, machine facts and Markdown/CSV output. Runs are interleaved variant by
variant so that a noisy neighbour slows every variant alike; results are medians.

ICRENDER_BUILD names the build folder (default: the repository's build/); renders run with the
repository root as working directory, so meshes resolve through ../shared/scenes."""
import csv
import datetime
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time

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


def require_binary():
    """Exits with a clear message when the icrender binary is not built."""
    if not (os.path.isfile(BIN) and os.access(BIN, os.X_OK)):
        sys.exit("perf: no icrender binary at %s. Build it (cmake -S . -B build-perf -DCMAKE_BUILD_TYPE=Release && "
                 "cmake --build build-perf -j2) and point ICRENDER_BUILD at the build folder." % BIN)


def load_average():
    """The 1/5/15-minute load averages as a string, e.g. '1.92 2.10 2.31'."""
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "n/a"


class RenderError(RuntimeError):
    pass


def render(scene, args, out_dir, image="image.exr", fatal=True):
    """Runs one render; returns its --stats JSON. On failure: exits (fatal) or raises RenderError."""
    require_binary()
    stats = os.path.join(out_dir, "stats.json")
    image = os.path.join(out_dir, image)
    cmd = [BIN, "render", os.path.join(ROOT, scene), "-o", image, "--stats", stats, "--quiet"] + list(args)
    before, started = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
    result = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.monotonic() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        message = "perf: %s failed (exit %d): %s" % (" ".join(cmd), result.returncode, result.stderr.strip())
        if fatal:
            sys.exit(message)
        raise RenderError(message)
    with open(stats) as f:
        s = json.load(f)
    # What the process got from the machine: CPU seconds (user + system) over its wall time, so
    # "_cores" is how many cores it actually ran on, on average (loading included).
    s["_wall_s"] = wall
    s["_cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    s["_cores"] = s["_cpu_s"] / wall if wall > 0 else 0.0
    return s


LOCKSTEP = os.path.join(BUILD, "perf", "icrender-lockstep")


def lockstep(scene, variants, threads, args, out_dir):
    """Runs an animation with every variant frame by frame in one process (perf/lockstep.cpp):
    frame f of each variant within a second of the others. Returns {variant: stats} shaped like
    icrender's --stats (frames, records, records_lost, cache.records_created, mean_fps_2_to_f),
    with "_cores" the render's CPU seconds over its wall seconds. Raises RenderError on failure."""
    if not (os.path.isfile(LOCKSTEP) and os.access(LOCKSTEP, os.X_OK)):
        sys.exit("perf: no %s; build the perf tools (cmake --build build)" % LOCKSTEP)
    out = os.path.join(out_dir, "lockstep.json")
    cmd = [LOCKSTEP, os.path.join(ROOT, scene), "--json", out, "--threads", str(threads),
           "--variants", ",".join(variants)] + list(args)
    result = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    if result.returncode != 0:
        raise RenderError("perf: %s failed (exit %d): %s" % (" ".join(cmd), result.returncode, result.stderr.strip()))
    with open(out) as f:
        j = json.load(f)
    stats = {}
    for v, s in j["variants"].items():
        s["cache"] = {"records_created": s["records_created"]}
        s["_cores"] = s["render_cpu_s"] / s["render_s"] if s["render_s"] > 0 else 0.0
        stats[v] = s
    return stats


def interleaved(scene, configs, runs, extra=(), fatal=True, progress=None):
    """configs: {name: [args]}. Returns {name: [stats of each run]}: run r renders every config once,
    back to back, starting at config r mod n (A B C, B C A, C A B, ...), so that no config always
    runs first or last in a round and runs of one round can be compared as a side-by-side pair.
    progress: an optional label; each render is then logged to stderr."""
    results = {name: [] for name in configs}
    names = list(configs)
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(runs):
            for k in range(len(names)):
                name = names[(run + k) % len(names)]
                if progress:
                    print("perf: %s run %d/%d %s" % (progress, run + 1, runs, name), file=sys.stderr, flush=True)
                results[name].append(render(scene, list(configs[name]) + list(extra), tmp, fatal=fatal))
    return results


def round_ratios(results, numerator, denominator, key="render_s"):
    """Per-round ratios numerator/denominator of `key` from interleaved(): each pair ran within one
    round, seconds apart, so a machine whose speed drifts (a shared host) cancels out of the ratio."""
    return [a[key] / b[key] for a, b in zip(results[numerator], results[denominator])]


def median(values):
    return statistics.median(values)


def markdown_table(header, rows):
    text = "| " + " | ".join(str(c) for c in header) + " |\n"
    text += "|" + "---|" * len(header) + "\n"
    for row in rows:
        text += "| " + " | ".join(str(c) for c in row) + " |\n"
    return text


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_table(path_base, header, rows, title, notes=()):
    write_csv(path_base + ".csv", header, rows)
    with open(path_base + ".md", "w") as f:
        f.write("# %s\n\n%s\n\n" % (title, machine_header()))
        for note in notes:
            f.write(note + "\n\n")
        f.write(markdown_table(header, rows))
    print(open(path_base + ".md").read())


def asset_folders():
    """The renderer's mesh search path, as seen from the repository root (see src/scene/assets.cpp)."""
    folders = [d for d in os.environ.get("ICRENDER_ASSETS", "").split(":") if d]
    folders.append(os.path.join(ROOT, "..", "shared", "scenes"))
    return folders


def missing_meshes(scene):
    """The mesh files of a scene file that cannot be found (the scene file itself if it is absent
    or unreadable), resolved like the renderer does: beside the scene file, then the asset path."""
    path = os.path.join(ROOT, scene)
    try:
        with open(path) as f:
            desc = json.load(f)
    except (OSError, ValueError) as e:
        return ["%s (%s)" % (scene, e.__class__.__name__)]
    missing = []
    for mesh in desc.get("meshes", []):
        name = mesh.get("file", "") if isinstance(mesh, dict) else ""
        places = [name] if os.path.isabs(name) else \
            [os.path.join(os.path.dirname(path), name)] + [os.path.join(d, name) for d in asset_folders()]
        if not any(os.path.isfile(p) for p in places):
            missing.append(name)
    return missing


def scene_available(scene, name=None):
    """True when the scene file and all its meshes are there; otherwise prints why it is skipped."""
    missing = missing_meshes(scene)
    if missing:
        print("perf: skipping %s: %s not found (meshes resolve beside the scene file, in ICRENDER_ASSETS "
              "and in ../shared/scenes)" % (name or scene, ", ".join(missing)), file=sys.stderr)
    return not missing
