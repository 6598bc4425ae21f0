# One diagnostic test: msspc must reject INPUT with exit status 1, write no output, and
# print what INPUT's CHECK lines say (file:line:col: error: ...), checked by FileCheck.
# With -DEXPECT_STATUS=0 (a warning), it must translate INPUT and print the CHECK lines.
if(NOT DEFINED EXPECT_STATUS)
  set(EXPECT_STATUS 1)
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/out)
execute_process(COMMAND ${MSSPC} ${INPUT} -o ${WORK}/out -- -std=c++17
                RESULT_VARIABLE status ERROR_FILE ${WORK}/stderr.txt OUTPUT_QUIET)
file(READ ${WORK}/stderr.txt diagnostics)
if(NOT status EQUAL EXPECT_STATUS)
  message(FATAL_ERROR "msspc exited with '${status}', expected ${EXPECT_STATUS}; it printed:\n${diagnostics}")
endif()
file(GLOB written ${WORK}/out/*)
if(written AND EXPECT_STATUS EQUAL 1)
  message(FATAL_ERROR "msspc rejected the input but wrote ${written}")
endif()
execute_process(COMMAND ${FILECHECK} --dump-input=fail ${INPUT} --input-file ${WORK}/stderr.txt
                RESULT_VARIABLE check_status)
if(NOT check_status EQUAL 0)
  message(FATAL_ERROR "the diagnostics do not match the CHECK lines of ${INPUT}")
endif()
