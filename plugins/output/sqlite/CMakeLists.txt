# output.sqlite: one SQLite database per study; each run appends its rows in one transaction.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
vertisim_add_plugin(vertisim_output_sqlite
  SOURCES sqlite_sink.cpp
  MANIFEST manifest.cpp
  LIBRARIES PkgConfig::SQLITE3)
