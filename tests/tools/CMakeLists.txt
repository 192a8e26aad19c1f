# Tests for src/tools (make_aircraft), and a glTF-Validator check that other tests can reuse.
#
#   aircraft_deterministic  make_aircraft run twice: both outputs byte-identical to each other and
#                           to the committed assets/aircraft.glb (check_aircraft.cmake).
#   aircraft_gltf_validator the Khronos glTF-Validator on assets/aircraft.glb: no errors, warnings,
#                           infos or hints (--strict).
#   gltf_validator_rejects_invalid
#                           a file with an error is reported as one (the check above can fail).
#
# The validator tests need Node.js (`node` on PATH, or -DGIMBAL_NODE_EXECUTABLE=...) and the npm
# package gltf-validator, installed with
#     npm install --prefix <dir> gltf-validator
# where <dir> is the cache variable GIMBAL_GLTF_VALIDATOR_DIR, by default
# ${CMAKE_SOURCE_DIR}/build-tools (git-ignored). The package then sits in
# <dir>/node_modules/gltf-validator; pointing the variable at that node_modules folder works too.
# Where node or the package is missing, the tests are SKIPPED with the reason in their output, never
# passed. The package is looked for again when the tests run: installing it needs no re-configure.

# --- aircraft asset ------------------------------------------------------------------------------
add_test(NAME aircraft_deterministic
         COMMAND ${CMAKE_COMMAND}
                 -DMAKE_AIRCRAFT=$<TARGET_FILE:make_aircraft>
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/aircraft
                 -DCOMMITTED=${CMAKE_SOURCE_DIR}/assets/aircraft.glb
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_aircraft.cmake)

# --- glTF-Validator ------------------------------------------------------------------------------
set(GIMBAL_GLTF_VALIDATOR_DIR "${CMAKE_SOURCE_DIR}/build-tools" CACHE PATH
    "npm --prefix directory holding node_modules/gltf-validator (Khronos glTF-Validator)")
find_program(GIMBAL_NODE_EXECUTABLE NAMES node nodejs DOC "Node.js, to run the glTF-Validator")

if(NOT GIMBAL_NODE_EXECUTABLE)
  message(STATUS "glTF-Validator tests: skipped (node not found; install Node.js)")
elseif(EXISTS "${GIMBAL_GLTF_VALIDATOR_DIR}/node_modules/gltf-validator/package.json" OR
       EXISTS "${GIMBAL_GLTF_VALIDATOR_DIR}/gltf-validator/package.json")
  message(STATUS "glTF-Validator tests: found (${GIMBAL_NODE_EXECUTABLE}, "
                 "${GIMBAL_GLTF_VALIDATOR_DIR})")
else()
  message(STATUS "glTF-Validator tests: skipped (gltf-validator not in "
                 "${GIMBAL_GLTF_VALIDATOR_DIR}; npm install --prefix "
                 "${GIMBAL_GLTF_VALIDATOR_DIR} gltf-validator)")
endif()

# gimbal_add_gltf_validation_test(NAME FILE [--strict | --expect-errors])
# The test fails on any validator error or warning in FILE (.gltf or .glb); --strict: also on an
# info or a hint; --expect-errors: unless FILE has an error. It is skipped, with the reason, where
# node or gltf-validator is missing. Other test folders may call it once this file has been read.
function(gimbal_add_gltf_validation_test name file)
  if(GIMBAL_NODE_EXECUTABLE)
    add_test(NAME ${name}
             COMMAND ${GIMBAL_NODE_EXECUTABLE} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/validate_gltf.mjs
                     --validator ${GIMBAL_GLTF_VALIDATOR_DIR} ${ARGN} ${file})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS gltf-validator)
  else()
    # No node to run a script that could exit 77: skip on the printed reason instead.
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: node (Node.js) not found at configure time; cannot run the glTF-Validator")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:"
                                            LABELS gltf-validator)
  endif()
endfunction()

gimbal_add_gltf_validation_test(aircraft_gltf_validator
                                ${CMAKE_SOURCE_DIR}/assets/aircraft.glb --strict)

# A file with an error (asset.version missing) must be reported as one. --expect-errors rather than
# WILL_FAIL: a script that crashed would "fail" too.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/invalid.gltf "{\"asset\":{}}\n")
gimbal_add_gltf_validation_test(gltf_validator_rejects_invalid
                                ${CMAKE_CURRENT_BINARY_DIR}/invalid.gltf --expect-errors)
