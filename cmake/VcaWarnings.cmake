# vca_set_warnings(target): -Wall -Wextra -Wpedantic on our own code only (third-party headers
# are included as SYSTEM by their imported targets). -Werror when VCA_WERROR is ON (CI).
function(vca_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local)
  if(VCA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# vca_add_module(name SOURCES ... DEPS ...): a static library vca_<name> with public headers in
# <name>/include (included as <vca/<name>/...>).
function(vca_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(vca_${name} STATIC ${ARG_SOURCES})
  add_library(vca::${name} ALIAS vca_${name})
  target_include_directories(vca_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(vca_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  vca_set_warnings(vca_${name})
endfunction()

# vca_add_gtest(name SOURCES ... DEPS ...): one gtest executable, tests discovered at test time.
function(vca_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vca_set_warnings(${name})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${ARG_LABEL}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
