# asa45_dds's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# The robot arm and asa36's crowd as before (the lesson model is now asa00_dds.ASE).
add_same_picture(${STEP} asa38_binary_read default ${ASE_MODELS_DIR}/asa00_robot_arm.ASE)
add_same_picture(${STEP} asa36_instance crowd25_time0.5 ${ASE_MODELS_DIR}/asa00_robot_arm.ASE --instances 25 --time 0.5)

# asa45: DDS textures. The lesson model's six boxes (DXT1, DXT3, DXT5, BGRA, RGBA, BGR) are the
# default golden, uploaded compressed where the context has S3TC; decoded to RGBA by libsquish
# (--decode-dds) they draw the same picture.
set(job_change ${CORPUS}/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d/Job_change.ase)
add_snapshot(${STEP} job_change ${job_change} --frame 10)  # (Cylinder03 shown, by its visibility track)
function(add_decoded_same_picture golden)
  set(test_name ${STEP}.decoded_same_picture.${golden})
  ase_test(NAME ${test_name}
           COMMAND bash ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${STEP}> ${GOLDEN_DIR}/${STEP}/${golden}.png
                   ${OUT_DIR}/${test_name} --decode-dds ${ARGN})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
endfunction()
add_decoded_same_picture(default)
add_decoded_same_picture(job_change ${job_change} --frame 10)

# What each way gives GL for Job_change's 256x128 DXT3 texture (one level): its 32768 bytes of
# blocks (16 bytes per 4x4 pixels), or 256 * 128 * 4 = 131072 bytes of RGBA.
ase_test(NAME ${STEP}.upload_bytes
         COMMAND bash -c "\"$1\" \"$2\" --headless --size 64x64 --screenshot \"$3/c.png\" | grep -q 'jobchange.dds: DXT3 256x128, mip levels 1, 32768 bytes to GL as DXT blocks' &&
                          \"$1\" \"$2\" --headless --size 64x64 --screenshot \"$3/d.png\" --decode-dds | grep -q 'jobchange.dds: DXT3 256x128, mip levels 1, 131072 bytes to GL as RGBA pixels'"
                 upload-bytes $<TARGET_FILE:${STEP}> ${job_change} ${OUT_DIR})

# A *BITMAP in another form: another extension, a DOS 8.3 name (tests/dds_names.sh).
ase_test(NAME ${STEP}.bitmap_other_names
         COMMAND bash ${TESTS_DIR}/dds_names.sh $<TARGET_FILE:${STEP}> $<TARGET_FILE:image_compare> ${ASE_MODELS_DIR}
                 ${GOLDEN_DIR}/${STEP}/default.png ${OUT_DIR}/${STEP}/names)
set_tests_properties(${STEP}.bitmap_other_names PROPERTIES LABELS "snapshot")

# The broken DDS files of tests/malformed/ (cases dds_*): each warning says what is wrong.
ase_test(NAME ${STEP}.broken_dds_say_why COMMAND bash ${TESTS_DIR}/dds_broken.sh $<TARGET_FILE:${STEP}> ${TESTS_DIR}/malformed)
