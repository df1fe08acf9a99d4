#!/usr/bin/env python3
"""scene_timings.py: direct-lighting (--gi none) render times of the project's real scenes.

Renders each scene file at its own size (600x400) and default spp with --threads 1 and 2,
REPEAT times each, keeps the run with the smallest render_s, and prints a Markdown table of
render_s and ray counts from --stats, then primary/shadow Mrays/s for Sponza.

  perf/tools/scene_timings.py [--bin build-scenes/icrender] [--repeat 3] [--out DIR]

Run from the repository root (meshes resolve through ../shared/scenes).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

SCENES = ["cornell", "cornell-box-original", "sponza", "sponza-sun", "conference", "veach-bidir", "classroom"]


def render(binary, scene, threads, out_dir, light_samples=None):
    tag = f"{scene}-t{threads}" + (f"-ls{light_samples}" if light_samples else "")
    stats = os.path.join(out_dir, tag + ".json")
    image = os.path.join(out_dir, tag + ".exr")
    extra = ["--light-samples", str(light_samples)] if light_samples else []
    subprocess.run([binary, "render", f"scenes/{scene}.json", "-o", image, "--gi", "none", "--threads", str(threads),
                    "--stats", stats, "--quiet"] + extra, check=True)
    with open(stats) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="build-scenes/icrender")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=None)
    ap.add_argument("--scenes", nargs="*", default=SCENES)
    args = ap.parse_args()
    out_dir = args.out or tempfile.mkdtemp(prefix="icrender-timings-")
    os.makedirs(out_dir, exist_ok=True)
    best = {}
    for scene in args.scenes:
        for threads in (1, 2):
            runs = [render(args.bin, scene, threads, out_dir) for _ in range(args.repeat)]
            best[(scene, threads)] = (min(runs, key=lambda s: s["render_s"]), [s["render_s"] for s in runs])
    print("| scene | triangles | lights | render_s 1 thread | render_s 2 threads | speed-up | primary rays | shadow rays |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for scene in args.scenes:
        s1, _ = best[(scene, 1)]
        s2, _ = best[(scene, 2)]
        print(f"| {scene} | {s1['scene']['triangles']:,} | {s1['scene']['lights']} | {s1['render_s']:.3f} | "
              f"{s2['render_s']:.3f} | {s1['render_s'] / s2['render_s']:.2f} | {s1['rays']['primary']:,} | "
              f"{s1['rays']['shadow']:,} |")
    print()
    print("All runs (render_s):")
    for (scene, threads), (_, times) in best.items():
        print(f"  {scene} t{threads}: " + ", ".join(f"{t:.3f}" for t in times))
    if "sponza" in args.scenes:
        # Throughput: (a) all rays over the whole render time (a lower bound: render_s also
        # holds shading); (b) shadow rays alone from the difference between light_samples 1
        # and LS_HIGH (same primary rays, more shadow rays): t_shadow = dt / d(shadow rays),
        # then primary = (render_s - shadow * t_shadow) per primary ray. Both include the work
        # around each ray (light sampling, hit shading), not Embree alone.
        ls_high = 8
        print()
        print(f"| Sponza, --gi none | primary rays | shadow rays | render_s | all rays Mrays/s | "
              f"shadow rays, light_samples 1 vs {ls_high}: extra shadow rays, extra s | shadow Mrays/s | primary Mrays/s |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for threads in (1, 2):
            s, _ = best[("sponza", threads)]
            hi = min((render(args.bin, "sponza", threads, out_dir, ls_high) for _ in range(args.repeat)),
                     key=lambda r: r["render_s"])
            p, sh, t = s["rays"]["primary"], s["rays"]["shadow"], s["render_s"]
            d_rays = hi["rays"]["shadow"] - sh
            d_t = hi["render_s"] - t
            t_shadow = d_t / d_rays
            t_primary = (t - sh * t_shadow) / p
            print(f"| {threads} thread{'s' if threads > 1 else ''} | {p:,} | {sh:,} | {t:.3f} | {(p + sh) / t / 1e6:.2f} | "
                  f"{d_rays:,} rays, {d_t:.3f} s | {1e-6 / t_shadow:.2f} | {1e-6 / t_primary:.2f} |")
    print(f"\n(images and stats in {out_dir})", file=sys.stderr)


if __name__ == "__main__":
    main()
