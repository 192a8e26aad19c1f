# aircraft_deterministic: make_aircraft must write the same bytes on every run, and those bytes must
# be the committed assets/aircraft.glb, so the asset cannot silently go stale.
#
#   cmake -DMAKE_AIRCRAFT=<program> -DOUT_DIR=<scratch dir> -DCOMMITTED=<assets/aircraft.glb>
#         -P check_aircraft.cmake
foreach(var MAKE_AIRCRAFT OUT_DIR COMMITTED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_aircraft.cmake: -D${var}=... is required")
  endif()
endforeach()

file(MAKE_DIRECTORY "${OUT_DIR}")
set(first "${OUT_DIR}/aircraft_run1.glb")
set(second "${OUT_DIR}/aircraft_run2.glb")
foreach(out IN ITEMS "${first}" "${second}")
  file(REMOVE "${out}")
  execute_process(COMMAND "${MAKE_AIRCRAFT}" "${out}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${out}")
    message(FATAL_ERROR "make_aircraft failed (${rc}) writing ${out}")
  endif()
endforeach()

# Fails with `what`, then both files' sizes and SHA-256.
function(fail_differ what a b)
  file(SIZE "${a}" size_a)
  file(SIZE "${b}" size_b)
  file(SHA256 "${a}" sha_a)
  file(SHA256 "${b}" sha_b)
  message(FATAL_ERROR "${what}\n  ${a}: ${size_a} bytes, sha256 ${sha_a}\n"
                      "  ${b}: ${size_b} bytes, sha256 ${sha_b}")
endfunction()

execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${first}" "${second}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail_differ("make_aircraft is not deterministic: two runs wrote different bytes"
              "${first}" "${second}")
endif()

if(NOT EXISTS "${COMMITTED}")
  message(FATAL_ERROR "the committed asset ${COMMITTED} is missing; make it with:\n"
                      "  ${MAKE_AIRCRAFT} ${COMMITTED}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${first}" "${COMMITTED}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  string(CONCAT stale "the committed asset is stale: it differs from what make_aircraft writes "
                      "now. If the generator change is intended, look at the new aircraft and "
                      "regenerate the asset with:\n  ${MAKE_AIRCRAFT} ${COMMITTED}")
  fail_differ("${stale}" "${first}" "${COMMITTED}")
endif()
message(STATUS "make_aircraft: two runs and ${COMMITTED} are byte-identical")
