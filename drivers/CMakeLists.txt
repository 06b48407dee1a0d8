# wsdf_drivers: bytes (files, packets, CAN frames) to typed, timestamped measurements.
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
find_package(Boost 1.74 REQUIRED)

add_library(wsdf_drivers STATIC)
target_include_directories(wsdf_drivers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wsdf_drivers PUBLIC wsdf_core ZLIB::ZLIB PkgConfig::PCAP Boost::boost Threads::Threads)
wsdf_target_options(wsdf_drivers)
wsdf_add_subdirectories()
