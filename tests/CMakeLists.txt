# tests/: every step's snapshot test, the malformed-input corpus against every step,
# unit tests, and checks of the harness itself. See tests/README.md.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(image_compare image_compare.cpp)
target_link_libraries(image_compare PRIVATE ase_common_viewer)

add_executable(unit_image unit/image_test.cpp)
target_link_libraries(unit_image PRIVATE ase_common_viewer GTest::gtest_main)
target_compile_definitions(unit_image PRIVATE ASE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_image TEST_PREFIX "unit.image." DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST)

# The real exports of other people (../shared/CONVENTIONS.md section 5), read in place.
set(ASE_CORPUS_DIR ${CMAKE_SOURCE_DIR}/../shared/corpus CACHE PATH "The shared corpus of real ASE files")
get_filename_component(ASE_CORPUS_DIR ${ASE_CORPUS_DIR} ABSOLUTE)
if(NOT EXISTS ${ASE_CORPUS_DIR}/MANIFEST.md)
  message(WARNING "No corpus at ${ASE_CORPUS_DIR}: the tests on real files will fail")
endif()
set(CORPUS ${ASE_CORPUS_DIR})

set(GOLDEN_DIR ${CMAKE_SOURCE_DIR}/tests/golden)
set(OUT_DIR ${CMAKE_BINARY_DIR}/test-output)

