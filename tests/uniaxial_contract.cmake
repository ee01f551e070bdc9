# Uniaxial cases through the CLI: a tiny case (60 particles, fast platens, self-checks relaxed)
# run with its levels branched from one loading path in child processes (--jobs 2) and the plain
# way (every level loads from the fill, in this process: --jobs 1) gives the same flow function
# bit for bit; --out writes result.json, the curves and no leftover checkpoints; bad input exits 2.
# Run as: cmake -DDEMKIT=... -DWORK=... -P uniaxial_contract.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/tiny)

function(run_demkit expect_rc name)
  execute_process(COMMAND ${DEMKIT} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expect_rc})
    message(FATAL_ERROR "${name}: exit ${rc}, expected ${expect_rc} (stderr: ${err})")
  endif()
  message(STATUS "ok  ${name}")
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

set(BODY [=[
  "kind": "uniaxial", "particles": 60, "sigma1": [4000, 8000], "seeds": [3, 4],
  "geometry": { "mould_radius": 2.5e-3, "platen_radius": 3e-3 }, "dt_factor": 0.2, "vtk": false,
  "stages": { "consolidation_speed": 0.02, "unconfined_speed": 0.02, "relax_time": 0.01, "settle_ke_pe": 1e-4,
              "inertial_limit": 1e9, "balance_rel_tol": 1e9, "post_peak_strain": 0.02 }]=])
file(WRITE ${WORK}/tiny/branched.json "{ \"case\": \"tiny/branched\", \"branching\": true, ${BODY} }")
file(WRITE ${WORK}/tiny/plain.json "{ \"case\": \"tiny/plain\", \"branching\": false, ${BODY} }")

run_demkit(0 "branched, 2 processes" run ${WORK}/tiny/branched.json --out ${WORK}/b --jobs 2 --quiet)
run_demkit(0 "plain, in process" run ${WORK}/tiny/plain.json --out ${WORK}/p --jobs 1 --quiet)
file(READ ${WORK}/b/result.json rb)
file(READ ${WORK}/p/result.json rp)
string(JSON fb GET "${rb}" flow_function)
string(JSON fp GET "${rp}" flow_function)
if(NOT fb STREQUAL fp)
  message(FATAL_ERROR "branched and plain flow functions differ:\n${fb}\n---\n${fp}")
endif()
string(JSON nb GET "${rb}" timing level_sphere_steps)
string(JSON np GET "${rp}" timing level_sphere_steps)
if(NOT np GREATER nb)
  message(FATAL_ERROR "the plain way should spend more steps in the level tasks (${np} vs ${nb})")
endif()
message(STATUS "ok  branched == plain bitwise (level sphere-steps ${nb} vs ${np})")
foreach(f seed3/fill.csv seed3/sigma4kPa/confined.csv seed3/sigma4kPa/unloading.csv seed4/sigma8kPa/unconfined.csv)
  if(NOT EXISTS ${WORK}/b/${f})
    message(FATAL_ERROR "missing output ${f}")
  endif()
endforeach()
if(EXISTS ${WORK}/b/work)
  message(FATAL_ERROR "the work directory (checkpoints) was left behind")
endif()
string(JSON sd GET "${rb}" flow_function 0 sigma_u sd)
if(sd STREQUAL "" OR sd STREQUAL "null")
  message(FATAL_ERROR "two seeds must give a sample standard deviation")
endif()

file(WRITE ${WORK}/tiny/bad.json "{ \"case\": \"tiny/bad\", \"branching\": true, \"sigma1\": [8000, 4000], \"kind\": \"uniaxial\" }")
run_demkit(2 "descending sigma1" run ${WORK}/tiny/bad.json --quiet)
if(NOT last_out STREQUAL "")
  message(FATAL_ERROR "bad input printed to stdout")
endif()

# A failed physical self-check is a failed run (exit 1, the message names the check), not an
# internal error (3): in this process and through the child processes of a branched run.
string(REPLACE "\"inertial_limit\": 1e9" "\"inertial_limit\": 1e-9" STRICT "${BODY}")
string(REPLACE "\"seeds\": [3, 4]" "\"seeds\": [3]" STRICT "${STRICT}")
file(WRITE ${WORK}/tiny/strict.json "{ \"case\": \"tiny/strict\", \"branching\": true, ${STRICT} }")
foreach(jobs 1 2)
  execute_process(COMMAND ${DEMKIT} run ${WORK}/tiny/strict.json --jobs ${jobs} --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "self-check: inertial number")
    message(FATAL_ERROR "failed self-check, --jobs ${jobs}: exit ${rc}, expected 1 (stderr: ${err})")
  endif()
  message(STATUS "ok  failed self-check exits 1 (--jobs ${jobs})")
endforeach()
