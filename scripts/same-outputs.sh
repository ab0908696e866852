#!/usr/bin/env bash
# same-outputs.sh [--base REV|BINARY] [--candidate BINARY] [--work DIR] [--no-time] [--rounds N] [--quick]
#  Runs two builds of roadgen on the same inputs and compares every file they write, byte for
#  byte, with what each printed and its exit status: the proof that a restructuring changed no
#  output. The base is a git revision (built in a worktree, default HEAD) or a binary; the
#  candidate is the working tree's release build (or --candidate BINARY).
#  Inputs: the demo; every test fixture (examples/fixture_files.rs); the fuzzers' network
#  regressions; the Andorra la Vella clip in 2D, with the GeoTIFF and with the .hgt.zip; the
#  whole Andorra PBF with the GeoTIFF; the Porto and Oakham clips in 2D; `roadgen terrain` on the
#  Bangkok DEM and imagery; `roadgen info --json` on the clip. Every writer, profiles included
#  where there is a DEM. --quick leaves out the whole PBF.
#  Then the whole Andorra PBF with its DEM and every writer, both binaries side by side --rounds
#  (5) times each, alternating: wall time, CPU time and peak memory from /usr/bin/time, their
#  medians and ratios (--no-time leaves this out). Exit status 1 when any output differs.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BASE=HEAD CANDIDATE="" WORK="${TMPDIR:-/tmp}/roadgen-same-outputs" TIME=1 QUICK=0 ROUNDS=5
while [[ $# -gt 0 ]]; do
  case $1 in
    --base) BASE=$2; shift 2 ;;
    --candidate) CANDIDATE=$2; shift 2 ;;
    --work) WORK=$2; shift 2 ;;
    --no-time) TIME=0; shift ;;
    --rounds) ROUNDS=$2; shift 2 ;;
    --quick) QUICK=1; shift ;;
    *) sed -n '2,16s/^# \{0,1\}//p' "$0"; exit 2 ;;
  esac
done
DATA=$ROOT/../shared/data
[[ -d $DATA/andorra ]] || { echo "same-outputs: needs ../shared/data" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "same-outputs: needs /usr/bin/time (Debian's time)" >&2; exit 2; }
mkdir -p "$WORK"

if [[ -x $BASE && -f $BASE ]]; then
  BASE_BIN=$(realpath "$BASE")
else
  rev=$(git rev-parse --verify "$BASE^{commit}")
  BASE_BIN=$WORK/base-$rev/roadgen
  if [[ ! -x $BASE_BIN ]]; then
    echo "same-outputs: building $BASE ($rev) in a worktree"
    tree=$WORK/tree-$rev
    [[ -d $tree ]] || git worktree add --detach "$tree" "$rev" >/dev/null
    (cd "$tree" && CARGO_TARGET_DIR=$WORK/target-base cargo build --release --quiet --bin roadgen)
    mkdir -p "$(dirname "$BASE_BIN")"
    cp "$WORK/target-base/release/roadgen" "$BASE_BIN"
    git worktree remove --force "$tree"
  fi
fi
if [[ -z $CANDIDATE ]]; then
  cargo build --release --quiet --bin roadgen
  CANDIDATE=$ROOT/target/release/roadgen
fi
CANDIDATE_BIN=$(realpath "$CANDIDATE")

inputs=$WORK/inputs
rm -rf "$inputs" && mkdir -p "$inputs"
cargo run --release --quiet --example fixture_files -- "$inputs/fixtures" >/dev/null

