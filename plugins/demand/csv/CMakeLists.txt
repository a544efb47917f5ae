# demand.csv: passenger arrivals read from a CSV file (time, origin, destination).
vertisim_add_plugin(vertisim_demand_csv
  SOURCES csv_demand.cpp
  MANIFEST manifest.cpp)
