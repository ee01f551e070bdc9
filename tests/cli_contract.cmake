# CLI contract: the stable command forms and bad input (one stderr line naming the field or
# file:line and the rule, exit code 2, nothing on stdout). Run as: cmake -DDEMKIT=... -DWORK=... -P
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY ${WORK})
set(failures 0)

include(${CMAKE_CURRENT_LIST_DIR}/cli_expect.cmake)


set(P ${WORK}/p.json)
file(WRITE ${P} [=[{"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 2.618e-6}]=])

# --- the value to check yourself (issue 2): restitution 0.4, tc 1.6744e-4 s, dmax 3.5153e-6 m
execute_process(COMMAND ${DEMKIT} oracle collision --params ${P} --v0 0.1 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(SEND_ERROR "oracle collision: exit ${rc}")
endif()
string(JSON e GET "${out}" restitution)
string(JSON tc GET "${out}" contact_time)
string(JSON dm GET "${out}" max_overlap)
string(JSON st GET "${out}" stuck)
foreach(pair "e;^0\\.(4|39999999999|40000000000)" "tc;^0\\.0001674(3[5-9]|4[0-4])|^1\\.674(3[5-9]|4[0-4])[0-9]*e-04" "dm;^3\\.515(2[5-9]|3[0-4])[0-9]*e-06" "st;^(OFF|false)$")
  list(GET pair 0 var)
  list(GET pair 1 re)
  if(NOT "${${var}}" MATCHES "${re}")
    message(SEND_ERROR "oracle collision ${var} = ${${var}} does not match ${re}")
  else()
    message(STATUS "ok  oracle collision ${var} = ${${var}}")
  endif()
endforeach()

execute_process(COMMAND ${DEMKIT} oracle capture --params ${P} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(JSON vc GET "${out}" capture_velocity)
if(NOT rc EQUAL 0 OR NOT vc EQUAL 0)
  message(SEND_ERROR "oracle capture without adhesion: rc ${rc}, capture_velocity ${vc} (expected 0)")
endif()

# --- contact path: header and branch column
file(WRITE ${WORK}/path.csv "t,delta\n0,0\n1,1e-5\n2,5e-6\n3,0\n")
file(WRITE ${WORK}/p2.json [=[{"k1": 1000, "k2": 3500, "f0": -0.003, "kadh": 500, "e": 0.4, "mass_star": 2.618e-6}]=])
execute_process(COMMAND ${DEMKIT} contact path --params ${WORK}/p2.json --path ${WORK}/path.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(REPLACE "\n" ";" rows "${out}")
list(GET rows 0 header)
list(GET rows 2 r2)
list(GET rows 3 r3)
list(GET rows 4 r4)
if(NOT rc EQUAL 0 OR NOT header STREQUAL "t,delta,delta_dot,f_hys,f_nd,f_n,branch,delta_p"
   OR NOT r2 MATCHES ",load," OR NOT r3 MATCHES ",adhesive," OR NOT r4 MATCHES ",free,")
  message(SEND_ERROR "contact path output unexpected:\n${out}")
else()
  message(STATUS "ok  contact path header and branches")
endif()

# --- contact path shows a counterexample of `verify plugin` (columns t,delta,delta_dot,v_t, as
# verify/drive_path's path_csv writes it: normal rows, then a tangential ramp holding delta): every
# row with its branch, the ramp rows with the force of the held delta, and a note on stderr that
# v_t is not evaluated (issue 21 item 5).
file(WRITE ${WORK}/cex.csv "t,delta,delta_dot,v_t\n1e-06,0,0,0\n2e-06,1e-05,0,0\n3e-06,5e-06,0,0\n4e-06,5e-06,0,0.01\n5e-06,5e-06,0,0.01\n")
execute_process(COMMAND ${DEMKIT} contact path --params ${WORK}/p2.json --path ${WORK}/cex.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE "\n" ";" rows "${out}")
list(LENGTH rows nrows)
list(GET rows 0 header)
list(GET rows 3 r3)
list(GET rows 4 r4)
list(GET rows 5 r5)
string(REGEX REPLACE "^[^,]*," "" r3f "${r3}")
string(REGEX REPLACE "^[^,]*," "" r4f "${r4}")
string(REGEX REPLACE "^[^,]*," "" r5f "${r5}")
if(NOT rc EQUAL 0 OR NOT nrows EQUAL 7 OR NOT header STREQUAL "t,delta,delta_dot,f_hys,f_nd,f_n,branch,delta_p"
   OR NOT r3 MATCHES ",adhesive," OR NOT r4f STREQUAL r3f OR NOT r5f STREQUAL r3f
   OR NOT err MATCHES "^demkit contact path: note: column 'v_t' is not evaluated .* its 2 rows with v_t != 0")
  message(SEND_ERROR "contact path of a counterexample unexpected (rc ${rc}):\n${out}\nstderr: ${err}")
else()
  message(STATUS "ok  contact path shows a counterexample's rows (${err})")
endif()

# --- bad input
file(WRITE ${WORK}/k2.json [=[{"k1": 1000, "k2": 500, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 1e-6}]=])
expect_fail("k2<k1" "k2: must be >= k1" oracle collision --params ${WORK}/k2.json --v0 0.1)
file(WRITE ${WORK}/unk.json [=[{"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 1e-6, "kn": 5}]=])
expect_fail("unknown key" "kn: unknown key" oracle capture --params ${WORK}/unk.json)
file(WRITE ${WORK}/miss.json [=[{"k1": 1000, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 1e-6}]=])
expect_fail("missing key" "k2: missing" oracle collision --params ${WORK}/miss.json --v0 0.1)
file(WRITE ${WORK}/e.json [=[{"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0, "mass_star": 1e-6}]=])
expect_fail("e=0" "e: must be in \\(0, 1\\]" oracle collision --params ${WORK}/e.json --v0 0.1)
file(WRITE ${WORK}/n.json [=[{"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.5, "n": -1, "mass_star": 1e-6}]=])
expect_fail("n<=0" "n: must be in \\(0, 10\\]" oracle collision --params ${WORK}/n.json --v0 0.1)
file(WRITE ${WORK}/f0.json [=[{"k1": 1000, "k2": 1000, "f0": 0.01, "kadh": 0, "e": 0.5, "mass_star": 1e-6}]=])
expect_fail("f0>0" "f0: must be <= 0" oracle collision --params ${WORK}/f0.json --v0 0.1)
file(WRITE ${WORK}/neg.json [=[{"k1": 1000, "k2": 1000, "f0": 0, "kadh": -3, "e": 0.5, "mass_star": 1e-6}]=])
expect_fail("kadh<0" "kadh: must be >= 0" oracle collision --params ${WORK}/neg.json --v0 0.1)
file(WRITE ${WORK}/nan.json [=[{"k1": NaN, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.5, "mass_star": 1e-6}]=])
expect_fail("NaN" "nan.json:1:[0-9]+: malformed JSON" oracle collision --params ${WORK}/nan.json --v0 0.1)
file(WRITE ${WORK}/bad.csv "t,delta\n0,0\n1,x\n")
expect_fail("bad csv" "bad.csv:3: column 'delta': not a finite number" contact path --params ${P} --path ${WORK}/bad.csv)
expect_fail("v0<=0" "--v0: must be" oracle collision --params ${P} --v0 -1)
expect_fail("no file" "cannot open" oracle collision --params ${WORK}/none.json --v0 1)
expect_fail("unknown option" "" oracle collision --params ${P} --v0 1 --bogus 3)

# check: bad case file exits 2; a failing golden exits 1
file(MAKE_DIRECTORY ${WORK}/single)
file(WRITE ${WORK}/single/c.json [=[{"case": "single/c", "kind": "collision", "law": {"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 2.618e-6}, "v0": 0.1}]=])
file(WRITE ${WORK}/single/c.golden.json [=[{"case": "single/c", "quantities": {"restitution": {"value": 0.5, "abs_tol": 1e-3, "why": "deliberately wrong"}}}]=])
execute_process(COMMAND ${DEMKIT} check ${WORK}/single/c.json RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 1)
  message(SEND_ERROR "check with a wrong golden: exit ${rc}, expected 1")
else()
  message(STATUS "ok  check with a wrong golden fails (exit 1)")
endif()
file(WRITE ${WORK}/single/d.json [=[{"case": "single/d", "kind": "collision", "law": {"k1": 1000, "k2": 1000, "f0": 0, "kadh": 0, "e": 0.4, "mass_star": 2.618e-6}, "v0": 0.1, "dtfactor": 0.1}]=])
expect_fail("case unknown key" "d.json.dtfactor: unknown key" check ${WORK}/single/d.json)
