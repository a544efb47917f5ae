# Wind models. field/ is a small static helper (space-time interpolation of gridded u/v data)
# shared by the gridded, synthetic and GRIB2 plugins; it links into each plugin, not the host.
add_subdirectory(field)
add_subdirectory(basic)
add_subdirectory(gridded)
add_subdirectory(synthetic)
add_subdirectory(grib2)
