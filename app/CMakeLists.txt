add_executable(walklab main.cpp)
target_link_libraries(walklab PRIVATE walklab_biped2d walklab_io CLI11::CLI11)
target_compile_definitions(walklab PRIVATE WALKLAB_VERSION="${PROJECT_VERSION}" WALKLAB_ASSET_DIR="${WALKLAB_ASSET_DIR}")
