# asa23_scene's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa23 (section 2.2): the scene's timing, with Max's defaults when a file has no *SCENE.
add_same_picture(${STEP} ${PREVIOUS_STEP} default)
add_printed(${STEP} scene_sample --print-scene --frame 12.5 ${CORPUS}/DXProject/DXProject/data/ASE/Sample.ASE)
add_printed(${STEP} scene_defaults --print-scene --time 1 ${TESTS_DIR}/malformed/no_scene.ASE)
