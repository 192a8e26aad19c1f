# Fuzz targets. Each target is one entry point, LLVMFuzzerTestOneInput:
#   fuzz_gltf    the glTF loader on .gltf (JSON) input, load_model_from_memory, no folder
#   fuzz_glb     the same on .glb input (inputs starting with the GLB magic)
#   fuzz_script  the scenario-script parser (parse_script), and running what parses
# (fuzz_model.cpp and fuzz_script.cpp say what each checks besides "no crash").
#
# Two kinds of program and test:
#   fuzz_replay_TARGET (any compiler): replay_main.cpp feeds every file in regressions/TARGET/
#       and corpus/TARGET/ to the entry point once. CTest fuzz.replay.TARGET. This keeps every
#       crash the fuzzers ever found tested in ordinary gcc builds (and under GIMBAL_SANITIZE).
#   fuzz_TARGET (clang only: libFuzzer): built with coverage, ASan and UBSan, together with its
#       own instrumented copies of gimbal_core, gimbal_asset, gimbal_app, tinygltf and stb_image.
#       In a GIMBAL_SANITIZE tree (clang) the libraries already have that instrumentation, and
#       only gimbal_asset (for tinygltf) and tinygltf are compiled again.
#       CTest fuzz.run.TARGET fuzzes for GIMBAL_FUZZ_SECONDS (label fuzz) and fails on a crash,
#       printing the crash file's path; fuzz.regressions.TARGET replays regressions/TARGET/ with
#       the fuzz binary itself (-runs=0).
# A crash found becomes a regression: copy the crash file into regressions/TARGET/ (a short name
# saying what it is), fix the bug, and both replay tests keep it fixed. See README.md here.
find_package(nlohmann_json 3 REQUIRED)  # header-only; the script target checks state_json with it

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fuzz_targets gltf glb script)
set(fuzz_lib_gltf gimbal_asset)
set(fuzz_lib_glb gimbal_asset)
set(fuzz_lib_script gimbal_app)
set(fuzz_src_gltf fuzz_model.cpp)
set(fuzz_src_glb fuzz_model.cpp)
set(fuzz_src_script fuzz_script.cpp)
set(fuzz_def_gltf GIMBAL_FUZZ_GLB=0)
set(fuzz_def_glb GIMBAL_FUZZ_GLB=1)
set(fuzz_def_script "")
set(fuzz_dict_gltf gltf.dict)
set(fuzz_dict_glb gltf.dict)
set(fuzz_dict_script script.dict)

# --- Replay, every compiler --------------------------------------------------------------------
foreach(t IN LISTS fuzz_targets)
  add_executable(fuzz_replay_${t} replay_main.cpp ${fuzz_src_${t}})
  target_compile_definitions(fuzz_replay_${t} PRIVATE ${fuzz_def_${t}})
  target_link_libraries(fuzz_replay_${t} PRIVATE ${fuzz_lib_${t}} nlohmann_json::nlohmann_json
                        gimbal_warnings)
  add_test(NAME fuzz.replay.${t}
           COMMAND fuzz_replay_${t} ${fuzz_dir}/regressions/${t} ${fuzz_dir}/corpus/${t})
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS fuzz-replay TIMEOUT 300)
endforeach()

# --- libFuzzer, clang only ---------------------------------------------------------------------
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "fuzz targets: skipped (needs clang)")
  return()
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles(
  "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
  GIMBAL_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT GIMBAL_HAVE_LIBFUZZER)
  message(STATUS "fuzz targets: skipped (clang cannot link -fsanitize=fuzzer; on Debian install "
                 "libclang-rt-${CMAKE_CXX_COMPILER_VERSION_MAJOR}-dev)")
  return()
endif()
message(STATUS "fuzz targets: found libFuzzer (${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION})")

set(GIMBAL_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz.run.* test fuzzes (libFuzzer -max_total_time)")
set(GIMBAL_FUZZ_RSS_MB 2560 CACHE STRING "libFuzzer -rss_limit_mb (and malloc limit) per fuzz target")
set(GIMBAL_FUZZ_UNIT_SECONDS 25 CACHE STRING "libFuzzer -timeout: one input taking longer is a finding")

# Coverage for libFuzzer; ASan and UBSan (every UB report is fatal) so that more than segfaults
# count as crashes.
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer)

# tinygltf and stb_image from their headers (tinygltf_impl.cpp says why).
add_library(fuzz_tinygltf STATIC tinygltf_impl.cpp)
target_include_directories(fuzz_tinygltf SYSTEM PUBLIC $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>
                           ${STB_INCLUDE_DIRS})
