# asa21_tm's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# Lesson 3.1 reads the node matrices, which the world-space vertices already include.
add_same_picture(${STEP} ${PREVIOUS_STEP} default)
add_snapshot(${STEP} turret ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_printed(${STEP} print_tm_torus --print-tm ${ASE_MODELS_DIR}/asa00_torus.ASE)
