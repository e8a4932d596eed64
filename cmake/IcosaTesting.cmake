include(GoogleTest)
find_package(GTest REQUIRED)

# icosa_add_gtest(NAME SOURCES s.cpp... [LIBS lib...] [NO_DDS] [SERIAL] [FIXTURE name]
#                 [TIMEOUT s] [COST c])
# One GoogleTest binary; every case becomes a CTest test. Each binary gets a
# DDS domain id of its own (ICOSA_DOMAIN_ID, from 100 up) and a resource lock
# on it, so `ctest -j` never lets two tests share a domain at the same time.
# NO_DDS: the code under test never touches DDS (sim/, coordination/): no domain and no lock,
# so the binary's cases run in parallel.
# SERIAL: run with no other test at all (for tests that look at /dev/shm).
# FIXTURE: every case needs this CTest fixture (FIXTURES_REQUIRED) to have run first.
# TIMEOUT: seconds a case may take (default 120).
# COST: how long a case takes, roughly, in seconds: ctest starts costly cases first, so on a
# fresh build (no timings recorded yet) a long case does not start last and run alone.
# Test code compiles without optimisation: it is mostly GoogleTest's macros and JSON, which
# compile a quarter faster at -O0 than at -O1 (test_cli_commands 13.9 -> 10.1 s) and a third
# faster than at -O2, and the work a test does runs in the -O2 libraries it calls.
function(icosa_fast_to_compile target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O0>)
endfunction()

function(icosa_add_gtest name)
  cmake_parse_arguments(ARG "SERIAL;NO_DDS" "FIXTURE;TIMEOUT;COST" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main icosa_test_support ${ARG_LIBS})
  icosa_fast_to_compile(${name})
  icosa_strict(${name})
  set(properties TIMEOUT ${ARG_TIMEOUT})
  if(NOT ARG_NO_DDS)
    icosa_test_domain(${name} properties)
  endif()
  if(ARG_COST)
    list(APPEND properties COST ${ARG_COST})
  endif()
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(ARG_FIXTURE)
    list(APPEND properties FIXTURES_REQUIRED ${ARG_FIXTURE})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 NO_PRETTY_VALUES PROPERTIES ${properties})
endfunction()

# A DDS domain id of the test binary's own: compiled in (ICOSA_TEST_DOMAIN_ID), set in its
# cases' environment (ICOSA_DOMAIN_ID) and locked while a case runs; appended to the list
# variable named `list_var` (a name of its own: a parameter would hide the caller's variable).
function(icosa_test_domain name list_var)
  get_property(domain GLOBAL PROPERTY ICOSA_NEXT_TEST_DOMAIN)
  if(NOT domain)
    set(domain 100)
  endif()
  if(domain GREATER 232)
    message(FATAL_ERROR "out of DDS domain ids for tests (Fast DDS fails above 232)")
  endif()
  math(EXPR next "${domain} + 1")
  set_property(GLOBAL PROPERTY ICOSA_NEXT_TEST_DOMAIN ${next})
  target_compile_definitions(${name} PRIVATE ICOSA_TEST_DOMAIN_ID=${domain})
  set(${list_var} ${${list_var}} ENVIRONMENT "ICOSA_DOMAIN_ID=${domain}"
                  RESOURCE_LOCK "dds_domain_${domain}" PARENT_SCOPE)
endfunction()
