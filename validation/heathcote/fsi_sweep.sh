#!/usr/bin/env bash
# The coupled Heathcote wings over the kG list (issue 12: the sweep table of both wings, kG 0-4.8, and the
# seed's trends on it, heathcote observations 4-7).
#
# Usage: bash validation/heathcote/fsi_sweep.sh OUTDIR WING [kG ...]
#   WING: flexible | highly_flexible (cases/heathcote/<WING>_fsi.toml)
#   default kG list: the rigid sweep's, 0.4 1.0 1.82 2.3 2.8 3.8 4.8
#
# For each kG this writes OUTDIR/<WING>/kG<kG>/<WING>_fsi.toml from the shipped case with
#   [motion] kG   = kG                                (f = kG U / (pi c))
#   [flow]   mach = min(0.05, 0.091 / kG)             (kG M held at the kG 1.82, M 0.05 value, as in
#                                                      rigid_sweep.sh: the low-Mach mapping's compressibility
#                                                      error is O((kG M)^2), ~1 % in the lift amplitude at
#                                                      every kG; plunge_section.md)
#   [motion] ramp_periods = RAMP_PERIODS              (only when RAMP_PERIODS is set: the plunge's smooth start
#                                                      ramp, plunge_case.cpp; a run continued must get the same)
#   [numerics] limiter = LIMITER                      (only when LIMITER is set: van_albada, the seed's and the
#                                                      shipped one, or none; the coarse wing's thrust with none
#                                                      is the medium grid's with van Albada's, at 0.7 of the
#                                                      cost per step: fsi_plunge.md "The limiter")
#   [shell]  startup_damping_ratio, _frequency,       (only when STARTUP_DAMPING="RATIO HZ HOLD RAMP" is set: the
#            _periods, _ramp_periods                   added mass-proportional damping held HOLD periods and
#                                                      removed over RAMP, structure/startup_damping.hpp; HZ 0 is
#                                                      the plunge frequency. One schedule for every kG given: run
#                                                      the points that need one separately)
#   [time]   periods = 2.75 (PERIODS overrides)       (from rest; the windows t/T 0.75-1.75 and 1.75-2.75
#                                                      give the last period and its change from the one
#                                                      before: fsi_sweep.py reports both, so the reader sees
#                                                      how periodic each point is)
#   [output] checkpoint_every = 8
#            cp_stations = [0.05, 0.15, ..., 0.95]    (ten span stations 0.1 s apart; each takes its nearest
#                                                      row of wall faces, six distinct rows on the coarse
#                                                      wing, y/s 0.19 0.49 0.68 0.80 0.87 0.94: the spanwise
#                                                      loads and the pressure-reversal line of the seed's
#                                                      Figs 12-13, span_loads.py, fsi_sweep.py --trends)
# and every other key as shipped (40 steps per period, the coupling and inner criteria, the grid level). It
# runs `fsi run` on it (one process, OMP_NUM_THREADS as set by the caller) and span_loads.py on its folder
# (the section loads of the last period's quarters, <WING>_fsi_span_loads.csv). A kG whose folder holds a
# finished history is skipped (its case file left as it ran), an interrupted one continues from its checkpoint
# (--restart; remove a stale OUTDIR/.../.lock of a killed run first; a larger PERIODS continues a finished
# run: the checkpoint does not fix the step count). Then
#   /usr/bin/python3 validation/heathcote/fsi_sweep.py OUTDIR
# writes the sweep table (CSV) and plot of the wings it finds.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
usage="usage: fsi_sweep.sh OUTDIR flexible|highly_flexible [kG ...]"
out="${1:?$usage}"
wing="${2:?$usage}"
shift 2
case "$wing" in
  flexible | highly_flexible) ;;
  *) echo "fsi_sweep.sh: WING must be flexible or highly_flexible, got '$wing'" >&2; exit 2 ;;
esac
kgs=("$@")
[ ${#kgs[@]} -gt 0 ] || kgs=(0.4 1.0 1.82 2.3 2.8 3.8 4.8)
periods="${PERIODS:-2.75}"
awk -v p="$periods" 'BEGIN { exit !(p + 0 >= 1.0 && p + 0 <= 100.0) }' ||
  { echo "fsi_sweep.sh: PERIODS must be a number in [1, 100], got '$periods'" >&2; exit 2; }
ramp="${RAMP_PERIODS:-}"
[ -z "$ramp" ] || awk -v r="$ramp" -v p="$periods" 'BEGIN { exit !(r ~ /^[0-9.]+$/ && r + 0 >= 0 && r + 0 <= p - 1.0) }' ||
  { echo "fsi_sweep.sh: RAMP_PERIODS must be a number in [0, PERIODS - 1] (the last period is fitted), got '$ramp'" >&2; exit 2; }
limiter="${LIMITER:-}"
case "$limiter" in
  "" | van_albada | none) ;;
  *) echo "fsi_sweep.sh: LIMITER must be van_albada or none, got '$limiter'" >&2; exit 2 ;;
