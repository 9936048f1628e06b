#!/usr/bin/env python3
r"""Sweep the predictor's open parameters with the evaluator (python3 stdlib only).

Each configuration is a set of PredictorDef overrides passed to
`crowdsight batch SCENARIO --seeds N --no-ablations --set predictor.KEY=VALUE ...` (checked exactly like a
value written in the scenario's `predictor:` section; the scenario file itself is never copied or modified)
and one line per configuration is printed (predictions, incorrect %, unseen %, hidden recall, incorrect % per
band). Every configuration is first checked with `crowdsight validate`, so a typo'd key stops the sweep before
any batch runs, with the CLI's own message. Tune ONLY on seeds 0-79 (the protocol's tuning seeds); seeds >= 80
are kept for checking.

  python3 tools/tune_predictor.py --cli build/release/tools/crowdsight --scenario scenarios/paper.yaml \
      --sweep trigger_max_turn_rad=0.15,0.2,0.25 --sweep obstacle_clearance_m=0.3,0.4,0.5 \
      [--base min_speed_mps=0.3] [--grid] [--seeds 80] [--out /tmp/tune]

Keys are `predictor:` keys, with or without the `predictor.` prefix; a key of another section is written with
its section (`--sweep lidar.rate_hz=10,20 --sweep reference_step_s=0,0.1 --grid` reruns the tracker-rate
study of predictor/README.md). Without --grid every --sweep is varied one
at a time around --base; with --grid all combinations run. Bad arguments exit 2. A validate or batch the CLI
refuses prints the CLI's message, then the failing command and its exit status, and exits with that status
(2 for a bad key or value).
"""
import argparse
import itertools
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

PROG = "tune_predictor"


def parse_kv(ap, option, text, single=False):
    """`key=v1,v2,...` -> (key, [v1, v2, ...]); anything malformed is an argparse error (exit 2)."""
    key, eq, values = text.partition("=")
    key = key.strip()
    if key.startswith("predictor."):
        key = key[len("predictor."):]
    vals = [v.strip() for v in values.split(",")]
    example = "gate_radius_m=0.8" if single else "gate_radius_m=0.6,0.8,1.0"
    if not eq or not key:
        ap.error("%s %r: expected KEY=%s (a predictor: key, e.g. %s)"
                 % (option, text, "VALUE" if single else "V1,V2,...", example))
    if not all(vals):
        ap.error("%s %r: empty value (expected KEY=%s, e.g. %s)"
                 % (option, text, "VALUE" if single else "V1,V2,...", example))
    if single and len(vals) > 1:
        ap.error("%s %r: takes one value (sweep several with --sweep)" % (option, text))
    return key, vals


def resolve_cli(ap, cli):
    """The crowdsight binary to run, or an argparse error that says how to get one."""
    hint = ("build it first (from the repository root: cmake --preset release && cmake --build --preset release) "
            "or pass --cli PATH/TO/crowdsight")
    if os.sep not in cli and not os.path.exists(cli):
        if shutil.which(cli) is None:
            ap.error("--cli %s: not found on PATH; %s" % (cli, hint))
        return cli
    if not os.path.isfile(cli):
        ap.error("--cli %s: no such file; %s" % (cli, hint))
    if not os.access(cli, os.X_OK):
        ap.error("--cli %s: not executable; %s" % (cli, hint))
    return cli


def sets(overrides):
    """`--set` arguments: a dotted key (`lidar.rate_hz`, `costmap.error_sigma_m`) is another section's and is
    passed as written; a plain key is a `predictor:` key (predictor keys have no dots)."""
    return [arg for k, v in overrides.items()
            for arg in ("--set", ("%s=%s" if "." in k else "predictor.%s=%s") % (k, v))]


def check(cmd):
    """Run a CLI command quietly; on failure print its stderr and one line naming it, and exit."""
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode == 0:
        return
    if p.stderr:
        sys.stderr.write(p.stderr if p.stderr.endswith("\n") else p.stderr + "\n")
    how = "exit status %d" % p.returncode if p.returncode > 0 else "killed by signal %d" % -p.returncode
    print("%s: command failed (%s): %s" % (PROG, how, shlex.join(cmd)), file=sys.stderr, flush=True)
    sys.exit(p.returncode if p.returncode > 0 else 128 - p.returncode)  # a signal: 128 + its number, as a shell


