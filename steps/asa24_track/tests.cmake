# asa24_track's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa24 (section 2.3) reads the tracks; nothing moves yet. A camera's second track is its target's.
add_same_picture(${STEP} ${PREVIOUS_STEP} default ${ASE_MODELS_DIR}/asa00_textured.ASE)
add_printed(${STEP} tracks_camera_child --print-tracks ${CORPUS}/assimp/test/models/ASE/CameraRollAnimWithChildObject.ase)
add_printed(${STEP} tracks_turret --print-tracks ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
