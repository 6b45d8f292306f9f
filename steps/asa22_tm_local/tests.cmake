# asa22_tm_local's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa22 (section 2.1) moves the vertices to local space and draws them with the world matrix.
add_same_picture(${STEP} ${PREVIOUS_STEP} default)
add_same_picture(${STEP} ${PREVIOUS_STEP} turret ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_printed(${STEP} print_tm_camera_child --print-tm ${CORPUS}/assimp/test/models/ASE/CameraRollAnimWithChildObject.ase)
