# cmake -DSRC=... -DIN=version.cpp.in -DOUT=version.cpp -DVCA_VERSION=x.y.z -P VcaGitHash.cmake
# Writes OUT with the git commit of SRC (12 hex digits, "+dirty" with uncommitted changes to
# tracked files; "unknown" without git). configure_file rewrites OUT only when the text changes,
# so an unchanged commit recompiles nothing.
execute_process(COMMAND git -C "${SRC}" rev-parse --short=12 HEAD OUTPUT_VARIABLE VCA_GIT_HASH
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rc EQUAL 0 OR VCA_GIT_HASH STREQUAL "")
  set(VCA_GIT_HASH "unknown")
else()
  execute_process(COMMAND git -C "${SRC}" diff --quiet HEAD -- RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    string(APPEND VCA_GIT_HASH "+dirty")
  endif()
endif()
configure_file("${IN}" "${OUT}" @ONLY)
