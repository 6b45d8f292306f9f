# asa43_tcb's own tests (included by tests/CMakeLists.txt, which explains STEP, PREVIOUS_STEP
# and the helpers; see tests/README.md). The unit tests of TCB are in tests/unit/keys_test.cpp
# (ASE_STEP_NUMBER >= 43): Catmull-Rom, straight segments, ease, end keys, Shoemake's squad.
set(keys_model ${ASE_MODELS_DIR}/asa00_keys.ASE)
set(effect3d ${CORPUS}/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d)

# asa43 (section 4.3): the lesson model (its default) with its TCB node moving too.
foreach(frame IN ITEMS 20 65)
  add_snapshot(${STEP} keys_frame${frame} --frame ${frame})
endforeach()
# 1111.ASE: TCB positions, rotations and scales (the cylinders and the four "pa" rings).
foreach(frame IN ITEMS 12 30)
  add_snapshot(${STEP} effect1111_frame${frame} --frame ${frame} ${effect3d}/1111.ASE)
endforeach()
# Job_change.ase's TCB rotations are all "no turn": its pictures are asa42's.
foreach(frame IN ITEMS 21 30)
  add_same_picture(${STEP} asa42_keys job_change_frame${frame} --frame ${frame} ${effect3d}/Job_change.ase)
endforeach()
add_printed(${STEP} print_tracks_keys --print-tracks ${keys_model})
add_printed(${STEP} print_tracks_1111 --print-tracks ${effect3d}/1111.ASE)
# No key-framed block of the two corpus files is left unread.
ase_test(NAME ${STEP}.no_unread_controllers
         COMMAND bash -c "out=$(\"$0\" --load-only \"$1\" 2>&1 && \"$0\" --load-only \"$2\" 2>&1) && ! grep 'is not read' <<< \"$out\""
                 $<TARGET_FILE:${STEP}>
                 ${effect3d}/1111.ASE ${effect3d}/Job_change.ase)
foreach(name_model IN ITEMS keys|${keys_model} 1111|${effect3d}/1111.ASE job_change|${effect3d}/Job_change.ase)
  string(REPLACE "|" ";" pair ${name_model})
  list(GET pair 0 name)
  list(GET pair 1 model)
  ase_test(NAME ${STEP}.check_${name} COMMAND $<TARGET_FILE:${STEP}> --check ${model})
  set_tests_properties(${STEP}.check_${name} PROPERTIES LABELS "oracle")
endforeach()
ase_test(NAME ${STEP}.keys_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${keys_model} 0 100)
ase_test(NAME ${STEP}.effect1111_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${effect3d}/1111.ASE 0 43)
ase_test(NAME ${STEP}.job_change_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${effect3d}/Job_change.ase 0 40)
ase_test(NAME ${STEP}.write_refuses_keys
         COMMAND bash ${TESTS_DIR}/write_refuses_keys.sh $<TARGET_FILE:${STEP}> ${keys_model}
                 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE ${OUT_DIR}/${STEP}/write_refuses_keys)

# The oracle written from docs' specification alone (tests/key_oracle.py, another author's):
# this step's --print-world agrees with it at 100 ticks of each file; asa38, which reads no keys, does not.
if(EXISTS ${TESTS_DIR}/key_oracle.py)
  ase_test(NAME ${STEP}.key_oracle
           COMMAND python3 ${TESTS_DIR}/key_oracle.py $<TARGET_FILE:${STEP}> ${keys_model}
                   ${effect3d}/1111.ASE ${effect3d}/Job_change.ase)
  ase_test(NAME ${STEP}.key_oracle_fails_on_asa38
           COMMAND python3 ${TESTS_DIR}/key_oracle.py $<TARGET_FILE:asa38_binary_read> ${keys_model})
  set_tests_properties(${STEP}.key_oracle_fails_on_asa38 PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(${STEP}.key_oracle ${STEP}.key_oracle_fails_on_asa38 PROPERTIES LABELS "oracle")
endif()

# asa38's binary tests still hold for every sampled file (a key-framed one is refused, see above).
ase_test(NAME ${STEP}.print_world_text_equals_binary
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh animated $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_animated)
ase_test(NAME ${STEP}.round_trip_corpus
         COMMAND bash ${TESTS_DIR}/binary_roundtrip.sh all $<TARGET_FILE:${STEP}> ${CORPUS} ${ASE_MODELS_DIR}
                 ${OUT_DIR}/${STEP}/roundtrip_all)
set_tests_properties(${STEP}.print_world_text_equals_binary ${STEP}.round_trip_corpus PROPERTIES LABELS "corpus")
