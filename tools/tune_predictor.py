#!/usr/bin/env python3
"""Sweep the predictor's open parameters with the evaluator (python3 stdlib only).

Each configuration is a set of PredictorDef overrides written into a copy of the scenario's
`predictor:` section; `crowdsight batch COPY --seeds N --no-ablations` scores it and one line per
configuration is printed (predictions, incorrect %, unseen %, hidden recall, incorrect % per band).
Tune ONLY on seeds 0-79 (the protocol's tuning seeds); seeds >= 80 are kept for checking.

  python3 tools/tune_predictor.py --cli build/release/tools/crowdsight --scenario scenarios/paper.yaml \
      --sweep trigger_max_turn_rad=0.15,0.2,0.25 --sweep obstacle_clearance_m=0.3,0.4,0.5 \
      [--base min_speed_mps=0.3] [--grid] [--seeds 80] [--out /tmp/tune]

Without --grid every --sweep is varied one at a time around --base; with --grid all combinations run.
"""
import argparse
import itertools
import json
import os
import re
import subprocess
import sys


def parse_kv(text):
    key, _, values = text.partition("=")
    return key.strip(), [v.strip() for v in values.split(",") if v.strip()]


def scenario_with(scenario_text, overrides):
    """The scenario text with `overrides` merged into (or appended as) its top-level predictor: map."""
    lines = [ln for ln in scenario_text.splitlines()]
    kept, existing, i = [], {}, 0
    while i < len(lines):
        if re.match(r"^predictor:\s*(#.*)?$", lines[i]):
            i += 1
            while i < len(lines) and (lines[i].startswith(" ") or not lines[i].strip()):
                m = re.match(r"^\s+(\w+):\s*(.*?)\s*(#.*)?$", lines[i])
                if m:
                    existing[m.group(1)] = m.group(2)
                i += 1
            continue
        kept.append(lines[i])
        i += 1
    existing.update(overrides)
    if existing:
        kept.append("predictor:")
        kept += ["  %s: %s" % (k, v) for k, v in existing.items()]
    return "\n".join(kept) + "\n"


def run(cli, scenario, overrides, seeds, first_seed, jobs, out):
    name = "_".join("%s=%s" % kv for kv in sorted(overrides.items())) or "defaults"
    os.makedirs(out, exist_ok=True)
    # Keep the copy next to the original so relative paths in it (datasets, maps) still resolve.
    copy = os.path.join(os.path.dirname(os.path.abspath(scenario)), ".tune_%d.yaml" % os.getpid())
    with open(scenario) as f:
        text = f.read()
    with open(copy, "w") as f:
        f.write(scenario_with(text, overrides))
    outdir = os.path.join(out, re.sub(r"[^\w=.,-]", "_", os.path.basename(scenario) + "__" + name))
    try:
        subprocess.run([cli, "batch", copy, "--seeds", str(seeds), "--first-seed", str(first_seed),
                        "--no-ablations", "--jobs", str(jobs), "--out", outdir],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    finally:
        os.remove(copy)
    with open(os.path.join(outdir, "summary.json")) as f:
        s = json.load(f)
    total = sum(b["count"] for b in s["bands"]) or 1
    unseen = sum(b["count"] * (b["unseen_pct"] or 0) for b in s["bands"]) / total
    return name, s, unseen


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default="build/release/tools/crowdsight")
    ap.add_argument("--scenario", action="append", default=[])
    ap.add_argument("--sweep", action="append", default=[], help="key=v1,v2,...")
    ap.add_argument("--base", action="append", default=[], help="key=value applied to every run")
    ap.add_argument("--grid", action="store_true", help="all combinations instead of one at a time")
    ap.add_argument("--seeds", type=int, default=80)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="/tmp/tune")
    a = ap.parse_args()
    if a.first_seed + a.seeds > 80:
        sys.exit("refusing to tune on seeds >= 80 (they are the held-out check seeds)")
    base = {k: v[0] for k, v in map(parse_kv, a.base)}
    sweeps = [parse_kv(s) for s in a.sweep]
    configs = [dict(base)]
    if a.grid and sweeps:
        keys = [k for k, _ in sweeps]
        configs = [dict(base, **dict(zip(keys, vals))) for vals in itertools.product(*[v for _, v in sweeps])]
    else:
        for k, vals in sweeps:
            configs += [dict(base, **{k: v}) for v in vals]
    print("scenario\tconfig\tpredictions\tincorrect_pct\tunseen_pct\thidden_recall\tincorrect_by_band"
          "\t| v2 benchmark (issue 11): per_frame_inc\ttable_n\ttable_inc\tap_full\tap_lidar\tmatched_full"
          "\tmatched_lidar\tmatched_obst_full\tmatched_obst_lidar\ttable_inc_by_band")
    for scenario in a.scenario or ["scenarios/paper.yaml"]:
        for cfg in configs:
            name, s, unseen = run(a.cli, scenario, cfg, a.seeds, a.first_seed, a.jobs, a.out)
            bands = " ".join("%.0f" % (b["incorrect_pct"] or 0) for b in s["bands"])
            v2 = ""
            if "paper_table" in s:
                occ, m, mo = s["occupancy"], s["hidden_recall_matched"], s["hidden_recall_matched_obstacles"]
                f = lambda x: "-" if x is None else "%.3f" % x
                tb = " ".join("-" if b["incorrect_pct"] is None else "%.1f" % b["incorrect_pct"]
                              for b in s["paper_table"]["bands"])
                v2 = "\t| %s\t%d\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s" % (
                    f(s["per_frame"]["incorrect_pct"]), s["paper_table"]["predictions"],
                    f(s["paper_table"]["incorrect_pct"]), f(occ["full"]["ap"]), f(occ["lidar_only"]["ap"]),
                    f(m.get("full")), f(m.get("lidar_only")), f(mo.get("full")), f(mo.get("lidar_only")), tb)
            print("%s\t%s\t%d\t%.1f\t%.1f\t%s\t%s%s" % (os.path.basename(scenario), name, s["predictions"],
                  s["incorrect_pct"], unseen, "-" if s["hidden_recall"] is None else "%.3f" % s["hidden_recall"],
                  bands, v2), flush=True)


if __name__ == "__main__":
    main()
