# Fails when a source includes a layer above its own (docs/DESIGN.md §2). The layers, bottom up:
#   common                                   core/common
#   physics                                  core/atmosphere, solver, flow, drogue, hose
#   simulation                               core/sim
#   loading                                  core/config (YAML schema, files -> Params)
#   program                                  core/app
#   node                                     node/ (Fast DDS)
#   tools                                    tools/
# A directory's "forbidden" list holds the include prefixes it may not use. Nothing in core/ may
# include DDS headers. Run with -DSOURCE_DIR=<tree>.
set(physics_forbidden core/sim/ core/config/ core/app/ node/ tools/)
set(forbidden_core/common core/atmosphere/ core/solver/ core/flow/ core/drogue/ core/hose/
    ${physics_forbidden})
foreach(dir core/atmosphere core/solver core/flow core/drogue core/hose)
  set(forbidden_${dir} ${physics_forbidden})
endforeach()
set(forbidden_core/sim core/config/ core/app/ node/ tools/)
set(forbidden_core/config core/app/ node/ tools/)
set(forbidden_core/app node/ tools/)
set(forbidden_node tools/)
set(dds_prefixes fastdds/ fastrtps/ aar/idl/)
set(dirs core/common core/atmosphere core/solver core/flow core/drogue core/hose core/sim
         core/config core/app node)

set(bad "")
set(checked 0)
foreach(dir IN LISTS dirs)
  set(forbidden ${forbidden_${dir}})
  if(dir MATCHES "^core/")
    list(APPEND forbidden ${dds_prefixes})
  endif()
  file(GLOB_RECURSE files ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.hpp
       ${SOURCE_DIR}/${dir}/*.h)
  foreach(f IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]*)[\">].*$" "\\1" target
                           "${line}")
      foreach(prefix IN LISTS forbidden)
        string(FIND "${target}" "${prefix}" at)
        if(at EQUAL 0)
          file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
          list(APPEND bad "${rel} includes ${target} (${dir} may not include ${prefix}*)")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "includes against the layers:\n  ${text}")
endif()
message(STATUS "layers: ${checked} files include only their own layer and those below")