def run(cli, scenario, overrides, seeds, first_seed, jobs, out):
    name = "_".join("%s=%s" % kv for kv in sorted(overrides.items())) or "defaults"
    outdir = os.path.join(out, re.sub(r"[^\w=.,-]", "_", os.path.basename(scenario) + "__" + name))
    check([cli, "batch", scenario, "--seeds", str(seeds), "--first-seed", str(first_seed),
           "--no-ablations", "--no-progress", "--jobs", str(jobs), "--out", outdir] + sets(overrides))
    with open(os.path.join(outdir, "summary.json")) as f:
        s = json.load(f)
    total = sum(b["count"] for b in s["bands"]) or 1
    unseen = sum(b["count"] * (b["unseen_pct"] or 0) for b in s["bands"]) / total
    return name, s, unseen


def main():
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default="build/release/tools/crowdsight", help="the crowdsight binary (default: %(default)s)")
    ap.add_argument("--scenario", action="append", default=[], help="scenario YAML, repeatable (default: scenarios/paper.yaml)")
    ap.add_argument("--sweep", action="append", default=[], help="key=v1,v2,...")
    ap.add_argument("--base", action="append", default=[], help="key=value applied to every run")
    ap.add_argument("--grid", action="store_true", help="all combinations instead of one at a time")
    ap.add_argument("--seeds", type=int, default=80)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2, help="parallel seeds per batch (0 = all cores)")
    ap.add_argument("--out", default="/tmp/tune")
    a = ap.parse_args()
    if a.seeds < 1:
        ap.error("--seeds must be >= 1, got %d" % a.seeds)
    if a.first_seed < 0:
        ap.error("--first-seed must be >= 0, got %d" % a.first_seed)
    if a.jobs < 0:
        ap.error("--jobs must be >= 0 (0 = all cores), got %d" % a.jobs)
    if a.first_seed + a.seeds > 80:
        ap.error("refusing to tune on seeds >= 80 (they are the held-out check seeds): "
                 "--first-seed %d + --seeds %d > 80" % (a.first_seed, a.seeds))
    cli = resolve_cli(ap, a.cli)
    scenarios = a.scenario or ["scenarios/paper.yaml"]
    for scenario in scenarios:
        if not os.path.isfile(scenario):
            ap.error("--scenario %s: no such file" % scenario)
    base = {k: v[0] for k, v in (parse_kv(ap, "--base", b, single=True) for b in a.base)}
    sweeps = [parse_kv(ap, "--sweep", s) for s in a.sweep]
    configs = [dict(base)]
    if a.grid and sweeps:
        keys = [k for k, _ in sweeps]
        twice = sorted({k for k in keys if keys.count(k) > 1})
        if twice:
            ap.error("--grid: --sweep %s given more than once (list all its values in one --sweep)" % twice[0])
        configs = [dict(base, **dict(zip(keys, vals))) for vals in itertools.product(*[v for _, v in sweeps])]
    else:
        for k, vals in sweeps:
            configs += [dict(base, **{k: v}) for v in vals]
    try:
        os.makedirs(a.out, exist_ok=True)
    except OSError as e:
        ap.error("--out %s: %s" % (a.out, e.strerror or e))
    # Check every configuration on every scenario before the first (long) batch starts.
    for cfg in configs:
        check([cli, "validate"] + scenarios + sets(cfg))
    print("scenario\tconfig\tpredictions\tincorrect_pct\tunseen_pct\thidden_recall\tincorrect_by_band"
          "\t| v2 benchmark (issue 11): per_frame_inc\ttable_n\ttable_inc\tap_full\tap_lidar\tmatched_full"
          "\tmatched_lidar\tmatched_obst_full\tmatched_obst_lidar\ttable_inc_by_band")
    for scenario in scenarios:
        for cfg in configs:
            name, s, unseen = run(cli, scenario, cfg, a.seeds, a.first_seed, a.jobs, a.out)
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
    try:
        main()
    except KeyboardInterrupt:  # the batch got the Ctrl-C too; it removes its partial outputs and resumes later
        print("%s: interrupted" % PROG, file=sys.stderr)
        sys.exit(130)
