# asa13_texture's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# Lesson 2.3: materials and textures of real exports (from the corpus).
add_snapshot(${STEP} multi_cameras ${CORPUS}/BG_DX/data/model/MultiCameras.ase)
add_snapshot(${STEP} palmtree ${CORPUS}/WGA2OutdoorsEditor/Data/Source/Terrain/Objects/palmtree.ASE)
add_snapshot(${STEP} hanged_man ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)
