# Runs COMMAND and checks its exit code and output.
#   -DCOMMAND=a|b|c          the command line, arguments separated by |
#   -DEXPECT_FAILURE=ON      the command must exit non-zero (default: must exit 0)
#   -DSTDOUT_REGEX=...       stdout must match
#   -DSTDERR_REGEX=...       stderr must match
#   -DWRITE_FILE=path -DWRITE_CONTENT=text   written before running (malformed inputs)
#   -DCHECK_FILE=path -DCHECK_REGEX=...      a file the command wrote must match
if (DEFINED WRITE_FILE)
  file(WRITE "${WRITE_FILE}" "${WRITE_CONTENT}")
endif ()
string(REPLACE "|" ";" COMMAND "${COMMAND}")
execute_process(COMMAND ${COMMAND}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit: ${result}\nstdout:\n${out}\nstderr:\n${err}")
if (EXPECT_FAILURE)
  if (result EQUAL 0)
    message(FATAL_ERROR "expected a non-zero exit code")
  endif ()
elseif (NOT result EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got ${result}")
endif ()
if (DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_REGEX}'")
endif ()
if (DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  message(FATAL_ERROR "stderr does not match '${STDERR_REGEX}'")
endif ()
if (DEFINED CHECK_FILE)
  file(READ "${CHECK_FILE}" written)
  message(STATUS "${CHECK_FILE}:\n${written}")
  if (NOT written MATCHES "${CHECK_REGEX}")
    message(FATAL_ERROR "${CHECK_FILE} does not match '${CHECK_REGEX}'")
  endif ()
endif ()
