# asa31_binary's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).
#
# Section 3.1 adds a reader, not a picture: the text form draws asa26 (section 2.5)'s pictures,
# and so does the binary form, which each test writes into the test output folder
# at test time (add_binary_same_picture below) and renders from there.
set(ARM ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
set(MOCAP ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
set(TURRET ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_same_picture(${STEP} asa26_interpolation default)

# add_binary_same_picture(NAME MODEL [ARGS...]): MODEL written with --write, its .asb
# rendered with ARGS against asa26's golden NAME. Test STEP.binary_same_as_asa26_interpolation[.NAME].
function(add_binary_same_picture name model)
  set(test_name ${STEP}.binary_same_as_asa26_interpolation)
  if(NOT name STREQUAL "default")
    set(test_name ${test_name}.${name})
  endif()
  set(out ${OUT_DIR}/${test_name})
  ase_test(NAME ${test_name}
           COMMAND bash -c "mkdir -p \"$1\" && \"$2\" \"$3\" --write \"$1/model.asb\" > /dev/null && shift 3 && exec bash \"$@\""
                   write-then-render ${out} $<TARGET_FILE:${STEP}> ${model}
                   ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${STEP}> ${GOLDEN_DIR}/asa26_interpolation/${name}.png
                   ${out} ${out}/model.asb ${ARGN})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
endfunction()
add_binary_same_picture(default ${ARM})
foreach(frame IN ITEMS 0 50 100)
  add_binary_same_picture(arm_frame${frame} ${ARM} --frame ${frame})
endforeach()
add_binary_same_picture(arm_time1.25 ${ARM} --time 1.25)
foreach(frame IN ITEMS 0 680 1358)
  add_binary_same_picture(motion_capture_frame${frame} ${MOCAP} --frame ${frame})
endforeach()
add_binary_same_picture(motion_capture_time12.34 ${MOCAP} --time 12.34)
foreach(frame IN ITEMS 0 25 50)
  add_binary_same_picture(turret_frame${frame} ${TURRET} --frame ${frame})
endforeach()

# Both forms print the same (tests/binary_roundtrip.sh): --print-world at three frames and
# --check of every animated corpus file; --print-tm, --print-tracks, --print-scene and
# --print-world of every corpus file and every lesson model.
ase_test(NAME ${STEP}.print_world_text_equals_binary
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh animated $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_animated)
ase_test(NAME ${STEP}.round_trip_corpus
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_all)
set_tests_properties(${STEP}.print_world_text_equals_binary ${STEP}.round_trip_corpus PROPERTIES LABELS "corpus")
# The same round trip over the malformed corpus: what the text reader takes, the binary
# form must give back (fuzz_binary found a name with a CR inside that it did not).
ase_test(NAME ${STEP}.round_trip_malformed
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${TESTS_DIR}/malformed ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_malformed)
