# asa21_tm's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa21 (section 2.1) reads the node matrices, which the world-space vertices already include.
add_same_picture(${STEP} ${PREVIOUS_STEP} default)
add_snapshot(${STEP} turret ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_printed(${STEP} print_tm_torus --print-tm ${ASE_MODELS_DIR}/asa00_torus.ASE)
# Section 2.1: the original's worked *NODE_TM example, converted (its printed digits are garbled).
add_printed(${STEP} print_tm_original_example --print-tm ${CMAKE_SOURCE_DIR}/tests/data/original_node_tm.ASE)
