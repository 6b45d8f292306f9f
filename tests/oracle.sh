#!/usr/bin/env bash
# tests/oracle.sh STEP_EXE CORPUS_DIR MODELS_DIR OUT_DIR
# The two oracles of an ASE file (--check): at the first frame, the tracks must
# give back the NODE_TMs and the vertices. Run on every animated file of the
# corpus and on the project's animated model. Then the other half of the proof:
# the same files with every rotation angle negated (the opposite sign convention)
# must FAIL the check, so the check can tell the right convention from the wrong one.
set -u
exe=$1 corpus=$2 models=$3 out=$4
mkdir -p "$out"
animated=(
  "$corpus/assimp/test/models/ASE/MotionCaptureROM.ase"
  "$corpus/BG_DX/data/model/Turret_Deploy.ASE"
  "$corpus/DXProject/DXProject/data/ASE/Sample.ASE"
  "$corpus/DXProject/DXProject/data/ASE/Sample2.ASE"
  "$corpus/DXProject/DXProject/data/ASE/Sample4.ASE"
  "$corpus/assimp/test/models/ASE/anim.ASE"
  "$corpus/assimp/test/models/ASE/anim2.ASE"
  "$corpus/assimp/test/models/ASE/RotatingCube.ASE"
  "$corpus/assimp/test/models/ASE/CameraRollAnim.ase"
  "$corpus/assimp/test/models/ASE/CameraRollAnimWithChildObject.ase"
  "$corpus/assimp/test/models/ASE/TargetCameraAnim.ase"
  "$corpus/BG_DX/data/model/BoxAnimation.ASE"
  "$corpus/BG_DX/data/model/scaleanimationmodel.ASE"
  "$corpus/prokvip-KGCA/data/object/BoxAnim50.ASE"
  "$corpus/nlinelast/LastProject/ASE File/FlyingFan.ASE"
  "$corpus/nlinelast/LastProject/ASE File/Map/Stage_Beta_Box.ASE"
  "$models/asa00_robot_arm.ASE"
)
# Files whose first-frame rotation is not the identity: there a wrong sign shows.
sign_sensitive=(
  "$corpus/assimp/test/models/ASE/MotionCaptureROM.ase"
  "$corpus/BG_DX/data/model/Turret_Deploy.ASE"
  "$corpus/assimp/test/models/ASE/RotatingCube.ASE"
  "$models/asa00_robot_arm.ASE"
)
# Known exceptions: none. (docs/exporter.md warns of a biped footsteps node whose
# first position sample disagrees with its NODE_TM; in MotionCaptureROM,
# "Bip01 Schritte" is off by less than the tolerance, so it passes.)
failures=0
for file in "${animated[@]}"; do
  "$exe" --check "$file" > "$out/check.txt" 2> "$out/stderr.txt"
  status=$?
  if [ $status -eq 0 ]; then
    echo "  pass  $(basename "$file"): $(tail -1 "$out/check.txt")"
  else
    echo "  FAIL  $(basename "$file") (exit $status):"; sed 's/^/          /' "$out/check.txt" "$out/stderr.txt" | head -20
    failures=$((failures + 1))
  fi
done
for file in "${sign_sensitive[@]}"; do
  negated="$out/negated-$(basename "$file")"
  awk 'BEGIN { OFS = "\t" } /^[ \t]*\*CONTROL_ROT_SAMPLE/ { $NF = -$NF; print "\t\t\t" $0; next } { print }' "$file" > "$negated"
  "$exe" --check "$negated" > "$out/check.txt" 2>&1
  status=$?
  if [ $status -eq 1 ]; then
    echo "  pass  $(basename "$file") with negated angles fails the check: $(tail -1 "$out/check.txt")"
  else
    echo "  FAIL  $(basename "$file") with negated angles should fail the check (exit 1), got exit $status"
    failures=$((failures + 1))
  fi
done
total=$(( ${#animated[@]} + ${#sign_sensitive[@]} ))
echo "$(basename "$exe"): $((total - failures)) of $total oracle checks pass"
[ $failures -eq 0 ]
