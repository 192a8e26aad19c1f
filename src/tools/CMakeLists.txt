# make_aircraft writes assets/aircraft.glb (see assets/README.md). Standalone: it links no project
# library, only glm and nlohmann/json (both header-only).
find_package(nlohmann_json 3 REQUIRED)
add_executable(make_aircraft make_aircraft.cpp)
target_link_libraries(make_aircraft PRIVATE glm::glm nlohmann_json::nlohmann_json gimbal_warnings)
# The output must be the same bytes on every machine: no fused multiply-add contraction, whatever
# the compiler's default for the target.
target_compile_options(make_aircraft
                       PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