target_link_libraries(fuzz_tinygltf PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(fuzz_tinygltf PRIVATE ${fuzz_flags} -w)
add_library(fuzz_stb_headers INTERFACE)  # stands in for PkgConfig::STB: its headers, no libstb.so
target_include_directories(fuzz_stb_headers SYSTEM INTERFACE ${STB_INCLUDE_DIRS})

# fuzz_copy(NEW ORIGINAL): NEW is ORIGINAL's sources compiled again with fuzz_flags, with
# ORIGINAL's include folders, definitions and libraries (the fuzz_* stand-ins where there are).
# Read from the targets themselves, so a source added to src/ is fuzzed without an edit here.
set(fuzz_stand_in_gimbal_core fuzz_core)
set(fuzz_stand_in_gimbal_asset fuzz_asset)
set(fuzz_stand_in_gimbal_app fuzz_app)
set(fuzz_stand_in_TinyGLTF::TinyGLTF fuzz_tinygltf)
set(fuzz_stand_in_PkgConfig::STB fuzz_stb_headers)
function(fuzz_copy new orig)
  get_target_property(srcs ${orig} SOURCES)
  get_target_property(dir ${orig} SOURCE_DIR)
  set(abs "")
  foreach(s IN LISTS srcs)
    if(IS_ABSOLUTE "${s}")
      list(APPEND abs "${s}")
    else()
      list(APPEND abs "${dir}/${s}")
    endif()
  endforeach()
  add_library(${new} STATIC ${abs})
  foreach(p INCLUDE_DIRECTORIES COMPILE_DEFINITIONS)
    get_target_property(v ${orig} ${p})
    if(v)
      set_property(TARGET ${new} PROPERTY ${p} "${v}")
    endif()
  endforeach()
  foreach(p INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS)
    get_target_property(v ${orig} ${p})
    if(v)
      set_property(TARGET ${new} PROPERTY ${p} "${v}")
    endif()
  endforeach()
  get_target_property(libs ${orig} LINK_LIBRARIES)
  set(mapped "")
  foreach(l IN LISTS libs)
    if(DEFINED fuzz_stand_in_${l})
      list(APPEND mapped ${fuzz_stand_in_${l}})
    else()
      list(APPEND mapped ${l})
    endif()
  endforeach()
  # PUBLIC: a static library passes all its libraries on to the link anyway.
  target_link_libraries(${new} PUBLIC ${mapped})
  target_compile_options(${new} PRIVATE ${fuzz_flags})
  # Library sources (unity-clean; the tests' are not): each copy compiles as a few unity files.
  set_property(TARGET ${new} PROPERTY UNITY_BUILD ON)
endfunction()
if(GIMBAL_SANITIZE)
  # The libraries are already compiled with fuzz_flags (top-level CMakeLists.txt); only the glTF
  # loader is copied, to link it to fuzz_tinygltf (instrumented) instead of libtinygltf.so.
  set(fuzz_stand_in_gimbal_core gimbal_core)
  fuzz_copy(fuzz_asset gimbal_asset)
  set(fuzz_stand_in_gimbal_app gimbal_app)
else()
  fuzz_copy(fuzz_core gimbal_core)
  fuzz_copy(fuzz_asset gimbal_asset)
  fuzz_copy(fuzz_app gimbal_app)
endif()

foreach(t IN LISTS fuzz_targets)
  add_executable(fuzz_${t} ${fuzz_src_${t}})
  target_compile_definitions(fuzz_${t} PRIVATE ${fuzz_def_${t}})
  target_compile_options(fuzz_${t} PRIVATE ${fuzz_flags})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${t} PRIVATE ${fuzz_stand_in_${fuzz_lib_${t}}}
                        nlohmann_json::nlohmann_json gimbal_warnings)

  set(common -DFUZZER=$<TARGET_FILE:fuzz_${t}> -DTARGET=${t}
             -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${t}
             -DSEEDS=${fuzz_dir}/corpus/${t} -DREGRESSIONS=${fuzz_dir}/regressions/${t}
             -DDICT=${fuzz_dir}/${fuzz_dict_${t}} -DRSS_MB=${GIMBAL_FUZZ_RSS_MB}
             -DUNIT_SECONDS=${GIMBAL_FUZZ_UNIT_SECONDS})
  add_test(NAME fuzz.run.${t}
           COMMAND ${CMAKE_COMMAND} ${common} -DSECONDS=${GIMBAL_FUZZ_SECONDS}
                   -P ${fuzz_dir}/run_fuzz.cmake)
  math(EXPR limit "${GIMBAL_FUZZ_SECONDS} + 120")
  # COST: started among the first in a ctest -j run (tests/window/CMakeLists.txt says why).
  set_tests_properties(fuzz.run.${t} PROPERTIES LABELS fuzz TIMEOUT ${limit}
                                                COST ${GIMBAL_FUZZ_SECONDS})
  add_test(NAME fuzz.regressions.${t}
           COMMAND ${CMAKE_COMMAND} ${common} -DSECONDS=0 -P ${fuzz_dir}/run_fuzz.cmake)
  set_tests_properties(fuzz.regressions.${t} PROPERTIES LABELS fuzz-replay TIMEOUT 300)
endforeach()
