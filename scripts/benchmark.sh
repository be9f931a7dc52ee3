#!/usr/bin/env bash
# Builds gcp_benchmark (Release) and runs it; the arguments are passed to it.
# Writes the Markdown tables to build/benchmark.md unless --output is given.
#   bash scripts/benchmark.sh                    # every case (about 15-25 min on 2 cores)
#   bash scripts/benchmark.sh --quick            # the ~100k-face cases only
#   bash scripts/benchmark.sh --max-faces 500000 --solvers
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build --target gcp_benchmark -j"$(nproc)"

args=("$@")
has_output=0
for a in "${args[@]+"${args[@]}"}"; do
  if [[ "$a" == "--output" ]]; then
    has_output=1
  fi
done
if [[ $has_output -eq 0 ]]; then
  args+=(--output build/benchmark.md)
fi

./build/benchmark/gcp_benchmark "${args[@]}"
