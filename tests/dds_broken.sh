#!/usr/bin/env bash
# tests/dds_broken.sh - asa45: the broken DDS files of tests/malformed/ (cases dds_*): each is
# refused with a warning that says what is wrong (the model loads, with a checker).
#
#   dds_broken.sh STEP_EXE MALFORMED_DIR
set -u
exe=$1 dir=$2 fail=0
for c in 'short_header:the file has 60 bytes, less than a DDS header' \
         'mip_chain_past_end:mip level 2 (16x16) needs 128 bytes at offset 2688, but the file has 2772' \
         'absurd_size:it declares 1000000x1000000 pixels' \
         "unknown_fourcc:its FourCC 'ATI2' is not one this reader reads" \
         'dx10_header:it has a DX10 header' \
         'mip_count_absurd:it declares 40 mip levels; a 64x64 image has at most 7'; do
  name=dds_${c%%:*} why=${c#*:}
  "$exe" "$dir/$name.ASE" --load-only > /dev/null 2> "${TMPDIR:-/tmp}/$name.$$" || { echo "FAIL: $name: exit $?"; fail=1; }
  if grep -q -F "cannot be used: $why" "${TMPDIR:-/tmp}/$name.$$"; then echo "pass  $name: $why"
  else echo "FAIL: $name should say '$why'; it says: $(cat "${TMPDIR:-/tmp}/$name.$$")"; fail=1; fi
  rm -f "${TMPDIR:-/tmp}/$name.$$"
done
exit $fail
