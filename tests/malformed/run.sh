#!/usr/bin/env bash
# tests/malformed/run.sh - runs one step's executable on every case of cases.txt.
#
#   run.sh STEP_EXE STEP_NAME KIND WORK_DIR     (KIND: text, viewer or viewer-render)
#
# viewer steps read each file with --load-only (no OpenGL: every error and warning
# comes from reading); viewer-render (the newest step) also renders each one headless.
# Checks, per case: no crash (exit >= 128) or hang (10 s guard); for an expected
# error from this step on, exit 1 and exactly one stderr line "PATH:LINE: error: WHAT";
# for an ok case, exit 0; a binary file's error (asa38 on) is "PATH: error: WHAT (offset N)",
# and a case with a MESSAGE must say it. Prints one line per case with its time.
set -u
exe=$1 step=$2 kind=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
step_number=${step:3:2}

# The cases made at run time, once for all steps (in the folder above WORK_DIR).
pyramid="$here/../../models/asa00_pyramid.ASE"
made="$(cd "$work/.." && pwd)/generated"
mkdir -p "$made"
make_case() {
  case $1 in
    MISSING_FILE) echo "$made/no_such_file.ASE" ;;
    DIRECTORY) mkdir -p "$made/a_directory.ASE"; echo "$made/a_directory.ASE" ;;
    LONG_COMMENT)  # a 3 MB line that is fine
      [ -f "$made/long_comment.ASE" ] || { head -1 "$pyramid"; printf '*COMMENT "'; head -c 3000000 /dev/zero | tr '\0' 'x'; printf '"\n'; tail -n +3 "$pyramid"; } > "$made/long_comment.ASE.$$"
      [ -f "$made/long_comment.ASE" ] || mv "$made/long_comment.ASE.$$" "$made/long_comment.ASE"
      echo "$made/long_comment.ASE" ;;
    LONG_NUMBER)  # a 3 MB number
      [ -f "$made/long_number.ASE" ] || { sed -n '1,53p' "$pyramid"; printf '\t\t\t*MESH_VERTEX 0\t'; head -c 3000000 /dev/zero | tr '\0' '7'; printf '\t0.0\t0.0\n'; tail -n +55 "$pyramid"; } > "$made/long_number.ASE.$$"
      [ -f "$made/long_number.ASE" ] || mv "$made/long_number.ASE.$$" "$made/long_number.ASE"
      echo "$made/long_number.ASE" ;;
    BITMAP_FIFO)  # the bitmap's name is a named pipe beside the model: not an image, and
      # opening it would wait for a writer forever; the search takes regular files only
      fifo="$made/bitmap_fifo"
      [ -p "$fifo/asa00_orientation.bmp" ] || { mkdir -p "$fifo" && mkfifo "$fifo/asa00_orientation.bmp"; }
      cp "$here/../../models/asa00_textured.ASE" "$fifo/bitmap_fifo.ASE"
      echo "$fifo/bitmap_fifo.ASE" ;;
    BIN_*)  # section 3.1's binary files, written by make_binary_cases.py once for every step
      # (the folder is named by the script's checksum: a changed script writes them anew)
      bin="$made/binary-$(cksum < "$here/make_binary_cases.py" | cut -d' ' -f1)"
      [ -d "$bin" ] || { python3 "$here/make_binary_cases.py" "$bin.$$" && mv -T "$bin.$$" "$bin" 2>/dev/null; rm -rf "$bin.$$"; }
      echo "$bin/$1.asb" ;;
    *) echo "$here/$1" ;;
  esac
}

failures=0 count=0
while read -r name expect from message; do
  case $name in ''|'#'*) continue ;; esac
  count=$((count + 1))
  # "warn FROM ok from asaNN": the warning of a block no step reads yet, until the lesson that reads it.
  if [[ $message =~ ^ok\ from\ asa([0-9][0-9])$ ]]; then
    [ "$step_number" -ge "${BASH_REMATCH[1]}" ] && expect=ok
    message=""
  fi
  path=$(make_case "$name")
  args=("$path")
  case $kind in
    viewer) args+=(--load-only) ;;
    viewer-render) args+=(--headless --size 64x64 --screenshot "$work/out.png") ;;
    text) args+=(--out "$work/out.txt") ;;
  esac
  start=${EPOCHREALTIME/./}
  timeout 10 "$exe" "${args[@]}" > "$work/stdout" 2> "$work/stderr"
  status=$?
  ms=$(( (${EPOCHREALTIME/./} - start) / 1000 ))
  mapfile -t errors < "$work/stderr"
  lines=${#errors[@]}
  first=${errors[0]:-}
  verdict=ok
  if [ $status -ge 124 ]; then
    verdict="crashed or hung (exit $status)"
  elif [ "$expect" = ok ] && [ "$step_number" -lt "${from:3:2}" ] && [ $status -ne 0 ]; then
    # A file only a later step reads (a binary model before section 3.1): one error line is fine.
    [ $status -eq 1 ] && [ "$lines" -eq 1 ] || verdict="before ${from}, exit 1 with one error line, got exit $status, $lines lines"
  elif [ "$expect" = ok ] || { [ "$expect" = warn ] && [ "$step_number" -lt "${from:3:2}" ]; }; then
    [ $status -eq 0 ] && [ "$lines" -eq 0 ] || verdict="should load, but exit $status: $first"
  elif [ "$expect" = warn ]; then
    if [ $status -ne 0 ]; then verdict="should load with a warning, but exit $status: $first"
    elif [ "$lines" -eq 0 ]; then verdict="should warn, but stderr is empty"
    elif grep -v -q -e "^$path:[0-9]*: warning: ." "$work/stderr"; then verdict="not all stderr lines are 'PATH:LINE: warning: WHAT': $first"
    fi
  elif [ "$step_number" -ge "${from:3:2}" ] || [ $status -ne 0 ]; then
    # An error (required from FROM on, allowed before it) must be one well-formed line.
    if [ $status -ne 1 ]; then verdict="should fail with exit 1, got $status"
    elif [ "$lines" -ne 1 ]; then verdict="stderr should be one line, has $lines: $(head -3 "$work/stderr" | tr '\n' '|')"
    else
      case $first in
        "$path":[0-9]*": error: "?*) ;;
        "$path: error: "?*" (offset "[0-9]*")") ;;  # a binary file (section 3.1) has offsets, not lines
        *) verdict="error line not 'PATH:LINE: error: WHAT' or 'PATH: error: WHAT (offset N)': $first" ;;
      esac
      # MESSAGE (the rest of the cases.txt line): from FROM on, the error must say it.
      if [ -n "$message" ] && [ "$step_number" -ge "${from:3:2}" ] && [ "$verdict" = ok ] && [[ $first != *"$message"* ]]; then
        verdict="the error should say '$message': $first"
      fi
    fi
  fi
  if [ "$verdict" = ok ]; then
    printf '  pass  %-32s %5d ms  exit %d  %s\n' "$name" "$ms" "$status" "${first#"$path"}"
  else
    printf '  FAIL  %-32s %5d ms  %s\n' "$name" "$ms" "$verdict"
    failures=$((failures + 1))
  fi
done < "$here/cases.txt"

echo "$step: $((count - failures)) of $count malformed-input cases pass"
[ $failures -eq 0 ]
