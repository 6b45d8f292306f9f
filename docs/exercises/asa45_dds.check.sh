#!/usr/bin/env bash
# The exercise of asa45: --print-dds FILE.dds prints the file's format and size with its number
# of mip levels, then one line per level: its size, its bytes and their offset, as ReadDds found
# them. Checked on the project's DXT1 and BGR files: the sizes halve down to 1x1; a DXT1 level
# holds 8 bytes per 4x4 block (at least one), a 24-bit level 3 bytes a pixel; each level starts
# where the one before ends, the first after the 128 bytes of "DDS " and the header. A broken file
# is refused with one error line and exit status 1.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
"$program" --print-dds "$source/models/asa45_dxt1.dds" > "$out/dxt1.txt"
[ "$(head -1 "$out/dxt1.txt")" = "DXT1 64x64, 7 mip levels" ]
awk 'NR > 1 {
    side = 64 / 2 ^ (NR - 2); blocks = int((side + 3) / 4); size = blocks * blocks * 8
    if ($0 != sprintf("level %d: %dx%d, %d bytes at offset %d", NR - 2, side, side, size, offset)) bad = 1
    offset += size
  } NR == 1 { offset = 128 } END { exit (bad || NR != 8 || offset != 2872) ? 1 : 0 }' "$out/dxt1.txt"
"$program" --print-dds "$source/models/asa45_bgr24.dds" > "$out/bgr24.txt"
[ "$(head -2 "$out/bgr24.txt")" = "BGR 24-bit 64x64, 7 mip levels
level 0: 64x64, 12288 bytes at offset 128" ]
[ "$(tail -1 "$out/bgr24.txt")" = "level 6: 1x1, 3 bytes at offset 16508" ]
status=0
"$program" --print-dds "$source/tests/malformed/dds_mip_chain_past_end.dds" > "$out/broken.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && [ "$(wc -l < "$out/broken.txt")" -eq 1 ]
grep -q "error: mip level 2 (16x16) needs 128 bytes at offset 2688, but the file has 2772" "$out/broken.txt"
