# `cmake --install build --prefix P` (GNUInstallDirs places):
#   P/bin/gimbal-demo
#   P/share/gimbal-demo/aircraft.glb, scenes/*.txt           the data (found from the program)
#   P/share/doc/gimbal-demo/README.md, docs/, assets/README.md
#   P/share/man/man1/gimbal-demo.1.gz                         generated from --help (help2man)
#   P/share/applications/gimbal-demo.desktop, P/share/icons/hicolor/scalable/apps/gimbal-demo.svg
# The shaders are compiled into the program; the HUD font is Debian's fonts-dejavu-core.

install(TARGETS gimbal-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/assets/aircraft.glb DESTINATION ${GIMBAL_DATA_INSTALL_DIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/assets/scenes DESTINATION ${GIMBAL_DATA_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.txt")

# The README's links (docs/..., assets/README.md) stay valid in the installed copy.
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${CMAKE_SOURCE_DIR}/assets/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/assets)

install(FILES ${CMAKE_SOURCE_DIR}/packaging/gimbal-demo.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/gimbal-demo.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# The man page is --help and --version turned into roff by help2man, with the sections of
# packaging/gimbal-demo.h2m added, so it cannot disagree with --help.
find_program(GIMBAL_HELP2MAN help2man)
find_program(GIMBAL_GZIP gzip)
if(GIMBAL_HELP2MAN AND GIMBAL_GZIP)
  set(man ${CMAKE_BINARY_DIR}/gimbal-demo.1)
  add_custom_command(
    OUTPUT ${man}.gz
    COMMAND ${GIMBAL_HELP2MAN} --no-info --section 1 --name "${PROJECT_DESCRIPTION}"
            --include ${CMAKE_SOURCE_DIR}/packaging/gimbal-demo.h2m --output ${man}
            $<TARGET_FILE:gimbal-demo>
    COMMAND ${GIMBAL_GZIP} -9nf ${man}
    DEPENDS gimbal-demo ${CMAKE_SOURCE_DIR}/packaging/gimbal-demo.h2m
    COMMENT "Man page from gimbal-demo --help (help2man)" VERBATIM)
  add_custom_target(gimbal-demo-man ALL DEPENDS ${man}.gz)
  install(FILES ${man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  set(GIMBAL_HAVE_MAN ON)
  message(STATUS "Man page: from --help with help2man")
else()
  set(GIMBAL_HAVE_MAN OFF)
  message(STATUS "Man page: skipped (help2man or gzip not found; apt-get install help2man)")
endif()

# The build-tree program (build/src/gimbal-demo) finds its data the way the installed one does:
# <its folder>/${GIMBAL_DATA_FROM_BIN} is a link to the source tree's assets/, so an edited scene
# shows at once, without an install.
get_target_property(program_dir gimbal-demo BINARY_DIR)
cmake_path(APPEND program_dir ${GIMBAL_DATA_FROM_BIN} OUTPUT_VARIABLE build_data_dir)
cmake_path(NORMAL_PATH build_data_dir)
cmake_path(GET build_data_dir PARENT_PATH build_data_parent)
file(MAKE_DIRECTORY ${build_data_parent})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/assets ${build_data_dir} SYMBOLIC)
