# Platform tests. The GL ones run once per headless backend built in, and skip with the reason when
# that backend cannot make a context on this machine. Each test runs in its own process (ctest), so
# a test that needs no GL really makes no GL call: glad's pointers are null there.
add_executable(platform_tests
  context_test.cpp
  png_writer_test.cpp
)
# libspng reads back what write_png wrote, strictly, and zlib checks every chunk CRC
# (png_read.cpp): a second, independent codec. The recording tests read their PNGs with it too.
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
find_package(ZLIB REQUIRED)
add_library(test_png_read STATIC png_read.cpp)
target_include_directories(test_png_read PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_png_read PUBLIC PkgConfig::SPNG ZLIB::ZLIB PRIVATE gimbal_warnings)
target_link_libraries(platform_tests PRIVATE gimbal_platform test_png_read GTest::gtest_main
                      gimbal_warnings)

# Mesa leaks on its own (measured on 22.3.6: 480 bytes per OSMesa context, 112 per scissored clear
# on llvmpipe), and its frames cannot be unwound cheaply enough for a suppression file to match. So
# under GIMBAL_SANITIZE the GL tests run without LeakSanitizer; the others keep it.
set(gl_tests "Backends/*:Headless.*")
set(gl_env "")
if(GIMBAL_SANITIZE)
  set(gl_env ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
endif()
gtest_discover_tests(platform_tests TEST_PREFIX "platform." NO_PRETTY_VALUES DISCOVERY_TIMEOUT 30
                     TEST_FILTER "${gl_tests}" PROPERTIES ${gl_env})
gtest_discover_tests(platform_tests TEST_PREFIX "platform." NO_PRETTY_VALUES DISCOVERY_TIMEOUT 30
                     TEST_FILTER "-${gl_tests}")
