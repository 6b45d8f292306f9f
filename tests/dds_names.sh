#!/usr/bin/env bash
# tests/dds_names.sh - asa45: a *BITMAP found in another form. The lesson model is copied with
# its textures to OUT_DIR and two names changed: "asa45_dxt1.dds" becomes "asa45_dxt1.bmp" (missing:
# the .dds is used) and "asa45_dxt3.dds" the DOS short name "ASA45_~4.DDS" (the fourth file, in name
# order, of the six asa45_*.dds: bgr24, bgra32, dxt1, dxt3). Each is warned about, naming the file
# used, and the picture is the lesson's golden.
#
#   dds_names.sh STEP_EXE IMAGE_COMPARE MODELS_DIR GOLDEN OUT_DIR
set -u
exe=$1 compare=$2 models=$3 golden=$4 out=$5
rm -rf "$out" && mkdir -p "$out"
cp "$models"/asa45_*.dds "$out"/
sed -e 's/asa45_dxt1\.dds/asa45_dxt1.bmp/' -e 's/asa45_dxt3\.dds/ASA45_~4.DDS/' "$models/asa00_dds.ASE" > "$out/names.ASE"
"$exe" "$out/names.ASE" --headless --size 480x360 --screenshot "$out/actual.png" > "$out/stdout.txt" 2> "$out/stderr.txt" ||
  { echo "FAIL: $exe exited with $?"; cat "$out/stderr.txt"; exit 1; }
cat "$out/stderr.txt"
fail=0
grep -q "names.ASE:[0-9]*: warning: bitmap \"C:\\\\3dsmax\\\\maps\\\\asa45_dxt1.bmp\" is not there; using $out/asa45_dxt1.dds (the same name as .dds)" "$out/stderr.txt" ||
  { echo "FAIL: no warning that asa45_dxt1.dds was used for asa45_dxt1.bmp"; fail=1; }
grep -q "names.ASE:[0-9]*: warning: bitmap \"C:\\\\3dsmax\\\\maps\\\\ASA45_~4.DDS\" is not there; using $out/asa45_dxt3.dds (the DOS short name expanded)" "$out/stderr.txt" ||
  { echo "FAIL: no warning that ASA45_~4.DDS was expanded to asa45_dxt3.dds"; fail=1; }
[ "$(grep -c warning "$out/stderr.txt")" = 2 ] || { echo "FAIL: other warnings than those two"; fail=1; }
"$compare" "$out/actual.png" "$golden" --diff "$out/diff.png" || { echo "FAIL: the picture is not $golden"; fail=1; }
exit $fail
