#!/usr/bin/env bash
# check-left-hand.sh [INPUT] [--work DIR]
#  Left-hand traffic end to end (issue 21), on Rutland's whole PBF by default (too big for CI's
#  sumo runs; the tests check the Oakham clip): roadgen builds every output (on flat ground at
#  100 m, --flat-outside: Rutland has no DEM), the report must say left from the country, and
#  every reader of ../shared/tools checks its file (scripts/reader-checks.sh: GEOS, SUMO with 3D
#  seams, OpenDRIVE with libOpenDRIVE strict, glTF; and check-cityjson). Then
#  scripts/bench-simulation.sh simulates 1000 trips on roadgen's net and on netconvert's (run with
#  --lefthand) and prints both time losses.
#  Exit status 1 when a check fails. (check-gltf --ground's degenerate_triangles is not to be
#  trusted on flat ground: it indexes welded vertex ids into the unwelded positions; its hole and
#  non-manifold counts are right. tests/common/glb.rs counts on the welded positions.)
set -uo pipefail
cd "$(dirname "$0")/.."
INPUT=../shared/data/rutland/rutland-2022-07-20.osm.pbf WORK="${TMPDIR:-/tmp}/roadgen-left-hand"
while [[ $# -gt 0 ]]; do
  case $1 in
    --work) WORK=$2; shift 2 ;;
    -*) sed -n '2,12s/^# \{0,1\}//p' "$0"; exit 2 ;;
    *) INPUT=$1; shift ;;
  esac
done
[[ -f $INPUT ]] || { echo "check-left-hand: no such input: $INPUT" >&2; exit 2; }
cargo build --release --quiet --bin roadgen
name=$(basename "$INPUT"); name=${name%%.*}
out=$WORK/out
rm -rf "$out"; mkdir -p "$out"
/usr/bin/time -f "build: %e s, %M kB" ./target/release/roadgen build "$INPUT" -o "$out" -q \
  --allow-missing-nodes --flat-outside 100 || exit 1
failed=0
side=$(python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['network']; print(r['driving_side'], r['passes']['driving_side'])" "$out/$name.report.json")
echo "== driving side: $side"
[[ $side == left* ]] || failed=1
scripts/reader-checks.sh "$out" || failed=1
c=$(../shared/tools/check-cityjson "$out/$name.city.json" 2>&1)
echo "== cityjson: $(grep -E '^result:' <<<"$c" | tail -1)"
grep -q '^result: PASS' <<<"$c" || failed=1
scripts/bench-simulation.sh "$INPUT" --no-geos --work "$WORK/sim" || failed=1
exit $failed
