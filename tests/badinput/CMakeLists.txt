# The bad-input table: cases.txt is the table, badinput.cpp runs it against the
# real gimbal-demo binary and prints it as markdown. One CTest per row, badinput.NAME (label
# badinput); a row that needs a GL context skips where none can be made. TABLE.md is generated:
#   cmake --build BUILD --target update-badinput-table
# and badinput.table_md_up_to_date fails while it differs from what cases.txt gives.
add_executable(badinput badinput.cpp)
target_link_libraries(badinput PRIVATE gimbal_warnings)

set(badinput_table ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
set(badinput_md ${CMAKE_CURRENT_SOURCE_DIR}/TABLE.md)
# A row is a line "name | ..."; re-read when cases.txt changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${badinput_table})
file(STRINGS ${badinput_table} badinput_rows REGEX "^[a-z0-9_]+ \\| ")
foreach(row IN LISTS badinput_rows)
  string(REGEX REPLACE " \\|.*" "" name "${row}")
  add_test(NAME badinput.${name}
           COMMAND badinput --demo $<TARGET_FILE:gimbal-demo>
                   --inputs ${CMAKE_CURRENT_SOURCE_DIR}/inputs
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work --row ${name} ${badinput_table})
  set_tests_properties(badinput.${name} PROPERTIES LABELS badinput SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()

add_test(NAME badinput.table_md_up_to_date
         COMMAND badinput --check-markdown ${badinput_md} ${badinput_table})
set_tests_properties(badinput.table_md_up_to_date PROPERTIES LABELS badinput)
add_custom_target(update-badinput-table
                  COMMAND badinput --markdown ${badinput_table} > ${badinput_md}
                  COMMAND ${CMAKE_COMMAND} -DTABLE=${badinput_md} -DREADME=${CMAKE_SOURCE_DIR}/README.md
                          -DMODE=update -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_table.cmake
                  DEPENDS badinput COMMENT "Writing ${badinput_md} from cases.txt" VERBATIM)
add_test(NAME badinput.readme_table_up_to_date
         COMMAND ${CMAKE_COMMAND} -DTABLE=${badinput_md} -DREADME=${CMAKE_SOURCE_DIR}/README.md
                 -DMODE=check -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_table.cmake)
set_tests_properties(badinput.readme_table_up_to_date PROPERTIES LABELS badinput)
