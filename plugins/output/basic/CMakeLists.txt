# output.csv and output.json: the basic file sinks, one library with two plugins.
vertisim_add_plugin(vertisim_output_basic
  SOURCES csv_sink.cpp json_sink.cpp text_format.cpp
  MANIFEST manifest.cpp)
