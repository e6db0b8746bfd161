#!/bin/sh
# Minimises the corpus of every fuzz target (or of TARGETS) with `cargo fuzz cmin`, keeping the
# inputs that reach new coverage; run after fuzz/run.sh, before committing the corpora.
set -eu
cd "$(dirname "$0")"
TARGETS=${TARGETS:-$(cargo +nightly fuzz list)}
for t in $TARGETS; do
  if [ "$t" = laz ]; then f="--no-trace-compares --target-dir target/no-debug-assertions"; else f=-a; fi
  before=$(ls "corpus/$t" | wc -l)
  # shellcheck disable=SC2086
  cargo +nightly fuzz cmin -O $f "$t" -- -rss_limit_mb=2048 -timeout=10 > "logs/$t.cmin.log" 2>&1
  echo "$t: $before -> $(ls "corpus/$t" | wc -l) inputs"
done
