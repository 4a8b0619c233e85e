# cfik_can_replay's command line: exit 2 with a message naming the argument for each kind of
# bad value (--sync-tolerance, --max-gap), good values still work.
if(NOT TARGET cfik_can_replay)
  return()
endif()
add_test(NAME can_replay_bad_arguments
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_arguments.sh ${CMAKE_CURRENT_BINARY_DIR}/replay_args.log
                 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:cfik_can_replay>)
set_tests_properties(can_replay_bad_arguments PROPERTIES LABELS unit TIMEOUT 60)