EVERY=report,geojson,preview,profiles,sumo,opendrive,gltf,cityjson,sumo-plain
# The runs: a name, then the arguments (run in a directory of their own; outputs go to out/).
runs=()
add() { runs+=("$*"); }
add "demo demo -o out --formats $EVERY"
for f in "$inputs"/fixtures/*.osm; do
  add "fixture-$(basename "$f" .osm) build $f -o out"
done
for f in "$ROOT"/fuzz/regressions/network/*.osm; do
  add "fuzz-$(basename "$f" .osm) build $f --allow-missing-nodes -o out"
done
clip=$DATA/andorra/andorra-la-vella-clip-2021-06-22.osm
tif=$DATA/andorra/andorra_srtm3_dem.tif
hgt=$DATA/andorra/N42E001.hgt.zip
add "clip-2d build $clip -o out"
add "clip-geotiff build $clip --dem $tif --formats $EVERY -o out"
add "clip-hgt build $clip --dem $hgt --formats $EVERY -o out"
add "clip-info info $clip --json"
[[ $QUICK == 1 ]] || add "andorra-geotiff build $DATA/andorra/andorra-2021-06-22.osm.pbf --dem $tif --formats $EVERY -o out"
add "porto-clip-2d build $DATA/porto/porto-ribeira-clip-2015-06-06.osm -o out"
add "oakham-clip-2d build $DATA/rutland/oakham-clip-2022-07-20.osm -o out"
bkk=$DATA/khlong_toei_bangkok
add "bangkok-terrain terrain --dem $bkk/dem_1arcsec.tif --imagery $bkk/satellite_sentinel2_rgb_10m.tif -o out"

# run WHICH BINARY: every run into $WORK/WHICH/NAME (stdout, stderr, status beside out/).
run() {
  local which=$1 bin=$2
  rm -rf "${WORK:?}/$which" && mkdir -p "$WORK/$which"
  for r in "${runs[@]}"; do
    read -r name args <<<"$r"
    local dir=$WORK/$which/$name
    mkdir -p "$dir"
    # shellcheck disable=SC2086
    (cd "$dir" && set +e; "$bin" -q $args >stdout.txt 2>stderr.txt; echo $? >status.txt)
  done
}
echo "same-outputs: base      $BASE_BIN"
echo "same-outputs: candidate $CANDIDATE_BIN"
run base "$BASE_BIN"
run candidate "$CANDIDATE_BIN"

files=0 differ=0
for r in "${runs[@]}"; do
  read -r name _ <<<"$r"
  while IFS= read -r -d '' f; do
    rel=${f#"$WORK/base/$name/"}
    files=$((files + 1))
    if ! cmp -s "$f" "$WORK/candidate/$name/$rel"; then
      echo "DIFFERS: $name/$rel"
      differ=$((differ + 1))
    fi
  done < <(find "$WORK/base/$name" -type f -print0)
  # Files only the candidate wrote.
  while IFS= read -r -d '' f; do
    rel=${f#"$WORK/candidate/$name/"}
    if [[ ! -e $WORK/base/$name/$rel ]]; then
      echo "ONLY IN CANDIDATE: $name/$rel"
      differ=$((differ + 1))
    fi
  done < <(find "$WORK/candidate/$name" -type f -print0)
  printf '  %-28s status %s, %3d files\n' "$name" "$(cat "$WORK/base/$name/status.txt")" \
    "$(find "$WORK/base/$name" -type f | wc -l)"
done
echo "same-outputs: ${#runs[@]} runs, $files files (outputs, stdout, stderr, status), $differ differ"

if [[ $TIME == 1 ]]; then
  pbf=$DATA/andorra/andorra-2021-06-22.osm.pbf
  echo "== whole Andorra PBF with the GeoTIFF, every writer, $ROUNDS rounds alternating =="
  : >"$WORK/times.txt"
  for round in $(seq "$ROUNDS"); do
    for which in base candidate; do
      bin=$BASE_BIN
      [[ $which == candidate ]] && bin=$CANDIDATE_BIN
      rm -rf "$WORK/timed"
      /usr/bin/time -f "%e %U %S %M" -o "$WORK/time.txt" "$bin" -q build "$pbf" --dem "$tif" \
        --formats all -o "$WORK/timed" >/dev/null 2>&1
      read -r wall user sys kb <"$WORK/time.txt"
      echo "$which $wall $user $sys $kb" >>"$WORK/times.txt"
      printf '  round %d %-10s %7.2f s wall %7.2f s cpu %6d MB\n' "$round" "$which" "$wall" \
        "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" $((kb / 1024))
    done
  done
  # Medians: a run's time on a shared machine is noisy, its median over the rounds less so.
  awk '
    function median(a, n,   i, j, t) {
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    { n[$1]++; w[$1, n[$1]] = $2; c[$1, n[$1]] = $3 + $4; m[$1, n[$1]] = $5 }
    END {
      for (k in n) {
        for (i = 1; i <= n[k]; i++) { W[i] = w[k, i]; C[i] = c[k, i]; M[i] = m[k, i] }
        mw[k] = median(W, n[k]); mc[k] = median(C, n[k]); mm[k] = median(M, n[k])
      }
      printf "  median wall: base %.2f s, candidate %.2f s (candidate/base %.3f)\n", mw["base"], mw["candidate"], mw["candidate"] / mw["base"]
      printf "  median cpu:  base %.2f s, candidate %.2f s (candidate/base %.3f)\n", mc["base"], mc["candidate"], mc["candidate"] / mc["base"]
      printf "  median peak memory: base %d MB, candidate %d MB (candidate/base %.3f)\n", mm["base"] / 1024, mm["candidate"] / 1024, mm["candidate"] / mm["base"]
    }' "$WORK/times.txt"
fi
[[ $differ == 0 ]]
