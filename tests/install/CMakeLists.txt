# install.relocated: `cmake --install` into a temporary prefix, move the prefix, and run the moved
# program from another folder with no environment variable: headless, and a bundled lecture scene
# by number (relocated.sh).
add_test(NAME install.relocated
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relocated.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${GIMBAL_HAVE_MAN})
set_tests_properties(install.relocated PROPERTIES LABELS install TIMEOUT 180)
