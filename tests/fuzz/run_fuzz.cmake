cmake_minimum_required(VERSION 3.25)
# Runs one libFuzzer target for CTest.
#   cmake -DFUZZER=bin -DTARGET=name -DWORK=dir -DSEEDS=dir -DREGRESSIONS=dir -DDICT=file
#         -DRSS_MB=n -DUNIT_SECONDS=n -DSECONDS=n -P run_fuzz.cmake
# SECONDS > 0: fuzz that long from the seed corpus and the regressions (new inputs go to
#   WORK/corpus, never into the source tree); a crash, leak, timeout or out-of-memory fails the
#   test and its input's path is printed as "fuzz finding: PATH".
# SECONDS = 0: replay every file in REGRESSIONS once (each must pass).
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
set(limits -rss_limit_mb=${RSS_MB} -malloc_limit_mb=${RSS_MB} -timeout=${UNIT_SECONDS})

if(SECONDS EQUAL 0)
  file(GLOB inputs LIST_DIRECTORIES false ${REGRESSIONS}/*)
  list(FILTER inputs EXCLUDE REGEX "/\\.gitkeep$")
  list(LENGTH inputs n)
  if(n EQUAL 0)
    message("fuzz ${TARGET}: no regression inputs in ${REGRESSIONS}")
    return()
  endif()
  # Files (not folders) as arguments: libFuzzer runs each once and exits.
  execute_process(COMMAND ${FUZZER} ${limits} ${inputs}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message("${out}${err}")
    message(FATAL_ERROR "fuzz ${TARGET}: a regression input in ${REGRESSIONS} fails again (exit ${rc})")
  endif()
  message("fuzz ${TARGET}: ${n} regression input(s) pass")
  return()
endif()

file(GLOB old LIST_DIRECTORIES false ${WORK}/artifacts/*)
if(old)
  file(REMOVE ${old})
endif()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${SECONDS} ${limits} -dict=${DICT} -print_final_stats=1
          -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus ${SEEDS} ${REGRESSIONS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(log "${out}${err}")
file(WRITE ${WORK}/fuzz.log "${log}")
# The last status line (coverage, features, corpus, exec/s) and the final stats.
string(REGEX MATCHALL "#[0-9]+[^\n]*(INITED|REDUCE|NEW|pulse|DONE)[^\n]*" status "${log}")
list(POP_BACK status last)
string(REGEX MATCHALL "stat::[a-z_]+:[ ]*[0-9]+" stats "${log}")
string(REPLACE ";" "\n" stats "${stats}")
file(GLOB findings LIST_DIRECTORIES false ${WORK}/artifacts/*)
if(NOT rc EQUAL 0 OR findings)
  # libFuzzer's own report (the sanitizer's stack trace) is the end of the log.
  string(LENGTH "${log}" len)
  if(len GREATER 12000)
    math(EXPR from "${len} - 12000")
    string(SUBSTRING "${log}" ${from} -1 log)
  endif()
  # Plain message(): printed as is (FATAL_ERROR text is re-wrapped, which would split the paths).
  message("${log}")
  foreach(f IN LISTS findings)
    message("fuzz finding: ${f}")
  endforeach()
  message("Replay one: ${FUZZER} FILE. Keep it as a regression: copy it into ${REGRESSIONS}/ "
          "under a name that says what it is. Full log: ${WORK}/fuzz.log")
  message(FATAL_ERROR "fuzz ${TARGET}: exit ${rc}, finding(s) above")
endif()
message("fuzz ${TARGET}: ${SECONDS} s, no finding\n${last}\n${stats}")
