# asa33_material's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).

# asa33 (section 3.3): every sub-material's map or colour on its faces, in three real exports:
# the turret open at frame 50 (15 sub-materials, ids up to 255), the rooms of MultiCameras
# (6 sub-materials on one mesh) and the palm tree (trunk and fronds).
add_snapshot(${STEP} turret_frame50 --frame 50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_snapshot(${STEP} multi_cameras ${CORPUS}/BG_DX/data/model/MultiCameras.ase)
add_snapshot(${STEP} palmtree ${CORPUS}/WGA2OutdoorsEditor/Data/Source/Terrain/Objects/palmtree.ASE)
# The vertex colours of MultiCameras, shown instead of the materials.
add_snapshot(${STEP} multi_cameras_vertex_colors --vertex-colors ${CORPUS}/BG_DX/data/model/MultiCameras.ase)
# The teapot in its material's colour, flat: asa34 (section 3.4) draws it again with --flat.
add_snapshot(${STEP} teapot ${ASE_MODELS_DIR}/asa00_teapot.ASE)
# anim2 flat: the picture asa34 (section 3.4) lights with the file's own lights.
add_snapshot(${STEP} anim2 ${CORPUS}/assimp/test/models/ASE/anim2.ASE)
# What the lesson model's material holds, and how many faces each sub-material gets.
add_printed(${STEP} print_materials --print-materials ${ASE_MODELS_DIR}/asa00_submaterial.ASE)
