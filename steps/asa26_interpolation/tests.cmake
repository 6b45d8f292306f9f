# asa26_interpolation's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md). The --check oracles of
# this step and every later one are a rule of tests/CMakeLists.txt.

# The frames of asa25 (section 2.4) again: at whole frames the interpolated poses.
foreach(frame IN ITEMS 0 50 100)
  add_snapshot(${STEP} arm_frame${frame} --frame ${frame})
endforeach()
foreach(frame IN ITEMS 0 680 1358)
  add_snapshot(${STEP} motion_capture_frame${frame} --frame ${frame} ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
endforeach()
foreach(frame IN ITEMS 0 25 50)
  add_snapshot(${STEP} turret_frame${frame} --frame ${frame} ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
endforeach()

# asa26 (section 2.5): poses between samples, at fractional times.
foreach(seconds IN ITEMS 0.4 1.25 2.9)
  add_snapshot(${STEP} arm_time${seconds} --time ${seconds})
endforeach()
add_snapshot(${STEP} motion_capture_time12.34 --time 12.34 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
add_printed(${STEP} print_world_arm_frame12.5 --print-world 12.5 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
# At a sample the two lessons agree; between samples only asa26 moves.
ase_test(NAME ${STEP}.differs_from_asa25_between_samples
         COMMAND bash ${TESTS_DIR}/interpolation.sh $<TARGET_FILE:asa25_hierarchic>
                 $<TARGET_FILE:${STEP}> ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
# The robot arm plays without a jump (steps of 0.1 frame).
ase_test(NAME ${STEP}.arm_continuity
         COMMAND python3 ${TESTS_DIR}/continuity.py $<TARGET_FILE:${STEP}> ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
