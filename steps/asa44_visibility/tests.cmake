# asa44_visibility's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# Without see-through parts the pictures of the chapter stay as they were: the lit teapot, the
# crowd of robot arms, the flat sub-materials.
add_same_picture(${STEP} asa35_light default ${ASE_MODELS_DIR}/asa00_teapot.ASE)
add_same_picture(${STEP} asa36_instance crowd25_time0.5 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --instances 25 --time 0.5)
add_same_picture(${STEP} asa31_submaterial default ${ASE_MODELS_DIR}/asa00_submaterial.ASE --flat)
# assimp's TestFormatDetection crowd: its transparent box, now drawn instance by instance and
# sorted, still gives asa36's picture.
add_same_picture(${STEP} asa36_instance crowd4_transparent --instances 4 --phase-zero ${CORPUS}/assimp/test/models/ASE/TestFormatDetection)
# asa44: the lesson model (default.png: frame 0, the Ghost shown); the Ghost fading (frame 25,
# visibility 0.65) and hidden (frame 100); flat (key N) the self-illuminated box stays unshaded.
add_snapshot(${STEP} ghost_fading_frame25 --frame 25)
add_snapshot(${STEP} ghost_hidden_frame100 --frame 100)
add_snapshot(${STEP} flat_frame25 --frame 25 --flat)
# The draw order: two transparent quads, Red first in the file; Red nearer at frame 0, Blue
# nearer at frame 100 (the pair turned half round). The nearer colour wins where they overlap.
add_snapshot(${STEP} overlap_red_near_frame0 ${ASE_MODELS_DIR}/asa00_overlap.ASE --frame 0)
add_snapshot(${STEP} overlap_blue_near_frame100 ${ASE_MODELS_DIR}/asa00_overlap.ASE --frame 100)
# A crowd: the see-through parts are drawn instance by instance, sorted with each other; the
# simple way (one draw per mesh per instance) draws the same picture.
add_snapshot(${STEP} crowd4_frame25 --instances 4 --phase-zero --frame 25)
ase_test(NAME ${STEP}.per_instance_same_as_instanced
         COMMAND bash ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${STEP}> ${GOLDEN_DIR}/${STEP}/crowd4_frame25.png
                 ${OUT_DIR}/${STEP}/per_instance --instances 4 --phase-zero --frame 25 --per-instance)
set_tests_properties(${STEP}.per_instance_same_as_instanced PROPERTIES
  ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
# The corpus's effects (their DDS bitmaps are checkers here, with a warning): Job_change.ase's
# Cylinder03 hidden (frame 0), fading in (frame 2, visibility 0.49), shown (frame 10) and gone
# (frame 30); 1111.ASE's two-sided, opacity-mapped, self-illuminated cylinders and planes.
set(effects ${CORPUS}/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d)
foreach(frame 0 2 10 30)
  add_snapshot(${STEP} job_change_frame${frame} ${effects}/Job_change.ase --frame ${frame})
endforeach()
add_snapshot(${STEP} effect_1111_frame20 ${effects}/1111.ASE --frame 20)
