#!/usr/bin/env bash
# bench-scale.sh [--sizes "1 2 4 8"] [--formats LIST] [--threads "2 1"] [--no-netconvert] [--work DIR]
#  The whole CLI on real data, wall time and peak memory from /usr/bin/time:
#  1. the scale series: the Andorra extract and its DEM tiled N x N (examples/tile_extract.rs,
#     then osmium to PBF), built with --formats (all) at each thread count; the ratios say how far
#     from linear each size is (time and memory over N^2 times the first size's);
#  2. netconvert side by side on the same input (the whole extract as OSM XML; the eclipse-sumo
#     wheel that ../shared/tools/check-sumo-net installs), .net.xml alone and with .xodr, against
#     roadgen on that XML with the DEM and every writer; the ratio is netconvert's time over ours.
#  The generated inputs stay in --work (default $TMPDIR/roadgen-bench); nothing is committed.
set -euo pipefail
cd "$(dirname "$0")/.."
SIZES="1 2 4 8" FORMATS=all THREADS="2 1" NETCONVERT=1 WORK="${TMPDIR:-/tmp}/roadgen-bench"
while [[ $# -gt 0 ]]; do
  case $1 in
    --sizes) SIZES=$2; shift 2 ;;
    --formats) FORMATS=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --no-netconvert) NETCONVERT=0; shift ;;
    --work) WORK=$2; shift 2 ;;
    *) sed -n '2,10s/^# \{0,1\}//p' "$0"; exit 2 ;;
  esac
done
DATA=../shared/data/andorra
PBF=$DATA/andorra-2021-06-22.osm.pbf DEM=$DATA/andorra_srtm3_dem.tif
[[ -f $PBF && -f $DEM ]] || { echo "bench-scale: needs ../shared/data/andorra" >&2; exit 2; }
command -v osmium >/dev/null || { echo "bench-scale: needs osmium (Debian's osmium-tool)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bench-scale: needs /usr/bin/time (Debian's time)" >&2; exit 2; }
mkdir -p "$WORK"
cargo build --release --quiet --bin roadgen --example tile_extract
ROADGEN=$PWD/target/release/roadgen TILE=$PWD/target/release/examples/tile_extract

# measure LABEL CMD... : runs CMD, prints "LABEL seconds peak-MB", sets SECS and MB.
measure() {
  local label=$1; shift
  if ! /usr/bin/time -f "%e %M" -o "$WORK/time.txt" "$@" >"$WORK/run.log" 2>&1; then
    echo "bench-scale: $label failed:" >&2; tail -5 "$WORK/run.log" >&2; exit 1
  fi
  read -r SECS KB <"$WORK/time.txt"
  MB=$((KB / 1024))
  printf '%-44s %8.2f s %7d MB\n' "$label" "$SECS" "$MB"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

echo "== scale series (--formats $FORMATS, with the DEM) =="
declare -A T1 M1
for n in $SIZES; do
  tiles=$WORK/tiles-$n
  if [[ ! -f $tiles.osm.pbf ]]; then
    "$TILE" "$PBF" "$DEM" "$n" "$tiles.opl" "$tiles.dem.tif" 2>/dev/null
    osmium cat --overwrite -o "$tiles.osm.pbf" "$tiles.opl"
    rm "$tiles.opl"
  fi
  for t in $THREADS; do
    rm -rf "$WORK/out"
    measure "x$((n * n)) ($n x $n tiles), $t threads" env RAYON_NUM_THREADS="$t" \
      "$ROADGEN" build "$tiles.osm.pbf" --dem "$tiles.dem.tif" --formats "$FORMATS" -o "$WORK/out" -q
    if [[ -z ${T1[$t]:-} ]]; then
      T1[$t]=$(awk -v s="$SECS" -v n="$n" 'BEGIN { print s / (n * n) }')
      M1[$t]=$(awk -v m="$MB" -v n="$n" 'BEGIN { print m / (n * n) }')
    fi
    printf '    time %s x linear, memory %s x linear\n' \
      "$(ratio "$SECS" "$(awk -v a="${T1[$t]}" -v n="$n" 'BEGIN { print a * n * n }')")" \
      "$(ratio "$MB" "$(awk -v a="${M1[$t]}" -v n="$n" 'BEGIN { print a * n * n }')")"
    [[ $t == "${THREADS%% *}" ]] && FAST=$SECS
  done
  if [[ $THREADS == *" "* ]]; then
    echo "    $(ratio "$SECS" "$FAST") x faster on ${THREADS%% *} threads than on ${THREADS##* }"
  fi
done

if [[ $NETCONVERT == 1 ]]; then
  echo "== netconvert side by side (the whole extract as OSM XML, both read the same file) =="
  source ../shared/tools/_common.sh
  sumo_ensure
  xml=$WORK/andorra-whole.osm
  [[ -f $xml ]] || osmium cat --overwrite -o "$xml" "$PBF"
  measure "netconvert .net.xml" netconvert --osm-files "$xml" -o "$WORK/nc.net.xml"
  NC_NET=$SECS
  measure "netconvert .net.xml + .xodr" netconvert --osm-files "$xml" -o "$WORK/nc.net.xml" \
    --opendrive-output "$WORK/nc.xodr"
  NC_ALL=$SECS
  rm -rf "$WORK/out"
  measure "roadgen sumo,opendrive (with the DEM)" "$ROADGEN" build "$xml" --dem "$DEM" \
    --formats sumo,opendrive -o "$WORK/out" -q
  echo "    netconvert .net.xml + .xodr / roadgen sumo,opendrive: $(ratio "$NC_ALL" "$SECS")"
  rm -rf "$WORK/out"
  measure "roadgen all writers (with the DEM)" "$ROADGEN" build "$xml" --dem "$DEM" \
    --formats all -o "$WORK/out" -q
  echo "    netconvert .net.xml + .xodr / roadgen all: $(ratio "$NC_ALL" "$SECS")"
  echo "    netconvert .net.xml / roadgen all: $(ratio "$NC_NET" "$SECS")"
fi
