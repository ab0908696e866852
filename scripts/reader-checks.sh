#!/usr/bin/env bash
# reader-checks.sh DIR [DEM ...]
#  Runs the independent readers of ../shared/tools on the outputs roadgen wrote into DIR, with
#  the limits of issue 20, and prints each checker's key figures and verdict:
#   check-geojson NAME.geojson                           GEOS validity, same-level overlaps
#   check-sumo-net NAME.net.xml --max-seam 0.01          XSD, netconvert, sumo, 3D seams
#   check-xodr NAME.xodr --max-gap 0.01 --strict-libopendrive
#                                                        (--libopendrive-only above 10 MB: the
#                                                        schema step takes hours on big files)
#   check-gltf NAME.glb --ground                         Khronos validator, the ground sheet
#   check-elevation NAME.net.xml DEM                     roughness ratio, p90 |z - DEM|, seams
#  check-elevation samples its DEM in lon/lat, so a projected DEM (Porto's EU-DEM in EPSG:3035)
#  is first warped to EPSG:4326 with rasterio (GDAL) from the checkers' venv; with several DEMs
#  the first is used. Exit status 1 when any check fails.
set -uo pipefail
dir=${1:?usage: reader-checks.sh DIR [DEM ...]}
shift
dem=${1:-}
tools=$(cd "$(dirname "$0")/../../shared/tools" && pwd)
venv=${XDG_CACHE_HOME:-$HOME/.cache}/roadgen-validators/venv/bin/python
failed=0

one() {
  local name=$1
  shift
  local out
  out=$("$@" 2>&1)
  local verdict
  verdict=$(grep -E '^result:' <<<"$out" | tail -1)
  echo "== $name: ${verdict#result: }"
  grep -E "$FIGURES" <<<"$out" | sed 's/^/   /'
  [[ $verdict == "result: PASS" ]] || failed=1
}

file() { find "$dir" -maxdepth 1 -name "*.$1" | head -1; }

if g=$(file geojson) && [[ -n $g ]]; then
  FIGURES='^(invalid_|overlapping_pairs|worst_overlap|intersection_area)' one geojson "$tools/check-geojson" "$g"
fi
if n=$(file net.xml) && [[ -n $n ]]; then
  FIGURES='^(seam_max_3d_m|seams_over_limit|arrived_pct|mean_timeloss|teleports|collisions|netconvert_errors|xsd_errors)' \
    one sumo "$tools/check-sumo-net" "$n" --max-seam 0.01
fi
if x=$(file xodr) && [[ -n $x ]]; then
  args=(--max-gap 0.01 --strict-libopendrive)
  (($(stat -c %s "$x") > 10000000)) && args+=(--libopendrive-only)
  FIGURES='^(qc_errors|xsd_errors|netconvert_errors|pyxodr_max_lane_link_gap_m|libopendrive_warnings|libopendrive_lane_link_gap_max_m)|WARN' \
    one xodr "$tools/check-xodr" "$x" "${args[@]}"
fi
if b=$(file glb) && [[ -n $b ]]; then
  FIGURES='^(numErrors|hole_edges|nonmanifold_edges|degenerate_triangles)' one gltf "$tools/check-gltf" "$b" --ground
fi
if [[ -n $dem && -n ${n:-} ]]; then
  lonlat=$dem
  if ! "$venv" -c "import rasterio,sys; sys.exit(0 if rasterio.open('$dem').crs.is_geographic else 1)" 2>/dev/null; then
    lonlat=$(mktemp --suffix=.tif)
    "$venv" "$(dirname "$0")/dem-to-lonlat.py" "$dem" "$lonlat"
  fi
  FIGURES='^(roughness_ratio|dem_deviation|seam_step_max)' one elevation "$tools/check-elevation" "$n" "$lonlat"
fi
exit $failed
