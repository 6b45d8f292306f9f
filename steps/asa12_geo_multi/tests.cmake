# asa12_geo_multi's own tests (included by tests/CMakeLists.txt, which explains STEP,
# PREVIOUS_STEP and the helpers; see tests/README.md).

# asa12 (section 1.6): a real model of many parts, each in its own colour (from the corpus).
add_snapshot(${STEP} motion_capture_parts ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
