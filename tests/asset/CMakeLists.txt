# asset_tests: the glTF loader (src/asset). No GL, no display: runs everywhere.
#
# The shared Khronos samples live outside the repository, in <GIMBAL_SHARED_DIR>/gltf-samples; the
# sample tests skip (with the reason) when that folder is absent.
set(GIMBAL_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding the shared test data (gltf-samples/, ...)")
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
get_filename_component(asset_shared_dir "${GIMBAL_SHARED_DIR}" ABSOLUTE)  # a relative -D works too
target_compile_definitions(asset_tests PRIVATE
  GIMBAL_GLTF_SAMPLES_DIR="${asset_shared_dir}/gltf-samples")
# TinyGLTF and STB: the part tests call the loader's internal pieces and write PNGs with stb.
target_link_libraries(asset_tests PRIVATE
  gimbal_asset GTest::gtest_main TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json
  gimbal_warnings)
gtest_discover_tests(asset_tests TEST_PREFIX "asset." DISCOVERY_TIMEOUT 60)
