#!/usr/bin/env bash
# fuzz/run.sh [--seconds N] [TARGET...]: runs each fuzz target (all by default) for N seconds
# (default 300) from its seeds (fuzz/seeds/TARGET) and its growing corpus (fuzz/corpus/TARGET,
# not committed), and prints per target: executions, coverage, and at which execution coverage
# last grew (the plateau). Crashes land in fuzz/artifacts/TARGET; a crash makes the run fail.
# Needs the nightly toolchain and cargo-fuzz (`cargo install cargo-fuzz`).
set -euo pipefail
cd "$(dirname "$0")"
SECONDS_EACH=300
if [[ ${1:-} == --seconds ]]; then SECONDS_EACH=$2; shift 2; fi
TARGETS=("$@")
if [[ ${#TARGETS[@]} -eq 0 ]]; then
  mapfile -t TARGETS < <(cargo +nightly fuzz list)
fi
# Inputs as large as a real file's head, but no larger: bigger inputs only slow every execution.
max_len() { case $1 in hgt|hgt_zip|geotiff|imagery|osm_pbf) echo 65536 ;; *) echo 16384 ;; esac; }
# Built once (release, with debug assertions so overflows panic; no sanitizer: the code is safe
# Rust, and what is hunted is panics, hangs and memory blow-ups), then each binary run directly.
cargo +nightly fuzz build -O -a --sanitizer none
BIN=target/$(rustc +nightly -vV | sed -n 's/^host: //p')/release
status=0
for t in "${TARGETS[@]}"; do
  mkdir -p "corpus/$t" "artifacts/$t" "seeds/$t"
  log=$(mktemp)
  start=$SECONDS
  if ! "$BIN/$t" "corpus/$t" "seeds/$t" -artifact_prefix="artifacts/$t/" \
      -max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 -timeout=20 -max_len="$(max_len "$t")" \
      -print_final_stats=1 >"$log" 2>&1; then
    status=1
    echo "$t: FAILED (see fuzz/artifacts/$t):"; grep -E "panicked|ERROR|SUMMARY" "$log" | head -5
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | grep -oE '[0-9]+' || echo 0)
  # The plateau: the execution at which the count of covered edges (cov) last went up.
  last_cov=$(awk '/^#[0-9]+/ && / cov: / {
      n = substr($1, 2); for (i = 1; i < NF; i++) if ($i == "cov:") c = $(i + 1)
      if (c > best) { best = c; at = n } } END { print at + 0 }' "$log")
  printf '%-10s %6ss %12s execs  cov %6s  cov last grew at exec %s\n' \
    "$t" "$((SECONDS - start))" "$execs" "$cov" "$last_cov"
  mkdir -p logs && mv "$log" "logs/$t.log"
done
exit $status
