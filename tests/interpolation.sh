#!/usr/bin/env bash
# tests/interpolation.sh HOLD_EXE INTERPOLATE_EXE MODEL
# At sample frames (every 5 frames in the model) holding and interpolating give
# the same world matrices; half-way between two moving samples they must differ.
set -u
hold=$1 blend=$2 model=$3
status=0
for frame in 0 10 25 50; do
  if cmp -s <("$hold" --print-world $frame "$model") <("$blend" --print-world $frame "$model"); then
    echo "  pass  frame $frame (a sample): the same pose"
  else
    echo "  FAIL  frame $frame (a sample): the poses differ"; status=1
  fi
done
for frame in 12.5 62.5; do
  changed=$(diff <("$hold" --print-world $frame "$model") <("$blend" --print-world $frame "$model") | grep -c '^>')
  if [ "$changed" -gt 0 ]; then
    echo "  pass  frame $frame (between samples): $changed nodes move on"
  else
    echo "  FAIL  frame $frame (between samples): interpolation changed nothing"; status=1
  fi
done
exit $status
