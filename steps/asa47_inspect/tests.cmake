# asa47_inspect's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# The lesson only prints: the pictures are asa38's (the default one) and asa35's. The two corpus
# files whose normals hold -0 and +0 (now one vertex, no longer two) still match asa35's goldens.
add_same_picture(${STEP} asa38_binary_read default)
add_same_picture(${STEP} asa36_instance crowd25_time0.5 --instances 25 --time 0.5)
add_same_picture(${STEP} asa35_light turret_frame50 --frame 50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_same_picture(${STEP} asa35_light motion_capture_frame680 --frame 680 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)

# --print-surfaces of two lesson models: the arm (a surface a geometry) and the sub-material box
# (four surfaces of one geometry, one a sub-material).
add_printed(${STEP} print_surfaces_arm ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --print-surfaces)
add_printed(${STEP} print_surfaces_submaterial ${ASE_MODELS_DIR}/asa00_submaterial.ASE --print-surfaces)

# The cubes against numbers worked out by hand (8 vertices when nothing differs at a position,
# 24 with a normal or texture vertex a side; colours and normals at given positions, the node
# matrix applied to the file's normals), as DarkRadiant's test/Models.cpp checks its loader.
ase_test(NAME ${STEP}.cubes_by_hand
         COMMAND bash ${TESTS_DIR}/asa47_cubes.sh $<TARGET_FILE:${STEP}> ${TESTS_DIR}/data)
# The second reader (tests/surface_counts.py) against the step: the cubes, the lesson models and
# every corpus file: each surface's counts, and its vertices' positions, texture coordinates,
# colours and normals after the node matrix.
file(GLOB lesson_models ${ASE_MODELS_DIR}/*.ASE ${TESTS_DIR}/data/asa47_cube_*.ASE)
list(SORT lesson_models)
ase_test(NAME ${STEP}.surface_counts_models
         COMMAND python3 ${TESTS_DIR}/surface_counts.py --check $<TARGET_FILE:${STEP}> ${lesson_models})
# The malformed files too: those both refuse agree; those the step alone refuses are not compared.
# Left out: axis_length_beyond_float.ASE, whose *NODE_TM has an axis of length 3e30: the local
# positions times that matrix, in float, do not give back the file's (the step prints 0 for its -40).
file(GLOB malformed_models ${TESTS_DIR}/malformed/*.ASE)
list(REMOVE_ITEM malformed_models ${TESTS_DIR}/malformed/axis_length_beyond_float.ASE)
# Left out too: the other exporters' habits that asa41 repairs (a block left open, a flat
# *NODE_TM, face normals alone), which the second reader refuses as the steps before asa41 do.
foreach(habit material_left_open node_tm_flat_plane node_tm_not_invertible normals_without_vertexnormals)
  list(REMOVE_ITEM malformed_models ${TESTS_DIR}/malformed/${habit}.ASE)
endforeach()
list(SORT malformed_models)
ase_test(NAME ${STEP}.surface_counts_malformed
         COMMAND python3 ${TESTS_DIR}/surface_counts.py --check $<TARGET_FILE:${STEP}> ${malformed_models})
ase_test(NAME ${STEP}.surface_counts_corpus
         COMMAND bash ${TESTS_DIR}/asa47_surface_counts.sh $<TARGET_FILE:${STEP}> ${CORPUS})
set_tests_properties(${STEP}.surface_counts_corpus PROPERTIES LABELS "corpus")
# The check fails when the step's answer is changed in one number.
ase_test(NAME ${STEP}.surface_counts_self_test
         COMMAND bash ${TESTS_DIR}/surface_counts_selftest.sh $<TARGET_FILE:${STEP}> ${TESTS_DIR}/data/asa47_cube_sides.ASE)
# The binary file gives the same surfaces as its text.
ase_test(NAME ${STEP}.print_surfaces_text_equals_binary
         COMMAND bash -c "mkdir -p \"$(dirname \"$3\")\" && \"$1\" \"$2\" --write \"$3.asb\" > /dev/null && cmp <(\"$1\" \"$2\" --print-surfaces) <(\"$1\" \"$3.asb\" --print-surfaces) && cmp <(\"$1\" \"$2\" --print-vertices 3) <(\"$1\" \"$3.asb\" --print-vertices 3) && echo same"
                 text-binary $<TARGET_FILE:${STEP}> ${ASE_MODELS_DIR}/asa00_robot_arm.ASE ${OUT_DIR}/${STEP}/arm)
# A surface that is not there is a usage error (exit 2), not a crash.
foreach(value 8 -1 1.5 x nan 1e30)
  ase_test(NAME ${STEP}.bad_surface_${value}
           COMMAND bash ${TESTS_DIR}/bad_option.sh $<TARGET_FILE:${STEP}> ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --print-vertices ${value})
endforeach()
