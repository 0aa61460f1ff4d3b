# Regenerates every shipped gripper's finger meshes and the demo part and compares them byte for
# byte with the files in the source tree (see CMakeLists.txt beside this file).
file(REMOVE_RECURSE "${WORK_DIR}")
set(failures "")
foreach(pair "default:groove" "pin:pin" "flat_pad:flat" "plate:plate" "bar:bar"
        "thin_pad:thin" "narrow_pad:narrow" "bore:bore" "small_bore:small_bore"
        "washer:washer")
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 gripper)
  list(GET parts 1 design)
  execute_process(COMMAND "${MAKE_GRIPPER}" --design ${design} "${WORK_DIR}/${gripper}"
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND failures "make_default_gripper --design ${design} exited with ${rc}")
    continue()
  endif()
  foreach(side negative positive)
    foreach(kind body contact)
      set(name "finger_${side}_${kind}.stl")
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
                      "${WORK_DIR}/${gripper}/${name}" "${SOURCE_DIR}/grippers/${gripper}/${name}"
                      RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        list(APPEND failures "grippers/${gripper}/${name} differs from --design ${design}'s")
      endif()
    endforeach()
  endforeach()
endforeach()
# A design name the tool does not know is refused (exit code not 0) and writes nothing.
execute_process(COMMAND "${MAKE_GRIPPER}" --design round "${WORK_DIR}/round"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE message)
if(rc EQUAL 0 OR EXISTS "${WORK_DIR}/round" OR NOT message MATCHES "round")
  list(APPEND failures "--design round: exit ${rc}, message '${message}'")
endif()
execute_process(COMMAND "${MAKE_DEMO_PART}" "${WORK_DIR}/stepped_shaft.stl" RESULT_VARIABLE rc
                OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/stepped_shaft.stl"
                "${SOURCE_DIR}/data/demo/stepped_shaft.stl" RESULT_VARIABLE same)
if(NOT rc EQUAL 0 OR NOT same EQUAL 0)
  list(APPEND failures "data/demo/stepped_shaft.stl differs from make_demo_part's (exit ${rc})")
endif()
if(failures)
  string(REPLACE ";" "\n  " text "${failures}")
  message(FATAL_ERROR "shipped meshes:\n  ${text}")
endif()
message(STATUS "10 grippers' finger meshes and the demo part match their generators")
