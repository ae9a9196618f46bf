# ctest package_deb: cpack the .deb into WORK, check its name, control fields and contents, then
# unpack it with dpkg -x (nothing is installed on the system) and run the unpacked
# usr/bin/aerobull on Case 2. Its Depends must name the package of every library the binary
# links (readelf NEEDED -> ldd path -> dpkg -S), and ffmpeg and gnuplot, which it starts.
cmake_minimum_required(VERSION 3.25)  # IN_LIST
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run_or_fail what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run_or_fail("cpack" ${CPACK} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${WORK}/out)
run_or_fail("dpkg --print-architecture" dpkg --print-architecture)
string(STRIP "${out}" arch)
file(GLOB debs ${WORK}/out/*.deb)
list(LENGTH debs count)
if(NOT count EQUAL 1 OR NOT debs MATCHES "/aerobull_[0-9]+\\.[0-9]+\\.[0-9]+_${arch}\\.deb$")
  message(FATAL_ERROR "expected one aerobull_<version>_${arch}.deb, found: ${debs}")
endif()

run_or_fail("dpkg-deb --info" dpkg-deb --info ${debs})
foreach(field "Package: aerobull" "Architecture: ${arch}" "Depends: ")
  if(NOT out MATCHES "${field}")
    message(FATAL_ERROR "control file has no '${field}':\n${out}")
  endif()
endforeach()
run_or_fail("dpkg-deb -f Depends" dpkg-deb -f ${debs} Depends)
string(STRIP "${out}" depends)
string(REPLACE "," ";" depends_list "${depends}")
set(depends_names)
foreach(entry IN LISTS depends_list)
  string(REGEX MATCHALL "[a-z0-9][a-z0-9.+-]+( \\(|$| \\||,)" names "${entry}")
  string(REGEX REPLACE "[ (|,]" "" names "${names}")
  list(APPEND depends_names ${names})
endforeach()

run_or_fail("dpkg-deb --contents" dpkg-deb --contents ${debs})
foreach(path ./usr/bin/aerobull ./usr/share/aerobull/scenarios/case2.yaml
        ./usr/share/aerobull/models/)
  string(FIND "${out}" " ${path}" at)
  if(at LESS 0)
    message(FATAL_ERROR "package does not contain ${path}:\n${out}")
  endif()
endforeach()
if(out MATCHES " \\./usr/(lib|include)/")
  message(FATAL_ERROR "package ships libraries or headers, it should hold the command only")
endif()

# unpacked, not installed
set(root ${WORK}/root)
run_or_fail("dpkg -x" dpkg -x ${debs} ${root})
set(exe ${root}/usr/bin/aerobull)

# every linked library's package is a dependency
run_or_fail("readelf" readelf -d ${exe})
string(REGEX MATCHALL "\\(NEEDED\\)[^[]*\\[[^]]+\\]" needed "${out}")
run_or_fail("ldd" ldd ${exe})
set(ldd_out "${out}")
foreach(entry IN LISTS needed)
  string(REGEX REPLACE ".*\\[([^]]+)\\]" "\\1" soname "${entry}")
  string(REGEX REPLACE "([.+])" "\\\\\\1" soname_regex "${soname}")  # libstdc++.so.6
  string(REGEX MATCH "${soname_regex} => ([^ ]+)" hit "${ldd_out}")
  if(NOT hit)
    message(FATAL_ERROR "ldd does not resolve ${soname}:\n${ldd_out}")
  endif()
  file(REAL_PATH ${CMAKE_MATCH_1} lib)
  execute_process(COMMAND dpkg -S ${lib} RESULT_VARIABLE rc OUTPUT_VARIABLE owner ERROR_QUIET)
  if(NOT rc EQUAL 0)  # merged /usr: dpkg knows some libraries under /lib only
    string(REGEX REPLACE "^/usr" "" lib "${lib}")
    execute_process(COMMAND dpkg -S ${lib} RESULT_VARIABLE rc OUTPUT_VARIABLE owner ERROR_QUIET)
  endif()
  string(REGEX REPLACE ":.*" "" owner "${owner}")
  if(NOT rc EQUAL 0 OR NOT owner IN_LIST depends_names)
    message(FATAL_ERROR "${soname} (${lib}, package '${owner}') is not in Depends: ${depends}")
  endif()
endforeach()
foreach(program ffmpeg gnuplot-nox)
  if(NOT program IN_LIST depends_names)
    message(FATAL_ERROR "aerobull starts ${program}, Depends does not name it: ${depends}")
  endif()
endforeach()

# the unpacked binary finds its data beside it: a scenario only the unpacked tree has is listed
file(READ ${root}/usr/share/aerobull/scenarios/case2.yaml probe)
string(REGEX REPLACE "\nname: [a-z0-9_]+" "\nname: unpacked_probe" probe "${probe}")
file(WRITE ${root}/usr/share/aerobull/scenarios/unpacked_probe.yaml "${probe}")
run_or_fail("unpacked aerobull list" ${exe} list)
if(NOT out MATCHES "unpacked_probe")
  message(FATAL_ERROR "the unpacked aerobull does not read ${root}/usr/share/aerobull:\n${out}")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/run_case2_check.cmake)
aerobull_check_runs_case2(${exe} ${root} ${WORK}/out/case2 "unpacked")
message(STATUS "${debs}: Depends ${depends}; unpacked aerobull ran case2")
