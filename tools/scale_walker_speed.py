#!/usr/bin/env python3
r"""Write a copy of a scenario whose walkers walk K times as fast (--factor K, finite and > 0).

The same scene with slower or faster walkers: the predictor's open parameters were tuned on seeds 0-79 of the
shipped scenarios, whose walkers walk at about 0.9-1.2 m/s (the occ_* family's authored walkers; paper.yaml's
are uniform in 0.8-1.3), so a copy at K = 0.75 or 1.3 checks that the results do not depend on the walking
speed they were tuned at. Every preferred speed under `people:` is multiplied by K: an authored person's
`speed:` (0, a standing person, stays 0) and a generator's (`random:`) `speed:`, both bounds of [min, max] or
the number, and its `speed_normal:` mean and sd (still exactly K times the drawn speeds while the simulator's
0.1 m/s floor stays below mean - 3 sd before and after; a warning says when it does not). A person or a
walking generator without a speed keeps the simulator's default (1.0 m/s; [0.8, 1.3] m/s): it is NOT scaled,
and a warning on stderr names its index in `people` (write the speed out to scale it). Nothing else changes:
the walker model's parameters (`accel_max`, `stuck_time`, ...), the robot, the sensors and the timing are
kept, so this is not a slowed-down clock. Speeds are rounded to 12 significant digits (0.9, not
0.8999999999999999). The copy's `name` gets a `_speedK` suffix (K formatted by %g: occ_corner_speed0.75).

  python3 tools/scale_walker_speed.py scenarios/occ_corner.yaml --factor 0.75 --out /tmp/occ_corner_speed0.75.yaml

Needs PyYAML (Debian: python3-yaml). Comments are not kept. Bad arguments, a dataset scenario (recorded
people) or a speed that is not a number (a generator's: or [min, max]) exit 2 with a message; ranges are left
to the loader (`crowdsight validate OUT.yaml`). The output is written to a temporary file and renamed.
"""
import argparse
import math
import os
import sys

import scenario_copy

TOOL = "scale_walker_speed"


def fail(msg):
    scenario_copy.fail(TOOL, msg)


def warn(msg):
    print(f"{TOOL}: warning: {msg}", file=sys.stderr)


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--factor", type=float, required=True, help="speed multiplier, finite and > 0")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    k = a.factor
    if not (math.isfinite(k) and k > 0):
        fail(f"--factor: must be a finite number > 0, got {k:g}")
    d = scenario_copy.load(TOOL, a.scenario)
    where = a.scenario
    if "dataset" in d:
        fail(f"{where}: a dataset scenario replays recorded people; scale the recording instead")

    def scaled(x):
        return float(f"{x * k:.12g}")

    people = d.get("people")
    if people is not None and not isinstance(people, list):
        fail(f"{where}: people: expected a list")
    for i, p in enumerate(people or []):
        if not isinstance(p, dict):
            fail(f"{where}: people[{i}]: expected a person or a random: generator mapping")
        if "random" in p:
            g = p["random"]
            if g is None:
                continue
            if not isinstance(g, dict):
                fail(f"{where}: people[{i}].random: expected a mapping")
            if "speed" in g:
                v = g["speed"]
                if is_number(v):
                    g["speed"] = scaled(v)
                elif isinstance(v, list) and len(v) == 2 and all(is_number(x) for x in v):
                    g["speed"] = [scaled(x) for x in v]
                else:
                    fail(f"{where}: people[{i}].random.speed: expected a number or [min, max], got {v!r}")
            if "speed_normal" in g:
                v = g["speed_normal"]
                if not (isinstance(v, list) and len(v) == 2 and all(is_number(x) for x in v)):
                    fail(f"{where}: people[{i}].random.speed_normal: expected [mean, sd], got {v!r}")
                if min(v[0] - 3 * v[1], k * (v[0] - 3 * v[1])) < 0.1:
                    warn(f"{where}: people[{i}].random.speed_normal: the simulator's 0.1 m/s floor cuts above "
                         f"mean - 3 sd, so the drawn speeds are not exactly {k:g} times the original's")
                g["speed_normal"] = [scaled(x) for x in v]
            if "speed" not in g and "speed_normal" not in g and g.get("count", 0) != 0:
                warn(f"{where}: people[{i}].random: no speed, keeps the simulator's default [0.8, 1.3] m/s "
                     f"(not scaled)")
        elif "speed" in p:
            v = p["speed"]
            if not is_number(v):
                fail(f"{where}: people[{i}].speed: expected a number, got {v!r}")
            p["speed"] = scaled(v)
        else:
            warn(f"{where}: people[{i}]: no speed, keeps the simulator's default 1.0 m/s (not scaled)")

    stem = os.path.splitext(os.path.basename(where))[0]
    d["name"] = f"{d.get('name', stem)}_speed{k:g}"
    scenario_copy.write(TOOL, d, a.out, f"{where} with walking speeds x{k:g} by tools/scale_walker_speed.py")

if __name__ == "__main__":
    main()
