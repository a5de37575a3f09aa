#!/usr/bin/env bash
# Sets up (packages + build) and runs the main job, headless.
# The motion module on the bundled demonstration path, the generated category
# objects, the paper's Table I on them and on their scans (with a figure per
# transfer), and the paper's Table II: the sweep of
# scenarios/paper.yaml (all four skills, every test object, five randomised
# trials each, wrist-camera perception with sensor noise), two trials at a time.
# The sweep is long (see README.md); an interrupted one goes on with
#   build/bin/gift run scenarios/paper.yaml --jobs 2 --resume build/run/paper
#   scripts/run.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh" "$root/build"
gift="$root/build/bin/gift"
out="$root/build/run"
mkdir -p "$out"

demo="$root/scenarios/motion/wipe_demo_path.txt"
goal="0.55 -0.15 0.12 0 0.9238795325 0.3826834324 0"
start="0.35 0.25 0.45 0 1 0 0"
echo "== motion: rebuild the demonstrated wiping path at a new goal, blend in from a new start"
"$gift" path rebuild --demo "$demo" --goal "$goal" --start "$start" --blend-s 1.5 \
  --max-linear-speed 0.25 --max-angular-speed 1.0 > "$out/wipe_rebuilt_path.txt"
echo "demo:    $(grep -cv '^\s*#' "$demo") poses, $(tail -n1 "$demo" | awk '{print $1}') s"
echo "rebuilt: $(wc -l < "$out/wipe_rebuilt_path.txt") poses, $(tail -n1 "$out/wipe_rebuilt_path.txt" | awk '{print $1}') s -> $out/wipe_rebuilt_path.txt"
echo "last pose: $(tail -n1 "$out/wipe_rebuilt_path.txt" | cut -d' ' -f2-)"
echo "goal:      $goal"

echo "== motion: ScLERP between two poses (5 steps)"
"$gift" sclerp --from "0.4 0 0.3 0 1 0 0" --to "0.6 0.2 0.1 0 0.7071067812 0.7071067812 0" --steps 5

echo "== objects: generate the category objects with ground truth (deterministic)"
"$gift" objects generate --out "$root/build/objects" > "$out/objects.txt" && tail -n +2 "$out/objects.txt" | wc -l | xargs echo "objects written to $root/build/objects:"

echo "== motion benchmark"
"$gift" bench motion --json "$out/bench_motion.json"

echo "== Table I: function transfer on the generated category objects and on their wrist-camera scans (a few minutes)"
"$gift" table1 --objects "$root/build/objects" --meshes both --images "$out/table1_images" \
  --json "$out/table1.json" --markdown "$out/table1.md"
echo "Table I written to $out/table1.md and $out/table1.json, a figure per transfer in $out/table1_images"

echo "== Table II: the paper sweep (scenarios/paper.yaml, --jobs 2; long)"
"$gift" run "$root/scenarios/paper.yaml" --jobs 2 --objects "$root/build/objects" \
  --out "$out/paper" --json "$out/paper/results.json"
"$gift" report "$out/paper" --csv "$out/paper/table2.csv" | tee "$out/table2.md"
echo "Table II written to $out/table2.md, $out/paper/table2.csv and $out/paper/results.json"
