#!/usr/bin/env bash
# The main workflow on real data, through the files, in fresh processes:
# `eikon learn` with the defaults writes a model, then `eikon reproduce` (a new
# process, reading only what learn wrote) starts from every demonstration's
# first point, and every reproduction must reach the goal.
#   round_trip.sh EIKON OUT_DIR DATA_DIR SET STORAGE VARIANT [METRIC]
#   SET: lasa (30 shapes), seds (24 SEDS motions) or kuka (8 KUKA 3-D demos)
#   STORAGE: dense | tiled        VARIANT: paper | authors
#   METRIC: isotropic (default) | anisotropic (direction-aware, its metric written and read back)
# Prints "real data not found" and exits 0 when DATA_DIR lacks the set (ctest skips).
set -uo pipefail
eikon=$1 out=$2 data=$3 set=$4 storage=$5 variant=$6 metric=${7:-isotropic}
case $set in
  lasa) dir=$data/lasa ;;
  seds) dir=$data/seds24/recorded_motions ;;
  kuka) dir=$data/kuka3d ;;
  *) echo "unknown set $set" >&2; exit 2 ;;
esac
shopt -s nullglob
files=("$dir"/*.mat)
if [ ${#files[@]} -eq 0 ]; then
  echo "real data not found in $dir: skipped"
  exit 0
fi
flags=(--variant "$variant" --metric "$metric")
[ "$storage" = tiled ] && flags+=(--tiled)
work=$out/round-trip-$set-$storage-$variant-$metric
rm -rf "$work" && mkdir -p "$work"
failed=0 total=0
for f in "${files[@]}"; do
  name=$(basename "$f" .mat)
  model=$work/$name
  if ! "$eikon" learn --demos "$f" "${flags[@]}" --out "$model" >"$work/$name.learn.txt" 2>&1; then
    echo "FAIL $name: learn: $(cat "$work/$name.learn.txt")"
    failed=$((failed + 1)); continue
  fi
  json=$("$eikon" reproduce --model "$model" --demos "$f" --json 2>"$work/$name.err.txt")
  code=$?
  reached=$(grep -o '"reached":[0-9]*' <<<"$json" | tail -1 | cut -d: -f2)
  count=$(grep -o '"count":[0-9]*' <<<"$json" | cut -d: -f2)
  if [ $code -ne 0 ] || [ -z "$count" ] || [ "$reached" != "$count" ]; then
    echo "FAIL $name: reproduce exited $code, reached ${reached:-?} of ${count:-?}: $(cat "$work/$name.err.txt")"
    failed=$((failed + 1)); continue
  fi
  total=$((total + count))
  rm -rf "$model"  # keep the disk footprint small; the failing ones stay for a look
done
echo "$set $storage $variant $metric: ${#files[@]} files, $total reproductions reached the goal, $failed files failed"
[ $failed -eq 0 ]
