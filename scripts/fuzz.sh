#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang with ASan and UBSan) in build-fuzz/ and runs
# each for a bounded time: first every regression input of fuzz/regressions/TARGET/, then
# new inputs mutated from the seeds (scenes/, assets/, the golden PNGs, fuzz_make_seeds).
# Prints, per target, the seconds run and the executions per second; exits non-zero on
# the first crash, leak, timeout or out-of-memory (the input is kept under
# build-fuzz/artifacts/: minimise it with -minimize_crash=1, fix the cause and add it to
# fuzz/regressions/TARGET/).
# The mutation seed is BUCKETDEM_FUZZ_SEED, by default a number made from the commit's hash
# (each commit explores other inputs). With BUCKETDEM_FUZZ_REPEATABLE=1 (scripts/test.sh, CI)
# every target starts from an empty corpus with seed 1 and stops after a fixed number of
# inputs (about 15 s each on two cores, SECONDS the cap): the same inputs on every machine
# and rerun, so CI fails only where a rerun here fails too.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET ...]   (default 30 s, all targets)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene measured_csv trajectory_csv checkpoint hull_readers vtp png)
out=build-fuzz
commit=$(git rev-parse --short=7 HEAD 2>/dev/null || echo 1)
seed=${BUCKETDEM_FUZZ_SEED:-$(( 16#${commit} % 2147483647 + 1 ))}
repeatable=${BUCKETDEM_FUZZ_REPEATABLE:-0}
[ "$repeatable" = 1 ] && seed=${BUCKETDEM_FUZZ_SEED:-1}
# the inputs a repeatable run tries per target: about 15 s each at this machine's rates
runs_of() {
  case $1 in
    scene) echo 500 ;; measured_csv) echo 8000 ;; trajectory_csv) echo 600000 ;; checkpoint) echo 20000 ;;
    hull_readers) echo 700 ;; vtp) echo 15000 ;; png) echo 3000 ;;
  esac
}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
build_start=$(date +%s)
cmake -S fuzz -B "$out" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None "${launcher[@]}" > /dev/null
cmake --build "$out" -j "$(nproc)" > "$out/build.log" || { tail -40 "$out/build.log"; exit 1; }
echo "fuzz: built in $(( $(date +%s) - build_start )) s"

seeds=$out/seeds
rm -rf "$seeds" "$out/artifacts"
mkdir -p "$seeds"/{scene,measured_csv,trajectory_csv,checkpoint,hull_readers,vtp,png} "$out/artifacts"
"$out/fuzz_make_seeds" "$seeds"
cp scenes/*.yaml scenes/series/*.yaml tests/run/reduced_dig.yaml "$seeds/scene/"
printf 'extends: small-dig.yaml\n#set soil.size_scale=2\n#set pile.half_domain=true\n#set render.enabled=true\n' > "$seeds/scene/overrides.yaml"
cp scenes/*.csv "$seeds/trajectory_csv/"
for csv in scenes/measured/*.csv; do
  { cat "$csv"; printf '\n---meta---\n'; cat "${csv%.csv}.meta.yaml"; } > "$seeds/measured_csv/$(basename "$csv")"
done
for obj in assets/*.obj; do { printf '\0'; cat "$obj"; } > "$seeds/hull_readers/$(basename "$obj")"; done
{ printf '\1'; cat assets/prototypes.yaml; } > "$seeds/hull_readers/prototypes.yaml"
cp tests/render/golden/*.png "$seeds/png/"

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
echo "fuzz: seed $seed"
printf '%-16s %8s %10s %8s\n' target seconds execs exec/s
for t in "${targets[@]}"; do
  corpus=$out/corpus/$t
  runs=()
  if [ "$repeatable" = 1 ]; then
    rm -rf "$corpus"
    runs=(-runs="$(runs_of "$t")")
  fi
  mkdir -p "$corpus" "fuzz/regressions/$t"
  log=$out/fuzz_$t.log
  start=$(date +%s.%N)
  if ! "$out/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -malloc_limit_mb=2048 \
      -print_final_stats=1 -seed="$seed" "${runs[@]}" -artifact_prefix="$out/artifacts/$t-" \
      "$corpus" "fuzz/regressions/$t" "$seeds/$t" > "$log" 2>&1; then
    tail -60 "$log"
    echo "fuzz: $t failed; its input is in $out/artifacts/"
    exit 1
  fi
  wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  printf '%-16s %8.1f %10d %8.0f\n' "$t" "$wall" "$execs" "$(awk -v n="$execs" -v s="$wall" 'BEGIN { print n / s }')"
done