# add_snapshot(STEP NAME [ARGS...]): renders (or prints) STEP and compares it with
# tests/golden/STEP/NAME.png (.txt for text steps). The test is called STEP for the
# "default" golden and STEP.NAME for the others.
function(add_snapshot step name)
  get_target_property(kind ${step} ASE_STEP_KIND)
  if(kind STREQUAL "text")
    set(golden ${GOLDEN_DIR}/${step}/${name}.txt)
  else()
    set(golden ${GOLDEN_DIR}/${step}/${name}.png)
    set(kind image)
  endif()
  set(test_name ${step}.${name})
  if(name STREQUAL "default")
    set(test_name ${step})
  endif()
  add_test(NAME ${test_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh ${kind} $<TARGET_FILE:${step}> ${golden}
                   ${OUT_DIR}/${step} ${ARGN})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>" LABELS "snapshot")
endfunction()

foreach(step IN LISTS ASE_STEPS)
  get_target_property(kind ${step} ASE_STEP_KIND)
  string(SUBSTRING ${step} 3 2 number)

  # The lesson model as the step shows it.
  add_snapshot(${step} default)

  # Every broken file of tests/malformed/ against this step (rendered, too, by the newest).
  list(GET ASE_STEPS -1 newest)
  set(malformed_kind ${kind})
  if(kind STREQUAL "viewer" AND step STREQUAL newest)
    set(malformed_kind viewer-render)
  endif()
  add_test(NAME malformed.${step}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run.sh $<TARGET_FILE:${step}> ${step} ${malformed_kind}
                   ${OUT_DIR}/malformed/${step})
  set_tests_properties(malformed.${step} PROPERTIES LABELS "malformed")

  # Unit tests of the step's own copy of the lesson code: the text helpers, from
  # lesson 2.1 on the geometry count, from lesson 3.5 on the animation maths.
  set(unit_sources unit/reader_test.cpp)
  if(number GREATER_EQUAL 11)
    list(APPEND unit_sources unit/geometry_count_test.cpp)
  endif()
  if(number GREATER_EQUAL 25)
    list(APPEND unit_sources unit/animation_test.cpp)
  endif()
  add_executable(unit_${step} ${unit_sources})
  target_compile_definitions(unit_${step} PRIVATE ASE_STEP_NUMBER=${number} ASE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             ASE_CORPUS_DIR="${ASE_CORPUS_DIR}")
  target_link_libraries(unit_${step} PRIVATE ${step}_lesson GTest::gtest_main)
  gtest_discover_tests(unit_${step} TEST_PREFIX "unit.${step}." DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST)

  if(number EQUAL 13 OR step STREQUAL newest)
    # Every real export of the corpus loads and renders: in the lesson that reads
    # textures (2.3), and in the newest step, which carries every lesson before it.
    add_test(NAME corpus.${step}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus.sh $<TARGET_FILE:${step}> ${ASE_CORPUS_DIR}
                     ${OUT_DIR}/corpus/${step})
    set_tests_properties(corpus.${step} PROPERTIES LABELS "corpus")
  endif()
endforeach()

# More lesson models and real files, per step.
add_snapshot(asa11_geo_single torus ${CMAKE_SOURCE_DIR}/models/asa00_torus.ASE)
add_snapshot(asa12_geo_multi motion_capture_parts ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
add_snapshot(asa13_texture multi_cameras ${CORPUS}/BG_DX/data/model/MultiCameras.ase)
add_snapshot(asa13_texture palmtree ${CORPUS}/WGA2OutdoorsEditor/Data/Source/Terrain/Objects/palmtree.ASE)
add_snapshot(asa13_texture hanged_man ${CORPUS}/tdm-hits1/models/darkmod/custom/hanged_man_v9e.ase)

# add_printed(STEP NAME ARGS...): what STEP prints with ARGS (a --print-... option)
# equals tests/golden/STEP/NAME.txt. The test is called STEP.NAME.
function(add_printed step name)
  add_test(NAME ${step}.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh stdout $<TARGET_FILE:${step}>
                   ${GOLDEN_DIR}/${step}/${name}.txt ${OUT_DIR}/${step} ${ARGN})
  set_tests_properties(${step}.${name} PROPERTIES LABELS "snapshot")
endfunction()

# add_same_picture(STEP EARLIER GOLDEN_NAME [ARGS...]): a lesson that changes how the
# code is built but not what it shows must render EARLIER's golden. Test STEP.same_as_EARLIER[.NAME].
function(add_same_picture step earlier name)
  set(test_name ${step}.same_as_${earlier})
  if(NOT name STREQUAL "default")
    set(test_name ${test_name}.${name})
  endif()
  add_test(NAME ${test_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh image $<TARGET_FILE:${step}>
                   ${GOLDEN_DIR}/${earlier}/${name}.png ${OUT_DIR}/${test_name} ${ARGN})
  # Never rewrite the earlier step's golden from here, even with ASE_UPDATE_GOLDENS=1.
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
endfunction()

# Lesson 1.6 moves the code behind an interface; the picture must not change.
add_same_picture(asa06_object asa05_viewer_pyramid default)
# Lesson 3.1 reads the node matrices, which the world-space vertices already include.
add_same_picture(asa21_tm asa13_texture default)
add_snapshot(asa21_tm turret ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
# Lesson 3.2 moves the vertices to local space and draws them with the world matrix.
add_same_picture(asa22_tm_local asa21_tm default)
add_same_picture(asa22_tm_local asa21_tm turret ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
add_printed(asa21_tm print_tm_torus --print-tm ${CMAKE_SOURCE_DIR}/models/asa00_torus.ASE)
add_printed(asa22_tm_local print_tm_camera_child --print-tm ${CORPUS}/assimp/test/models/ASE/CameraRollAnimWithChildObject.ase)
# Lesson 3.3: the scene's timing, with Max's defaults when a file has no *SCENE.
add_same_picture(asa23_scene asa22_tm_local default)
add_printed(asa23_scene scene_sample --print-scene --frame 12.5 ${CORPUS}/DXProject/DXProject/data/ASE/Sample.ASE)
add_printed(asa23_scene scene_defaults --print-scene --time 1 ${CMAKE_CURRENT_SOURCE_DIR}/malformed/no_scene.ASE)
# Lesson 3.4 reads the tracks; nothing moves yet. A camera's second track is its target's.
add_same_picture(asa24_track asa23_scene default ${CMAKE_SOURCE_DIR}/models/asa00_textured.ASE)
add_printed(asa24_track tracks_camera_child --print-tracks ${CORPUS}/assimp/test/models/ASE/CameraRollAnimWithChildObject.ase)
add_printed(asa24_track tracks_turret --print-tracks ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)

# Lessons 3.5 and 3.6: the animation, proven on real files (tests/oracle.sh) and seen at several frames.
foreach(step IN ITEMS asa25_hierarchic asa26_interpolation)
  if(NOT TARGET ${step})
    continue()
  endif()
  add_test(NAME ${step}.oracles
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/oracle.sh $<TARGET_FILE:${step}> ${ASE_CORPUS_DIR}
                   ${CMAKE_SOURCE_DIR}/models ${OUT_DIR}/${step}/oracles)
  set_tests_properties(${step}.oracles PROPERTIES LABELS "oracle")
  foreach(frame IN ITEMS 0 50 100)
    add_snapshot(${step} arm_frame${frame} --frame ${frame})
  endforeach()
  foreach(frame IN ITEMS 0 680 1358)
    add_snapshot(${step} motion_capture_frame${frame} --frame ${frame} ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
  endforeach()
  foreach(frame IN ITEMS 0 25 50)
    add_snapshot(${step} turret_frame${frame} --frame ${frame} ${CORPUS}/BG_DX/data/model/Turret_Deploy.ASE)
  endforeach()
endforeach()
add_printed(asa25_hierarchic print_world_arm_frame40 --print-world 40 ${CMAKE_SOURCE_DIR}/models/asa00_robot_arm.ASE)
# The benchmark of the animation update (tests/benchmark.sh runs it; not a test).
add_executable(bench_animation bench_animation.cpp)
target_link_libraries(bench_animation PRIVATE asa26_interpolation_lesson)

# Lesson 3.6: poses between samples, at fractional times.
foreach(seconds IN ITEMS 0.4 1.25 2.9)
  add_snapshot(asa26_interpolation arm_time${seconds} --time ${seconds})
endforeach()
add_snapshot(asa26_interpolation motion_capture_time12.34 --time 12.34 ${CORPUS}/assimp/test/models/ASE/MotionCaptureROM.ase)
add_printed(asa26_interpolation print_world_arm_frame12.5 --print-world 12.5 ${CMAKE_SOURCE_DIR}/models/asa00_robot_arm.ASE)
# At a sample the two lessons agree; between samples only asa26 moves.
add_test(NAME asa26_interpolation.differs_from_asa25_between_samples
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interpolation.sh $<TARGET_FILE:asa25_hierarchic>
                 $<TARGET_FILE:asa26_interpolation> ${CMAKE_SOURCE_DIR}/models/asa00_robot_arm.ASE)

# The same render twice, and on one llvmpipe thread, gives the same pixels.
add_test(NAME harness.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:asa06_object>
                 $<TARGET_FILE:image_compare> ${OUT_DIR}/determinism)

# A golden with a region painted over must make the snapshot test fail.
add_test(NAME harness.catches_changed_golden
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/changed_golden.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:image_compare> ${GOLDEN_DIR}/asa05_viewer_pyramid/default.png ${OUT_DIR}/changed_golden)

# The window backend under Xvfb takes the same picture as the headless golden.
add_test(NAME harness.window_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_xvfb.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:image_compare> ${GOLDEN_DIR}/asa05_viewer_pyramid/default.png ${OUT_DIR}/window_xvfb)

# Every step folder has its target, README, docs page and golden.
add_test(NAME harness.steps_complete
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/steps_complete.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)

# The EGL headless backend (common/headless_egl.cpp), for Mesa without OSMesa: every
# viewer step's default snapshot again, as test STEP.egl (labels snapshot and egl), run
# with ASE_HEADLESS_BACKEND=egl against the same golden, which it never rewrites; and
# the two backends against each other on asa05 and asa26 (tests/backends.sh).
foreach(step IN LISTS ASE_STEPS)
  get_target_property(kind ${step} ASE_STEP_KIND)
  if(kind STREQUAL "viewer")
    add_test(NAME ${step}.egl
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snapshot.sh image $<TARGET_FILE:${step}>
                     ${GOLDEN_DIR}/${step}/default.png ${OUT_DIR}/egl/${step})
    set_tests_properties(${step}.egl PROPERTIES LABELS "snapshot;egl"
      ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_HEADLESS_BACKEND=egl;ASE_UPDATE_GOLDENS=0")
  endif()
endforeach()
add_test(NAME harness.backends_agree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/backends.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:asa26_interpolation> $<TARGET_FILE:image_compare> ${OUT_DIR}/backends)
set_tests_properties(harness.backends_agree PROPERTIES LABELS "egl")