esac
startup="${STARTUP_DAMPING:-}"
[ -z "$startup" ] || awk -v s="$startup" 'BEGIN { n = split(s, a, " "); if (n != 4) exit 1;
    for (i = 1; i <= 4; ++i) if (a[i] !~ /^[0-9.]+$/) exit 1; exit !(a[1] + 0 <= 10) }' ||
  { echo "fsi_sweep.sh: STARTUP_DAMPING must be four numbers >= 0, \"RATIO HZ HOLD RAMP\" (ratio <= 10), got '$startup'" >&2; exit 2; }
fsi="${FSI:-$root/build/release/bin/fsi}"
[ -x "$fsi" ] || { echo "fsi_sweep.sh: no fsi at $fsi (build first: bash scripts/build.sh)" >&2; exit 2; }
case_file="$root/cases/heathcote/${wing}_fsi.toml"
mkdir -p "$out/$wing"
# Run a private copy of the binary: a rebuild during the sweep (hours) must not change or break the runs
# still to start.
bin="$(mktemp "$out/$wing/.fsi.XXXXXX")"
trap 'rm -f "$bin"' EXIT
cp "$fsi" "$bin"
chmod u+x "$bin"
for kg in "${kgs[@]}"; do
  read -r mach steps < <(awk -v k="$kg" -v p="$periods" 'BEGIN {
      if (!(k > 0 && k <= 20)) exit 1;
      m = 0.091 / k; if (m > 0.05) m = 0.05;
      printf "%.4f %d\n", m, int(p * 40 + 0.5) }') ||
    { echo "fsi_sweep.sh: kG must be a number in (0, 20], got '$kg'" >&2; exit 2; }
  dir="$out/$wing/kG$kg"
  name="${wing}_fsi"
  history="$dir/${name}_history.csv"
  if [ -f "$history" ] && [ "$(($(wc -l < "$history") - 1))" -ge "$steps" ]; then
    echo "$wing kG $kg: done already ($dir)"
    continue
  fi
  mkdir -p "$dir"
  # Section-aware edit: [response] also has a `periods` key.
  awk -v kg="$kg" -v mach="$mach" -v periods="$periods" -v wing="$wing" -v ramp="$ramp" -v limiter="$limiter" \
    -v startup="$startup" '
    /^\[/ { section = $0 }
    section == "[motion]" && /^kG = / { print "kG = " kg; if (ramp != "") print "ramp_periods = " ramp; next }
    section == "[flow]" && /^mach = / { print "mach = " mach; next }
    section == "[numerics]" && /^limiter = / && limiter != "" { print "limiter = \"" limiter "\""; next }
    section == "[time]" && /^periods = / { print "periods = " periods; next }
    section == "[shell]" && /^alpha = / && startup != "" {
      print; split(startup, d, " ")
      print "startup_damping_ratio = " d[1]; print "startup_damping_frequency = " d[2]
      print "startup_damping_periods = " d[3]; print "startup_damping_ramp_periods = " d[4]; next }
    section == "[case]" && /^description = / {
      print "description = \"Heathcote " wing " wing, kG = " kg ", M " mach " (fsi_sweep.sh)\""; next }
    { print }
    section == "[output]" && /^\[output\]/ {
      print "checkpoint_every = 8"
      print "cp_stations = [0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95]" }
  ' "$case_file" > "$dir/$name.toml"
  restart=()
  [ -f "$dir/$name.checkpoint" ] && restart=(--restart)
  echo "$wing kG $kg: M = $mach, $periods periods ($steps steps) -> $dir"
  if ! "$bin" run "$dir/$name.toml" -o "$dir" "${restart[@]}" >> "$dir/log.txt" 2>&1; then
    echo "$wing kG $kg: fsi failed, see $dir/log.txt" >&2
    continue
  fi
  /usr/bin/python3 "$root/validation/heathcote/span_loads.py" "$dir" >> "$dir/log.txt" 2>&1 ||
    echo "$wing kG $kg: span_loads.py failed, see $dir/log.txt" >&2
done
