"""perflib.py: the one library of the perf/ scripts; each script is a main() over it.

- Set-up: `parser()` (every script's --quick, --build DIR, --results DIR and, where asked, --extra
  and the shared --scenes, --runs, --threads and --base REV), `base_build()` and `require_base()`
  (another commit built in a worktree of its own, to compare against), `parse_args()`, `use_build()`, `output_base()`, `require_binary()`, `require_tool()`,
  `require_program()` (a Debian package's program, e.g. perf or povray), `pyplot()` (matplotlib,
  or how to install it).
- Scenes: `SCENES` (the paper's scenes and their stand-ins), `shipped_scenes()` (scenes/*.json), `select_scenes()`, `missing_meshes()` /
  `scene_available()` (mesh files resolved like the renderer does).
- Rendering: `render()` (one `icrender render` with --stats, in the free mode unless the arguments
  say --deterministic; returns the stats JSON plus the process's CPU and wall seconds), `interleaved()` (configurations rendered round by round in a
  rotating order), `round_ratios()`, `lockstep()` (an animation's variants frame by frame in
  build/perf/icrender-lockstep), `lockstep_stills()` (still images round by round in that tool),
  `still_configs()` (table1's configurations), `best_ratio()`.
- Images: `compare()` and `image_stats()`, both through build/perf/icrender-compare
  (perf/imgcompare.cpp): the RMSE of pixels clamped to [0, 1], optionally of differences of
  images, over a mask, against a reference K times larger.
- Statistics: `median()`, `median_range()`; machine facts: `machine_header()`, `load_average()`,
  `Clock`.
- Output: `markdown_table()`, `write_csv()`, `write_text()`, `write_table()` (Markdown + CSV).

The build folder is --build, else $ICRENDER_BUILD, else the repository's build/. Renders run with
the repository root as working directory, so meshes resolve through ../shared/scenes (and
$ICRENDER_ASSETS). Results go to perf/results/ unless --results names another folder; quick runs
write `NAME-quick*` beside the full `NAME*` files."""
import argparse
import csv
import datetime
import glob
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "perf", "results")

# The paper's scenes and their stand-ins here.
SCENES = {
    "cornell": "scenes/cornell.json",
    "conference": "scenes/conference.json",
    "desk (veach-bidir)": "scenes/veach-bidir.json",
    "office (classroom)": "scenes/classroom.json",
    "sponza": "scenes/sponza.json",
}


# --- Set-up ------------------------------------------------------------------------------------

def use_build(folder):
    """Takes the binaries from this build folder: icrender, perf/icrender-lockstep, perf/icrender-compare."""
    global BUILD, BIN, LOCKSTEP, COMPARE
    BUILD = os.path.abspath(folder)
    BIN = os.path.join(BUILD, "icrender")
    LOCKSTEP = os.path.join(BUILD, "perf", "icrender-lockstep")
    COMPARE = os.path.join(BUILD, "perf", "icrender-compare")


use_build(os.environ.get("ICRENDER_BUILD", os.path.join(ROOT, "build")))


