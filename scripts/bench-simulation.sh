#!/usr/bin/env bash
# bench-simulation.sh INPUT [--dem FILE]... [--seeds "42"] [--trips N] [--work DIR] [--no-geos]
#  roadgen and netconvert on the same extract, side by side in one run (issue 20):
#  1. build: roadgen's .net.xml (and .geojson) from INPUT (with the DEMs given), netconvert's from
#     the same data as OSM XML (osmium converts a PBF; netconvert with its defaults, the eclipse-sumo
#     wheel that ../shared/tools/check-sumo-net installs, and --lefthand where roadgen's net is
#     left-hand): wall time, peak memory, file size;
#  2. simulation: ../shared/tools/check-sumo-net --trips N --period-end N --end 7200 on both nets
#     for each seed: mean time loss, mean speed, arrived, teleports, collisions; and the mean over
#     the seeds (one seed's figure moves by a few seconds with any change of the net);
#  3. junction sizes: the 95th percentile and the largest area of netconvert's junction shapes
#     against roadgen's Intersections (GEOS on the GeoJSON, ../shared/tools/check-geojson, which
#     also gives validity and same-level overlaps). --no-geos skips it.
#  For extracts too big for the tests (Porto's PBF); nothing is committed, outputs stay in --work.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { sed -n '2,15s/^# \{0,1\}//p' "$0"; exit 2; }
[[ $# -ge 1 ]] || usage
INPUT=$1; shift
DEMS=() SEEDS=42 TRIPS=1000 WORK="${TMPDIR:-/tmp}/roadgen-bench-sim" GEOS=1
while [[ $# -gt 0 ]]; do
  case $1 in
    --dem) DEMS+=(--dem "$2"); shift 2 ;;
    --seeds) SEEDS=$2; shift 2 ;;
    --trips) TRIPS=$2; shift 2 ;;
    --work) WORK=$2; shift 2 ;;
    --no-geos) GEOS=0; shift ;;
    *) usage ;;
  esac
done
TOOLS=../shared/tools
[[ -f $INPUT ]] || { echo "bench-simulation: no such input: $INPUT" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bench-simulation: needs /usr/bin/time (Debian's time)" >&2; exit 2; }
mkdir -p "$WORK"
cargo build --release --quiet --bin roadgen
ROADGEN=$PWD/target/release/roadgen
# shellcheck source=/dev/null
source "$TOOLS/_common.sh"
sumo_ensure >/dev/null
pip_ensure shapely==2.1.1 pyproj==3.7.1  # junction-areas.py; the spec check-geojson installs

# measure LABEL FILE CMD... : runs CMD, prints time, peak memory and the size of FILE.
measure() {
  local label=$1 file=$2; shift 2
  if ! /usr/bin/time -f "%e %M" -o "$WORK/time.txt" "$@" >"$WORK/run.log" 2>&1; then
    echo "bench-simulation: $label failed:" >&2; tail -5 "$WORK/run.log" >&2; exit 1
  fi
  read -r secs kb <"$WORK/time.txt"
  printf '%-12s %8.2f s %7d MB %8d MB written\n' "$label" "$secs" $((kb / 1024)) \
    $(($(stat -c %s "$file") / 1048576))
}

name=$(basename "$INPUT"); name=${name%%.*}
xml=$WORK/$name.osm
case $INPUT in
  *.pbf) [[ -f $xml ]] || { command -v osmium >/dev/null ||
      { echo "bench-simulation: a PBF needs osmium (Debian's osmium-tool)" >&2; exit 2; }
    osmium cat --overwrite -o "$xml" "$INPUT"; } ;;
  *) xml=$INPUT ;;
esac
echo "== build: $INPUT =="
measure roadgen "$WORK/rg/$name.net.xml" "$ROADGEN" build "$INPUT" "${DEMS[@]}" \
  --allow-missing-nodes --formats sumo,geojson -o "$WORK/rg" --name "$name" -q
# The same rule of the road for netconvert as roadgen found (left-hand traffic: --lefthand).
NC_SIDE=()
grep -q -m1 'lefthand="true"' "$WORK/rg/$name.net.xml" && NC_SIDE=(--lefthand)
measure netconvert "$WORK/nc.net.xml" netconvert --osm-files "$xml" "${NC_SIDE[@]}" -o "$WORK/nc.net.xml"

echo "== simulation: --trips $TRIPS --period-end $TRIPS --end 7200, seeds $SEEDS =="
printf '%-12s %6s %12s %10s %8s %10s %10s\n' net seed "time loss s" "speed m/s" arrived teleports collisions
# val KEY FILE : the number after "KEY: " in a check-sumo-net output.
val() { sed -n "s/^$1: \([-0-9.e+]*\).*/\1/p" "$2" | head -1; }
declare -A SUM
for net in roadgen netconvert; do
  file=$WORK/rg/$name.net.xml; [[ $net == netconvert ]] && file=$WORK/nc.net.xml
  SUM[$net]=0
  for seed in $SEEDS; do
    out=$WORK/sim-$net-$seed.txt
    "$TOOLS/check-sumo-net" "$file" --trips "$TRIPS" --period-end "$TRIPS" --end 7200 \
      --seed "$seed" --min-arrived 0 >"$out" 2>&1 || true
    loss=$(val mean_timeloss_s "$out")
    printf '%-12s %6s %12s %10s %8s %10s %10s\n' "$net" "$seed" "${loss:-?}" \
      "$(val mean_speed_mps "$out")" "$(val vehicles_arrived "$out")" "$(val teleports "$out")" \
      "$(val collisions "$out")"
    SUM[$net]=$(awk -v a="${SUM[$net]}" -v b="${loss:-0}" 'BEGIN { print a + b }')
  done
done
n=$(wc -w <<<"$SEEDS")
awk -v r="${SUM[roadgen]}" -v c="${SUM[netconvert]}" -v n="$n" 'BEGIN {
  printf "mean time loss over %d seed(s): roadgen %.2f s, netconvert %.2f s, ratio %.3f\n", n, r / n, c / n, r / c }'

echo "== junction sizes =="
"$VENV/bin/python" scripts/junction-areas.py "$WORK/nc.net.xml"
if [[ $GEOS == 1 ]]; then
  "$TOOLS/check-geojson" "$WORK/rg/$name.geojson" | grep -E '^(invalid|intersection_area|overlapping|  )' || true
fi
