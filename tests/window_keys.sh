#!/usr/bin/env bash
# tests/window_keys.sh STEP_EXE IMAGE_COMPARE GOLDEN_BEFORE GOLDEN_AFTER KEY OUT_DIR [ARGS...]
# The window answers the keyboard: the step runs in a real GLFW window on a virtual X
# server (Xvfb), and xdotool types into it: P (a screenshot, STEP-1.png), then KEY, then
# P again (STEP-2.png), then Esc. The first screenshot must be GOLDEN_BEFORE, the
# second GOLDEN_AFTER (the key's effect), under the usual tolerance. ARGS (a model, options)
# go to the step.
set -u
exe=$(realpath "$1") compare=$(realpath "$2") before=$(realpath "$3") after=$(realpath "$4") key=$5 out=$6
shift 6
rm -rf "$out"
mkdir -p "$out"
for tool in xvfb-run xdotool; do
  command -v $tool > /dev/null || { echo "FAIL: $tool is not installed (.ci/install-deps)"; exit 1; }
done
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"  # as in window_xvfb.sh: Mesa's GLX driver
cd "$out"
xvfb-run -a -s "-screen 0 1024x768x24" bash -c '
  "$1" --size 480x360 "${@:3}" > log 2>&1 &
  pid=$!
  for i in $(seq 300); do  # the window, once it is mapped (slow under the sanitizers)
    window=$(xdotool search --onlyvisible --pid $pid 2> /dev/null | head -1)
    [ -n "$window" ] && break
    sleep 0.1
  done
  [ -n "$window" ] || { echo "no window"; kill $pid; exit 1; }
  sleep 1  # a few frames drawn
  for k in p "$2" p; do xdotool key --window $window $k; sleep 1; done
  xdotool key --window $window Escape 2> /dev/null  # the window may be gone before xdotool is done
  for i in $(seq 50); do kill -0 $pid 2> /dev/null || break; sleep 0.1; done
  kill $pid 2> /dev/null && { echo "Esc did not close the window"; exit 1; }
  wait $pid' _ "$exe" "$key" "$@"
status=$?
cat log 2> /dev/null
[ $status -eq 0 ] || { echo "FAIL: the windowed run exited with $status"; exit 1; }
step=$(basename "$exe")
for shot in 1 2; do [ -f "$step-$shot.png" ] || { echo "FAIL: no $step-$shot.png (the P key did not save it)"; exit 1; }; done
"$compare" "$step-1.png" "$before" --diff diff-1.png || { echo "FAIL: before the key"; exit 1; }
"$compare" "$step-2.png" "$after" --diff diff-2.png || { echo "FAIL: after the key $key"; exit 1; }
echo "pass: the window saved both screenshots, and the key $key changed the picture as it must"
