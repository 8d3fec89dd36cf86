# The browser front end of the teaching session (`ilosa teach`, `ilosa view`; docs/teach.md):
# the HTTP/JSON API on cpp-httplib (Debian's libcpp-httplib-dev: its header and shared library,
# found through pkg-config), the real-time
# loop, the scene and field JSON the page draws. The page itself lives in web/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED cpp-httplib)
ilosa_add_library(teach
  SOURCES
    api_requests.cpp
    control_arbiter.cpp
    field_slice.cpp
    run_playback.cpp
    realtime_loop.cpp
    scene_json.cpp
    spacenav_input.cpp
    static_files.cpp
    task_props.cpp
    teach_server.cpp
    view_server.cpp
  PUBLIC_DEPS ilosa::session ilosa::transport ilosa::report ilosa::control ilosa::common
    nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS ${HTTPLIB_LINK_LIBRARIES})
# The library was built with these (TLS, compression): the header must see the same ones.
target_compile_options(ilosa_teach PRIVATE ${HTTPLIB_CFLAGS_OTHER})
target_compile_definitions(ilosa_teach PRIVATE ILOSA_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
