# The physics library: no OpenGL, no threads of its own, no files but io/.
# Every .cpp under core/ belongs to it; a new module is a new folder.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rotorsim_core STATIC ${CORE_SOURCES})
target_include_directories(rotorsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorsim_core PUBLIC Eigen3::Eigen fmt::fmt PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
target_compile_definitions(rotorsim_core PUBLIC ROTORSIM_VERSION="${PROJECT_VERSION}")
# `omp simd` reductions in the film's band solver, without OpenMP threads or -ffast-math.
target_compile_options(rotorsim_core PRIVATE -fopenmp-simd)

# Run files (core/io/RunFile) use the HDF5 C API; the waterfall (core/post) uses FFTW3.
find_package(HDF5 REQUIRED COMPONENTS C)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_include_directories(rotorsim_core PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(rotorsim_core PUBLIC ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(rotorsim_core PUBLIC ${HDF5_C_LIBRARIES} PkgConfig::FFTW3)

# The CVODE integrator (core/dynamics/CvodeIntegrator), measured against the project's own
# ROS2 scheme (README, "Time integration"); SUNDIALS 6.4 from Debian.
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
target_link_libraries(rotorsim_core PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
target_compile_definitions(rotorsim_core PUBLIC ROTORSIM_WITH_SUNDIALS)
