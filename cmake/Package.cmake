# `cpack -G DEB` in the build folder: gimbal-demo_VERSION_ARCH.deb, installing under /usr.
# Depends is computed by dpkg-shlibdeps from the libraries the program links (dpkg-dev), plus what
# it opens at run time that no link shows:
#   fonts-dejavu-core  the HUD font (GIMBAL_FONT, read when the renderer starts)
#   libegl-mesa0       Mesa's EGL vendor library, which libEGL (glvnd) dispatches to
#   libgl1-mesa-dri    Mesa's drivers (llvmpipe without a GPU) that EGL loads
# The window's GLX (libglx-mesa0) comes with libglfw3 -> libgl1 -> libglx0.
set(GIMBAL_PACKAGE_CONTACT "gimbal-demo maintainers <gimbal-demo@localhost>" CACHE STRING
    "Maintainer field of the Debian package")

set(CPACK_PACKAGE_NAME gimbal-demo)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${GIMBAL_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # gimbal-demo_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libegl-mesa0, libgl1-mesa-dri")
# FFmpeg's libraries are opened with dlopen (src/record/av_api.h), so dpkg-shlibdeps cannot see
# them: name Debian's runtime packages (libavcodec59 for libavcodec.so.59) from the found versions.
if(GIMBAL_HAVE_FFMPEG)
  foreach(lib libavformat libavcodec libswscale libavutil)
    string(REGEX MATCH "^[0-9]+" major "${FFMPEG_${lib}_VERSION}")
    string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", ${lib}${major}")
  endforeach()
endif()
# OSMesa, also opened with dlopen, is only the second headless backend: recommended, not needed.
if(GIMBAL_HAVE_OSMESA)
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6")
endif()
# Debian's long description; the summary above is its first line.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A lecturer drives a glTF aircraft from the keyboard; its orientation comes from an Euler
gimbal stack (12 rotation orders, gimbal lock shown on screen), an accumulated quaternion or
an accumulated float matrix (drift and its cure). Bundled lecture scenes follow the lecture
step by step. Renders in a window, or headless (EGL) to PNG files.")

include(CPack)
