# asa42_keys's own tests (included by tests/CMakeLists.txt, which explains STEP, PREVIOUS_STEP
# and the helpers; see tests/README.md). The unit tests of the key-framed tracks are
# tests/unit/keys_test.cpp (from asa42 on).
set(keys_model ${ASE_MODELS_DIR}/asa00_keys.ASE)
set(effect3d ${CORPUS}/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d)

# asa42 (section 4.2): the lesson model (its default) between its keys: linear, Bezier and the
# node that mixes samples with keys move; the TCB node keeps its static pose (asa43 reads it).
foreach(frame IN ITEMS 20 65)
  add_snapshot(${STEP} keys_frame${frame} --frame ${frame})
endforeach()
# A real export with Bezier position and scale keys: the two cylinders of Job_change.ase.
foreach(frame IN ITEMS 21 30)
  add_snapshot(${STEP} job_change_frame${frame} --frame ${frame} ${effect3d}/Job_change.ase)
endforeach()
# Each channel's kind and key count.
add_printed(${STEP} print_tracks_keys --print-tracks ${keys_model})
add_printed(${STEP} print_tracks_job_change --print-tracks ${effect3d}/Job_change.ase)
# The first frame is the file's pose (the first keys are the NODE_TM), and the keys play without a jump.
ase_test(NAME ${STEP}.check_keys COMMAND $<TARGET_FILE:${STEP}> --check ${keys_model})
ase_test(NAME ${STEP}.check_job_change COMMAND $<TARGET_FILE:${STEP}> --check ${effect3d}/Job_change.ase)
set_tests_properties(${STEP}.check_keys ${STEP}.check_job_change PROPERTIES LABELS "oracle")
ase_test(NAME ${STEP}.keys_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${keys_model} 0 100)
ase_test(NAME ${STEP}.job_change_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${effect3d}/Job_change.ase 0 40)
# The binary file holds samples only: --write of keys is one error line, nothing written.
ase_test(NAME ${STEP}.write_refuses_keys
         COMMAND bash ${TESTS_DIR}/write_refuses_keys.sh $<TARGET_FILE:${STEP}> ${keys_model}
                 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE ${OUT_DIR}/${STEP}/write_refuses_keys)

# asa38's binary tests still hold for every sampled file (a key-framed one is refused, see above).
ase_test(NAME ${STEP}.print_world_text_equals_binary
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh animated $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_animated)
ase_test(NAME ${STEP}.round_trip_corpus
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_all)
set_tests_properties(${STEP}.print_world_text_equals_binary ${STEP}.round_trip_corpus PROPERTIES LABELS "corpus")
# The robot arm's crowd drawn from its .asb is asa36's picture.
set(out ${OUT_DIR}/${STEP}.binary_snapshot.crowd25)
ase_test(NAME ${STEP}.binary_snapshot.asa36_instance.crowd25_time0.5
         COMMAND bash -c "mkdir -p \"$1\" && \"$2\" \"$3\" --write \"$1/model.asb\" > /dev/null && shift 3 && exec bash \"$@\""
                 write-then-render ${out} $<TARGET_FILE:${STEP}> ${ASE_MODELS_DIR}/asa00_robot_arm.ASE
                 ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${STEP}> ${GOLDEN_DIR}/asa36_instance/crowd25_time0.5.png
                 ${out} ${out}/model.asb --instances 25 --time 0.5)
set_tests_properties(${STEP}.binary_snapshot.asa36_instance.crowd25_time0.5 PROPERTIES
  ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
