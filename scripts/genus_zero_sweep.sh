#!/usr/bin/env bash
# Maps every genus-0 mesh (sphere or disk) found in the given folders with
# gcparam, re-reads each written map with scripts/check_map_file.py, and
# prints a Markdown table (the manual's table of genus-0 maps was made so):
#   bash scripts/genus_zero_sweep.sh OUTDIR FOLDER... [-- GCPARAM_OPTIONS]
# Meshes of other topologies are skipped; a file name seen before is skipped.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=$1; shift
folders=(); options=()
while [[ $# -gt 0 && "$1" != "--" ]]; do folders+=("$1"); shift; done
[[ $# -gt 0 ]] && { shift; options=("$@"); }
mkdir -p "$out"
declare -A seen
echo "| mesh | faces | map | construction | Newton steps | flipped as written | mean / max angle error (deg) | min / max area scale | collapsed | time (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in $(for d in "${folders[@]}"; do ls "$d"/*.{off,obj,ply,stl,ts} 2>/dev/null; done); do
  b=$(basename "$f"); b=${b%.*}
  [[ -n "${seen[$b]:-}" ]] && continue
  seen[$b]=1
  start=$(date +%s.%N)
  timeout 600 build/examples/gcparam "$f" --report "$out/$b.json" --uv "$out/$b.obj" "${options[@]+"${options[@]}"}" \
    > "$out/$b.log" 2>&1
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  python3 - "$out/$b.json" "$out/$b.obj" "$b" "$seconds" <<'PY' || true
import json, os, subprocess, sys
report, obj, name, seconds = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
r = json.load(open(report))
kind = {'sphere map': 'sphere', 'disk map': 'disk'}.get(r.get('method'))
if kind is None:
    sys.exit(0)
d, g = r.get('distortion') or {}, r.get('genus_zero') or {}
flipped = 'no map written'
if os.path.exists(obj) and r.get('status') == 'Success':
    words = subprocess.run(['python3', 'scripts/check_map_file.py', 'uv' if kind == 'disk' else 'sphere', obj],
                           capture_output=True, text=True).stdout.split()
    flipped = str(int(words[3]) + int(words[5])) if len(words) > 5 else 'unreadable'
elif r.get('status') != 'Success':
    flipped = 'error: ' + str(r.get('status'))
print(f"| `{name}` | {r['input']['faces']} | {kind} | {g.get('construction', '-')} | {g.get('optimization_steps', '-')} | "
      f"{flipped} | {d.get('angle_mean_deg', float('nan')):.3g} / {d.get('angle_max_deg', float('nan')):.3g} | "
      f"{d.get('area_scale_min', 0):.2g} / {d.get('area_scale_max', 0):.2g} | {g.get('collapsed_faces', '-')} | {seconds:.2f} |")
PY
done
