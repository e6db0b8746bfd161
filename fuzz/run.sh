#!/bin/sh
# Runs every fuzz target of roadsight's readers for RUNS executions (default 1,000,000), JOBS at
# a time (default 2), from the seeds in fuzz/seeds/<target>/, growing the committed corpora in
# fuzz/corpus/<target>/. Crashes land in
# fuzz/artifacts/<target>/; each log in fuzz/logs/<target>.log ends with libFuzzer's figures.
# Needs a nightly toolchain and cargo-fuzz (cargo install cargo-fuzz).
set -eu
cd "$(dirname "$0")"
RUNS=${RUNS:-1000000}
JOBS=${JOBS:-2}
TARGETS=${TARGETS:-$(cargo +nightly fuzz list)}
# Debug assertions on (-a), so that integer overflow is found too; but not for laz, whose
# arithmetic decoder debug-asserts on corrupt input that release builds decode and refuse
# (built apart, in target/no-debug-assertions), and without the comparison tracing that took
# most of its time (laz sets up hundreds of adaptive models per chunk: 16 ms an input, 7 without).
cargo +nightly fuzz build -O -a
cargo +nightly fuzz build -O --no-trace-compares --target-dir target/no-debug-assertions laz
mkdir -p logs
echo "$TARGETS" | tr ' ' '\n' | xargs -P "$JOBS" -I{} sh -c \
  "if [ {} = laz ]; then f='--no-trace-compares --target-dir target/no-debug-assertions'; else f=-a; fi; \
   cargo +nightly fuzz run -O \$f {} corpus/{} seeds/{} -- -runs=$RUNS -rss_limit_mb=2048 -timeout=10 \
     -print_final_stats=1 > logs/{}.log 2>&1; echo \"{}: exit \$?\""
printf '%-10s %12s %10s %8s\n' target executions seconds exec/s
for t in $TARGETS; do
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "logs/$t.log" | grep -o '[0-9]*$' || echo -)
  secs=$(grep -o 'stat::slowest_unit_time_sec' "logs/$t.log" >/dev/null; grep -o 'Done [0-9]* runs in [0-9]* second' "logs/$t.log" | grep -o 'in [0-9]*' | grep -o '[0-9]*' || echo -)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "logs/$t.log" | grep -o '[0-9]*$' || echo -)
  printf '%-10s %12s %10s %8s\n' "$t" "$runs" "$secs" "$rate"
done
