#!/usr/bin/env python3
"""ctest rotate_scenario: tools/rotate_scenario.py turns a scene by quarter turns, exactly, and refuses bad input.

Usage: check_rotate_scenario.py SOURCE_DIR CLI WORK_DIR. Exits 77 (skipped) with a message without PyYAML.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from scenario_tool_harness import start  # noqa: E402

yaml, src, cli, work, run, check = start("rotate_scenario", "rotate_scenario.py")

corner = os.path.join(src, "scenarios", "occ_corner.yaml")
out90 = os.path.join(work, "corner90.yaml")
r = run(corner, "--deg", "90", "--out", out90)
check(r.returncode == 0, f"90 deg: exit {r.returncode}: {r.stderr}")
d = yaml.safe_load(open(out90))
check(d["name"] == "occ_corner_rot90", f"name {d['name']}")
# The box at (1.8, 1.7), 0 deg, turns to (-1.7, 1.8) at 90 deg; the wall (-5, 1) -> (1.5, 1) to
# (-1, -5) -> (-1, 1.5); the first walker's start (-1, 0.6) to (-0.6, -1); the robot (0, 0, 0) to (0, 0, 90).
box = d["obstacles"][4]["box"]
check(box["center"] == [-1.7, 1.8] and box["angle_deg"] == 90, f"box {box}")
wall = d["obstacles"][0]["wall"]
check(wall["from"] == [-1.0, -5.0] and wall["to"] == [-1.0, 1.5], f"wall {wall}")
check(d["people"][0]["start"] == [-0.6, -1.0], f"start {d['people'][0]['start']}")
check(d["robot"]["pose"] == [0, 0, 90], f"robot {d['robot']['pose']}")
check(d["world"]["min"] == [-5, -5] and d["world"]["max"] == [5, 5], f"world {d['world']}")
# Four quarter turns give the scene back, position for position.
prev = corner
for k in range(4):
    nxt = os.path.join(work, f"turn{k}.yaml")
    check(run(prev, "--deg", "90", "--out", nxt).returncode == 0, f"turn {k}")
    prev = nxt
orig, back = yaml.safe_load(open(corner)), yaml.safe_load(open(prev))
check(back["obstacles"][4]["box"]["center"] == orig["obstacles"][4]["box"]["center"], "4 turns: box")
check(back["people"][0]["waypoints"] == orig["people"][0]["waypoints"], "4 turns: waypoints")
check(back["robot"]["pose"][:2] == orig["robot"]["pose"][:2] and back["robot"]["pose"][2] == 360, "4 turns: robot")
# The turned scene is a valid scenario; a navigation scene's robot start and goal turn too.
v = subprocess.run([cli, "validate", out90], capture_output=True, text=True)
check(v.returncode == 0, f"validate: {v.stdout}{v.stderr}")
nav = os.path.join(work, "nav180.yaml")
check(run(os.path.join(src, "scenarios", "nav_doorway.yaml"), "--deg", "180", "--out", nav).returncode == 0, "nav")
n = yaml.safe_load(open(nav))
check(n["robot"]["start"] == [4.0, -0.0, 180] and n["robot"]["goal"] == [-4.0, -0.0], f"nav robot {n['robot']}")
check(subprocess.run([cli, "validate", nav], capture_output=True).returncode == 0, "validate nav")
# Bad input: exit 2 with a message, nothing written.
bad = os.path.join(work, "bad.yaml")
r = run(corner, "--deg", "45", "--out", bad)
check(r.returncode == 2 and "--deg" in r.stderr and not os.path.exists(bad), f"--deg 45: {r.returncode} {r.stderr}")
r = run(os.path.join(work, "missing.yaml"), "--out", bad)
check(r.returncode == 2 and "missing.yaml" in r.stderr and not os.path.exists(bad), f"missing: {r.stderr}")
print("rotate_scenario: ok")
