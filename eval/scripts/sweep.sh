#!/usr/bin/env bash
# Tune the predictor's open parameters with the evaluator (issue 3): one-at-a-time sweep around the
# defaults on seeds 0-79 of a shipped scenario only. Each setting is a copy of the scenario with a
# `predictor:` section appended (the scenario loader stays the one place YAML is read).
#   eval/scripts/sweep.sh [SCENARIO] [SEEDS]       (default scenarios/paper.yaml 80)
#   CROWDSIGHT=build/release/tools/crowdsight PARAMS="gate_radius_m=0.5,1.0" eval/scripts/sweep.sh
# Prints one TSV row per setting: predictions, incorrect %, unseen %, hidden recall, lead time median,
# and score = 100*recall - incorrect% (higher is better; ties: lower incorrect).
set -euo pipefail
cd "$(dirname "$0")/../.."
SCENARIO="${1:-scenarios/paper.yaml}"
SEEDS="${2:-80}"
CLI="${CROWDSIGHT:-build/release/tools/crowdsight}"
OUT="${SWEEP_OUT:-out/sweep/$(basename "$SCENARIO" .yaml)}"
PARAMS="${PARAMS:-trigger_mean_turn_rad=0.03,0.05,0.08 trigger_max_turn_rad=0.1,0.15,0.25 obstacle_clearance_m=0.3,0.5,0.7 gate_radius_m=0.5,1.0,1.5 retention_s=1.5,3.0,5.0 sector_count=24,36,72 window_s=0.5,1.0,1.5}"
mkdir -p "$OUT"

field() { grep -m1 "^  \"$2\": " "$1/summary.json" | sed -e "s/^  \"$2\": //" -e 's/,$//'; }

run_one() {  # name, then YAML lines for the predictor section
  local name="$1"; shift
  local dir="$OUT/$name" yaml="$OUT/$name.yaml"
  if grep -q '^predictor:' "$SCENARIO"; then
    echo "sweep.sh: $SCENARIO already has a predictor: section; start from a copy without it" >&2; exit 2
  fi
  { cat "$SCENARIO"; echo; echo "predictor:"; for kv in "$@"; do echo "  ${kv%%=*}: ${kv#*=}"; done; } > "$yaml"
  "$CLI" batch "$yaml" --seeds "$SEEDS" --no-ablations --no-progress --out "$dir" > "$dir.log" 2>&1 ||
    { echo "failed: $name (see $dir.log)" >&2; return; }
  local inc rec
  inc=$(field "$dir" incorrect_pct); rec=$(field "$dir" hidden_recall)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$(field "$dir" predictions)" "$inc" "$(field "$dir" unseen_pct)" \
    "$rec" "$(field "$dir" lead_time_s_median)" "$(awk -v r="$rec" -v i="$inc" 'BEGIN{printf "%.2f", 100*r-i}')"
}

printf 'setting\tpredictions\tincorrect_pct\tunseen_pct\thidden_recall\tlead_median_s\tscore\n'
rm -rf "$OUT/defaults"
run_one defaults "window_s=1.0"
for p in $PARAMS; do
  key="${p%%=*}"
  IFS=, read -ra vals <<< "${p#*=}"
  for v in "${vals[@]}"; do
    rm -rf "$OUT/$key=$v"
    run_one "$key=$v" "$key=$v"
  done
done
