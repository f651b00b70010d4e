#!/usr/bin/env bash
# Builds the spec fuzzer (clang, libFuzzer + ASan + UBSan) in build-fuzz/ and runs it for a
# bounded time. Called from CI; a crash, sanitizer report, uncaught exception, hang or OOM makes
# it exit non-zero and leaves the input in build-fuzz/fuzz/artifacts/.
#
#   fuzz/run.sh [SECONDS=60] [extra libFuzzer flags...]
#   fuzz/run.sh 0 build-fuzz/fuzz/artifacts/crash-...   # replay one input (SECONDS=0: just run it)
#
# Environment: TASKGRASP_FUZZ_BUILD (default <repo>/build-fuzz), FUZZ_JOBS (parallel workers, default 1).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${TASKGRASP_FUZZ_BUILD:-$root/build-fuzz}
seconds=${1:-60}
shift || true

# A build directory configured with another compiler cannot be switched to clang: start afresh.
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$build/CMakeCache.txt"; then
  echo "fuzz/run.sh: $build was configured without clang; reconfiguring from scratch" >&2
  rm -rf "$build"
fi
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DTASKGRASP_FUZZ=ON -DTASKGRASP_BENCH=OFF >/dev/null
ninja -C "$build" spec_fuzzer

fuzzer="$build/bin/spec_fuzzer"
[ -x "$fuzzer" ] || fuzzer="$build/fuzz/spec_fuzzer"

# Replay mode: run the given inputs once.
if [ "$seconds" = 0 ]; then
  exec "$fuzzer" "$@"
fi

# Seeds: every spec of the repository and the bad-input corpus, refreshed on each run; the
# corpus of inputs the fuzzer found interesting persists across runs.
corpus="$build/fuzz/corpus"
seeds="$build/fuzz/seeds"
artifacts="$build/fuzz/artifacts"
rm -rf "$seeds"
mkdir -p "$corpus" "$seeds" "$artifacts"
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$seeds/$(printf '%04d' "$n")_$(basename "$f")"
  n=$((n + 1))
done < <(find "$root/specs" "$root/examples" "$root/tests/bad_input" -type f \( -name '*.yaml' -o -name '*.yml' \) -print0 2>/dev/null)
echo "fuzz/run.sh: $n seed files, ${seconds}s" >&2

jobs=${FUZZ_JOBS:-1}
parallel=()
if [ "$jobs" -gt 1 ]; then parallel=(-fork="$jobs"); fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
"$fuzzer" "${parallel[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -dict="$root/fuzz/spec.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 "$@" "$corpus" "$seeds"
