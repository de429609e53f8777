#!/bin/bash
# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Crops of half the surface, with and without a similarity, read through the default extraction
# (align, resample, extract) at the geometric protocol's MRMS, one line per trial:
#   model fraction similarity seed bit_errors detected verified alignment_error alignment_ok seconds
# and the alignment's trust after the strongest attacks that still let a mark be read.
# Usage: crop_alignment.sh SPECTRAL_WATERMARK_BINARY DATA_DIR WORK_DIR [SEEDS]
# Documentation/history/issue-15-crop-alignment.md was made with it.
set -euo pipefail
binary=$1
data=$2
work=$3
seeds=${4:-5}
key="$data/demo.key"
message=0x5357a7e3c0ffee42
mkdir -p "$work"
cd "$work"
field() { /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print($1)"; }
for mesh in bunny_closed_34835v.off spot_triangulated.obj elephant_cgal_2775v.off \
  human_neutral.obj boot.obj; do
  name=${mesh%%.*}
  "$binary" embed "$data/$mesh" "$name.vtp" --reference "$name.ref.vtp" --key-file "$key" \
    --message $message --target-mrms 0.019 --force --threads 1 >/dev/null 2>&1
  for similarity in 0 1; do
    for seed in $(seq 1 "$seeds"); do
      moved=()
      if [ "$similarity" = 1 ]; then moved=(--type similarity --seed $((seed + 100))); fi
      "$binary" attack "$name.vtp" suspect.vtp --type crop --fraction 0.5 --seed "$seed" \
        "${moved[@]}" --force >/dev/null 2>&1
      start=$(date +%s.%N)
      report=$("$binary" extract suspect.vtp --reference "$name.ref.vtp" --key-file "$key" \
        --expect $message --json --threads 1 2>/dev/null)
      seconds=$(echo "$(date +%s.%N) - $start" | bc)
      echo "$name 0.5 $similarity $seed $(echo "$report" | field '"%d %d %d %.2e %s" % (d["bit_errors"], d["detected"], d["verified"], d["alignment_error"], d.get("alignment_ok", ""))') $seconds"
    done
  done
done
for name in elephant_cgal_2775v spot_triangulated; do
  for attack in "sinc --passband 0.02" "simplify --ratio 0.95" "smooth --iterations 50" \
    "noise --amplitude 0.005 --distribution gaussian" "remesh --vertex-ratio 0.5" \
    "quantize --bits 7"; do
    # shellcheck disable=SC2086
    "$binary" attack "$name.vtp" suspect.vtp --type $attack --type similarity --force \
      >/dev/null 2>&1
    "$binary" extract suspect.vtp --reference "$name.ref.vtp" --key-file "$key" \
      --expect $message --json --threads 1 2>/dev/null |
      field '"'"$name ${attack%% *}"' bits %d ok %s error %.2e inliers %.3f" % (d["bit_errors"], d.get("alignment_ok"), d["alignment_error"], d.get("alignment_inliers", -1))'
  done
done
