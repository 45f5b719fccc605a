# app/video (the frame queue, the render thread, the video options of `run`/`render`) is a
# small library of its own, so that tests/video can link it without the program's main().
file(GLOB VIDEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/video/*.cpp)
add_library(rotorsim_video STATIC ${VIDEO_SOURCES})
target_link_libraries(rotorsim_video PUBLIC rotorsim_render CLI11::CLI11 Threads::Threads)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rotorsim ${APP_SOURCES})
target_link_libraries(rotorsim PRIVATE rotorsim_core rotorsim_render rotorsim_video CLI11::CLI11 Threads::Threads)
