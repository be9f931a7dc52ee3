#!/usr/bin/env bash
# fuzz.sh SECONDS [JOBS]: builds the libFuzzer target test/fuzz/fuzz_pipeline.cpp
# (reader, soup preparation, validation, one-forms, integration) with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer into build-fuzz/, and runs it
# for SECONDS on JOBS processes (default 1). It starts from the regression
# corpus test/fuzz/corpus/ and keeps the inputs that reach new code in
# build-fuzz/corpus/; an input that crashes or trips a sanitizer is written to
# build-fuzz/findings/. Not part of CI; scripts/install_dependencies.sh --fuzz
# installs clang. GCP_FUZZ_KEEP_GOING=1 runs libFuzzer's fork mode on JOBS
# processes instead, which writes each finding and goes on until SECONDS have
# passed (without it the run stops at the first finding).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds="${1:?usage: scripts/fuzz.sh SECONDS [JOBS]}"
jobs="${2:-1}"
command -v clang++ >/dev/null 2>&1 || bash scripts/install_dependencies.sh --fuzz

mkdir -p build-fuzz/corpus build-fuzz/findings
target=build-fuzz/fuzz_pipeline
if [[ ! -x "$target" || test/fuzz/fuzz_pipeline.cpp -nt "$target" ||
      -n "$(find include -name '*.h' -newer "$target" -print -quit)" ]]; then
  echo "fuzz.sh: building $target"
  clang++ -std=c++17 -O1 -g -DNDEBUG -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -fno-omit-frame-pointer -Iinclude -isystem /usr/include/eigen3 \
    test/fuzz/fuzz_pipeline.cpp -o "$target" -lgmpxx -lmpfr -lgmp -lpthread
fi

# The seeds: each file of the regression corpus behind the byte that makes
# the target read it with its own extension (fuzz_pipeline.cpp).
mkdir -p build-fuzz/seeds
for input in test/fuzz/corpus/*; do
  case "${input##*.}" in off) byte=0 ;; obj) byte=1 ;; ply) byte=2 ;; stl) byte=3 ;; ts) byte=4 ;; *) continue ;; esac
  { printf "\\$(printf '%03o' "$byte")"; cat "$input"; } > "build-fuzz/seeds/$(basename "$input")"
done

# -rss_limit_mb and -malloc_limit_mb: an input whose header made the reader
# allocate far beyond its size is a finding, not a slow run.
if [[ "${GCP_FUZZ_KEEP_GOING:-0}" == 1 ]]; then
  parallel=(-fork="$jobs" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
else
  parallel=(-jobs="$jobs" -workers="$jobs")
fi
"$target" build-fuzz/corpus build-fuzz/seeds \
  -max_total_time="$seconds" "${parallel[@]}" -max_len=65536 -timeout=30 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -artifact_prefix=build-fuzz/findings/ -print_final_stats=1
