# The HUD font on the CPU (metrics for layout; the renderer bakes its atlas from the same face).
add_library(gimbal_text STATIC font_face.cpp)
target_include_directories(gimbal_text PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gimbal_text PUBLIC PkgConfig::STB PRIVATE gimbal_warnings)

# The HUD font comes from Debian's fonts-dejavu-core.
find_file(GIMBAL_FONT DejaVuSansMono.ttf PATHS /usr/share/fonts/truetype/dejavu
          DOC "Monospace TrueType font for the HUD")
if(NOT GIMBAL_FONT)
  message(FATAL_ERROR "DejaVuSansMono.ttf not found: install fonts-dejavu-core or set GIMBAL_FONT")
endif()
message(STATUS "HUD font: ${GIMBAL_FONT}")
target_compile_definitions(gimbal_text PRIVATE GIMBAL_FONT="${GIMBAL_FONT}")