def parser(doc, quick, extra=None, results=True, scenes=None, runs=None, threads=None, base=False):
    """An ArgumentParser with the script's doc block as --help and the options every script has:
    --quick (its help: `quick`), --build DIR, --results DIR (unless results=False: a script that
    writes no results file); --extra ARGS (more icrender arguments, split at spaces) when `extra`
    gives its help. The shared options, each where the script gives its default: --scenes
    (`scenes`: comma-separated scene names, "" for every scenes/*.json), --runs (`runs`: rounds or
    timing samples), --threads (`threads`: an int, or a string of comma-separated counts), and
    --base REV (`base`: the commit to compare against, built by base_build())."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help=quick)
    p.add_argument("--build", default=None, metavar="DIR",
                   help="build folder with icrender and perf/ (default $ICRENDER_BUILD or build/: %s)" % BUILD)
    if results:
        p.add_argument("--results", default=None, metavar="DIR",
                       help="folder for the outputs (default perf/results; the file names stay the same)")
    if extra:
        p.add_argument("--extra", default="", metavar="ARGS", help=extra)
    if scenes is not None:
        p.add_argument("--scenes", default=scenes, metavar="NAMES",
                       help="comma-separated scene names (scenes/*.json stems; default %s)" % (scenes or "all"))
    if runs is not None:
        p.add_argument("--runs", type=int, default=runs, help="rounds or timing samples (default %d)" % runs)
    if threads is not None:
        p.add_argument("--threads", type=type(threads), default=threads, help="render threads (default %s)" % threads)
    if base:
        p.add_argument("--base", default=None, metavar="REV",
                       help="the commit to compare against (any git revision), built in a worktree of its own "
                            "under build-base/ and kept there for the next run")
    return p


def base_build(rev):
    """The build folder of commit `rev`: checked out in a worktree of its own
    (build-base/SHA/src, detached) and built there (build-base/SHA/build, Release, icrender and the
    perf/ tools), once; later calls reuse it. Exits with git's or the build's message when either
    fails."""
    sha = subprocess.run(["git", "-C", ROOT, "rev-parse", "--verify", rev + "^{commit}"],
                         capture_output=True, text=True)
    if sha.returncode != 0:
        sys.exit("perf: --base %s: not a commit (%s)" % (rev, sha.stderr.strip()))
    sha = sha.stdout.strip()
    top = os.path.join(ROOT, "build-base", sha[:12])
    src, build = os.path.join(top, "src"), os.path.join(top, "build")
    if os.access(os.path.join(build, "icrender"), os.X_OK):
        return build
    if not os.path.isdir(src):
        os.makedirs(top, exist_ok=True)
        subprocess.run(["git", "-C", ROOT, "worktree", "add", "--detach", src, sha], check=True)
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"] if shutil.which("ccache") else []
    print("perf: building %s in %s" % (sha[:12], build), file=sys.stderr)
    steps = [["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DICRENDER_TESTS=OFF"] + launcher,
             ["cmake", "--build", build, "-j%d" % (os.cpu_count() or 2)]]
    for step in steps:
        if subprocess.run(step, stdout=subprocess.DEVNULL).returncode != 0:
            sys.exit("perf: --base %s: the build failed (%s)" % (rev, " ".join(step)))
    return build


def require_base(a):
    """The build folder of --base, or an exit that asks for it."""
    if not a.base:
        sys.exit("perf: name the commit to compare against: --base REV (e.g. --base main)")
    return base_build(a.base)


def parse_args(p, argv=None):
    """p.parse_args(), then applies --build and --results."""
    global RESULTS
    a = p.parse_args(argv)
    if a.build:
        use_build(a.build)
    if getattr(a, "results", None):
        RESULTS = os.path.abspath(a.results)
    return a


def common_args(a):
    """The --build and --results of parsed arguments `a`, to pass on to another perf/ script."""
    return (["--build", a.build] if a.build else []) + \
        (["--results", a.results] if getattr(a, "results", None) else [])


def output_base(name, quick=False, out=""):
    """Where a script's outputs go, without extension: `out` when given, else RESULTS/NAME[-quick]."""
    base = out or os.path.join(RESULTS, name + ("-quick" if quick else ""))
    os.makedirs(os.path.dirname(os.path.abspath(base)), exist_ok=True)
    return base


def require_binary():
    """Exits with a clear message when the icrender binary is not built."""
    if not (os.path.isfile(BIN) and os.access(BIN, os.X_OK)):
        sys.exit("perf: no icrender binary at %s. Build it (cmake -S . -B build-perf -DCMAKE_BUILD_TYPE=Release && "
                 "cmake --build build-perf -j2) and point ICRENDER_BUILD (or --build) at the build folder." % BIN)


def require_tool(path):
    """Exits with a clear message when a perf/ tool of the build folder (e.g. COMPARE) is not built."""
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        sys.exit("perf: no %s: build the perf/ tools (cmake --build %s --target %s; ICRENDER_BENCHMARKS=ON, the "
                 "default)" % (path, BUILD, os.path.basename(path)))


