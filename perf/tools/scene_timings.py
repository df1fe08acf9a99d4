#!/usr/bin/python3
"""scene_timings.py: direct-lighting (--gi none) render times of the project's real scenes
(perf/scene_timings.md).

Renders each scene file at its own size (600x400) and default spp with --threads 1 and 2,
REPEAT times each, keeps the run with the smallest render_s, and prints a Markdown table of
render_s and ray counts from --stats, then primary/shadow Mrays/s for Sponza (from the difference
between --light-samples 1 and 8). Renders go through perflib.render; images and stats stay in
--out (default: a new temporary folder).

  perf/tools/scene_timings.py [--repeat 3] [--scenes cornell sponza ...] [--out DIR] [--build DIR]
  perf/tools/scene_timings.py --quick     # cornell and sponza, one run each
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import perflib  # noqa: E402

SCENES = ["cornell", "cornell-box-original", "sponza", "sponza-sun", "conference", "veach-bidir", "classroom"]
LS_HIGH = 8  # light samples of the Sponza throughput renders


def render(scene, threads, out_dir, light_samples=None):
    """One --gi none render of scenes/SCENE.json; its images and stats are kept, named after it."""
    tag = f"{scene}-t{threads}" + (f"-ls{light_samples}" if light_samples else "")
    extra = ["--light-samples", str(light_samples)] if light_samples else []
    return perflib.render(f"scenes/{scene}.json", ["--gi", "none", "--threads", str(threads)] + extra, out_dir,
                          image=tag + ".exr", stats=tag + ".json")


def main():
    p = perflib.parser(__doc__, quick="cornell and sponza, one run each", results=False)
    p.add_argument("--bin", default=None, metavar="FILE", help="the icrender binary (its folder is then the build)")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--out", default=None, help="folder for the images and stats (default: a new temporary folder)")
    p.add_argument("--scenes", nargs="*", default=SCENES)
    args = perflib.parse_args(p)
    if args.bin:
        perflib.use_build(os.path.dirname(os.path.abspath(args.bin)))
        perflib.BIN = os.path.abspath(args.bin)
    perflib.require_binary()
    scenes, repeat = args.scenes, args.repeat
    if args.quick:
        scenes, repeat = [s for s in scenes if s in ("cornell", "sponza")], 1
    scenes = [s for s in scenes if perflib.scene_available(f"scenes/{s}.json", s)]
    out_dir = args.out or tempfile.mkdtemp(prefix="icrender-timings-")
    os.makedirs(out_dir, exist_ok=True)
    best = {}
    for scene in scenes:
        for threads in (1, 2):
            runs = [render(scene, threads, out_dir) for _ in range(repeat)]
            best[(scene, threads)] = (min(runs, key=lambda s: s["render_s"]), [s["render_s"] for s in runs])
    print("| scene | triangles | lights | render_s 1 thread | render_s 2 threads | speed-up | primary rays | shadow rays |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for scene in scenes:
        s1, _ = best[(scene, 1)]
        s2, _ = best[(scene, 2)]
        print(f"| {scene} | {s1['scene']['triangles']:,} | {s1['scene']['lights']} | {s1['render_s']:.3f} | "
              f"{s2['render_s']:.3f} | {s1['render_s'] / s2['render_s']:.2f} | {s1['rays']['primary']:,} | "
              f"{s1['rays']['shadow']:,} |")
    print()
    print("All runs (render_s):")
    for (scene, threads), (_, times) in best.items():
        print(f"  {scene} t{threads}: " + ", ".join(f"{t:.3f}" for t in times))
    if "sponza" in scenes:
        # Throughput: (a) all rays over the whole render time (a lower bound: render_s also
        # holds shading); (b) shadow rays alone from the difference between light_samples 1
        # and LS_HIGH (same primary rays, more shadow rays): t_shadow = dt / d(shadow rays),
        # then primary = (render_s - shadow * t_shadow) per primary ray. Both include the work
        # around each ray (light sampling, hit shading), not Embree alone.
        print()
        print(f"| Sponza, --gi none | primary rays | shadow rays | render_s | all rays Mrays/s | "
              f"shadow rays, light_samples 1 vs {LS_HIGH}: extra shadow rays, extra s | shadow Mrays/s | primary Mrays/s |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for threads in (1, 2):
            s, _ = best[("sponza", threads)]
            hi = min((render("sponza", threads, out_dir, LS_HIGH) for _ in range(repeat)), key=lambda r: r["render_s"])
            p_, sh, t = s["rays"]["primary"], s["rays"]["shadow"], s["render_s"]
            d_rays = hi["rays"]["shadow"] - sh
            d_t = hi["render_s"] - t
            t_shadow = d_t / d_rays
            t_primary = (t - sh * t_shadow) / p_
            print(f"| {threads} thread{'s' if threads > 1 else ''} | {p_:,} | {sh:,} | {t:.3f} | {(p_ + sh) / t / 1e6:.2f} | "
                  f"{d_rays:,} rays, {d_t:.3f} s | {1e-6 / t_shadow:.2f} | {1e-6 / t_primary:.2f} |")
    print(f"\n(images and stats in {out_dir})", file=sys.stderr)


if __name__ == "__main__":
    main()
