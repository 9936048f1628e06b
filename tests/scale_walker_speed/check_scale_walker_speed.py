#!/usr/bin/env python3
"""ctest scale_walker_speed: tools/scale_walker_speed.py scales every walker's speed, nothing else, and refuses bad input.

Usage: check_scale_walker_speed.py SOURCE_DIR CLI WORK_DIR. Exits 77 (skipped) with a message without PyYAML.
"""
import copy
import glob
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from scenario_tool_harness import start  # noqa: E402

yaml, src, cli, work, run, check = start("scale_walker_speed", "scale_walker_speed.py")


def near(a, b):
    if isinstance(b, list):
        return isinstance(a, list) and len(a) == len(b) and all(near(x, y) for x, y in zip(a, b))
    return isinstance(a, (int, float)) and math.isclose(a, b, rel_tol=0, abs_tol=1e-9)


def without_speeds(d):
    """The scenario with its name and every speed removed: what the tool must leave as it was."""
    d = copy.deepcopy(d)
    d.pop("name", None)
    for p in d.get("people") or []:
        g = p.get("random") if "random" in p else p
        for key in ("speed", "speed_normal"):
            (g or {}).pop(key, None)
    return d


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


synth = write("synth.yaml", """\
name: synth
dt: 0.05
duration: 10
world: {min: [-5, -5], max: [5, 5], walls: true}
obstacles:
  - circle: {center: [2.0, 2.0], radius: 0.3}
people:
  - {start: [-3.0, 0.0], speed: 1.2, waypoints: [[3.0, 0.0], [-3.0, 0.0]]}
  - {start: [0.0, 3.0], speed: 0}
  - {start: [0.0, -3.0], waypoints: [[0.0, -4.0], [3.0, -4.0]]}
  - random: {count: 3, radius: 0.2, speed: [0.8, 1.3], keepout: 0.8}
  - random: {count: 1, speed: 1}
  - random: {count: 2, speed_normal: [1.5, 0.26]}
  - random: {count: 2, stationary: 1}
robot: {pose: [0, 0, 0], radius: 0.25}
lidar: {rays: 90, fov_deg: 360, range_max: 3.0, rate_hz: 10}
tracker: {min_hits: 2}
""")

# Factor 0.75, by hand: 1.2 -> 0.9, 0 stays 0, no speed stays absent (a warning), [0.8, 1.3] -> [0.6, 0.975],
# 1 -> 0.75, N(1.5, 0.26) -> N(1.125, 0.195); the generator without a speed stays (a warning).
outdir = os.path.join(work, "out")
os.makedirs(outdir)
slow = os.path.join(outdir, "synth_slow.yaml")
r = run(synth, "--factor", "0.75", "--out", slow)
check(r.returncode == 0, f"0.75: exit {r.returncode}: {r.stderr}")
check(os.listdir(outdir) == ["synth_slow.yaml"], f"temporary files left: {os.listdir(outdir)}")
d, orig = yaml.safe_load(open(slow)), yaml.safe_load(open(synth))
pp = d["people"]
check(d["name"] == "synth_speed0.75", f"name {d['name']}")
check(near(pp[0]["speed"], 0.9), f"people[0].speed {pp[0].get('speed')}")
check(near(pp[1]["speed"], 0.0), f"people[1].speed {pp[1].get('speed')}")
check("speed" not in pp[2], f"people[2] got a speed: {pp[2]}")
check(near(pp[3]["random"]["speed"], [0.6, 0.975]), f"people[3].random.speed {pp[3]['random'].get('speed')}")
check(near(pp[4]["random"]["speed"], 0.75), f"people[4].random.speed {pp[4]['random'].get('speed')}")
check(near(pp[5]["random"]["speed_normal"], [1.125, 0.195]), f"people[5].random {pp[5]['random']}")
check("speed" not in pp[6]["random"] and "speed_normal" not in pp[6]["random"], f"people[6] {pp[6]}")
check("0.8999999" not in open(slow).read(), "speeds are not rounded")
warned = [f"people[{i}]" in r.stderr for i in range(7)]
check(warned == [False, False, True, False, False, False, True] and "warning" in r.stderr,
      f"warnings should name people[2] and people[6] only: {r.stderr}")
