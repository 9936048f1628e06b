#!/usr/bin/env python3
r"""Write a copy of a scenario turned by a quarter turn (90, 180 or 270 degrees CCW about the origin).

The turned world is the same world: every authored position (obstacles, people's starts and waypoints, the
robot's pose, start and goal) is rotated, boxes and the robot turn with it, the world's bounds are rotated
(a quarter turn keeps them axis-aligned) and generators (`random:`) are kept, since they draw from the
turned bounds the same distribution. The simulator, the LiDAR (its rays turn with the robot) and the
evaluator should then give the same numbers within their intervals: the seeds' episodes differ (jitter and
Box2D's arithmetic are in world axes), so the turned copy is 80 further seeds of the same scene, and a
difference beyond the intervals would be an axis-dependent bug. The copy's `name` gets a `_rotNNN` suffix.

  python3 tools/rotate_scenario.py scenarios/occ_corner.yaml --deg 90 --out /tmp/occ_corner_rot90.yaml

Needs PyYAML (Debian: python3-yaml). Comments are not kept. Bad arguments or a scenario with a key this
tool does not know how to turn exit 2 with a message; the output is written to a temporary file and renamed.
"""
import argparse

import scenario_copy

TOOL = "rotate_scenario"


def fail(msg):
    scenario_copy.fail(TOOL, msg)


def turn(deg):
    q = {90: (0, -1, 1, 0), 180: (-1, 0, 0, -1), 270: (0, 1, -1, 0)}[deg]
    return lambda p: [q[0] * p[0] + q[1] * p[1], q[2] * p[0] + q[3] * p[1]]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--deg", type=int, default=90, help="90, 180 or 270 (counter-clockwise)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.deg not in (90, 180, 270):
        fail(f"--deg: must be 90, 180 or 270, got {a.deg}")
    d = scenario_copy.load(TOOL, a.scenario)
    R = turn(a.deg)
    where = a.scenario

    w = d.get("world", {})
    if "min" in w or "max" in w:
        lo, hi = w.get("min", [-5, -5]), w.get("max", [5, 5])
        corners = [R(p) for p in (lo, hi, [lo[0], hi[1]], [hi[0], lo[1]])]
        w["min"] = [min(c[0] for c in corners), min(c[1] for c in corners)]
        w["max"] = [max(c[0] for c in corners), max(c[1] for c in corners)]

    for i, o in enumerate(d.get("obstacles", []) or []):
        if not isinstance(o, dict) or len(o) != 1:
            fail(f"{where}: obstacles[{i}]: expected one shape key")
        (k, v), = o.items()
        if k == "circle":
            v["center"] = R(v["center"])
        elif k == "box":
            v["center"] = R(v["center"])
            v["angle_deg"] = v.get("angle_deg", 0) + a.deg
        elif k == "wall":
            v["from"], v["to"] = R(v["from"]), R(v["to"])
        elif k == "polygon":
            o[k] = [R(p) for p in v]
        elif k != "random":
            fail(f"{where}: obstacles[{i}]: unknown shape '{k}'")

    for i, p in enumerate(d.get("people", []) or []):
        if "random" in p:
            continue
        for key in ("start", "goal"):
            if key in p:
                p[key] = R(p[key])
        if "waypoints" in p:
            p["waypoints"] = [R(q) for q in p["waypoints"]]

    r = d.get("robot", {})
    if "pose" in r:
        x, y, yaw = r["pose"]
        r["pose"] = R([x, y]) + [yaw + a.deg]
    for key in ("start", "goal"):
        if key in r:
            v = r[key]
            r[key] = R(v[:2]) + ([v[2] + a.deg] if len(v) > 2 else [])
    if "dataset" in d:
        fail(f"{where}: a dataset scenario replays recorded people; turn the recording instead")

    d["name"] = f"{d.get('name', 'scenario')}_rot{a.deg}"
    scenario_copy.write(TOOL, d, a.out, f"{where} turned {a.deg} deg CCW by tools/rotate_scenario.py")

if __name__ == "__main__":
    main()
