#!/usr/bin/env python3
"""How scenarios/paper-trap.yaml was found (docs/paper-notes.md, "The trap scene"): two spheres
drawn between the flange's start (0.3, 0.3, 0.4) and target (0.3, -0.3, 0.4), with the paper's
radii range and budget (500 iterations, no clearance margin); a scene is printed when, in both
variants, classical `apf` stops in a local minimum more than 0.05 m from the target and
`apf-astar` reaches it with at least one local minimum and one A* escape.

Usage: scripts/find-trap.py [SEED] [SCENES]   (needs build/release/apfstar; seed 1, 300 scenes
printed the trap scene's spheres among others)."""
import json
import pathlib
import random
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
BINARY = ROOT / "build/release/apfstar"


def run(scene, planner, variant, out):
    args = [str(BINARY), "plan", scene, "--planner", planner, "--set", "variant=" + variant, "--no-view", "--raw",
            "--json", "--out", out]
    p = subprocess.run(args, capture_output=True, text=True, check=False)
    return json.loads(p.stdout) if p.stdout.strip() else None


def escapes(r):
    return r is not None and r["status"] == "reached" and r["local_minima"] >= 1 and r["astar_escapes"] >= 1


def trapped(r):
    return r is not None and r["status"] == "local_minimum" and r["target_error_m"] > 0.05


def main():
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    rng = random.Random(seed)
    work = tempfile.mkdtemp(prefix="find-trap-")
    scene = work + "/scene.yaml"
    for _ in range(count):
        spheres = [(round(rng.uniform(0.2, 0.45), 3), round(rng.uniform(-0.12, 0.12), 3),
                    round(rng.uniform(0.2, 0.65), 3), round(rng.uniform(0.06, 0.13), 3)) for _ in range(2)]
        with open(scene, "w", encoding="utf-8") as f:
            f.write("robot: irb120\nstart: {position: [0.3, 0.3, 0.4]}\ngoal: {position: [0.3, -0.3, 0.4]}\n")
            f.write("obstacles:\n")
            for s in spheres:
                f.write("  - {center: [%g, %g, %g], radius: %g}\n" % s)
            f.write("planner: {clearance_margin_m: 0, max_iterations: 500}\n")
        ok = all(escapes(run(scene, "apf-astar", v, work + "/out")) and trapped(run(scene, "apf", v, work + "/out"))
                 for v in ("robust", "paper"))
        if ok:
            print(spheres, flush=True)


if __name__ == "__main__":
    main()