check(without_speeds(d) == without_speeds(orig), "a key other than name and the speeds changed")
v = subprocess.run([cli, "validate", slow], capture_output=True, text=True)
check(v.returncode == 0, f"validate: {v.stdout}{v.stderr}")

# Bad input: exit 2 with a message naming the problem, nothing written (no output, no temporary file).
bad_dir = os.path.join(work, "bad")
os.makedirs(bad_dir)
bad = os.path.join(bad_dir, "bad.yaml")


def refused(what, args, needle, prefix="scale_walker_speed: "):
    r = run(*args, "--out", bad)
    check(r.returncode == 2 and needle in r.stderr and r.stderr.startswith(prefix),
          f"{what}: exit {r.returncode}, stderr {r.stderr!r} (expected exit 2 naming {needle!r})")
    check(os.listdir(bad_dir) == [], f"{what}: wrote {os.listdir(bad_dir)}")


for k in ("0", "-1", "nan", "inf"):
    refused(f"--factor {k}", [synth, "--factor", k], "--factor: must be a finite number > 0")
refused("--factor fast", [synth, "--factor", "fast"], "argument --factor", prefix="usage:")  # argparse's own
refused("dataset", [write("rec.yaml", "name: rec\ndataset: {format: csv, path: tracks.csv}\n"), "--factor", "2"],
        "scale the recording")
refused("missing", [os.path.join(work, "missing.yaml"), "--factor", "2"], "missing.yaml:")
refused("yaml error", [write("broken.yaml", "people: [\n"), "--factor", "2"], "broken.yaml:")
refused("not a mapping", [write("list.yaml", "- 1\n- 2\n"), "--factor", "2"], "list.yaml: not a scenario mapping")
refused("people", [write("ppl.yaml", "people: {start: [0, 0]}\n"), "--factor", "2"], "ppl.yaml: people:")
refused("speed", [write("spd.yaml", "people:\n  - {start: [0, 0], speed: fast}\n"), "--factor", "2"],
        "spd.yaml: people[0].speed")
refused("range", [write("rng.yaml", "people:\n  - random: {count: 1, speed: [1, 2, 3]}\n"), "--factor", "2"],
        "rng.yaml: people[0].random.speed")

# Every shipped scenario without a dataset converts at 1.3: each speed times 1.3, the rest as it was, and the
# simulator accepts the copies.
shipped_dir = os.path.join(work, "shipped")
os.makedirs(shipped_dir)
outs = []
for path in sorted(glob.glob(os.path.join(src, "scenarios", "*.yaml"))):
    orig = yaml.safe_load(open(path))
    if "dataset" in orig:
        continue
    out = os.path.join(shipped_dir, os.path.basename(path))
    r = run(path, "--factor", "1.3", "--out", out)
    check(r.returncode == 0, f"{path}: exit {r.returncode}: {r.stderr}")
    d = yaml.safe_load(open(out))
    check(d["name"] == f"{orig.get('name', os.path.basename(path)[:-5])}_speed1.3", f"{path}: name {d['name']}")
    check(without_speeds(d) == without_speeds(orig), f"{path}: a key other than name and the speeds changed")
    for i, (p, q) in enumerate(zip(orig.get("people") or [], d.get("people") or [])):
        p, q = (p.get("random") or {}, q.get("random") or {}) if "random" in p else (p, q)
        for key in ("speed", "speed_normal"):
            if key in p:
                want = [x * 1.3 for x in p[key]] if isinstance(p[key], list) else p[key] * 1.3
                check(near(q.get(key), want), f"{path}: people[{i}].{key} {p[key]} -> {q.get(key)}")
    outs.append(out)
check(len(outs) >= 10, f"only {len(outs)} shipped scenarios converted")
v = subprocess.run([cli, "validate", *outs], capture_output=True, text=True)
check(v.returncode == 0, f"validate shipped copies: {v.stdout}{v.stderr}")
print(f"scale_walker_speed: ok ({len(outs)} shipped scenarios)")