def require_program(name, package):
    """The path of program `name`, or exit saying which Debian package provides it."""
    path = shutil.which(name)
    if not path:
        sys.exit("perf: %s is not installed (apt-get install %s, or ./setup.sh --extras)" % (name, package))
    return path


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend; exits saying how to install it when it is missing."""
    try:
        import matplotlib
    except ImportError:
        hint = "" if sys.executable == "/usr/bin/python3" else \
            " (and run the script itself, whose #!/usr/bin/python3 sees Debian's packages, not %s)" % sys.executable
        sys.exit("perf: %s plots with matplotlib, which is not installed: apt-get install python3-matplotlib, or "
                 "./setup.sh --extras%s" % (os.path.basename(sys.argv[0]), hint))
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


# --- Scenes ------------------------------------------------------------------------------------

def shipped_scenes():
    """{name: scene file relative to the repository root} for every scenes/*.json, named by its stem."""
    paths = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.json")))
    return {os.path.splitext(os.path.basename(p))[0]: os.path.relpath(p, ROOT) for p in paths}


def select_scenes(wanted, scenes=None):
    """The entries of `scenes` (default SCENES) named in `wanted` (a comma-separated string or a
    list; a name matches itself or its first word, "desk" for "desk (veach-bidir)"), in `scenes`'
    order; all of them when `wanted` is empty. Exits on a name that matches none."""
    scenes = SCENES if scenes is None else scenes
    if isinstance(wanted, str):
        wanted = wanted.split(",")
    wanted = [w.strip() for w in wanted or [] if w.strip()]
    if not wanted:
        return dict(scenes)
    match = lambda key, w: key == w or key.startswith(w + " ")
    unknown = [w for w in wanted if not any(match(k, w) for k in scenes)]
    if unknown:
        sys.exit("perf: unknown scene %s (known: %s)" % (", ".join(unknown), ", ".join(scenes)))
    return {k: v for k, v in scenes.items() if any(match(k, w) for w in wanted)}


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


# --- Rendering ---------------------------------------------------------------------------------

class RenderError(RuntimeError):
    pass


# The CLI's defaults that changed under these scripts, pinned so that a script measures what it did
# before and builds on either side of the change compare alike: one thread unless --threads is
# given (the default became every core), and the render waits for the image module (it starts
# while the module loads now) so that render_s is the render's alone; render(alone=False) lets it
# overlap, as a user's render does.
def _pinned(args, alone):
    pinned = [] if "--threads" in args else ["--threads", "1"]
    env = dict(os.environ, ICRENDER_RENDER_ALONE="1" if alone else "0")
    return pinned, env


def render(scene, args, out_dir, image="image.exr", stats="stats.json", fatal=True, label=None, wrapper=(),
           alone=True):
    """Runs `icrender render SCENE -o OUT_DIR/IMAGE --stats OUT_DIR/STATS --quiet ARGS` (scene
    relative to the repository root) and returns its --stats JSON, plus "_wall_s" and "_cpu_s" (the
    process's wall and CPU seconds, loading included), "_cores" (their ratio: the cores it actually
    got) and "_image" (the image's path). label: logged to stderr first. wrapper: a command the
    render runs under (e.g. perf record ... --). alone: see _pinned. On failure: exits (fatal) or
    raises RenderError."""
    require_binary()
    stats_path = os.path.join(out_dir, stats)
    image = os.path.join(out_dir, image)
    cmd = list(wrapper) + [BIN, "render", os.path.join(ROOT, scene), "-o", image, "--stats", stats_path,
                           "--quiet"] + free_unless_asked(BIN, args) + list(args)
    pinned, env = _pinned(args, alone)
    cmd += pinned
    if label:
        print("perf: %s" % label, file=sys.stderr, flush=True)
    before, started = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
    result = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, env=env)
    wall = time.monotonic() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        message = "perf: %s failed (exit %d): %s" % (" ".join(cmd), result.returncode, result.stderr.strip())
        if fatal:
            sys.exit(message)
        raise RenderError(message)
    with open(stats_path) as f:
        s = json.load(f)
    # What the process got from the machine: CPU seconds (user + system) over its wall time, so
    # "_cores" is how many cores it actually ran on, on average (loading included).
    s["_wall_s"] = wall
    s["_cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    s["_cores"] = s["_cpu_s"] / wall if wall > 0 else 0.0
    s["_image"] = image
    return s


_KNOWS_FREE = {}


def free_unless_asked(binary, args):
    """["--free"] unless args choose a mode (--deterministic or --free) or the binary predates the
    modes: still images are deterministic by default (README), and the paper's numbers (speed-ups,
    Table 1, memory) are measured in the free mode."""
    if "--deterministic" in args or "--free" in args:
        return []
    if binary not in _KNOWS_FREE:
        r = subprocess.run([binary, "render", "--help"], capture_output=True, text=True)
        _KNOWS_FREE[binary] = "--free" in r.stdout
    return ["--free"] if _KNOWS_FREE[binary] else []


_KNOWS_WALK = {}


def paper_lookups(tool):
    """["--walk-lookups"] where the tool has it: the paper's protocol, which the lockstep
    benchmarks (Table 1, Figure 1, the orbits, perf/speedup) keep, is one read of the shared
    cache per camera sample. icrender's default (--lookups pixel) answers the samples of several
    pixels from one gathered candidate set instead, and a pixel's later samples from its first
    answer, which would hide most of what the variants' access control costs; perf/lookups
    measures that saving on its own."""
    if tool not in _KNOWS_WALK:
        r = subprocess.run([tool, "--help"], capture_output=True, text=True)
        _KNOWS_WALK[tool] = "--walk-lookups" in r.stdout
    return ["--walk-lookups"] if _KNOWS_WALK[tool] else []


def lockstep(scene, variants, threads, args, out_dir):
    """Runs an animation with every variant frame by frame in one process (perf/lockstep.cpp):
    frame f of each variant within a second of the others. Returns {variant: stats} shaped like
    icrender's --stats (frames, records, records_lost, cache.records_created, mean_fps_2_to_f),
    with "_cores" the render's CPU seconds over its wall seconds. Raises RenderError on failure."""
    require_tool(LOCKSTEP)
    out = os.path.join(out_dir, "lockstep.json")
    cmd = [LOCKSTEP, os.path.join(ROOT, scene), "--json", out, "--threads", str(threads),
           "--variants", ",".join(variants)] + paper_lookups(LOCKSTEP) + list(args)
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


def still_configs(threads, variants=("lck", "lw", "wf")):
    """Table 1's configurations: "tra-1", then VARIANT-T for each variant and thread count."""
    return ["tra-1"] + ["%s-%d" % (v, t) for v in variants for t in threads]


def lockstep_stills(scene, configs, rounds, args, out_dir, progress=True):
    """Still images in lockstep (icrender-lockstep --stills, perf/lockstep.cpp): one process loads
    the scene once and runs `rounds` rounds; in each, every configuration of `configs` (names
    "VARIANT-THREADS", e.g. "tra-1", "wf-2") renders the still once from an empty cache, in an
    order that rotates from round to round. Returns {config: [icrender's --stats JSON of each
    round]}, shaped like interleaved()'s (so round_ratios() applies), each with "_cores": the
    render's CPU seconds over its render seconds. progress: the tool's line per render goes to
    stderr. Raises RenderError on failure."""
    require_tool(LOCKSTEP)
    out = os.path.join(out_dir, "stills.json")
    cmd = [LOCKSTEP, os.path.join(ROOT, scene), "--stills", "--json", out, "--rounds", str(rounds),
           "--configs", ",".join(configs)] + paper_lookups(LOCKSTEP) + list(args)
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=None if progress else subprocess.PIPE, text=True,
                            cwd=ROOT)
    if result.returncode != 0:
        raise RenderError("perf: %s failed (exit %d)%s" % (" ".join(cmd), result.returncode,
                                                           ": " + result.stderr.strip() if result.stderr else ""))
    with open(out) as f:
        j = json.load(f)
    for runs in j["configs"].values():
        for s in runs:
            s["_cores"] = s["phases"]["render_cpu_s"] / s["render_s"] if s["render_s"] > 0 else 0.0
    return j["configs"]


def best_ratio(results, numerator, denominator, key="render_s"):
    """The ratio of the fastest `key` of each configuration (best of N): interference only ever
    slows a render down, so each one's fastest render is the closest to its own cost."""
    return min(s[key] for s in results[numerator]) / min(s[key] for s in results[denominator])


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
                label = "%s run %d/%d %s" % (progress, run + 1, runs, name) if progress else None
                results[name].append(render(scene, list(configs[name]) + list(extra), tmp, fatal=fatal, label=label))
    return results


def round_ratios(results, numerator, denominator, key="render_s"):
    """Per-round ratios numerator/denominator of `key` from interleaved(): each pair ran within one
    round, seconds apart, so a machine whose speed drifts (a shared host) cancels out of the ratio."""
    return [a[key] / b[key] for a, b in zip(results[numerator], results[denominator])]


# --- Images ------------------------------------------------------------------------------------

def compare(a, b, minus_a=None, minus_b=None, shrink_b=1, mask=None, mask_max=None, clamp=1.0):
    """Compares image files a and b with build/perf/icrender-compare (perf/imgcompare.cpp, the one
    image comparison of perf/): the RMSE over pixels and channels, each value clamped to [0, clamp]
    first. minus_a / minus_b: compare a - minus_a and/or b - minus_b instead (an image's indirect
    part: the image minus a --gi none render); shrink_b: b first averaged over shrink_b x shrink_b
    blocks (a reference at that multiple of the size); mask, mask_max: only the pixels whose largest
    channel in image `mask` is at most mask_max. Returns {"rmse", "mean_a", "mean_b", "min_a",
    "max_a", "min_b", "max_b", "pixels", "kept", "negative_a", "negative_b"} (over the compared
    pixels; negative: pixels with a channel below -1e-4). Exits on failure."""
    require_tool(COMPARE)
    options = []
    if clamp != 1.0:
        options += ["--clamp", repr(float(clamp))]
    if minus_a:
        options += ["--minus-a", minus_a]
    if minus_b:
        options += ["--minus-b", minus_b]
    if shrink_b != 1:
        options += ["--shrink-b", str(shrink_b)]
    if mask:
        options += ["--mask", mask] + (["--mask-max", repr(float(mask_max))] if mask_max is not None else [])
    cmd = [COMPARE, a, b] + options
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("perf: %s failed (exit %d): %s" % (" ".join(cmd), r.returncode, r.stderr.strip()))
    result = json.loads(r.stdout)
    if options and "kept" not in result:  # a tool built before the options existed ignores them
        sys.exit("perf: %s predates perf/imgcompare.cpp's options: rebuild it (cmake --build %s --target "
                 "icrender-compare)" % (COMPARE, BUILD))
    return result


def image_stats(image, minus=None):
    """Mean, min and max over the channels of image (minus image `minus`), its pixel count and the
    pixels with a channel below -1e-4: {"mean", "min", "max", "pixels", "negative"}."""
    c = compare(image, image, minus_a=minus)
    return {"mean": c["mean_a"], "min": c["min_a"], "max": c["max_a"], "pixels": c["pixels"],
            "negative": c["negative_a"]}


# --- Statistics and machine facts --------------------------------------------------------------

def median(values):
    return statistics.median(values)


def median_range(values, fmt="%.3f"):
    """'median (min-max)' of values, each formatted with fmt; '-' when there are none."""
    values = list(values)
    if not values:
        return "-"
    return ("%s (%s-%s)" % (fmt, fmt, fmt)) % (median(values), min(values), max(values))


def machine_header(quick=False):
    """'CPU model, N cores, YYYY-MM-DD HH:MM', plus ' (quick run)' for a quick run."""
    cpu = platform.processor() or "cpu"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores, %s%s" % (cpu, os.cpu_count(), datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
                                   " (quick run)" if quick else "")


def load_average():
    """The 1/5/15-minute load averages as a string, e.g. '1.92 2.10 2.31'."""
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "n/a"


class Clock:
    """A measurement's start: the load average then (load_before) and the time; elapsed() since."""

    def __init__(self):
        self.load_before = load_average()
        self.started = time.time()

    def elapsed(self):
        return time.time() - self.started


# --- Output ------------------------------------------------------------------------------------

def markdown_table(header, rows):
    text = "| " + " | ".join(str(c) for c in header) + " |\n"
    text += "|" + "---|" * len(header) + "\n"
    for row in rows:
        text += "| " + " | ".join(str(c) for c in row) + " |\n"
    return text


def write_csv(path, header, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_text(path, text, echo=True):
    """Writes a Markdown (or any text) output; echo: prints it too."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    if echo:
        print(text)


def write_table(path_base, header, rows, title, notes=()):
    """PATH_BASE.csv with the rows, and PATH_BASE.md: the title, machine header, notes and the table."""
    write_csv(path_base + ".csv", header, rows)
    text = "# %s\n\n%s\n\n" % (title, machine_header())
    for note in notes:
        text += note + "\n\n"
    write_text(path_base + ".md", text + markdown_table(header, rows))
