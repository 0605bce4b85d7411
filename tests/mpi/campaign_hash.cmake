# ctest campaign_mpi_hash (label mpi): the campaign's result files (results.sqlite, results.csv, envelope.csv) are
# byte-identical whether it runs with 1 thread in a plain process or on 2 MPI ranks (1 and 2 threads per rank).
#   cmake -DCLI=… -DMPIRUN="mpirun;--allow-run-as-root;…;-np;2" -DCAMPAIGN=….yaml -DWORK_DIR=… -P campaign_hash.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run_campaign(OUT THREADS [LAUNCHER...]): the campaign into WORK_DIR/OUT, THREADS per process.
function(run_campaign out threads)
  execute_process(COMMAND ${ARGN} ${CLI} campaign ${CAMPAIGN} --out ${WORK_DIR}/${out} --threads ${threads}
                  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr
                  TIMEOUT 240)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "campaign into ${out} failed (${rc}):\n${stdout}\n${stderr}")
  endif()
  # One summary whatever the launcher: under mpirun only rank 0 writes and prints (two would mean two separate
  # 1-rank runs, i.e. MPI was not active).
  string(REGEX MATCHALL "(^|\n)campaign mpi-smoke: " summaries "${stdout}")
  list(LENGTH summaries n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "campaign into ${out}: ${n} summaries printed, not 1:\n${stdout}")
  endif()
endfunction()

function(results_hash out var)
  set(hash "")
  foreach(name results.sqlite results.csv envelope.csv)
    if(NOT EXISTS ${WORK_DIR}/${out}/${name})
      message(FATAL_ERROR "${out}/${name} was not written")
    endif()
    file(SHA256 ${WORK_DIR}/${out}/${name} h)
    string(APPEND hash "${name}=${h} ")
  endforeach()
  set(${var} "${hash}" PARENT_SCOPE)
endfunction()

# The reference: one plain process, 1 thread (no mpirun: MPI stays off).
run_campaign(one 1)
results_hash(one reference)
file(STRINGS ${WORK_DIR}/one/results.csv lines)
list(LENGTH lines n)
if(NOT n EQUAL 25)
  message(FATAL_ERROR "one/results.csv has ${n} lines, not 25 (a header and 24 rows)")
endif()

foreach(threads 1 2)
  run_campaign(mpi${threads} ${threads} ${MPIRUN})
  results_hash(mpi${threads} got)
  if(NOT got STREQUAL reference)
    message(FATAL_ERROR "2 ranks, ${threads} thread(s) each: ${got}\n1 thread:                 ${reference}")
  endif()
  message(STATUS "2 ranks × ${threads} thread(s): ${got}(equal to 1 thread)")
endforeach()
