#!/usr/bin/env bash
# tests/backends.sh ASA05_EXE ASA26_EXE IMAGE_COMPARE OUT_DIR
# The two headless backends, OSMesa and EGL, draw the same pictures to the bit: the
# pyramid of asa05 (section 1.4) and the robot arm of asa26 (section 2.5) at frame 50, each rendered on
# both and compared with image_compare --exact (the figures of the snapshot rule are
# printed too). Both backends must report Mesa's llvmpipe, the goldens' rasteriser.
set -u
asa05=$1 asa26=$2 compare=$3 out=$4
mkdir -p "$out"
status=0
for backend in osmesa egl; do
  # --bench 1 prints the backend and the renderer; the pyramid does not move.
  line=$("$asa05" --backend "$backend" --bench 1 --size 480x360 --screenshot "$out/asa05-$backend.png" | grep "frames a second")
  echo "$backend: $line"
  case $line in
    *"($backend, llvmpipe"*) ;;
    *) echo "FAIL: the $backend backend does not render with llvmpipe"; status=1 ;;
  esac
  "$asa26" --backend "$backend" --frame 50 --size 480x360 --screenshot "$out/asa26-$backend.png" > /dev/null \
    || { echo "FAIL: asa26 on $backend exited with $?"; status=1; }
done
for picture in asa05 asa26; do
  [ -f "$out/$picture-osmesa.png" ] && [ -f "$out/$picture-egl.png" ] || continue
  echo "$picture, egl against osmesa:"
  "$compare" "$out/$picture-egl.png" "$out/$picture-osmesa.png" | sed 's/^/  rule:  /'
  "$compare" "$out/$picture-egl.png" "$out/$picture-osmesa.png" --exact --diff "$out/diff-$picture.png" | sed 's/^/  exact: /'
  [ "${PIPESTATUS[0]}" -eq 0 ] || status=1
done
exit $status
