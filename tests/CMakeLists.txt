# tests/: every step's snapshot test, the malformed-input corpus against every step,
# unit tests, and checks of the harness itself. See tests/README.md.
#
# Which tests a step gets:
#   - the rules below, for every step or for a lesson and every step after it
#     (keyed on the step's number: the NN of asaNN), and for the newest step (the
#     last folder of steps/);
#   - the tests declared beside the step, in steps/STEP/tests.cmake, if it has one.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(GOLDEN_DIR ${CMAKE_SOURCE_DIR}/tests/golden)
set(OUT_DIR ${CMAKE_BINARY_DIR}/test-output)

add_executable(image_compare image_compare.cpp)
target_link_libraries(image_compare PRIVATE ase_common_viewer)

add_executable(unit_image unit/image_test.cpp)
target_link_libraries(unit_image PRIVATE ase_common_viewer GTest::gtest_main)
target_compile_definitions(unit_image PRIVATE ASE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(unit_image TEST_PREFIX "unit.image." DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST)
add_executable(unit_camera unit/camera_test.cpp)
target_link_libraries(unit_camera PRIVATE ase_common_viewer GTest::gtest_main)
gtest_discover_tests(unit_camera TEST_PREFIX "unit.camera." DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST)

# The corpus of real exports by other people (docs/corpus.md), read in place, never
# copied into the project. ASE_CORPUS_DIR, the environment variable at configure
# time, wins over the cache variable of the same name; the default is
# ../shared/corpus beside the project. A relative path is taken from the project folder.
set(ASE_CORPUS_DIR ${CMAKE_SOURCE_DIR}/../shared/corpus CACHE PATH "The corpus of real ASE exports (docs/corpus.md)")
if(NOT "$ENV{ASE_CORPUS_DIR}" STREQUAL "")
  set(ASE_CORPUS_DIR "$ENV{ASE_CORPUS_DIR}" CACHE PATH "The corpus of real ASE exports (docs/corpus.md)" FORCE)
endif()
get_filename_component(ASE_CORPUS_DIR ${ASE_CORPUS_DIR} ABSOLUTE BASE_DIR ${CMAKE_SOURCE_DIR})
if(EXISTS ${ASE_CORPUS_DIR}/MANIFEST.md)
  message(STATUS "Corpus of real exports: ${ASE_CORPUS_DIR}")
else()
  message(NOTICE "No corpus at ${ASE_CORPUS_DIR}: the tests that read it will be skipped. "
                 "Set ASE_CORPUS_DIR=/path/to/corpus and re-run cmake (see docs/corpus.md).")
endif()
set(CORPUS ${ASE_CORPUS_DIR})

# ase_test(NAME name COMMAND command [args...]): add_test, but a test that reads the
# corpus (an argument that is the corpus folder or a path in it) runs through
# needs_corpus.sh, which skips it (exit 77, "Skipped" in CTest) when the corpus is
# not there when the test runs. Every test of this folder and of steps/*/tests.cmake
# is added through here, so no list of the corpus tests is kept by hand.
function(ase_test)
  cmake_parse_arguments(TEST "" "NAME" "COMMAND" ${ARGN})
  set(reads_corpus FALSE)
  foreach(arg IN LISTS TEST_COMMAND)
    string(FIND "${arg}" "${ASE_CORPUS_DIR}/" at)
    if(arg STREQUAL ASE_CORPUS_DIR OR at EQUAL 0)
      set(reads_corpus TRUE)
    endif()
  endforeach()
  if(reads_corpus)
    add_test(NAME ${TEST_NAME} COMMAND bash ${TESTS_DIR}/needs_corpus.sh ${ASE_CORPUS_DIR} ${TEST_COMMAND})
    set_tests_properties(${TEST_NAME} PROPERTIES SKIP_RETURN_CODE 77)
  else()
    add_test(NAME ${TEST_NAME} COMMAND ${TEST_COMMAND})
  endif()
endfunction()

# add_snapshot(STEP NAME [ARGS...]): renders (or prints) STEP and compares it with
# tests/golden/STEP/NAME.png (.txt for text steps) under the snapshot rule of
# docs/testing.md. The test is called STEP for the "default" golden and STEP.NAME
# for the others.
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
  ase_test(NAME ${test_name}
           COMMAND bash ${TESTS_DIR}/snapshot.sh ${kind} $<TARGET_FILE:${step}> ${golden} ${OUT_DIR}/${step} ${ARGN})
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>" LABELS "snapshot")
endfunction()

# add_printed(STEP NAME ARGS...): what STEP prints with ARGS (a --print-... option)
# equals tests/golden/STEP/NAME.txt. The test is called STEP.NAME.
function(add_printed step name)
  ase_test(NAME ${step}.${name}
           COMMAND bash ${TESTS_DIR}/snapshot.sh stdout $<TARGET_FILE:${step}>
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
  ase_test(NAME ${test_name}
           COMMAND bash ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${step}>
                   ${GOLDEN_DIR}/${earlier}/${name}.png ${OUT_DIR}/${test_name} ${ARGN})
  # Never rewrite the earlier step's golden from here, even with ASE_UPDATE_GOLDENS=1.
  set_tests_properties(${test_name} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_UPDATE_GOLDENS=0" LABELS "snapshot")
endfunction()

list(GET ASE_STEPS -1 newest)
set(previous "")
foreach(step IN LISTS ASE_STEPS)
  get_target_property(kind ${step} ASE_STEP_KIND)
  string(SUBSTRING ${step} 3 2 number)

  # The lesson model as the step shows it.
  add_snapshot(${step} default)

  # Every broken file of tests/malformed/ against this step (rendered, too, by the newest).
  set(malformed_kind ${kind})
  if(kind STREQUAL "viewer" AND step STREQUAL newest)
    set(malformed_kind viewer-render)
  endif()
  ase_test(NAME malformed.${step}
           COMMAND bash ${TESTS_DIR}/malformed/run.sh $<TARGET_FILE:${step}> ${step} ${malformed_kind}
                   ${OUT_DIR}/malformed/${step})
  set_tests_properties(malformed.${step} PROPERTIES LABELS "malformed")

  # Unit tests of the step's own copy of the lesson code: the text helpers, from
  # asa11 (section 1.6) on the geometry count, from asa25 (section 2.4) on the animation maths,
  # from asa31 (section 3.1) on the materials, from asa33 the normals and lights, from asa36 the instances.
  set(unit_sources unit/reader_test.cpp)
  if(number GREATER_EQUAL 11)
    list(APPEND unit_sources unit/geometry_count_test.cpp)
  endif()
  if(number GREATER_EQUAL 25)
    list(APPEND unit_sources unit/animation_test.cpp)
  endif()
  if(number GREATER_EQUAL 31)
    list(APPEND unit_sources unit/material_test.cpp)  # asa31 (section 3.1): sub-materials; asa32: placement
  endif()
  if(number GREATER_EQUAL 33)
    list(APPEND unit_sources unit/light_test.cpp)  # asa33 (section 3.3) on: normals, smoothing groups, lights
  endif()
  if(number GREATER_EQUAL 36)
    list(APPEND unit_sources unit/instance_test.cpp)  # asa36 (section 3.6): instances of an original
  endif()
  if(number GREATER_EQUAL 41)
    list(APPEND unit_sources unit/exporters_test.cpp)  # asa41 (section 4.1): blocks an exporter left open
  endif()
  if(number GREATER_EQUAL 42)
    list(APPEND unit_sources unit/keys_test.cpp)  # asa42 (section 4.2): key-framed tracks; asa43: TCB
  endif()
  if(number GREATER_EQUAL 46)
    list(APPEND unit_sources unit/file_camera_test.cpp)  # asa46: the file's cameras
  endif()
  if(number GREATER_EQUAL 44)
    list(APPEND unit_sources unit/visibility_test.cpp)  # asa44: visibility and see-through materials
  endif()
  if(number GREATER_EQUAL 45)
    list(APPEND unit_sources unit/dds_test.cpp)  # asa45: the DDS reader, its decode, the bitmap's other names
  endif()
  add_executable(unit_${step} ${unit_sources})
  target_compile_definitions(unit_${step} PRIVATE ASE_STEP_NUMBER=${number} ASE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             ASE_CORPUS_DIR="${ASE_CORPUS_DIR}")
  target_link_libraries(unit_${step} PRIVATE ${step}_lesson GTest::gtest_main)
  # A unit test that needs the corpus calls GTEST_SKIP without it; the module
  # marks such a test "Skipped" in CTest (its SKIP_REGULAR_EXPRESSION).
  gtest_discover_tests(unit_${step} TEST_PREFIX "unit.${step}." DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST)

  if(number EQUAL 13 OR step STREQUAL newest)
    # Every real export of the corpus loads and renders: in the lesson that reads
    # textures (2.3), and in the newest step, which carries every lesson before it.
    ase_test(NAME corpus.${step}
             COMMAND bash ${TESTS_DIR}/corpus.sh $<TARGET_FILE:${step}> ${ASE_CORPUS_DIR} ${OUT_DIR}/corpus/${step})
    set_tests_properties(corpus.${step} PROPERTIES LABELS "corpus")
  endif()

  if(number GREATER_EQUAL 25)
    # From asa25 (section 2.4) on the animation plays: the --check oracles on every animated
    # file of the corpus and on the robot arm (tests/oracle.sh).
    ase_test(NAME ${step}.oracles
             COMMAND bash ${TESTS_DIR}/oracle.sh $<TARGET_FILE:${step}> ${ASE_CORPUS_DIR}
                     ${ASE_MODELS_DIR} ${OUT_DIR}/${step}/oracles)
    set_tests_properties(${step}.oracles PROPERTIES LABELS "oracle")
  endif()

  # The step's own tests, declared beside it. tests.cmake sees STEP (this step),
  # PREVIOUS_STEP, the functions above (add ordinary tests with ase_test) and the
  # folders CORPUS, ASE_MODELS_DIR and TESTS_DIR.
  set(STEP ${step})
  set(PREVIOUS_STEP ${previous})
  include(${CMAKE_SOURCE_DIR}/steps/${step}/tests.cmake OPTIONAL)
  set(previous ${step})
endforeach()

# Label sanitizer_repeat: tests that run, many times over, code that other tests of the
# same step already run under the sanitizers. The asan preset leaves them out (its run
# would take ten minutes longer); the default run keeps them. They are the continuity
# samplers (one --print-world per tick, hundreds of runs of one file: the print and key
# code runs under ASan in the step's print, oracle and golden tests) and the binary round
# trips of the steps after asa38 whose binary reader is asa38's, byte for byte (asa38's
# round trips, and every step's fuzz_binary target, run that reader under ASan).
get_property(ase_all_tests DIRECTORY PROPERTY TESTS)
file(READ ${CMAKE_SOURCE_DIR}/steps/asa38_binary_read/binary_reader.cpp asa38_binary_reader)
foreach(test IN LISTS ase_all_tests)
  set(round_trip_step "")
  if(test MATCHES "^(asa[0-9][0-9]_[a-z_]+)\\.(round_trip_|print_world_text_equals_binary)")
    set(round_trip_step ${CMAKE_MATCH_1})
  endif()
  set(repeat FALSE)
  if(test MATCHES "_continuity$")
    set(repeat TRUE)
  elseif(round_trip_step AND NOT round_trip_step STREQUAL "asa38_binary_read"
         AND EXISTS ${CMAKE_SOURCE_DIR}/steps/${round_trip_step}/binary_reader.cpp)
    file(READ ${CMAKE_SOURCE_DIR}/steps/${round_trip_step}/binary_reader.cpp reader)
    if(reader STREQUAL asa38_binary_reader)
      set(repeat TRUE)
    endif()
  endif()
  if(repeat)
    set_property(TEST ${test} APPEND PROPERTY LABELS sanitizer_repeat)
  endif()
endforeach()

# The benchmark of the animation update, on the newest step's lesson code
# (tests/benchmark.sh runs it; not a test).
add_executable(bench_animation bench_animation.cpp)
target_link_libraries(bench_animation PRIVATE ${newest}_lesson)
# The binary reader's text-path floor, the original's fgets + sscanf loop in C, the floor of
# any loader (new memory written once), and asa36's (section 3.6) pose update of many
# instances (tests/bench_text.sh and tests/benchmark.sh).
add_executable(bench_fgets bench_fgets.c)
add_executable(bench_touch bench_touch.c)
if(TARGET asa36_instance_lesson)
  add_executable(bench_instances bench_instances.cpp)
  target_compile_definitions(bench_instances PRIVATE ASE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(bench_instances PRIVATE asa36_instance_lesson)
endif()

# The same render twice, and on one llvmpipe thread, gives the same pixels.
ase_test(NAME harness.determinism
         COMMAND bash ${TESTS_DIR}/determinism.sh $<TARGET_FILE:asa06_object>
                 $<TARGET_FILE:image_compare> ${OUT_DIR}/determinism)

# A golden with a region painted over must make the snapshot test fail.
ase_test(NAME harness.catches_changed_golden
         COMMAND bash ${TESTS_DIR}/changed_golden.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:image_compare> ${GOLDEN_DIR}/asa05_viewer_pyramid/default.png ${OUT_DIR}/changed_golden)

# The window backend under Xvfb takes the same picture as the headless golden.
# The window answers the keyboard: the newest step in a real window, key N types into it
# (lit, then flat: asa35's lit teapot, then the flat one of asa31), P saves each picture.
if(TARGET asa35_light)  # (a renumbered light step takes this test with it)
  ase_test(NAME harness.window_keys
           COMMAND bash ${TESTS_DIR}/window_keys.sh $<TARGET_FILE:asa35_light> $<TARGET_FILE:image_compare>
                   ${GOLDEN_DIR}/asa35_light/default.png ${GOLDEN_DIR}/asa31_submaterial/teapot.png n ${OUT_DIR}/window_keys)
  # xvfb-run -a picks the first free display, but two started at once can pick the same one.
  set_tests_properties(harness.window_keys PROPERTIES RESOURCE_LOCK xvfb)
endif()
ase_test(NAME harness.window_xvfb
         COMMAND bash ${TESTS_DIR}/window_xvfb.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:image_compare> ${GOLDEN_DIR}/asa05_viewer_pyramid/default.png ${OUT_DIR}/window_xvfb)
set_tests_properties(harness.window_xvfb PROPERTIES RESOURCE_LOCK xvfb)

# Every step folder has its target, README, docs page and golden.
ase_test(NAME harness.steps_complete
         COMMAND bash ${TESTS_DIR}/steps_complete.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)

# The table of lines added and removed per lesson in docs/index.md matches the steps.
ase_test(NAME harness.diff_stats COMMAND bash ${CMAKE_SOURCE_DIR}/docs/diff-stats.sh --check)

# A step option's bad value, found only once the model is read (in Init), is a usage error
# (exit 2), not a crash: asa36 on, --instances.
foreach(step IN LISTS ASE_STEPS)
  string(SUBSTRING ${step} 3 2 number)
  if(number GREATER_EQUAL 36)
    foreach(value 0 2.5)
      ase_test(NAME ${step}.bad_instances_${value} COMMAND bash ${TESTS_DIR}/bad_option.sh $<TARGET_FILE:${step}> --instances ${value})
    endforeach()
  endif()
endforeach()

# Every step's exercise: its solution applied to a copy of the step, built, checked. (Not
# in the sanitizer build: the solutions are the docs' code; the steps' own code is what
# that build checks, and the copies would double its compile time.)
if(NOT ASE_SANITIZE)
  include(${TESTS_DIR}/exercises.cmake)
endif()

# Every lesson's code first appears in its own step, none of it in common/
# (tests/lesson_names.txt lists the names); the check catches each kind of break.
ase_test(NAME harness.lesson_names COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/lesson_names.py ${CMAKE_SOURCE_DIR})
ase_test(NAME harness.lesson_names_self_test
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/lesson_names.py ${CMAKE_SOURCE_DIR} --self-test)

# Every step's teacher's page (docs/STEP.md) and student README in the six parts, with
# its exercise (harness.pages_shape); every code name they cite in backticks in the
# step's code, the original's names in the original's text (harness.pages_names, with
# Universal Ctags); every command under the README's "Type this" run in a copy of the
# repository alone (harness.readme_commands). Each check catches broken copies of a
# page (*_self_test). tests/pages.py explains them.
# The steps whose pages are not in the six parts yet: the checks skip them, and
# harness.pages_shape fails when one of them already is. Take a step off this list
# when its pages land.
set(pages_pending)
list(JOIN pages_pending "," pages_pending)
set(ASE_ORIGINAL_TEXT ${CMAKE_SOURCE_DIR}/../shared/seed/000_083aaa3fb94044de.txt CACHE FILEPATH
    "harness.pages_names: the original course's text, whose names the pages cite (skipped when missing)")
ase_test(NAME harness.pages_shape
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py shape ${CMAKE_SOURCE_DIR} --pending=${pages_pending})
ase_test(NAME harness.pages_names
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py names ${CMAKE_SOURCE_DIR} --pending=${pages_pending}
                 --original=${ASE_ORIGINAL_TEXT})
ase_test(NAME harness.readme_commands
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py commands ${CMAKE_SOURCE_DIR} --pending=${pages_pending}
                 --build-dir=${CMAKE_BINARY_DIR})
foreach(check shape names)
  ase_test(NAME harness.pages_${check}_self_test
           COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py ${check} ${CMAKE_SOURCE_DIR} --self-test
                   --original=${ASE_ORIGINAL_TEXT})
endforeach()
# The Korean pages (README.ko.md, docs/ko/, steps/STEP/README.ko.md) beside the English:
# the same headings, pictures, fenced blocks, quoted output and links to code
# (harness.pages_ko, tests/pages_ko.py); their code names as for the English
# (harness.pages_names_ko). The pages not translated yet: a page's path, or a step (or
# the start of its name) for both its pages. pages_ko.py reads this list from this file,
# and fails when a listed page is already translated, so the list cannot go stale.
set(pages_ko_pending)
ase_test(NAME harness.pages_ko COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages_ko.py ${CMAKE_SOURCE_DIR})
ase_test(NAME harness.pages_ko_self_test
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages_ko.py ${CMAKE_SOURCE_DIR} --self-test)
ase_test(NAME harness.pages_names_ko
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py names ${CMAKE_SOURCE_DIR} --lang ko
                 --pending=${pages_pending} --original=${ASE_ORIGINAL_TEXT})
ase_test(NAME harness.readme_commands_self_test
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/pages.py commands ${CMAKE_SOURCE_DIR} --self-test
                 --build-dir=${CMAKE_BINARY_DIR})

# No lesson file over ASE_MAX_LESSON_FILE_LINES lines, no function over
# ASE_MAX_FUNCTION_LINES (how they are counted: tests/README.md).
set(ASE_MAX_LESSON_FILE_LINES 300 CACHE STRING "harness.lesson_sizes: the most lines a lesson file (steps/*/*.cpp|h) may have")
set(ASE_MAX_FUNCTION_LINES 60 CACHE STRING "harness.lesson_sizes: the most lines a function of a lesson file may have")
ase_test(NAME harness.lesson_sizes
         COMMAND ${Python3_EXECUTABLE} ${TESTS_DIR}/lesson_sizes.py ${CMAKE_SOURCE_DIR}
                 --max-file-lines ${ASE_MAX_LESSON_FILE_LINES} --max-function-lines ${ASE_MAX_FUNCTION_LINES})

# The original's summary point 5, positions <= texture vertices, counted over the corpus and our models.
ase_test(NAME corpus.positions_vs_texture_vertices
         COMMAND bash ${TESTS_DIR}/snapshot.sh stdout python3
                 ${GOLDEN_DIR}/corpus/positions_vs_texture_vertices.txt ${OUT_DIR}/corpus
                 ${TESTS_DIR}/texture_vertex_count.py ${ASE_CORPUS_DIR} ${CMAKE_SOURCE_DIR}/models)
set_tests_properties(corpus.positions_vs_texture_vertices PROPERTIES LABELS "corpus")
# Every program output quoted in docs/ and the READMEs is what the program prints.
ase_test(NAME harness.docs_snippets
         COMMAND python3 ${TESTS_DIR}/docs_snippets.py ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin ${ASE_CORPUS_DIR})

# The EGL headless backend (common/headless_egl.cpp), for Mesa without OSMesa: every
# viewer step's default snapshot again, as test STEP.egl (labels snapshot and egl), run
# with ASE_HEADLESS_BACKEND=egl against the same golden, which it never rewrites; and
# the two backends against each other on asa05 and asa26 (tests/backends.sh).
foreach(step IN LISTS ASE_STEPS)
  get_target_property(kind ${step} ASE_STEP_KIND)
  if(kind STREQUAL "viewer")
    ase_test(NAME ${step}.egl
             COMMAND bash ${TESTS_DIR}/snapshot.sh image $<TARGET_FILE:${step}>
                     ${GOLDEN_DIR}/${step}/default.png ${OUT_DIR}/egl/${step})
    set_tests_properties(${step}.egl PROPERTIES LABELS "snapshot;egl"
      ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>;ASE_HEADLESS_BACKEND=egl;ASE_UPDATE_GOLDENS=0")
  endif()
endforeach()
ase_test(NAME harness.backends_agree
         COMMAND bash ${TESTS_DIR}/backends.sh $<TARGET_FILE:asa05_viewer_pyramid>
                 $<TARGET_FILE:asa26_interpolation> $<TARGET_FILE:image_compare> ${OUT_DIR}/backends)
set_tests_properties(harness.backends_agree PROPERTIES LABELS "egl")
