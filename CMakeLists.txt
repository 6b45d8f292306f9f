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

# ccache (Debian's package, installed by .ci/install-deps) as the compiler launcher when
# it is there: a rebuild of unchanged files (every step copies most of the one before)
# is a cache hit.
# Paths are taken relative to this folder and the working folder is not hashed, so a
# clone in another folder (CI's) finds what this one compiled. em++ (the web build) is a
# script around clang: there ccache wraps that clang, through EM_COMPILER_WRAPPER.
find_program(ASE_CCACHE ccache)
if(ASE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=true)
  if(EMSCRIPTEN)
    list(APPEND launcher EM_COMPILER_WRAPPER=${ASE_CCACHE})
  else()
    list(APPEND launcher ${ASE_CCACHE})
  endif()
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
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

# The fuzz preset (tests/fuzz/, tests/fuzz.sh): clang's libFuzzer with ASan and UBSan.
# Every file is instrumented (the lesson code is what is fuzzed); only the fuzz
# targets and the libraries they need are built, the steps' programs and the
# CTest suite are not.
option(ASE_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang)" OFF)
if(ASE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ASE_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only (see .ci/install-deps).
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)  # optional: without it the EGL backend renders headless
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# Where the lesson models live; a step finds its default model here from any directory.
set(ASE_MODELS_DIR ${CMAKE_SOURCE_DIR}/models)

enable_testing()
add_subdirectory(common)
include(cmake/shaders.cmake)

# add_step(NAME [TEXT]): one lesson step = one executable built from steps/NAME/*.cpp.
# TEXT steps print text and need no OpenGL.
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
  ase_step_shaders(${name}_lesson ${CMAKE_SOURCE_DIR}/steps/${name})
  add_executable(${name} ${CMAKE_SOURCE_DIR}/steps/${name}/main.cpp)
  if(ASE_FUZZ)
    set_property(TARGET ${name} PROPERTY EXCLUDE_FROM_ALL ON)
  endif()
  target_link_libraries(${name} PRIVATE ${name}_lesson)
  if(STEP_TEXT)
    target_link_libraries(${name}_lesson PUBLIC ase_common_core)
    set_property(TARGET ${name} PROPERTY ASE_STEP_KIND text)
  else()
    target_link_libraries(${name}_lesson PUBLIC ase_common_viewer)
    set_property(TARGET ${name} PROPERTY ASE_STEP_KIND viewer)
  endif()
  # A step that needs a library of its own links it in its libraries.cmake (asa45: libsquish).
  if(EXISTS ${CMAKE_SOURCE_DIR}/steps/${name}/libraries.cmake)
    include(${CMAKE_SOURCE_DIR}/steps/${name}/libraries.cmake)
  endif()
  set(ASE_STEPS ${ASE_STEPS} ${name} CACHE INTERNAL "")
endfunction()

# The steps are the folders steps/asa*/, in name order (the last one is the newest):
# adding a lesson means adding its folder, nothing here. A step whose main.cpp
# includes "common/app.h" runs in the viewer framework; any other is a text step.
file(GLOB step_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/steps/asa*)
list(SORT step_dirs)
foreach(dir IN LISTS step_dirs)
  if(NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/main.cpp)
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(STRINGS ${dir}/main.cpp viewer REGEX "^[ \t]*#[ \t]*include[ \t]*\"common/app\\.h\"")
  if(viewer)
    add_step(${name})
  else()
    add_step(${name} TEXT)
  endif()
endforeach()

# `cmake --build build --target steps` builds every lesson and nothing else.
add_custom_target(steps DEPENDS ${ASE_STEPS})

if(ASE_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tests)
endif()
