#!/usr/bin/env bash
# Formats the C++ sources with the pinned clang-format (see .clang-format).
# Only *.cpp and *.hpp are formatted: CMake files are not C++ and *.inc files are
# generated (manufactured-solution terms); neither is given to clang-format.
# `--check` lists unformatted files and exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if [ "${1:-}" = "--check" ]; then
  clang-format --dry-run --Werror "${files[@]}"
else
  clang-format -i "${files[@]}"
fi
