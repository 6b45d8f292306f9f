#!/usr/bin/env bash
# tests/window_xvfb.sh STEP_EXE IMAGE_COMPARE GOLDEN OUT_DIR
# Runs the step in a real GLFW window on a virtual X server (Xvfb, Mesa's GLX),
# takes the screenshot through the window backend, and compares it with the
# headless golden under the usual tolerance.
set -u
exe=$1 compare=$2 golden=$3 out=$4
mkdir -p "$out"
rm -f "$out/window.png"
command -v xvfb-run > /dev/null || { echo "FAIL: xvfb-run is not installed (Debian package xvfb)"; exit 1; }
# Under the sanitizer preset: Mesa's GLX driver is dlopen'ed and unloaded again at
# glfwTerminate, so LeakSanitizer sees its few cached blocks with no module to name
# or suppress. Leak checking stays on in every other test of our code.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
xvfb-run -a -s "-screen 0 1024x768x24" "$exe" --size 480x360 --screenshot "$out/window.png" > "$out/log" 2>&1
status=$?
cat "$out/log"
[ $status -eq 0 ] || { echo "FAIL: the windowed run exited with $status"; exit 1; }
if grep -q "headless" "$out/log"; then echo "FAIL: the run fell back to headless"; exit 1; fi
"$compare" "$out/window.png" "$golden" --diff "$out/diff.png"
