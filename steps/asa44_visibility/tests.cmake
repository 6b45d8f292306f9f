# asa38_binary_read's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# The step draws asa36's pictures from the text.
add_same_picture(${STEP} asa36_instance crowd25_time0.5 --instances 25 --time 0.5)
# The written file is still the documented layout (asa37's check, from this step's writer).
ase_test(NAME ${STEP}.layout_corpus
         COMMAND bash ${TESTS_DIR}/binary_layout.sh $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR} ${OUT_DIR}/${STEP}/layout)
set_tests_properties(${STEP}.layout_corpus PROPERTIES LABELS "corpus")

# asa38 (section 3.8): the binary file holds the whole AseFile: sub-materials, colours, material
# ids, smoothing groups, normals and lights, so it draws and prints what the text does.
# Both forms print the same (tests/binary_roundtrip.sh): --print-world at three frames and --check of
# every animated file; --print-tm, --print-tracks, --print-scene, --print-world at frame 0 and a middle
# frame, --print-materials, --print-lights and --compare-normals of every corpus file, lesson model
# and malformed case that loads.
ase_test(NAME ${STEP}.print_world_text_equals_binary
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh animated $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_animated)
ase_test(NAME ${STEP}.round_trip_corpus
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_all)
set_tests_properties(${STEP}.print_world_text_equals_binary ${STEP}.round_trip_corpus PROPERTIES LABELS "corpus")
ase_test(NAME ${STEP}.round_trip_malformed
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${TESTS_DIR}/malformed ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_malformed)

# add_binary_same_pixels(NAME MODEL [ARGS...]): MODEL's text and its .asb draw the same pixels
# (tests/binary_same_pixels.sh). Test STEP.binary_same_pixels.NAME.
function(add_binary_same_pixels name model)
  set(test_name ${STEP}.binary_same_pixels.${name})
  ase_test(NAME ${test_name}
           COMMAND bash ${TESTS_DIR}/binary_same_pixels.sh $<TARGET_FILE:${STEP}> $<TARGET_FILE:image_compare>
                   ${model} ${OUT_DIR}/${test_name} ${ARGN})
  set_tests_properties(${test_name} PROPERTIES LABELS "snapshot")
endfunction()
# Every corpus file (the list is taken when CMake runs; without the corpus, one test that skips).
file(GLOB_RECURSE corpus_models LIST_DIRECTORIES false ${CORPUS}/*.ase ${CORPUS}/*.ASE ${CORPUS}/*.Ase)
list(REMOVE_DUPLICATES corpus_models)
list(SORT corpus_models)
if(NOT corpus_models)
  add_binary_same_pixels(corpus ${CORPUS}/no_corpus.ASE)
endif()
foreach(model IN LISTS corpus_models)
  file(RELATIVE_PATH relative ${CORPUS} ${model})
  string(REGEX REPLACE "[^A-Za-z0-9_.-]" "_" name ${relative})
  add_binary_same_pixels(${name} ${model})
endforeach()
# The crowd of asa36 (section 3.6), from the binary file: 25 instances, each at its own phase.
add_binary_same_pixels(robot_arm_instances25 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --instances 25 --time 0.5)
add_binary_same_pixels(motion_capture_instances25 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase --instances 25 --time 0.5)

# add_binary_snapshot(GOLDEN_STEP NAME MODEL [ARGS...]): MODEL written with --write, its .asb drawn
# with ARGS against GOLDEN_STEP's golden NAME. Test STEP.binary_snapshot[.GOLDEN_STEP].NAME.
function(add_binary_snapshot golden_step name model)
  set(test_name ${STEP}.binary_snapshot.${name})
  if(NOT golden_step STREQUAL STEP)
    set(test_name ${STEP}.binary_snapshot.${golden_step}.${name})
  endif()
  set(out ${OUT_DIR}/${test_name})
  ase_test(NAME ${test_name}
           COMMAND bash -c "mkdir -p \"$1\" && \"$2\" \"$3\" --write \"$1/model.asb\" > /dev/null && shift 3 && exec bash \"$@\""
                   write-then-render ${out} $<TARGET_FILE:${STEP}> ${model}
                   ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${STEP}> ${GOLDEN_DIR}/${golden_step}/${name}.png
                   ${out} ${out}/model.asb ${ARGN})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
endfunction()
# The goldens of the chapter drawn from the .asb: each lesson's pictures, the crowd's and the flat ones.
add_binary_snapshot(${STEP} default ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
add_binary_snapshot(asa31_submaterial default ${ASE_MODELS_DIR}/asa00_submaterial.ASE --flat)
add_binary_snapshot(asa31_submaterial teapot ${ASE_MODELS_DIR}/asa00_teapot.ASE --flat)
add_binary_snapshot(asa31_submaterial turret_frame50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE --flat --frame 50)
add_binary_snapshot(asa32_map multi_cameras_vertex_colors ${CORPUS}/BG_DX/data/model/MultiCameras.ase --flat --vertex-colors)
add_binary_snapshot(asa32_map uv_tiling2_angle45 ${CORPUS}/assimp/test/models/ASE/TestUVTransform/UVTransform_ScaleUV2x_Rotate45.ASE --flat)
add_binary_snapshot(asa35_light default ${ASE_MODELS_DIR}/asa00_teapot.ASE)
add_binary_snapshot(asa35_light anim2 ${CORPUS}/assimp/test/models/ASE/anim2.ASE)
add_binary_snapshot(asa35_light motion_capture_frame680 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase --frame 680)
add_binary_snapshot(asa35_light hanged_man ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)
add_binary_snapshot(asa35_light turret_frame50 ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE --frame 50)
add_binary_snapshot(asa36_instance crowd25_time0.5 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --instances 25 --time 0.5)
add_binary_snapshot(asa36_instance crowd4_transparent ${CORPUS}/assimp/test/models/ASE/TestFormatDetection --instances 4 --phase-zero)
