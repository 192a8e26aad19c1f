cmake_minimum_required(VERSION 3.25)
project(gimbal-demo VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Teaching 3D orientation: Euler gimbals, gimbal lock, quaternions, matrix drift")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# compile_commands.json: clang-tidy's naming check (.ci/style) reads the flags from it.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GIMBAL_WERROR "Treat compiler warnings as errors" OFF)
option(GIMBAL_WITH_EGL "Build the EGL headless backend" ON)
option(GIMBAL_WITH_OSMESA "Build the OSMesa headless backend (Mesa < 25.1 only)" ON)
option(GIMBAL_WITH_GLFW "Build the GLFW window viewer" ON)
option(GIMBAL_WITH_FFMPEG "Record MP4, WebM and GIF through FFmpeg's libraries" ON)
option(GIMBAL_BUILD_TESTS "Build the tests" ON)
option(GIMBAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings apply to our targets only (generated glad code is compiled without them).
add_library(gimbal_warnings INTERFACE)
target_compile_options(gimbal_warnings INTERFACE -Wall -Wextra $<$<BOOL:${GIMBAL_WERROR}>:-Werror>)
if(GIMBAL_SANITIZE)
  # Every UB report is fatal; run the tests with .ci/sanitize (it sets ASAN/LSAN/UBSAN_OPTIONS and
  # the Mesa-only suppressions in tests/sanitizers/).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # libFuzzer's coverage too, so that tests/fuzz links its fuzz_* programs to these libraries
    # instead of compiling its own instrumented copies: one sanitizer tree serves both (CI).
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  message(STATUS "Sanitizers: AddressSanitizer + UndefinedBehaviorSanitizer (GIMBAL_SANITIZE=ON)")
endif()

if(EMSCRIPTEN)
  # The web build (bash .ci/web, emcmake): the same core, app, asset, render and text, driven by
  # src/web/ in a WebGL 2 canvas. No context backends, recording, tests or install.
  # Errors are C++ exceptions (a bad script line, a bad model): Emscripten catches none unless
  # asked to, at compile and link time.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  include(cmake/WebDeps.cmake)
  include(cmake/Glad.cmake)
  include(cmake/DataDir.cmake)
  add_subdirectory(src)
  return()
endif()

find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

include(cmake/Backends.cmake)
include(cmake/Glad.cmake)
include(cmake/DataDir.cmake)

add_subdirectory(src)

include(cmake/Install.cmake)
include(cmake/Package.cmake)

if(GIMBAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
