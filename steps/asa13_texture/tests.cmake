# asa13_texture's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa13 (section 1.7): materials and textures of real exports (from the corpus).
add_snapshot(${STEP} multi_cameras ${CORPUS}/BG_DX/data/model/MultiCameras.ase)
add_snapshot(${STEP} palmtree ${CORPUS}/WGA2OutdoorsEditor/Data/Source/Terrain/Objects/palmtree.ASE)
add_snapshot(${STEP} hanged_man ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)
# Summary point 7: render vertices from the k-th face and T-face; the split count printed
# (the line naming where the bitmap was found is left out: it holds this machine's path).
set(without_bitmap_line [=[set -o pipefail && "$0" --load-only "$1" | grep -v '^bitmap ']=])
foreach(pair IN ITEMS "splits_textured|${ASE_MODELS_DIR}/asa00_textured.ASE"
                      "splits_multi_cameras|${CORPUS}/BG_DX/data/model/MultiCameras.ase")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 model)
  ase_test(NAME ${STEP}.${name}
           COMMAND bash ${TESTS_DIR}/snapshot.sh stdout bash ${GOLDEN_DIR}/${STEP}/${name}.txt
                   ${OUT_DIR}/${STEP} -c ${without_bitmap_line} $<TARGET_FILE:${STEP}> ${model})
  set_tests_properties(${STEP}.${name} PROPERTIES LABELS "snapshot")
endforeach()
