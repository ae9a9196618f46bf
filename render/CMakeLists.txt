# Headless rendering: OSMesa context, offscreen MuJoCo renderer, overlays, frame clock,
# ffmpeg video encoder and PNG export. Depends on MuJoCo and system libraries only: the runner
# hands it an mjModel/mjData and the overlay values, so it needs neither controller/ nor sim/.
find_package(mujoco REQUIRED)
# Debian's mujocoConfig lists /usr/include/libqhull_r/ as an include directory although
# libmujoco-dev does not need (or pull in) libqhull-dev; CMake refuses imported targets with a
# missing include path, so keep only the directories that exist. The target is local to this
# directory, so other modules' mujoco::mujoco are untouched.
get_target_property(_aerobull_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_aerobull_mujoco_existing_includes)
foreach(dir IN LISTS _aerobull_mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND _aerobull_mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_aerobull_mujoco_existing_includes}")
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# OSMesa, through pkg-config when present, else a plain library + header search.
# libmujoco's GL loader takes the first platform library it finds in the process (EGL, then
# OSMesa, then GLX): link OSMesa and never EGL, or mjr_makeContext fails with "gladLoadGL error".
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(TARGET PkgConfig::OSMESA)
  set(AEROBULL_OSMESA_TARGET PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY NAMES OSMesa)
  find_path(OSMESA_INCLUDE_DIR NAMES GL/osmesa.h)
  if(NOT OSMESA_LIBRARY OR NOT OSMESA_INCLUDE_DIR)
    message(FATAL_ERROR "render/: OSMesa not found (Debian package libosmesa6-dev)")
  endif()
  add_library(aerobull_osmesa INTERFACE)
  target_link_libraries(aerobull_osmesa INTERFACE ${OSMESA_LIBRARY})
  target_include_directories(aerobull_osmesa SYSTEM INTERFACE ${OSMESA_INCLUDE_DIR})
  set(AEROBULL_OSMESA_TARGET aerobull_osmesa)
endif()

add_subdirectory(process)

add_library(aerobull_render
  src/camera_spec.cpp
  src/frame_clock.cpp
  src/offscreen_renderer.cpp
  src/osmesa_context.cpp
  src/overlays.cpp
  src/png_writer.cpp
  src/renderer_startup.cpp
  src/still.cpp
  src/video_encoder.cpp
  src/video_recorder.cpp
)
add_library(aerobull::render ALIAS aerobull_render)
target_include_directories(aerobull_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(aerobull_render
  PUBLIC mujoco::mujoco Threads::Threads aerobull::process  # ffmpeg
  PRIVATE ${AEROBULL_OSMESA_TARGET} PNG::PNG aerobull_warnings)
target_compile_features(aerobull_render PUBLIC cxx_std_17)
