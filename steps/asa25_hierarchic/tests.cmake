# asa25_hierarchic's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md). The --check oracles of this
# step and every later one are a rule of tests/CMakeLists.txt.

# asa25 (section 2.4): the animation seen at several frames, held between samples.
foreach(frame IN ITEMS 0 50 100)
  add_snapshot(${STEP} arm_frame${frame} --frame ${frame})
endforeach()
foreach(frame IN ITEMS 0 680 1358)
  add_snapshot(${STEP} motion_capture_frame${frame} --frame ${frame} ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
endforeach()
foreach(frame IN ITEMS 0 25 50)
  add_snapshot(${STEP} turret_frame${frame} --frame ${frame} ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
endforeach()
add_printed(${STEP} print_world_arm_frame40 --print-world 40 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
