# tests/fuzz/: libFuzzer targets (ASE_FUZZ=ON, `cmake --preset fuzz`), each built
# against every step's own copy of the lesson code (STEP_lesson), like the unit
# tests, so a fix that is not carried forward is found:
#   fuzz_reader_STEP  every step   the line reader; from asa02 the value scanner
#   fuzz_mesh_STEP    asa03 on     LoadAseMesh (asa03-asa06) or LoadAseFile (asa11 on)
#   fuzz_anim_STEP    asa25 on     LoadAseFile, then Animator::Evaluate at several ticks
#   fuzz_binary_STEP  asa38 on     LoadBinaryFile; a text input: written as binary, read back
#   fuzz_create_STEP  asa06 on     CreateModel: textures, render arrays, camera box, FrameMove
#   fuzz_dds_STEP     asa45 on     ReadDds on any bytes; a file it takes, every level decoded
# tests/fuzz.sh runs them; docs/fuzzing.md says how and what they found.
set(ASE_FUZZ_TARGETS "" CACHE INTERNAL "")
function(add_fuzz_target kind step number)
  set(name fuzz_${kind}_${step})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${kind}.cpp)
  target_compile_definitions(${name} PRIVATE ASE_STEP_NUMBER=${number})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${step}_lesson)
  target_compile_definitions(${name} PRIVATE ASE_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(ASE_FUZZ_TARGETS ${ASE_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

foreach(step IN LISTS ASE_STEPS)
  string(SUBSTRING ${step} 3 2 number)
  add_fuzz_target(reader ${step} ${number})
  if(number GREATER_EQUAL 3)
    add_fuzz_target(mesh ${step} ${number})
  endif()
  if(number GREATER_EQUAL 6)
    add_fuzz_target(create ${step} ${number})
  endif()
  if(number GREATER_EQUAL 25)
    add_fuzz_target(anim ${step} ${number})
  endif()
  if(number GREATER_EQUAL 38)
    add_fuzz_target(binary ${step} ${number})
  endif()
  if(number GREATER_EQUAL 45)
    add_fuzz_target(dds ${step} ${number})
  endif()
endforeach()
# `cmake --build build-fuzz --target fuzz` builds them all.
add_custom_target(fuzz DEPENDS ${ASE_FUZZ_TARGETS})
