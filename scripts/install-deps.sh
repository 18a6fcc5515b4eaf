#!/usr/bin/env bash
# Installs the Debian packages the toolkit needs. Idempotent: packages already
# present are skipped by apt-get. Must run as root (or via sudo).
#
#   libeigen3-dev        dense/sparse linear algebra (header-only)
#   libsuitesparse-dev   UMFPACK / CHOLMOD sparse direct factorisations
#   libcli11-dev         command-line parsing of the `fsi` program
#   libtomlplusplus-dev  TOML case files
#   libspectra-dev       sparse eigenproblems (modal analysis)
#   libfmt-dev           string formatting in the logger and reports
#   libgtest-dev         GoogleTest (verification suite)
#   libbenchmark-dev     Google Benchmark (benchmarks/)
#   libbenchmark-tools   its compare.py (U test against a stored baseline: scripts/bench.sh)
#   libopenblas0-serial  optimised BLAS behind UMFPACK's dense frontal updates (Debian's libblas.so.3
#                        alternative, picked at run time; serial, so it cannot oversubscribe OpenMP)
#   cmake g++ make       build
#   python3 python3-matplotlib  plotting scripts in validation/
#   python3-numpy python3-scipy  compare.py's U test (libbenchmark-tools does not pull them in)
#   time                 GNU time (/usr/bin/time -v: peak memory of a run, validation/heathcote/wing_cost.sh)
set -euo pipefail

packages=(cmake g++ make pkg-config libeigen3-dev libsuitesparse-dev libcli11-dev
  libtomlplusplus-dev libspectra-dev libfmt-dev libgtest-dev libbenchmark-dev libbenchmark-tools libopenblas0-serial python3 python3-matplotlib
  python3-numpy python3-scipy time)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${missing[*]}"
