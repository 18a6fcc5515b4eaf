#!/usr/bin/env bash
# Cost of the rigid Heathcote wing per plunge period (issue 11, performance): wall time per step
# and its split, GMRES products per step, and peak memory, at a wing level and thread count.
#
# Usage: bash validation/heathcote/wing_cost.sh OUTDIR LEVEL THREADS [STEPS]
#   LEVEL   tiny | coarse | medium | seed (fluid/wing_grid.hpp); THREADS: OMP_NUM_THREADS; STEPS default 3.
#
# Runs cases/heathcote/rigid_wing.toml (kG 1.82, 40 steps per period, Newton-Krylov) at LEVEL for STEPS
# steps from rest into OUTDIR/LEVEL_tTHREADS/ under /usr/bin/time -v, then prints one Markdown row:
# cells, threads, mean wall s per step over the BDF2 steps (2..STEPS; step 1 is BDF1 from the uniform
# start), that times 40 (one period, at the start-up's GMRES counts — the long runs' logs give the
# ratio to the periodic state), GMRES products per step, peak RSS and bytes per cell, and the split of
# those steps from rigid_wing_timing.csv (residual evaluations incl. the Jacobian products', AF-ADI
# preconditioner factorisation + application, grid motion, loads, rest).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:?usage: wing_cost.sh OUTDIR LEVEL THREADS [STEPS]}"
level="${2:?level}"
threads="${3:?threads}"
steps="${4:-3}"
case "$level" in tiny | coarse | medium | seed) ;; *) echo "wing_cost.sh: level '$level' is not tiny, coarse, medium or seed" >&2; exit 2 ;; esac
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "wing_cost.sh: THREADS must be a positive integer, got '$threads'" >&2; exit 2; }
[[ "$steps" =~ ^[1-9][0-9]*$ ]] && [ "$steps" -ge 2 ] || { echo "wing_cost.sh: STEPS must be an integer >= 2, got '$steps'" >&2; exit 2; }
fsi="${FSI:-$root/build/release/bin/fsi}"
[ -x "$fsi" ] || { echo "wing_cost.sh: no fsi at $fsi (build first: bash scripts/build.sh)" >&2; exit 2; }
dir="$out/${level}_t$threads"
rm -rf "$dir"
mkdir -p "$dir"
# periods = steps / 40 (40 steps per period); no flow output, no checkpoints: the cost of the solve.
periods="$(awk -v s="$steps" 'BEGIN { printf "%.6f", s / 40 }')"
sed -e "s/^level = .*/level = \"$level\"/" -e "s/^periods = .*/periods = $periods/" \
    -e "s/^vtk_every = .*/vtk_every = 0/" -e "s/^checkpoint_every = .*/checkpoint_every = 0/" \
    -e "s/^cp_stations = .*/cp_stations = []/" \
    "$root/cases/heathcote/rigid_wing.toml" > "$dir/rigid_wing.toml"
OMP_NUM_THREADS="$threads" /usr/bin/time -v "$fsi" run "$dir/rigid_wing.toml" -o "$dir/run" > "$dir/log.txt" 2>&1
/usr/bin/python3 - "$dir" "$level" "$threads" << 'PY'
import csv, re, sys
d, level, threads = sys.argv[1], sys.argv[2], sys.argv[3]
log = open(f"{d}/log.txt").read()
cells = int(re.search(r"(\d+) cells", log).group(1))
rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", log).group(1))
products = [int(x) for x in re.findall(r"\((\d+) GMRES products", log)]
rows = list(csv.DictReader(open(f"{d}/run/rigid_wing_timing.csv")))
bdf2 = [r for r in rows if int(float(r["step"])) >= 2]
tot = {k: sum(float(r[k]) for r in bdf2) for k in bdf2[0] if k != "step"}
n = len(bdf2)
wall = tot["wall_s"] / n
res = (tot["residual_s"] + tot["jacobian_residual_s"]) / tot["wall_s"]
pre = (tot["local_time_step_s"] + tot["preconditioner_factor_s"] + tot["preconditioner_apply_s"]) / tot["wall_s"]
grid, loads = tot["grid_s"] / tot["wall_s"], tot["loads_s"] / tot["wall_s"]
rest = 1.0 - res - pre - grid - loads
gm = sum(products[1:]) / max(len(products) - 1, 1)
print(f"| {level} | {cells:,} | {threads} | {wall:.2f} | {40 * wall / 60:.1f} | {gm:.0f} | "
      f"{1e6 * wall / (cells * gm):.2f} | {rss_kb / 1024:.0f} | {rss_kb * 1024 / cells:,.0f} | "
      f"{100 * res:.0f} / {100 * pre:.0f} / {100 * grid:.1f} / {100 * loads:.1f} / {100 * rest:.0f} |")
PY
