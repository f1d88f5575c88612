# The committed seed corpus is what make_corpus.cpp writes: runs GENERATOR into OUT_DIR and
# compares every file it writes with the file of the same name in CORPUS_DIR. Other files in
# CORPUS_DIR (crash inputs added by hand) are not compared.
#   cmake -DGENERATOR=... -DOUT_DIR=... -DCORPUS_DIR=... -P check_corpus.cmake
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")
execute_process(COMMAND "${GENERATOR}" "${OUT_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed (exit ${rc})")
endif()
file(GLOB generated RELATIVE "${OUT_DIR}" "${OUT_DIR}/*")
if(NOT generated)
  message(FATAL_ERROR "${GENERATOR} wrote no files")
endif()
set(stale)
foreach(name IN LISTS generated)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT_DIR}/${name}" "${CORPUS_DIR}/${name}"
    RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    list(APPEND stale ${name})
  endif()
endforeach()
if(stale)
  list(JOIN stale " " stale_str)
  message(FATAL_ERROR
    "the seed corpus differs from what the generator writes: ${stale_str}\n"
    "Regenerate it with: ${GENERATOR} ${CORPUS_DIR}")
endif()
