# asa46_camera's own tests (included by tests/CMakeLists.txt, which explains
# STEP, PREVIOUS_STEP and the helpers; see tests/README.md).
#
# The orbit camera is still the default: the lesson model and asa38's crowd draw as before.
add_same_picture(${STEP} asa38_binary_read default)
add_same_picture(${STEP} asa36_instance crowd25_time0.5 --instances 25 --time 0.5)

# The view through each camera of the file: the hand-made file's two (a Free camera square on to
# the cube, a Target one at its corner with clip planes), and the corpus's target cameras, one
# rolled about the line to its target (CameraRollAnim, frames 0 and 150), one whose camera and
# target both move (TargetCameraAnim, frame 100), anim2's and the one with a child box.
set(two_cameras ${TESTS_DIR}/data/asa46_two_cameras.ASE)
set(assimp ${CORPUS}/assimp/test/models/ASE)
add_snapshot(${STEP} two_cameras_orbit ${two_cameras})
add_snapshot(${STEP} two_cameras_front ${two_cameras} --camera Front)
add_snapshot(${STEP} two_cameras_corner ${two_cameras} --camera Corner)
add_snapshot(${STEP} camera_roll_frame0 ${assimp}/CameraRollAnim.ase --camera Camera01 --frame 0)
add_snapshot(${STEP} camera_roll_frame150 ${assimp}/CameraRollAnim.ase --camera Camera01 --frame 150)
add_snapshot(${STEP} target_camera_frame100 ${assimp}/TargetCameraAnim.ase --camera Camera01 --frame 100)
add_snapshot(${STEP} anim2_camera_frame50 ${assimp}/anim2.ASE --camera Camera01 --frame 50)
add_snapshot(${STEP} camera_child_frame150 ${assimp}/CameraRollAnimWithChildObject.ase --camera Camera01 --frame 150)
add_printed(${STEP} print_cameras_two_cameras --print-cameras ${two_cameras})
add_printed(${STEP} print_cameras_camera_roll_frame150 --print-cameras --frame 150 ${assimp}/CameraRollAnim.ase)
add_printed(${STEP} print_cameras_target_camera_frame100 --print-cameras --frame 100 ${assimp}/TargetCameraAnim.ase)

# The view against a computation of its own (tests/camera_projection.py: the file's numbers in
# Max's axes, the fov read as the horizontal one): the box of what is drawn, to 2 pixels.
foreach(view "two_cameras;${two_cameras};Front" "two_cameras;${two_cameras};Corner"
             "camera_roll;${assimp}/CameraRollAnim.ase;Camera01" "target_camera;${assimp}/TargetCameraAnim.ase;Camera01"
             "anim2;${assimp}/anim2.ASE;Camera01" "camera_child;${assimp}/CameraRollAnimWithChildObject.ase;Camera01")
  list(GET view 0 name)
  list(GET view 1 model)
  list(GET view 2 camera)
  ase_test(NAME ${STEP}.projection.${name}.${camera}
           COMMAND python3 ${TESTS_DIR}/camera_projection.py $<TARGET_FILE:${STEP}> ${model} ${camera}
                   ${OUT_DIR}/${STEP}/projection_${name})
endforeach()

# --camera with a name the file does not have: a usage error (exit 2) that names its cameras.
ase_test(NAME ${STEP}.bad_camera
         COMMAND bash ${TESTS_DIR}/bad_option.sh $<TARGET_FILE:${STEP}> ${two_cameras} --camera Back)
set_tests_properties(${STEP}.bad_camera PROPERTIES PASS_REGULAR_EXPRESSION "pass: .*its cameras: \"Front\", \"Corner\"")

# Key C in a real window: the orbit camera, then the file's first camera.
ase_test(NAME ${STEP}.window_key_c
         COMMAND bash ${TESTS_DIR}/window_keys.sh $<TARGET_FILE:${STEP}> $<TARGET_FILE:image_compare>
                 ${GOLDEN_DIR}/${STEP}/two_cameras_orbit.png ${GOLDEN_DIR}/${STEP}/two_cameras_front.png c
                 ${OUT_DIR}/${STEP}/window_key_c ${two_cameras})
set_tests_properties(${STEP}.window_key_c PROPERTIES RESOURCE_LOCK xvfb)
