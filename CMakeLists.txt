# ase-lessons: 3ds Max ASE files read and rendered, one lesson per step.
# Every step is one executable target named after its folder in steps/.
cmake_minimum_required(VERSION 3.22)
project(ase_lessons LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# The web build (the `web` preset, emscripten's toolchain) is web/web.cmake: every
# viewer step as a WebAssembly page. None of the desktop build below applies to it.
if(EMSCRIPTEN)
  include(${CMAKE_SOURCE_DIR}/web/web.cmake)
  return()
endif()

# Every executable lands in build/bin, so `build/bin/asa05_viewer_pyramid` runs any step.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ASE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ASE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only (see .ci/install-deps).
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# Where the lesson models live; a step finds its default model here from any directory.
set(ASE_MODELS_DIR ${CMAKE_SOURCE_DIR}/models)

enable_testing()
add_subdirectory(common)

# add_step(NAME [TEXT]): one lesson step = one executable built from steps/NAME/*.cpp.
# TEXT steps (asa01-asa03) print text and need no OpenGL.
set(ASE_STEPS "" CACHE INTERNAL "")
# The lesson's code (every .cpp but main.cpp) is compiled once, into NAME_lesson,
# which the step and its unit tests share.
function(add_step name)
  cmake_parse_arguments(STEP "TEXT" "" "" ${ARGN})
  file(GLOB lesson CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/steps/${name}/*.cpp)
  list(FILTER lesson EXCLUDE REGEX "/main\\.cpp$")
  add_library(${name}_lesson OBJECT ${lesson})
  target_include_directories(${name}_lesson PUBLIC ${CMAKE_SOURCE_DIR}/steps/${name})
  target_compile_definitions(${name}_lesson PUBLIC ASE_STEP_NAME="${name}")
  add_executable(${name} ${CMAKE_SOURCE_DIR}/steps/${name}/main.cpp)
  target_link_libraries(${name} PRIVATE ${name}_lesson)
  if(STEP_TEXT)
    target_link_libraries(${name}_lesson PUBLIC ase_common_core)
    set_property(TARGET ${name} PROPERTY ASE_STEP_KIND text)
  else()
    target_link_libraries(${name}_lesson PUBLIC ase_common_viewer)
    set_property(TARGET ${name} PROPERTY ASE_STEP_KIND viewer)
  endif()
  set(ASE_STEPS ${ASE_STEPS} ${name} CACHE INTERNAL "")
endfunction()

add_step(asa01_text_read TEXT)
add_step(asa02_text_parse TEXT)
add_step(asa03_struct TEXT)
add_step(asa04_viewer_basic)
add_step(asa05_viewer_pyramid)
add_step(asa06_object)
add_step(asa11_geo_single)
add_step(asa12_geo_multi)
add_step(asa13_texture)
add_step(asa21_tm)
add_step(asa22_tm_local)
add_step(asa23_scene)
add_step(asa24_track)
add_step(asa25_hierarchic)
add_step(asa26_interpolation)

# `cmake --build build --target steps` builds every lesson and nothing else.
add_custom_target(steps DEPENDS ${ASE_STEPS})

add_subdirectory(tests)
