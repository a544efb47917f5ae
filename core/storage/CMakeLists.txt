# The host's SQLite wrapper (sqlite_database.hpp), shared by the study and sweep databases.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(vertisim_storage STATIC sqlite_database.cpp)
target_include_directories(vertisim_storage PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_storage PRIVATE PkgConfig::SQLITE3)
