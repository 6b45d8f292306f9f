#!/usr/bin/env bash
# tests/needs_corpus.sh CORPUS_DIR COMMAND [ARGS...] - runs a test that reads the
# corpus of real exports (docs/corpus.md), or skips it when there is no corpus.
# tests/CMakeLists.txt puts this in front of every test with an argument in the
# corpus folder. The corpus is looked for when the test runs, not when CMake
# configures: a corpus that appears later is used without a new configure.
# Exit 77 (the tests' SKIP_RETURN_CODE: CTest reports "Skipped") when
# CORPUS_DIR/MANIFEST.md is missing, otherwise whatever COMMAND exits with.
set -u
corpus=$1
shift
if [ ! -f "$corpus/MANIFEST.md" ]; then
  echo "skipped: no corpus at $corpus: set ASE_CORPUS_DIR=/path/to/corpus and re-run cmake (see docs/corpus.md)"
  exit 77
fi
exec "$@"
