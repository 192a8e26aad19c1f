# GL contexts behind one interface (context.h), offscreen framebuffer, readback and PNG output.
# One file per backend; a backend that is not found is not compiled, and asking for it at run time
# is a ContextError that says so. The GLFW window (glfw_window.cpp) fills the same GlContext; it is
# built with the viewer (src/viewer/), where GLFW is found.
add_library(gimbal_platform STATIC
  context.cpp
  offscreen.cpp
  png_writer.cpp
  atomic_file.cpp
  gl_check.cpp
  heap.cpp
)
target_include_directories(gimbal_platform PUBLIC ${CMAKE_SOURCE_DIR}/src)
# PNG files are compressed by libdeflate (src/platform/png_writer.cpp).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(gimbal_platform
  PUBLIC gimbal_glad
  PRIVATE PkgConfig::LIBDEFLATE gimbal_warnings)

if(GIMBAL_HAVE_EGL)
  target_sources(gimbal_platform PRIVATE egl_context.cpp)
  target_link_libraries(gimbal_platform PRIVATE PkgConfig::EGL)
  target_compile_definitions(gimbal_platform PUBLIC GIMBAL_HAVE_EGL=1)
endif()
if(GIMBAL_HAVE_OSMESA)
  # Only the header: libOSMesa is opened with dlopen when asked for (osmesa_context.cpp).
  target_sources(gimbal_platform PRIVATE osmesa_context.cpp)
  target_include_directories(gimbal_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(gimbal_platform PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(gimbal_platform PUBLIC GIMBAL_HAVE_OSMESA=1
                             PRIVATE GIMBAL_OSMESA_SONAME="${GIMBAL_OSMESA_SONAME}")
endif()
