# asa34_light's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).

# asa34 (section 3.4): lit by the file's own lights (anim2: two directional lights and a
# sky), by a head light where a file has none (MotionCaptureROM, the hanged man).
add_snapshot(${STEP} anim2 ${CORPUS}/assimp/test/models/ASE/anim2.ASE)
add_snapshot(${STEP} motion_capture_frame680 --frame 680 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
add_snapshot(${STEP} hanged_man ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)
add_snapshot(${STEP} turret_frame50 --frame 50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
# The flat shading of the earlier steps is a key away: with --flat the teapot and the turret
# are asa33's pictures.
add_same_picture(${STEP} asa33_material teapot --flat ${ASE_MODELS_DIR}/asa00_teapot.ASE)
add_same_picture(${STEP} asa33_material turret_frame50 --flat --frame 50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
# The file's normals against the smoothing groups' (goal: under 1 degree inside a group).
add_printed(${STEP} compare_normals_turret --compare-normals ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_printed(${STEP} compare_normals_hanged_man --compare-normals ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)
add_printed(${STEP} compare_normals_palmtree --compare-normals ${CORPUS}/WGA2OutdoorsEditor/Data/Source/Terrain/Objects/palmtree.ASE)
add_printed(${STEP} print_lights_anim2 --print-lights ${CORPUS}/assimp/test/models/ASE/anim2.ASE)
