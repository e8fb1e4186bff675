# Runs LAUNCH FILE and passes when it exits nonzero naming the missing executable.
execute_process(COMMAND ${LAUNCH} ${FILE} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "grindid-launch succeeded with a missing executable:\n${out}${err}")
endif()
if(NOT err MATCHES "grindid-no-such-program")
  message(FATAL_ERROR "the error does not name the executable:\n${err}")
endif()
