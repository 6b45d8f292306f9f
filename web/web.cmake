# web/web.cmake - the web build: every viewer step as a WebAssembly page (emscripten,
# WebGL 2). Included by the top-level CMakeLists.txt when the toolchain is emscripten
# (the `web` preset: cmake --preset web && cmake --build --preset web).
#
# The same lesson code and the same common/ framework as the desktop build; what
# differs is only here and behind __EMSCRIPTEN__ in common/: GLES 3 headers instead of
# glad, GLFW from emscripten, the main loop through emscripten_set_main_loop, the
# shaders' "#version 300 es" prelude, stb compiled from its headers, and a float
# std::from_chars (common/web/from_chars_float.h) that Debian's emscripten lacks.
#
# Output: build-web/web/STEP/index.html (+ STEP.js, STEP.wasm, STEP.data), one folder
# per viewer step, build-web/web/step.js (the pages' script) and build-web/web/index.html.

if(EMSCRIPTEN_VERSION VERSION_LESS 3.1)
  message(WARNING "emscripten ${EMSCRIPTEN_VERSION}: the web build is tried with 3.1.6")
endif()

include(${CMAKE_SOURCE_DIR}/cmake/shaders.cmake)
set(WEB_OUT ${CMAKE_BINARY_DIR}/web)
set(WEB_MODELS /models)  # where the pages' files live in emscripten's in-memory file system

# Header-only dependencies from Debian packages (libglm-dev, libstb-dev), seen through a
# folder of links: /usr/include itself holds the host's C headers and must not be searched.
set(WEB_INCLUDE ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${WEB_INCLUDE})
foreach(link glm:/usr/include/glm stb_image.h:/usr/include/stb/stb_image.h
             stb_image_write.h:/usr/include/stb/stb_image_write.h)
  string(REPLACE ":" ";" parts ${link})
  list(GET parts 0 name)
  list(GET parts 1 target)
  if(NOT EXISTS ${target})
    message(FATAL_ERROR "${target} is missing: install libglm-dev and libstb-dev (.ci/install-deps)")
  endif()
  file(CREATE_LINK ${target} ${WEB_INCLUDE}/${name} SYMBOLIC)
endforeach()

set(WEB_COMPILE -fexceptions "$<$<COMPILE_LANGUAGE:CXX>:SHELL:-include ${CMAKE_SOURCE_DIR}/common/web/from_chars_float.h>")

set(core_names error model_path options text_file)  # as in common/CMakeLists.txt
set(core_sources "")
foreach(n ${core_names})
  if(EXISTS ${CMAKE_SOURCE_DIR}/common/${n}.cpp)
    list(APPEND core_sources ${CMAKE_SOURCE_DIR}/common/${n}.cpp)
  endif()
endforeach()
add_library(ase_common_core STATIC ${core_sources})
target_include_directories(ase_common_core PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(ase_common_core SYSTEM PUBLIC ${WEB_INCLUDE})
target_compile_definitions(ase_common_core PRIVATE ASE_MODELS_DIR="${WEB_MODELS}")
target_compile_options(ase_common_core PUBLIC ${WEB_COMPILE} -Wall -Wextra -Wshadow)

# The viewer framework: every common/*.cpp but the core's and the desktop's headless backends.
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/common/*.cpp)
list(FILTER viewer_sources EXCLUDE REGEX "/(error|model_path|options|text_file|headless[^/]*|egl[^/]*|osmesa[^/]*)\\.cpp$")
add_library(ase_common_viewer STATIC ${viewer_sources} ${CMAKE_SOURCE_DIR}/common/web/stb_impl.c)
set_source_files_properties(${CMAKE_SOURCE_DIR}/common/web/stb_impl.c PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(ase_common_viewer PUBLIC ase_common_core)
target_link_options(ase_common_viewer PUBLIC
  -fexceptions -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1
  "-sEXPORTED_RUNTIME_METHODS=['FS','ccall']")

# The pages' shared script, and the page template filled in per step.
configure_file(${CMAKE_SOURCE_DIR}/web/step.js ${WEB_OUT}/step.js COPYONLY)
configure_file(${CMAKE_SOURCE_DIR}/web/step.css ${WEB_OUT}/step.css COPYONLY)

# Every viewer step: a folder steps/asa*/ whose main.cpp includes "common/app.h".
file(GLOB step_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/steps/asa*)
set(ASE_WEB_STEPS "")
foreach(dir ${step_dirs})
  if(NOT IS_DIRECTORY ${dir} OR NOT EXISTS ${dir}/main.cpp)
    continue()
  endif()
  file(READ ${dir}/main.cpp main_text)
  if(NOT main_text MATCHES "#include \"common/app.h\"")
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  # The lesson model is the StepInfo's model name in main.cpp; its textures are the
  # *BITMAP files of that model found beside it in models/.
  string(REGEX MATCH "\"(asa00_[A-Za-z0-9_]+\\.ASE)\"" model_match "${main_text}")
  if(NOT model_match)
    message(FATAL_ERROR "${dir}/main.cpp: no lesson model (\"asa00_....ASE\") found")
  endif()
  set(model ${CMAKE_MATCH_1})
  set(preload "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/models/${model}@${WEB_MODELS}/${model}")
  set(preloaded ${CMAKE_SOURCE_DIR}/models/${model})
  file(STRINGS ${CMAKE_SOURCE_DIR}/models/${model} bitmaps REGEX "\\*BITMAP ")
  foreach(line ${bitmaps})
    string(REGEX MATCH "[^\\\\/\"]+\"[ \t]*$" file_name "${line}")
    string(REGEX REPLACE "\"[ \t]*$" "" file_name "${file_name}")
    if(file_name AND EXISTS ${CMAKE_SOURCE_DIR}/models/${file_name} AND NOT ${CMAKE_SOURCE_DIR}/models/${file_name} IN_LIST preloaded)
      list(APPEND preload "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/models/${file_name}@${WEB_MODELS}/${file_name}")
      list(APPEND preloaded ${CMAKE_SOURCE_DIR}/models/${file_name})
    endif()
  endforeach()

  file(GLOB lesson CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER lesson EXCLUDE REGEX "/main\\.cpp$")
  add_executable(${name} ${dir}/main.cpp ${lesson})
  target_include_directories(${name} PRIVATE ${dir})
  target_compile_definitions(${name} PRIVATE ASE_STEP_NAME="${name}")
  target_link_libraries(${name} PRIVATE ase_common_viewer)
  ase_step_shaders(${name} ${dir})
  target_link_options(${name} PRIVATE ${preload})
  set_target_properties(${name} PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${WEB_OUT}/${name}
                        LINK_DEPENDS "${preloaded}")
  set(STEP ${name})
  set(MODEL ${model})
  configure_file(${CMAKE_SOURCE_DIR}/web/step.html ${WEB_OUT}/${name}/index.html @ONLY)
  list(APPEND ASE_WEB_STEPS ${name})
endforeach()

# The list of pages.
set(STEP_LINKS "")
foreach(name ${ASE_WEB_STEPS})
  string(APPEND STEP_LINKS "    <li><a href=\"${name}/\">${name}</a></li>\n")
endforeach()
configure_file(${CMAKE_SOURCE_DIR}/web/index.html ${WEB_OUT}/index.html @ONLY)
file(WRITE ${WEB_OUT}/steps.txt "")
foreach(name ${ASE_WEB_STEPS})
  file(APPEND ${WEB_OUT}/steps.txt "${name}\n")
endforeach()
add_custom_target(steps DEPENDS ${ASE_WEB_STEPS})
message(STATUS "web build: ${ASE_WEB_STEPS}")
