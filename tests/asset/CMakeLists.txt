# asset_tests: the glTF loader (src/asset). No GL, no display: runs everywhere.
# The Khronos sample models are in the repository: tests/data/gltf-samples/ (see its README).
find_package(nlohmann_json 3 REQUIRED)  # the tests edit glTF JSON to make broken files

add_executable(asset_tests
  asset_test_support.cpp
  samples_test.cpp
  bad_input_test.cpp
  external_files_test.cpp
  behaviour_test.cpp
  parts_test.cpp
  mutation_test.cpp
)
target_compile_definitions(asset_tests PRIVATE
  GIMBAL_GLTF_SAMPLES_DIR="${CMAKE_SOURCE_DIR}/tests/data/gltf-samples")
# TinyGLTF and STB: the part tests call the loader's internal pieces and write PNGs with stb.
target_link_libraries(asset_tests PRIVATE
  gimbal_asset GTest::gtest_main TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json
  gimbal_warnings)
gimbal_test_pch(asset_tests <nlohmann/json.hpp>)
gtest_discover_tests(asset_tests TEST_PREFIX "asset." DISCOVERY_TIMEOUT 60)
