# tests/exercises.cmake - the solution of every step's exercise ("Try it" on its pages),
# built and checked. docs/exercises/STEP.patch is the solution, a diff against
# steps/STEP/ (paths a/FILE, b/FILE); docs/exercises/STEP.check.sh checks what the
# exercise asks. At configure time the step is copied to build/exercises/STEP and
# the patch applied (a patch that no longer applies stops the configure, so CI fails);
# the copy is built as the target STEP_exercise of this build tree, and the test
# exercise.STEP runs the check on it, and on the step itself, where it must fail:
# the check sees the change the exercise asks for, not just any program.
file(GLOB exercise_patches CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/exercises/*.patch)
foreach(patch IN LISTS exercise_patches)
  get_filename_component(step ${patch} NAME_WE)
  if(NOT TARGET ${step})
    message(SEND_ERROR "docs/exercises/${step}.patch: there is no step ${step}")
    continue()
  endif()
  set(copy ${CMAKE_BINARY_DIR}/exercises/${step})
  # The copy is made at configure time: a change to the patch or to any file of the step
  # configures again, so the copy is never older than the step.
  file(GLOB_RECURSE step_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/steps/${step}/*)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${patch} ${step_files})
  file(REMOVE_RECURSE ${copy})
  file(COPY ${CMAKE_SOURCE_DIR}/steps/${step}/ DESTINATION ${copy})
  execute_process(COMMAND patch -s -p1 --no-backup-if-mismatch -d ${copy} -i ${patch}
                  RESULT_VARIABLE applied OUTPUT_VARIABLE why ERROR_VARIABLE why)
  if(NOT applied EQUAL 0)
    message(SEND_ERROR "docs/exercises/${step}.patch does not apply to steps/${step}: ${why}")
    continue()
  endif()
  # The files the solution changes or adds. When it changes only .cpp files (and adds any),
  # the exercise is those files plus the step's own objects for the rest: nothing is
  # compiled twice. A changed header or shader of the step is seen by every file, so then
  # the whole copy is compiled.
  file(STRINGS ${patch} changed REGEX "^\\+\\+\\+ b/")
  list(TRANSFORM changed REPLACE "^\\+\\+\\+ b/([^\t]*).*$" "\\1")
  set(whole FALSE)
  foreach(file IN LISTS changed)
    if(NOT file MATCHES "\\.cpp$" AND EXISTS ${CMAKE_SOURCE_DIR}/steps/${step}/${file})
      set(whole TRUE)
    endif()
  endforeach()
  if(whole)
    file(GLOB sources ${copy}/*.cpp)
    add_executable(${step}_exercise ${sources})
    ase_step_shaders(${step}_exercise ${copy} ${step}_exercise)
  else()
    set(sources "")
    set(replaced "^$")  # the step's objects that the solution's files replace
    foreach(file IN LISTS changed)
      if(file MATCHES "\\.cpp$")
        list(APPEND sources ${copy}/${file})
        string(REPLACE "." "\\." pattern "${file}")
        string(APPEND replaced "|/${pattern}\\.o(bj)?$")
      endif()
    endforeach()
    if(NOT "main.cpp" IN_LIST changed)
      list(APPEND sources ${CMAKE_SOURCE_DIR}/steps/${step}/main.cpp)
    endif()
    add_executable(${step}_exercise ${sources} "$<FILTER:$<TARGET_OBJECTS:${step}_lesson>,EXCLUDE,${replaced}>")
    target_include_directories(${step}_exercise PRIVATE ${CMAKE_BINARY_DIR}/shaders/${step})
    add_dependencies(${step}_exercise ${step}_lesson)
  endif()
  target_include_directories(${step}_exercise PRIVATE ${copy})
  target_compile_definitions(${step}_exercise PRIVATE ASE_STEP_NAME="${step}")
  get_target_property(kind ${step} ASE_STEP_KIND)
  if(kind STREQUAL "text")
    target_link_libraries(${step}_exercise PRIVATE ase_common_core)
  else()
    target_link_libraries(${step}_exercise PRIVATE ase_common_viewer)
  endif()
  # And what the step's libraries.cmake links (asa45 on: libsquish).
  target_link_libraries(${step}_exercise PRIVATE "$<TARGET_PROPERTY:${step}_lesson,INTERFACE_LINK_LIBRARIES>")
  set_target_properties(${step}_exercise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/exercises/bin)
  ase_test(NAME exercise.${step}
           COMMAND bash ${TESTS_DIR}/exercise.sh ${CMAKE_SOURCE_DIR}/docs/exercises/${step}.check.sh
                   $<TARGET_FILE:${step}_exercise> $<TARGET_FILE:${step}> ${CMAKE_SOURCE_DIR}
                   ${OUT_DIR}/exercise/${step})
  set_tests_properties(exercise.${step} PROPERTIES
    ENVIRONMENT "IMAGE_COMPARE=$<TARGET_FILE:image_compare>" LABELS "exercise")
endforeach()
