# Where the bundled data (assets/: aircraft.glb, scenes/) lives once installed, and the step from
# the program's folder to it, which the program follows at run time (src/app/session/data_paths.h).
include(GNUInstallDirs)
set(GIMBAL_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/gimbal-demo)
file(RELATIVE_PATH GIMBAL_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/gimbal-demo)
if(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  message(WARNING "CMAKE_INSTALL_BINDIR or CMAKE_INSTALL_DATADIR is absolute: the installed "
                  "program finds its data at ${GIMBAL_DATA_FROM_BIN} from its folder, so the prefix "
                  "cannot be moved")
endif()
message(STATUS "Data folder: <program folder>/${GIMBAL_DATA_FROM_BIN}")
