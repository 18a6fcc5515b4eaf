#!/usr/bin/env bash
# The rigid Heathcote wing over the kG list (issue 11 item 5: the sweep table of mean C_T, C_P, eta vs kG).
#
# Usage: bash validation/heathcote/rigid_sweep.sh OUTDIR [kG ...]
#   (default kG list: the structural cases', 0.4 1.0 1.82 2.3 2.8 3.8 4.8)
#
# For each kG this writes OUTDIR/kG<kG>/rigid_wing.toml from cases/heathcote/rigid_wing.toml with
#   frequency f = kG U / (pi c)                      (U = 1, c = 0.1 in grid units),
#   Mach      M = min(0.05, 0.091 / kG)              (kG M held at the kG 1.82, M 0.05 value: the low-Mach
#                                                     mapping's compressibility error is O((kG M)^2), about
#                                                     +1 % in the lift amplitude, the same at every kG;
#                                                     validation/heathcote/plunge_section.md),
#   periods   3 up to kG 2, 4 above                  (the start-up wake is convected c·pi/kG per period, so
#                                                     the high kG runs need more periods; the table reports the
#                                                     last-period change so the reader sees how periodic each is),
# runs `fsi run` on it (one process, OMP_NUM_THREADS as set by the caller) and leaves the loads history
# OUTDIR/kG<kG>/rigid_wing_loads.csv. A run whose folder already holds a finished history is skipped, and an
# interrupted one continues from its checkpoint (--restart). Then
#   /usr/bin/python3 validation/heathcote/rigid_sweep.py OUTDIR
# writes the sweep table (CSV) and plot.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${1:?usage: rigid_sweep.sh OUTDIR [kG ...]}"
shift
kgs=("$@")
[ ${#kgs[@]} -gt 0 ] || kgs=(0.4 1.0 1.82 2.3 2.8 3.8 4.8)
fsi="${FSI:-$root/build/release/bin/fsi}"
[ -x "$fsi" ] || { echo "rigid_sweep.sh: no fsi at $fsi (build first: bash scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
# Run a private copy of the binary: a rebuild during the sweep (hours) must not change
# or break the runs still to start.
bin="$(mktemp "$out/.fsi.XXXXXX")"
trap 'rm -f "$bin"' EXIT
cp "$fsi" "$bin"
chmod u+x "$bin"
for kg in "${kgs[@]}"; do
  read -r f mach periods < <(awk -v k="$kg" 'BEGIN {
      if (!(k > 0)) exit 1;
      m = 0.091 / k; if (m > 0.05) m = 0.05;
      printf "%.6f %.4f %d\n", k / (0.1 * 3.14159265358979), m, (k > 2.0 ? 4 : 3) }') ||
    { echo "rigid_sweep.sh: kG must be a number > 0, got '$kg'" >&2; exit 2; }
  dir="$out/kG$kg"
  mkdir -p "$dir"
  sed -e "s/^frequency = .*/frequency = $f/" \
      -e "s/^mach = .*/mach = $mach/" \
      -e "s/^periods = .*/periods = $periods/" \
      -e "s/^name = .*/name = \"rigid_wing\"/" \
      -e "s/^description = .*/description = \"Heathcote wing, rigid, plunge z0\/c = 0.175 at kG = $kg, Re 3e4, M $mach\"/" \
      "$root/cases/heathcote/rigid_wing.toml" > "$dir/rigid_wing.toml"
  steps=$((periods * 40))
  if [ -f "$dir/rigid_wing_loads.csv" ] && [ "$(($(wc -l < "$dir/rigid_wing_loads.csv") - 1))" -ge "$steps" ]; then
    echo "kG $kg: done already ($dir)"
    continue
  fi
  restart=()
  [ -f "$dir/rigid_wing.checkpoint" ] && restart=(--restart)
  echo "kG $kg: f = $f, M = $mach, $periods periods -> $dir"
  "$bin" run "$dir/rigid_wing.toml" -o "$dir" "${restart[@]}" >> "$dir/log.txt" 2>&1
done
