#!/usr/bin/env bash
# Installs what is missing, builds everything and the documentation (Doxygen
# warnings are errors), and runs the whole test suite; then the sanitizer
# stage: gcparam built again with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-sanitize/, GCP_SANITIZE), and gcparam's
# cases and the fuzz corpus run there (any sanitizer report fails), and a
# ThreadSanitizer build of test/tsan/two_threads.cpp runs two pipelines on
# two threads at once, and an atlas search whose attempts run two at a time.
# GCP_SKIP_SANITIZER_STAGE=1 leaves the stage out. The unit tests are left
# out of this stage to keep CI under 45 minutes on 2 cores: built with the
# sanitizers they took more than 17 minutes (test_forms.cpp alone more than
# 8); GCP_SANITIZE_UNIT_TESTS=1 builds and runs them too.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install_dependencies.sh

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cmake --build build --target doc
ctest --test-dir build --output-on-failure

if [[ "${GCP_SKIP_SANITIZER_STAGE:-0}" != 1 ]]; then
  start=$(date +%s)
  unit_tests=OFF
  [[ "${GCP_SANITIZE_UNIT_TESTS:-0}" == 1 ]] && unit_tests=ON
  # -O1 -g1 (line tables: the reports still name files and lines):
  # gcparam.cpp compiles in 395 s instead of 547 s at -O2 -g1, and more at
  # RelWithDebInfo's -O2 -g (about 13 minutes).
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DGCP_SANITIZE=ON \
    -DGCP_BUILD_TESTS=$unit_tests -DGCP_BUILD_BENCHMARKS=OFF -DGCP_BUILD_DOC=OFF
  targets=(gcparam)
  [[ $unit_tests == ON ]] && targets+=(gcp_tests)
  cmake --build build-sanitize --target "${targets[@]}" -j"$(nproc)"
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"
  # ThreadSanitizer: two Holomorphic_one_forms on two threads at once give
  # the bits of one after the other (test/tsan/two_threads.cpp), with Eigen's
  # solver: CHOLMOD and libgomp are not instrumented, and their reports are false.
  g++ -std=c++17 -O1 -g -fsanitize=thread -frounding-math -Iinclude -isystem /usr/include/eigen3 \
    test/tsan/two_threads.cpp -o build-sanitize/two_threads -lgmpxx -lmpfr -lgmp -lpthread
  TSAN_OPTIONS=halt_on_error=1:exitcode=66 build-sanitize/two_threads data 2
  echo "test.sh: the sanitizer stage took $(( $(date +%s) - start )) s"
fi
