file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rotorsim ${APP_SOURCES})
target_link_libraries(rotorsim PRIVATE rotorsim_core rotorsim_render CLI11::CLI11 Threads::Threads)
