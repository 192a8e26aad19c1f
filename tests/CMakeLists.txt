find_package(GTest REQUIRED)
include(GoogleTest)
# Test files keep helpers of the same names in their anonymous namespaces: never one unity file.
set(CMAKE_UNITY_BUILD OFF)

# GoogleTest and GLM parsed once per test program, not once per file: about 3 s of each test
# file's compile at -O2 -g was these headers alone (g++ on a file that only includes them).
function(gimbal_test_pch target)
  target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <glm/glm.hpp>
                            <glm/gtc/quaternion.hpp> <cmath> <functional> <map> <memory> <random>
                            <sstream> <string> <vector> ${ARGN})
endfunction()
add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(asset)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(golden)
add_subdirectory(window)
add_subdirectory(bench)
add_subdirectory(fuzz)
add_subdirectory(badinput)
add_subdirectory(install)
add_subdirectory(record)
add_subdirectory(web)
