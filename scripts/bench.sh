#!/usr/bin/env bash
# Benchmark regression tracking (see benchmarks/README.md).
#
#   scripts/bench.sh [--quick] [--repetitions N] [--min-time S] [--filter REGEX]
#                    [--alpha P] [--threshold F] [--record]
#
# Runs every program in build/release/bench/ with N repetitions, writes Google
# Benchmark JSON (with the machine's context) to benchmarks/results/<stamp>/
# (ignored by git), merges them into all.json and compares that with the stored
# baseline benchmarks/baselines/<machine>.json using Google Benchmark's own
# compare.py (Debian package libbenchmark-tools) and its Mann-Whitney U test.
# A benchmark is a regression when the U test rejects "same distribution" at
# level --alpha (default 0.05) AND its median CPU time grew by more than
# --threshold (default 0.05 = 5%). Exit status: 0 none, 1 a regression,
# 2 usage or setup error. --record stores the run as the new baseline instead.
#
#   --quick        only the benchmarks listed in benchmarks/quick.txt (the set the
#                  stored baselines were recorded with; the full set takes ~30 min)
#   machine name   $FSI_BENCH_MACHINE, else the CPU model and core count
#                  ("amd-epyc-2cpu"): a baseline is only comparable on its machine.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench_dir="$root/build/release/bench"
compare=/usr/share/benchmark/compare.py
python=/usr/bin/python3

quick=0 repetitions=9 min_time=0.1 filter="" alpha=0.05 threshold=0.05 record=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --repetitions) repetitions="$2"; shift ;;
    --min-time) min_time="$2"; shift ;;
    --filter) filter="$2"; shift ;;
    --alpha) alpha="$2"; shift ;;
    --threshold) threshold="$2"; shift ;;
    --record) record=1 ;;
    -h | --help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

[ -d "$bench_dir" ] || { echo "bench.sh: $bench_dir missing; build first (scripts/build.sh)" >&2; exit 2; }
[ -f "$compare" ] || { echo "bench.sh: $compare missing; install libbenchmark-tools (scripts/install-deps.sh)" >&2; exit 2; }

if [ -n "${FSI_BENCH_MACHINE:-}" ]; then
  machine="$FSI_BENCH_MACHINE"
else
  model="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- || echo unknown)"
  machine="$(echo "$model" | tr 'A-Z' 'a-z' | sed -e 's/([^)]*)//g' -e 's/[^a-z0-9]\+/-/g' -e 's/^-//' -e 's/-$//')-$(nproc)cpu"
fi
case "$machine" in
  *[!A-Za-z0-9_.-]* | "" | . | ..) echo "bench.sh: machine name '$machine' must be a plain file name" >&2; exit 2 ;;
esac
baseline="$root/benchmarks/baselines/$machine.json"
commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
results="$root/benchmarks/results/$(date -u +%Y%m%dT%H%M%SZ)"
mkdir -p "$results"

# program -> filter (".": all); the quick set comes from benchmarks/quick.txt
declare -A filters
for prog in "$bench_dir"/bench_*; do filters[$(basename "$prog")]="${filter:-.}"; done
if [ "$quick" = 1 ]; then
  filters=()
  while read -r prog f; do
    case "$prog" in "" | \#*) continue ;; esac
    filters[$prog]="${filter:-$f}"
  done < "$root/benchmarks/quick.txt"
fi

echo "bench.sh: machine $machine, commit $commit, $repetitions repetitions, results in $results"
for prog in $(printf '%s\n' "${!filters[@]}" | sort); do
  [ -x "$bench_dir/$prog" ] || { echo "bench.sh: $bench_dir/$prog not built" >&2; exit 2; }
  if ! "$bench_dir/$prog" --benchmark_list_tests --benchmark_filter="${filters[$prog]}" 2>/dev/null | grep -q .; then
    echo "  $prog: no benchmark matches '${filters[$prog]}', skipped"
    continue
  fi
  echo "  $prog (filter '${filters[$prog]}')"
  "$bench_dir/$prog" --benchmark_filter="${filters[$prog]}" --benchmark_repetitions="$repetitions" \
    --benchmark_min_time="$min_time" --benchmark_out="$results/$prog.json" --benchmark_out_format=json \
    --benchmark_context=machine="$machine" --benchmark_context=commit="$commit" \
    --benchmark_context=quick="$quick" > "$results/$prog.txt"
done

# One file: the context of the first program (host, CPU, load average, caches,
# library build type) and every program's benchmarks.
"$python" - "$results" <<'EOF'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
merged = None
for f in sorted(out.glob("bench_*.json")):
    d = json.loads(f.read_text())
    for b in d["benchmarks"]:
        b["program"] = f.stem
    if merged is None:
        # the program path names the checkout: keep its name only (no machine paths in baselines)
        d["context"]["executable"] = pathlib.Path(d["context"].get("executable", f.stem)).name
        merged = d
    else:
        merged["benchmarks"] += d["benchmarks"]
(out / "all.json").write_text(json.dumps(merged, indent=1))
EOF

if [ "$record" = 1 ]; then
  mkdir -p "$(dirname "$baseline")"
  cp "$results/all.json" "$baseline"
  echo "bench.sh: recorded baseline $baseline"
  exit 0
fi
[ -f "$baseline" ] || { echo "bench.sh: no baseline for machine '$machine' ($baseline); record one with --record" >&2; exit 2; }

"$python" "$compare" -a --no-color --alpha "$alpha" -d "$results/compare.json" \
  benchmarks "$baseline" "$results/all.json" | tee "$results/compare.txt"

"$python" - "$results/compare.json" "$alpha" "$threshold" <<'EOF'
import json, statistics, sys
report, alpha, threshold = json.load(open(sys.argv[1])), float(sys.argv[2]), float(sys.argv[3])
slower = []
for b in report:
    u = b.get("utest") or {}
    if b.get("run_type") == "aggregate" or not u or u.get("cpu_pvalue") is None:
        continue
    old = statistics.median(m["cpu_time"] for m in b["measurements"])
    new = statistics.median(m["cpu_time_other"] for m in b["measurements"])
    change = new / old - 1.0
    if u["cpu_pvalue"] < alpha and change > threshold:
        slower.append((b["name"], change, u["cpu_pvalue"], u["nr_of_repetitions"]))
if not slower:
    print(f"bench.sh: no benchmark slower than the baseline beyond the noise "
          f"(U test p < {alpha} and median CPU time +{100 * threshold:.0f}%)")
    sys.exit(0)
print("bench.sh: significantly slower than the baseline:")
for name, change, p, n in slower:
    print(f"  {name}: median CPU time {100 * change:+.1f}% (U test p = {p:.3g}, {n} repetitions)")
sys.exit(1)
EOF
